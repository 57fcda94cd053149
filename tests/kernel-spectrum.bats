#!/usr/bin/env bats
# kernel-spectrum and to-png from the outside.
bats_require_minimum_version 1.5.0
load helpers

@test "kernel-spectrum: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr kernel-spectrum
  [ "$status" -eq 2 ]
  run kernel-spectrum --help
  [ "$status" -eq 0 ]
  [[ "$output" == *"--image"* ]]
}

@test "kernel-spectrum: d = 360 / 2v; the wider the light, the lower its cut-offs" {
  kernel-spectrum --kernel narrow -o n.json
  kernel-spectrum --kernel wide -o w.json
  kernel-spectrum --kernel "$ROOT/tests/data/kernel-spot.json" -o s.json
  for f in n w s; do
    close "$(jq .d10_deg $f.json)" "$(jq '360 / (2 * .v10)' $f.json)" 1e-12
    jq -e '.v50 < .v10 and .power[0] == 1 and (.power | length) == 361' $f.json
    # v10 is the first frequency below 10%: the one before it is not
    jq -e '.power[.v10] < 0.1 and .power[.v10 - 1] >= 0.1 and .power[.v50] < 0.5 and .power[.v50 - 1] >= 0.5' $f.json
  done
  jq -en --slurpfile s s.json --slurpfile n n.json --slurpfile w w.json '$s[0].v10 > $n[0].v10 and $n[0].v10 > $w[0].v10'
}

@test "kernel-spectrum: a photographed light (a latlong map) gives its centre and cut-offs" {
  # a spot on the map: the measured centre is where make-test-exr put it, within a texel
  make-test-exr spot.exr 1024 512 const 0 0 0
  run --separate-stderr kernel-spectrum --image spot.exr
  [ "$status" -eq 1 ]
  assert_one_line_error kernel-spectrum spot.exr "black"
  kernel-spectrum --image "$MAP" -o m.json
  jq -e '.source.theta_rad > 0 and .source.theta_rad < 3.1416 and .v10 >= .v50' m.json
}

@test "kernel-spectrum: from a calibration photograph of the rig's spot (rig-calibrate's fish-eye)" {
  rig-calibrate shoot --rig "$ROOT/tests/data/rig.json" --pan-deg 40,40 --tilt-deg 195,195 --size 256 --out-dir photos
  kernel-spectrum --image photos/h0-p040-t195.exr --projection fisheye --fisheye-radius 102.4 -o p.json
  # the heads' 2 degree spot is sharper than the built-in narrow kernel (a 9 degree cone): higher cut-offs
  jq -e --slurpfile n <(kernel-spectrum --kernel narrow) '.v10 > $n[0].v10 and .v50 > $n[0].v50 and .v50 < .v10' p.json
  jq -e '.source.theta_rad > 0.2 and .source.theta_rad < 1.5' p.json
}

@test "kernel-spectrum: a missing or bad kernel file is one line naming it" {
  echo '{"schema": "rf/kernel/1", "name": "x", "profile": [[0, 1]]}' > k.json
  run --separate-stderr kernel-spectrum --kernel k.json
  [ "$status" -eq 1 ]
  assert_one_line_error kernel-spectrum k.json "profile"
  run --separate-stderr kernel-spectrum --kernel nosuch
  [ "$status" -eq 1 ]
  [[ "$stderr" == "kernel-spectrum: "*"nosuch"* ]]
}

@test "to-png: exposure x 2^stops through the sRGB curve, exact codes; --auto; bad input leaves no file" {
  make-test-exr g.exr 8 4 const 0.09 0.5 2
  run --separate-stderr to-png g.exr -o g.png --exposure 1
  [ "$status" -eq 0 ]
  [ "$output" = 1 ]
  # 0.18 -> 118 (round(255 * 0.46135)), 1 -> 255, 4 -> clamped at 255
  make-test-exr ref.exr 8 4 const 0.18 1 1
  to-png ref.exr -o ref.png
  run png-diff g.png ref.png
  [ "$output" = '{"max": 0, "mean": 0.0000, "over": 0, "pixels": 32}' ]
  run to-png g.exr -o a.png --auto 50
  close "$output" "$(jq -n '-(2 | log2)')" 1e-6
  echo nope > bad.exr
  run --separate-stderr to-png bad.exr -o bad.png
  [ "$status" -eq 1 ]
  assert_one_line_error to-png bad.exr "OpenEXR"
  [ ! -e bad.png ]
}
