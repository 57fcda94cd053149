#!/usr/bin/env bats
# scheme-fit (an interpolating RBF fitted to a sparse capture by leave-one-out) and its use by weights and sse-eval
# (--rbf), on the real RTI capture in tests/data; the pipelines' SCHEME=auto.
bats_require_minimum_version 1.5.0
load helpers

LP="$ROOT/tests/data/rti/loewenkopf/dirs.lp"

setup() {
  cd "$BATS_TEST_TMPDIR"
  lp-import "$LP" -o imp 2>/dev/null
  triangulate imp/set.json -o imp/tri.json
}

@test "scheme-fit: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr scheme-fit
  [ "$status" -eq 2 ]
  run scheme-fit --help
  [ "$status" -eq 0 ]
}

@test "scheme-fit: the barycentric leave-one-out equals sse-eval --loo; the RBF's equals leaving each light out for real" {
  scheme-fit imp/tri.json --images imp/images -o s.json
  jq -e '.scheme == "rbf" and (.ids | length) == 60 and .width_rad > 0 and .tried > 0 and (.degree == 0 or .degree == 1)' s.json
  # barycentric: the same number by sse-eval's own path (images read there, not inner products)
  sse-eval imp/tri.json --images imp/images --loo -o loo.json
  close "$(jq .loo.barycentric s.json)" "$(jq .relative_sse loo.json)" 1e-9
  # the RBF with the chosen parameters (Rippa's closed form): for three lights, the field without it, the same
  # parameters, predicting it through sse-eval --rbf
  for id in 0 17 42; do
    jq --argjson id "$id" '.directions |= map(select(.id != $id))' imp/set.json > w.json
    jq --argjson id "$id" '.directions |= map(select(.id == $id))' imp/set.json > o.json
    triangulate w.json -o wt.json
    jq --argjson id "$id" '.ids |= map(select(. != $id))' s.json > ws.json
    sse-eval wt.json --images imp/images --rbf ws.json --reference o.json --reference-images imp/images -o e.json
    close "$(jq .total_sse e.json)" "$(jq --argjson id "$id" '.per_direction[] | select(.id == $id) | .rbf' s.json)" 1e-6
    jq -e '.scheme == "rbf" and .rbf.file == "ws.json"' e.json
  done
  # totals are the sums over the lights, relative to the images' energy (the sum of the loo.json's references)
  jq -n -e --slurpfile s s.json --slurpfile l loo.json '
    ($l[0].total_sse / $l[0].relative_sse) as $energy
    | ((([$s[0].per_direction[].rbf_nested] | add) / $energy) - $s[0].loo.rbf_nested | fabs) < 1e-9 * $s[0].loo.rbf_nested
    and $s[0].loo.rbf_nested >= $s[0].loo.rbf * 0.9'
}

@test "weights --rbf: the weights of a light sum to its energy; relight uses them as any weights" {
  scheme-fit imp/tri.json --images imp/images -o s.json
  weights imp/tri.json --rbf s.json --map "$ROOT/tests/data/envmaps/studio.exr" -q -o w.json
  jq -e '.scheme == "rbf" and .rbf.file == "s.json"' w.json
  jq -e '.totals as $t | [0, 1, 2] | all(($t.sum_k[.] - $t.upper[.] | fabs) <= 1e-9 * $t.upper[.])' w.json
  relight w.json --images imp/images -q -o r.exr
  [ -s r.exr ]
  # at a query: every light weighs in, the weights sum to one
  weights imp/tri.json --rbf s.json --at-deg 30,40 -o l.json
  jq -e '.queries[0].in == "rbf" and (.queries[0].ids | length) == 60 and ((.queries[0].lambda | add) - 1 | fabs) < 1e-9' l.json
}

@test "scheme-fit, weights --rbf, sse-eval --rbf: bad input" {
  scheme-fit imp/tri.json --images imp/images -o s.json
  # a fit of another field
  jq '.directions |= .[:40]' imp/set.json > small.json
  triangulate small.json -o small-tri.json
  run --separate-stderr weights small-tri.json --rbf s.json --at-deg 30,40
  [ "$status" -eq 1 ]
  assert_one_line_error weights s.json "ids: is the fit of another field (60 directions; this one has 40 or other ids): run scheme-fit on this field"
  # --loo with --rbf: the nested error is scheme-fit's
  run --separate-stderr sse-eval imp/tri.json --images imp/images --loo --rbf s.json
  [ "$status" -eq 2 ]
  [[ "$stderr" == *"not with --loo: scheme-fit reports the RBF's leave-one-out error"* ]]
  # too many directions for the RBF
  run --separate-stderr scheme-fit imp/tri.json --images imp/images --max-directions 50 -o t.json
  [ "$status" -eq 1 ]
  assert_one_line_error scheme-fit imp/tri.json "60 directions: the RBF is for sparse captures (at most 50, --max-directions)"
  [ ! -e t.json ]
}

@test "fixed.mk SCHEME=auto on a replay capture: the RBF relights and is evaluated; the summary puts it beside barycentric" {
  run --separate-stderr make --no-print-directory -f "$ROOT/pipelines/fixed.mk" SESSION=s N=28 CAMERA=replay:imp SCHEME=auto summary
  [ "$status" -eq 0 ] || { echo "$stderr"; return 1; }
  [[ "$output" == *"scheme     auto: a Gaussian RBF over the 28 directions, width "*"nested leave-one-out relative error "*" against barycentric "* ]]
  jq -e '.scheme == "rbf"' s/light/studio.json
  jq -e '.scheme == "rbf" and .references == 30' s/eval/ref.json
  # the held-out error of the RBF, recomputed by sse-eval from the session's files
  (cd s && sse-eval iter/000/tri.json --images images --rbf scheme.json --reference ref/set.json --reference-images ref/images -o ../e.json)
  close "$(jq .total_sse e.json)" "$(jq .total_sse s/eval/ref.json)" 1e-12
  # the report evaluates it barycentric (the RBF is the final field's), and its Runs table says so
  make --no-print-directory -f "$ROOT/pipelines/report.mk" SESSION=s MAPS="$ROOT/tests/data/envmaps/studio.exr" >/dev/null 2>&1
  jq -e '.scheme == "solid-angle"' s/report/eval/000.json
  grep -q "interpolated barycentric (solid-angle) at every iteration: the RBF SCHEME=auto fitted is for the final field" s/report/index.html
}
