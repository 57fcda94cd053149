#!/usr/bin/env bats
# rig-calibrate and pipelines/calibrate.mk from the outside (the accuracy against the hidden truth is the unit test
# Calibration.TheRecoveredMappingHitsTheTruthWithinHalfADegree: 0.1 degrees at worst up to the horizon, brightness
# within 0.8%).
bats_require_minimum_version 1.5.0
load helpers

@test "rig-calibrate: no arguments print usage and exit 2; --help exits 0" {
  run --separate-stderr rig-calibrate
  [ "$status" -eq 2 ]
  run rig-calibrate --help
  [ "$status" -eq 0 ]
}

@test "calibrate.mk: photographs, then the table; aiming at a table entry's direction gives back its pan and tilt" {
  run make --no-print-directory -f "$ROOT/pipelines/calibrate.mk" SESSION=s STEP_DEG=15 PAN_DEG=0,345 TILT_DEG=135,255 SIZE=128
  [ "$status" -eq 0 ]
  [ "$(jq '.photos | length' s/calibration/fisheye/photos.json)" -eq $((2 * 24 * 9)) ]
  jq -e '.schema == "rf/calibration/1" and .heads == ["left", "right"] and ([.table[] | select(.lit)] | length) > 250' s/calibration.json
  # an entry away from the table's edges: its own direction aims back at it (the interpolation passes through it)
  e=$(jq -c '[.table[] | select(.lit and .head == 0 and .pan_deg == 90 and .tilt_deg == 165)][0]' s/calibration.json)
  a=$(rig-calibrate aim s/calibration.json --theta-deg "$(jq '.theta_rad * 57.29577951308232' <<<"$e")" \
      --phi-deg "$(jq '.phi_rad * 57.29577951308232' <<<"$e")")
  # either the left head, at the entry's own pan and tilt and brightness, or the right one, because it is brighter there
  if [ "$(jq -r .head <<<"$a")" = left ]; then
    jq -e '((.pan_deg - 90) | fabs) < 0.01 and ((.tilt_deg - 165) | fabs) < 0.01' <<<"$a"
    close "$(jq .brightness <<<"$a")" "$(jq .brightness <<<"$e")" 1e-6
  else
    jq -e --argjson e "$e" '.head == "right" and .brightness >= $e.brightness' <<<"$a"
  fi
  # the re-run does nothing
  run make --no-print-directory -f "$ROOT/pipelines/calibrate.mk" SESSION=s STEP_DEG=15 PAN_DEG=0,345 TILT_DEG=135,255 SIZE=128
  [[ "$output" == *"Nothing to be done"* ]]
  # below the horizon no head reaches
  run --separate-stderr rig-calibrate aim s/calibration.json --theta-deg 120
  [ "$status" -eq 1 ]
  [[ "$stderr" == "rig-calibrate: s/calibration.json: no head reaches theta 120"* ]]
}

@test "rig-calibrate fit: a photograph that is not square is one line naming it" {
  make-test-exr wide.exr 64 32 const 1 1 1
  echo '{"schema": "rf/photos/1", "camera": "x", "projection": "fisheye", "heads": ["a"], "step_deg": 10,
         "photos": [{"head": 0, "pan_deg": 0, "tilt_deg": 0, "file": "wide.exr"}]}' > p.json
  run --separate-stderr rig-calibrate fit p.json -o c.json
  [ "$status" -eq 1 ]
  assert_one_line_error rig-calibrate wide.exr "must be square"
  [ ! -e c.json ]
}
