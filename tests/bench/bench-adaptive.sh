#!/usr/bin/env bash
# make bench-adaptive: the paper's Fig. 7 on the virtual rig. Adaptive (256 + 16 j, to 1024) against fixed
# patterns (256, 384, 512, 768, 1025) on bottle, board and figure with the narrow kernel, against 2000 references
# of the same scene; refine-next time beside the error; the Delaunay edge-angle percentiles of the final sets
# (Fig. 15). CSV in build/bench/.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}
RES=${RES:-48}
REF_N=${REF_N:-2000}
SCENES=${SCENES:-bottle board figure}
mkdir -p "$OUT" "$W"
now() { date +%s.%N; }
CSV=$OUT/adaptive.csv
echo "method,scene,n,total_sse,relative_sse,refine_s,capture_s" > "$CSV"
printf "%-9s %-7s %5s %12s %10s %10s %10s\n" method scene n "total SSE" relative refine_s capture_s
for scene in $SCENES; do
  R=$W/ref-$scene-$RES
  if [ ! -s "$R/capture.json" ]; then
    mkdir -p "$R/images"
    "$B/fixed-pattern" -n "$REF_N" --seed 1000 -o "$R/set.json"
    "$B/rig-render" --scene $scene --set "$R/set.json" --out-dir "$R/images" --width $RES --height $RES -q --record "$R/capture.json"
  fi
  evaluate() { "$B/sse-eval" "$1" --images "$2" --reference "$R/set.json" --reference-images "$R/images" -q; }
  # fixed patterns
  for n in 256 384 512 768 1025; do
    S=$W/fixed-$scene-$RES-$n
    rm -rf "$S"
    mkdir -p "$S/images"
    "$B/fixed-pattern" -n $n -o "$S/set.json"
    t0=$(now)
    "$B/rig-render" --scene $scene --set "$S/set.json" --out-dir "$S/images" --width $RES --height $RES -q
    cs=$(echo "$(now) - $t0" | bc)
    "$B/triangulate" "$S/set.json" -o "$S/tri.json"
    e=$(evaluate "$S/tri.json" "$S/images")
    printf "%-9s %-7s %5d %12.3f %10.5f %10s %10.2f\n" fixed $scene $n "$(jq .total_sse <<<"$e")" "$(jq .relative_sse <<<"$e")" - "$cs"
    echo "fixed,$scene,$n,$(jq .total_sse <<<"$e"),$(jq .relative_sse <<<"$e"),,$cs" >> "$CSV"
  done
  # adaptive: 48 iterations of 16 from 256, the paper's settings (no tolerance: it runs to 1024)
  A=$W/adaptive-$scene-$RES
  rm -rf "$A"
  # The pipeline runs the tools through timing wrappers: one line per refine-next and per capture, in order.
  TB=$W/timed-bin; rm -rf "$TB"; mkdir -p "$TB"; : > "$W/times.log"
  for t in "$B"/*; do ln -s "$t" "$TB/"; done
  for t in refine-next rig-render; do
    rm "$TB/$t"
    printf '#!/usr/bin/env bash\nexec /usr/bin/time -a -o %q -f "%s %%e" %q "$@"\n' "$W/times.log" "$t" "$B/$t" > "$TB/$t"
    chmod +x "$TB/$t"
  done
  t0=$(now)
  make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" BIN="$TB" SCENE=$scene N0=256 ITERATIONS=48 M=16 \
    TOLERANCE=0 WIDTH=$RES HEIGHT=$RES "$A/iter/048/capture.json" "$A/iter/048/tri.json" >/dev/null 2>&1
  total_s=$(echo "$(now) - $t0" | bc)
  for j in 0 8 16 32 48; do
    jj=$(printf %03d $j)
    n=$(jq '.directions | length' "$A/iter/$jj/set.json")
    e=$(evaluate "$A/iter/$jj/tri.json" "$A/images")
    # cumulative to S_j: j refine-next runs and j + 1 captures
    rs=$(awk -v j=$j '$1 == "refine-next" && ++k <= j { s += $2 } END { printf "%.2f", s }' "$W/times.log")
    cs=$(awk -v j=$j '$1 == "rig-render" && ++k <= j + 1 { s += $2 } END { printf "%.2f", s }' "$W/times.log")
    printf "%-9s %-7s %5d %12.3f %10.5f %10s %10s\n" adaptive $scene $n "$(jq .total_sse <<<"$e")" "$(jq .relative_sse <<<"$e")" "$rs" "$cs"
    echo "adaptive,$scene,$n,$(jq .total_sse <<<"$e"),$(jq .relative_sse <<<"$e"),$rs,$cs" >> "$CSV"
  done
  # refine-next alone, iteration 1 against iteration 47: the cost follows the new images (inner products reused)
  for j in 1 47; do
    jj=$(printf %03d $j); nx=$(printf %03d $((j + 1)))
    t0=$(now)
    (cd "$A" && "$B/refine-next" iter/$jj/set.json --tri iter/$jj/tri.json --images images -m 16 --cache iter/$(printf %03d $((j - 1)))/inner.json \
       --errors /tmp/rf-bench-e.json -o /tmp/rf-bench-s.json)
    rs=$(echo "$(now) - $t0" | bc)
    t0=$(now); "$B/triangulate" "$A/iter/$nx/set.json" -o /tmp/rf-bench-t.json; ts=$(echo "$(now) - $t0" | bc)
    printf "  refine-next iteration %2d: %s s (%s pairs computed, %s reused, %s images read); + triangulate %s s: %.3f s per new image (paper: 1.9 s)\n" \
      $j "$rs" "$(jq .pairs_computed /tmp/rf-bench-e.json)" "$(jq .pairs_reused /tmp/rf-bench-e.json)" "$(jq .images_read /tmp/rf-bench-e.json)" "$ts" \
      "$(echo "($rs + $ts) / 16" | bc -l)"
  done
  echo "  whole adaptive session (48 iterations, capture included): $total_s s"
  # Fixed, adaptive and two-level at equal stored images, relit in a real environment map, against the reference
  # relit in the same map (sse-eval --render --against: the metric that compares fields of different kernels).
  make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" SCENE=$scene N0=256 ITERATIONS=48 M=16 \
    TOLERANCE=0 WIDTH=$RES HEIGHT=$RES two-level "$A/renders/studio.exr" >/dev/null 2>&1
  [ -s "$R/tri.json" ] || "$B/triangulate" "$R/set.json" -o "$R/tri.json"
  "$B/weights" "$R/tri.json" --map "$ROOT/tests/data/envmaps/studio.exr" -o "$R/w.json" 2>/dev/null
  "$B/relight" "$R/w.json" --images "$R/images" -q -o "$R/studio.exr"
  F=$W/fixed-$scene-$RES-1025
  "$B/weights" "$F/tri.json" --map "$ROOT/tests/data/envmaps/studio.exr" -o "$F/w.json" 2>/dev/null
  "$B/relight" "$F/w.json" --images "$F/images" -q -o "$F/studio.exr"
  p=$(jq .two_level.wide "$A/two-level/set.json")
  for x in "fixed 1025:$F/studio.exr" "adaptive 1024:$A/renders/studio.exr" "two-level 1024 (p = $p re-recorded wide):$A/renders/studio-two-level.exr"; do
    rel=$("$B/sse-eval" --render "${x#*:}" --against "$R/studio.exr")
    printf "  in studio.exr: %-38s relative SSE against the reference rendering %.5f\n" "${x%%:*}" "$(jq .relative_sse <<<"$rel")"
  done
  # Fig. 15: Delaunay edge angles of the final sets, percentiles, with the narrow kernel's d10% = 2.5 and d50% = 4.286 deg
  for T in "$A/iter/048/tri.json" "$W/fixed-$scene-$RES-1025/tri.json"; do
    jq -r --arg name "$(basename "$(dirname "$(dirname "$T")")")/$(basename "$(dirname "$T")")" '
      (.vertices | map({(.id | tostring): .dir}) | add) as $d
      | [.triangles[].ids | [[.[0],.[1]], [.[1],.[2]], [.[2],.[0]]][] | sort] | unique
      | map([$d[.[0] | tostring], $d[.[1] | tostring]] | (.[0][0]*.[1][0] + .[0][1]*.[1][1] + .[0][2]*.[1][2]) | if . > 1 then 1 else . end | acos * 57.29577951308232)
      | sort | . as $a | [10, 25, 50, 75, 90] | map($a[(length * 0 + ($a | length) * . / 100 | floor)] * 100 | round / 100)
      | "  edge angles \($name): p10 \(.[0])° p25 \(.[1])° p50 \(.[2])° p75 \(.[3])° p90 \(.[4])° (narrow d10% 2.5°, d50% 4.286°)"' "$T"
  done
done
echo "CSV: $CSV"
