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

@test "calibrate.mk: a fish-eye camera that takes brackets (exec frames, as gphoto2's) gives the virtual fish-eye's table; a re-run retakes only what is missing" {
  cal() { make -s --no-print-directory -f "$ROOT/pipelines/calibrate.mk" STEP_DEG=45 PAN_DEG=0,315 TILT_DEG=135,225 SIZE=96 "$@"; }
  cal SESSION=lin
  # the exec camera photographs the spot where the recorded universe put the head, through an 8-bit sRGB camera
  export DMXCAM_BIN="$ROOT/bin" DMXCAM_RIG=rig/rig.json DMXCAM_SOURCE="state:$PWD/br/rig-state.json" DMXCAM_LOG="$PWD/frames.log"
  run --separate-stderr cal SESSION=br FISHEYE_CAMERA="exec:$ROOT/tests/tools/dmx-camera" FISHEYE_EXPOSURES_MS=10,40,200
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ -z "$stderr" ]
  jq -e '.schema == "rf/response/1"' br/calibration/fisheye/response.json >/dev/null
  jq -e '.response == "calibration/fisheye/response.json" and (.photos | length) == 48' br/calibration/fisheye/photos.json >/dev/null
  # every frame taken once: the brackets' frames are the frames the camera was asked for
  [ "$(wc -l < frames.log)" -eq "$(cat br/calibration/fisheye/*/bracket.json | jq -s 'map(.frames | length) | add')" ]
  # the same spots lit; each direction within 0.05 degrees of the linear photograph's (the spot's centroid moves
  # with the 8-bit quantisation of its edge; measured 0.007); the brightness one factor for all (the recovered
  # response has its own unit) within 3% (the 8-bit steps and the response's fit; measured 1.4%)
  jq -en --slurpfile a lin/calibration.json --slurpfile b br/calibration.json '[$a[0].table, $b[0].table] | transpose
    | (map(select(.[0].lit)) | length) as $n | map(select(.[0].lit == .[1].lit)) | length == 48 and $n > 30' >/dev/null
  jq -en --slurpfile a lin/calibration.json --slurpfile b br/calibration.json '[$a[0].table, $b[0].table] | transpose
    | map(select(.[0].lit)) | (map((.[0].theta_rad | sin) * (.[1].theta_rad | sin) * ((.[0].phi_rad - .[1].phi_rad) | cos)
      + (.[0].theta_rad | cos) * (.[1].theta_rad | cos) | [., 1] | min | acos * 57.29577951308232) | max) < 0.05
      and (map(.[1].brightness / .[0].brightness) | max / min) < 1.03' >/dev/null
  # killed before photos.json, with one bracket merged but not written and one cut short after its first frame:
  # the first is merged again, only the second is taken again
  b=br/calibration/fisheye/h1-p045-t135
  rm br/calibration/fisheye/photos.json br/calibration/fisheye/h0-p090-t180.exr $b.exr $b/bracket.json $b/frame-[12].png
  before=$(wc -l < frames.log)
  run --separate-stderr cal SESSION=br FISHEYE_CAMERA="exec:$ROOT/tests/tools/dmx-camera" FISHEYE_EXPOSURES_MS=10,40,200
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(tail -n +$((before + 1)) frames.log | cut -d' ' -f2 | sort -u)" = right ]
  [ "$(tail -n +$((before + 1)) frames.log | wc -l)" -eq "$(jq '.frames | length' $b/bracket.json)" ]
  [ -s br/calibration/fisheye/h0-p090-t180.exr ] && [ -s $b.exr ] && [ -s br/calibration/fisheye/photos.json ]
  # gphoto2 takes brackets only; the virtual fish-eye none
  run --separate-stderr rig-calibrate shoot --rig br/rig/rig.json --camera gphoto2 --out-dir x
  [ "$status" -eq 2 ] && [[ "$stderr" == *"gphoto2 takes brackets: give --exposures-ms"* ]]
  run --separate-stderr rig-calibrate shoot --rig br/rig/rig.json --exposures-ms 10,40 --out-dir x
  [ "$status" -eq 2 ] && [[ "$stderr" == *"one linear photograph"* ]]
}
