#!/usr/bin/env bats
# pipelines/report.mk: a session folder of several runs becomes one HTML page whose numbers are the session's own.
bats_require_minimum_version 1.5.0
load helpers

small=(WIDTH=16 HEIGHT=16 REF_N=60)
report() { make --no-print-directory -f "$ROOT/pipelines/report.mk" MAPS="$MAP" "$@"; }

setup_file() {
  cd "$BATS_FILE_TMPDIR"
  make -s -f "$ROOT/pipelines/two-level.mk" SESSION=s/adaptive N0=32 ITERATIONS=2 M=4 TOLERANCE=0 "${small[@]}" all two-level >/dev/null 2>&1
  make -s -f "$ROOT/pipelines/fixed.mk" SESSION=s/fixed N=40 "${small[@]}" >/dev/null 2>&1
  make --no-print-directory -f "$ROOT/pipelines/report.mk" SESSION=s MAPS="$MAP" > report.log 2>&1
}

setup() { cd "$BATS_FILE_TMPDIR"; }

@test "report: one page, every image embedded and a real PNG, every section there" {
  grep -q "^report: s/report/index.html" report.log
  for h in Runs Parameters Timings "Fig. 5" "Fig. 6" "Fig. 7" "Fig. 14" "Fig. 15" "Relit in environment maps"; do
    grep -q "<h2>[^<]*$h" s/report/index.html || { echo "no section $h"; return 1; }
  done
  # 2 runs x (Fig. 5 + Fig. 6) + Fig. 7 + 14 + 15 + renders: reference, adaptive, its two-level field, fixed
  [ "$(grep -o '<img src="data:image/png;base64,' s/report/index.html | wc -l)" -eq 11 ]
  grep -o 'base64,[^"]*' s/report/index.html | cut -c8- | while read -r b; do
    [ "$(base64 -d <<<"$b" | head -c 8 | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
  done
  ! grep -q 'src="[^d]' s/report/index.html   # nothing outside the page
}

@test "report: Fig. 7 data are the evaluations: one point per iteration, the last equals the session's own" {
  [ "$(wc -l < s/report/data/adaptive-curve.dat)" -eq 3 ]
  [ "$(cut -d' ' -f1 s/report/data/adaptive-curve.dat | tr '\n' ' ')" = "32 36 40 " ]
  close "$(tail -1 s/report/data/adaptive-curve.dat | cut -d' ' -f2)" "$(jq .total_sse s/adaptive/eval/ref.json)" 1e-12
  close "$(cut -d' ' -f2 s/report/data/fixed-curve.dat)" "$(jq .total_sse s/fixed/eval/ref.json)" 1e-12
  # the two-level field: one point at n + p images, its error sse-eval's
  p=$(jq .two_level.wide s/adaptive/two-level/set.json)
  [ "$(cut -d' ' -f1 s/report/data/adaptive-two-level-curve.dat)" -eq $((40 + p)) ]
  close "$(cut -d' ' -f2 s/report/data/adaptive-two-level-curve.dat)" "$(jq .total_sse s/adaptive/report/eval/two-level.json)" 1e-12
  # more images, less error: the adaptive field improves on its start set
  awk 'NR == 1 {a = $2} END {exit !($2 < a)}' s/report/data/adaptive-curve.dat
  # the dashed curve: each iteration's own estimate on the total SSE's scale; none for the last (not analysed) or fixed
  for j in 0 1; do
    e=s/adaptive/report/eval/00$j.json
    close "$(sed -n "$((j + 1))p" s/report/data/adaptive-curve.dat | cut -d' ' -f4)" \
      "$(jq -n --slurpfile v $e --slurpfile r s/adaptive/iter/00$j/errors.json '$r[0].estimated_relative_error * $v[0].total_sse / $v[0].relative_sse')" 1e-12
  done
  [ "$(tail -1 s/report/data/adaptive-curve.dat | cut -d' ' -f4)" = "?" ]
  [ "$(cut -d' ' -f4 s/report/data/fixed-curve.dat)" = "?" ]
}

@test "report: Fig. 15 edges: Euler's count for a triangulated disc, sorted, wide ends from the two-level set" {
  v=$(jq '.vertices | length' s/fixed/iter/000/tri.json)
  b=$(jq '.boundary | length' s/fixed/iter/000/tri.json)
  [ "$(wc -l < s/report/data/fixed-edges.dat)" -eq $((3 * v - 3 - b)) ]
  sort -g -c s/report/data/fixed-edges.dat
  awk '{if ($2 <= p || $2 >= 100) exit 1; p = $2}' s/report/data/fixed-edges.dat
  wide=$(jq '[.directions[] | select(.kernel == "wide")] | length' s/adaptive/two-level/set.json)
  [ "$wide" -gt 0 ]
  [ "$(awk '$3 == 1' s/report/data/adaptive-edges.dat | wc -l)" -gt 0 ]
  [ "$(awk '$3 == 1' s/report/data/fixed-edges.dat | wc -l)" -eq 0 ]
  [ "$(awk '$4 == "wide"' s/report/data/adaptive-set.dat | wc -l)" -eq "$wide" ]
}

@test "report: the kernel table is kernel-spectrum's; timings add up to the logs; render errors are sse-eval's" {
  grep -q "<td>narrow</td><td class=n>$(jq .v10 s/report/data/spectrum-narrow.json)</td>" s/report/index.html
  total=$(find s/fixed/log -name '*.json' -exec cat {} + | jq -s 'map(.seconds) | add * 100 | round / 100')
  grep -q "<th>fixed</th><th>all</th><th class=n>[0-9]*</th><th class=n>$total</th>" s/report/index.html
  rel=$(jq '.relative_sse * 1e5 | round / 1e5' s/adaptive/report/compare/two-level-studio.json)
  grep -q "adaptive two-level: relative SSE $rel<" s/report/index.html
  # the two-level field relit differs from the narrow one
  ! cmp -s s/adaptive/report/renders/studio.exr s/adaptive/report/renders/two-level-studio.exr
}

@test "report: a re-run does nothing; a folder without a session is one clear line" {
  run report SESSION=s
  [ "$status" -eq 0 ]
  [[ "$output" == *"Nothing to be done"* ]]
  mkdir -p empty
  run --separate-stderr report SESSION=empty
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"empty: no session.json here or one level down; run a pipeline first (make demo)"* ]]
}
