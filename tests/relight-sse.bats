#!/usr/bin/env bats
# relight and sse-eval from the outside, checked against each other and against direct renders.
bats_require_minimum_version 1.5.0
load helpers

setup() {
  cd "$BATS_TEST_TMPDIR"
  fixed-pattern -n 40 -o set.json
  triangulate set.json -o tri.json
  mkdir images
  rig-render --scene figure --set set.json --out-dir images --width 20 --height 20
}

@test "relight: a light on a captured direction gives back that image exactly" {
  jq '{schema: "rf/lights/1", lights: [{theta_rad: .directions[5].theta_rad, phi_rad: .directions[5].phi_rad, rgb: [1, 1, 1]}]}' set.json > l.json
  weights tri.json --lights l.json -o w.json
  relight w.json --images images -o relit.exr
  id=$(jq '.directions[5].id' set.json)
  close "$(sse-eval --render relit.exr --against images/$id.exr | jq .total_sse)" 0 1e-9
}

@test "relight: linear: twice the light is twice the image, half floats within half precision" {
  weights tri.json --map "$MAP" -o w.json 2>/dev/null
  weights tri.json --map "$MAP" --scale 2 -o w2.json 2>/dev/null
  relight w.json --images images -o a.exr
  relight w2.json --images images -o b.exr
  relight w.json --images images --half -o h.exr
  # b = 2a exactly when |b - a|^2 / |a|^2 = 1 (to float rounding)
  close "$(sse-eval --render b.exr --against a.exr | jq .relative_sse)" 1 1e-6
  rel=$(sse-eval --render h.exr --against a.exr | jq .relative_sse)
  jq -en --argjson r "$rel" '$r < 1e-6'  # half: 11-bit significand, relative squared error below (2^-11)^2
  RF_THREADS=1 relight w.json --images images -o a1.exr
  cmp a.exr a1.exr  # the same bytes with one thread
}

@test "relight: a point-light sequence writes numbered frames" {
  mkdir seq
  relight tri.json --images images --sequence-deg 50,0,5,0.5 --out-dir seq
  [ "$(ls seq | wc -l)" -eq 11 ]
  [ -s seq/frame_0010.exr ]
}

@test "sse-eval: the field against itself is exact, against denser references it is not" {
  run --separate-stderr sse-eval tri.json --images images --reference set.json --reference-images images
  [ "$status" -eq 0 ]
  close "$(echo "$output" | jq .total_sse)" 0 1e-20   # lambda = 1 at every captured direction
  # ... and it says that such a reference is not held out
  [[ "$stderr" == *"a reference direction is one of the field's own"* ]]
  jq -e '.closest_reference_deg == 0' <<<"$output"
  fixed-pattern -n 100 --seed 9 -o ref.json
  mkdir refimg
  rig-render --scene figure --set ref.json --out-dir refimg --width 20 --height 20
  sse-eval tri.json --images images --reference ref.json --reference-images refimg -o e.json
  [ "$(jq '.per_direction | length' e.json)" -eq 100 ]
  close "$(jq '[.per_direction[].sse] | add' e.json)" "$(jq .total_sse e.json)" 1e-12
  jq -e '.relative_sse > 0.001 and .relative_sse < 1' e.json
  # a region and a box filter reduce the pixels compared
  sse-eval tri.json --images images --reference ref.json --reference-images refimg --roi 2,2,16,16 --box 4 -o b.json
  [ "$(jq .pixels b.json)" -eq 16 ]
}

@test "sse-eval and relight: missing images, different sizes, NaN pixels, another kernel" {
  fixed-pattern -n 10 --seed 3 -o ref.json
  mkdir refimg
  rig-render --scene figure --set ref.json --out-dir refimg --width 24 --height 24
  echo '{"old": 1}' > e.json
  run --separate-stderr sse-eval tri.json --images images --reference ref.json --reference-images refimg -o e.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"is 24x24, the other images of the field are 20x20"* ]]
  [ "$(cat e.json)" = '{"old": 1}' ]
  rm refimg/*
  rig-render --scene figure --kernel wide --set ref.json --out-dir refimg --width 20 --height 20
  run --separate-stderr sse-eval tri.json --images images --reference ref.json --reference-images refimg -o e.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"kernel: is wide, the other images were taken with narrow"* ]]
  # on purpose (a two-level field against a narrow reference): --any-kernel, and the error is positive
  sse-eval tri.json --images images --reference ref.json --reference-images refimg --any-kernel -o e.json
  jq -e '.total_sse > 0 and .references == 10' e.json
  weights tri.json --map "$MAP" -o w.json 2>/dev/null
  rm images/3.exr
  run --separate-stderr relight w.json --images images -o r.exr
  [ "$status" -eq 1 ]
  assert_one_line_error relight images/3.exr "no such file"
  [ ! -e r.exr ]
  make-test-exr images/3.exr 20 20 nan
  run --separate-stderr relight w.json --images images -o r.exr
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"is NaN"* ]]
}
