#!/usr/bin/env bats
# rig-render from the outside: images with their attributes, a set rendered and resumed, bad input.
bats_require_minimum_version 1.5.0
load helpers

@test "rig-render: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr rig-render
  [ "$status" -eq 2 ]
  run rig-render --help
  [ "$status" -eq 0 ]
  [[ "$output" == *"mirror-sphere"* ]]
}

@test "rig-render: one direction; the empty scene is black, a lit one is not" {
  rig-render --scene diffuse-sphere --kernel wide --theta-deg 79 --phi-deg 0 --width 33 --height 33 -o d.exr
  rig-render --scene empty --theta-deg 79 --width 33 --height 33 -o e.exr
  # |e - d|^2 / |d|^2 = 1 exactly when e is black everywhere (and d is not)
  close "$(sse-eval --render e.exr --against d.exr | jq .relative_sse)" 1 1e-12
  # the same direction renders the same bytes (deterministic, whatever the threads)
  RF_THREADS=1 rig-render --scene diffuse-sphere --kernel wide --theta-deg 79 --phi-deg 0 --width 33 --height 33 -o d1.exr
  cmp d.exr d1.exr
}

@test "rig-render: a set, with a capture manifest; a re-run skips what is there" {
  fixed-pattern -n 12 -o set.json
  mkdir images
  rig-render --scene bottle --set set.json --out-dir images --width 16 --height 16 --record capture.json
  [ "$(jq '.images | length' capture.json)" -eq 12 ]
  jq -e '.camera == "sim:bottle" and .kernel == "narrow" and .width == 16' capture.json
  touch -d '2001-01-01' images/3.exr
  rig-render --scene bottle --set set.json --out-dir images --width 16 --height 16
  [ "$(stat -c %Y images/3.exr)" -lt 1000000000 ]  # not re-rendered
  rig-render --scene bottle --set set.json --id 3 --width 16 --height 16 -o again.exr
  cmp again.exr images/3.exr || [ "$(sse-eval --render again.exr --against images/3.exr | jq .total_sse)" = 0 ]
}

@test "rig-render: bad scene, direction below the horizon, unknown id" {
  run --separate-stderr rig-render --scene teapot --theta-deg 10 -o x.exr
  [ "$status" -eq 2 ]
  run --separate-stderr rig-render --theta-deg 120 -o x.exr
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"below the horizon"* ]]
  [ ! -e x.exr ]
  fixed-pattern -n 5 -o set.json
  run --separate-stderr rig-render --set set.json --id 77 -o x.exr
  [ "$status" -eq 1 ]
  assert_one_line_error rig-render set.json "has no id 77"
}

@test "rig-render: kernels are data: a kernel file renders, a bad one is named" {
  rig-render --kernel "$ROOT/tests/data/kernel-spot.json" --theta-deg 30 --width 8 --height 8 -o k.exr
  [ -s k.exr ]
  echo '{"schema": "rf/kernel/1", "name": "x", "profile": [[0, 1], [0, 1]]}' > bad.json
  run --separate-stderr rig-render --kernel bad.json --theta-deg 30 -o x.exr
  [ "$status" -eq 1 ]
  assert_one_line_error rig-render bad.json "profile[1]: angles must increase"
  [ ! -e x.exr ]
}
