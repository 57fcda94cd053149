#!/usr/bin/env bats
# The rig through the wire (hardware in the loop): the pipelines' DMX goes to a real receiver, and an exec camera
# photographs what the receiver holds, decoded through the virtual rig's hidden geometry, not what the capture
# meant to light. A session run so must give the images of CAMERA=rig RIG_CAMERA=sim DMX=sim; a frame not kept
# alive past the receiver's timeout is caught; a killed session resumes without taking a bracket twice.
bats_require_minimum_version 1.5.0
load helpers

# heads as fast as the test wants (the travel model's waits are real on a real back end)
setup_file() {
  cd "$BATS_FILE_TMPDIR"
  cp -r "$ROOT/tests/data/fixtures" .
  jq '.heads[] |= (.pan_speed_deg_s = 4000 | .tilt_speed_deg_s = 4000 | .settle_s = 0.02)' "$ROOT/tests/data/rig.json" > fast-rig.json
  # a small adaptive session on the rig (a script, so that it also runs inside olad's network namespace)
  cat > adaptive <<SH
#!/usr/bin/env bash
exec make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SCENE=board CAMERA=rig RIG="$BATS_FILE_TMPDIR/fast-rig.json" \\
  N0=12 M=6 ITERATIONS=2 CAL_N=6 CAL_STEP_DEG=30 CAL_SIZE=96 REF_N=10 WIDTH=24 HEIGHT=24 EXPOSURES_MS=20,200 \\
  MIN_EXPOSURE_MS=20 "\$@"
SH
  chmod +x adaptive
  # the virtual rig's own session, to compare with
  ./adaptive SESSION=sim DMX=sim RIG_CAMERA=sim >/dev/null
}
setup() {
  cd "$BATS_FILE_TMPDIR"
  export DMXCAM_BIN="$ROOT/bin" DMXCAM_SCENE=board DMXCAM_RIG=rig/rig.json DMXCAM_WIDTH=24 DMXCAM_HEIGHT=24
}
netns_ok() {
  [ "$(id -u)" -eq 0 ] || skip "needs root for a network namespace (unshare -n) with a TAP device"
  command -v olad >/dev/null && command -v setpriv >/dev/null || skip "OLA is not installed (scripts/install-deps installs ola)"
  id olad >/dev/null 2>&1 || skip "no user olad (Debian's ola package creates it)"
  unshare -n bash -c 'ip tuntap add dev t0 mode tap' 2>/dev/null || skip "this machine allows no network namespace with a TAP device"
}
# every image of session A is the image of session B with the same id: the same universe gave the same light
same_images() {  # A B
  local n=0
  for f in "$2"/images/*.exr; do
    exr-rel "$1/images/$(basename "$f")" "$f" 1e-4 1e9 | jq -e '(.scale - 1 | fabs) < 1e-3 and .worst < 1e-3' >/dev/null ||
      { echo "$(basename "$f") differs: $(exr-rel "$1/images/$(basename "$f")" "$f" 1e-4 1e9)"; return 1; }
    n=$((n + 1))
  done
  [ "$n" -eq "$(ls "$1"/images | wc -l)" ] && [ "$n" -ge 24 ]
}

@test "rig over olad: calibration and an adaptive session, the DMX through a real olad, photographed as olad holds it, are the virtual rig's" {
  netns_ok
  cd "$BATS_FILE_TMPDIR"
  run --separate-stderr unshare -n "$ROOT/tests/tools/olad-netns" ola env DMXCAM_SOURCE=olad DMXCAM_LOG="$PWD/ola-shots.log" \
    ./adaptive SESSION=ola DMX=ola:1 RIG_CAMERA="exec:$ROOT/tests/tools/dmx-camera" FISHEYE_CAMERA="exec:$ROOT/tests/tools/dmx-camera"
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  # the calibration's fish-eye photographs were taken of the spots where olad's universe put them
  [ "$(grep -c '^fisheye ' ola-shots.log)" -eq "$(jq '.photos | length' ola/calibration/fisheye/photos.json)" ]
  jq -e '.dmx == "ola:1" and (.camera | startswith("exec:"))' ola/calibration/fisheye/photos.json
  cmp <(jq -c .samples ola/calibration.json) <(jq -c .samples sim/calibration.json)
  same_images ola sim
  jq -e '.dmx == "ola:1" and .schema == "rf/aim/1"' ola/shots/3/aim.json
  jq -e '.camera | startswith("rig:exec:")' ola/iter/002/capture.json
  cmp <(jq -c '.directions' ola/iter/002/set.json) <(jq -c '.directions' sim/iter/002/set.json)
  # the reference and the error against it are the same too
  cmp <(jq -c '.totals' ola/eval/ref.json) <(jq -c '.totals' sim/eval/ref.json) || close "$(jq .totals.relative_sse ola/eval/ref.json)" "$(jq .totals.relative_sse sim/eval/ref.json)" 1e-3
}

@test "rig over E1.31: the capture keeps the frame alive through a slow camera; without it the receiver's timeout is caught" {
  cd "$BATS_FILE_TMPDIR"
  mkdir -p ka && cd ka
  cp -r ../sim/rig ../sim/calibration.json ../sim/response.json .
  fixed-pattern -n 2 --seed 5 -o set.json
  "$ROOT/tests/tools/e131-receiver" held.json & rpid=$!
  for _ in $(seq 50); do [ -e held.json.ready ] && break; sleep 0.1; done
  # a camera that takes 3 s per frame (longer than E1.31's 2.5 s network data loss timeout)
  export DMXCAM_SOURCE=file:held.json DMXCAM_DELAY_S=3
  run --separate-stderr capture set.json --camera "exec:$ROOT/tests/tools/dmx-camera" --dmx sacn:127.0.0.1:1 \
    --exposures-ms 20 --min-exposure-ms 20 --width 24 --height 24 -o capture.json
  [ "$status" -eq 0 ] || { echo "$stderr"; kill $rpid; false; }
  [ "$(jq .packets held.json)" -ge 6 ]   # resent about every second while the camera worked
  # the same images as the sim camera (same universe, same noise)
  mkdir sim && cp -r rig calibration.json response.json set.json sim/ && rm -f sim/rig-state.json
  (cd sim && capture set.json --camera sim:board --exposures-ms 20 --min-exposure-ms 20 --width 24 --height 24 -o capture.json)
  for id in $(jq '.directions[].id' set.json); do
    exr-rel images/$id.exr sim/images/$id.exr 1e-4 1e9 | jq -e '(.scale - 1 | fabs) < 1e-3 and .worst < 1e-3'
  done
  # without the keep-alive the receiver drops the source before the first frame is taken: the capture stops there
  rm -rf images shots capture.json rig-state.json
  run --separate-stderr capture set.json --camera "exec:$ROOT/tests/tools/dmx-camera" --dmx sacn:127.0.0.1:1 \
    --keep-alive-s 0 --exposures-ms 20 --min-exposure-ms 20 --width 24 --height 24 -o capture.json
  kill $rpid
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"dmx-camera: no DMX for "*" s: the receiver dropped the source (E1.31 network data loss after 2.5 s)"* ]]
  [[ "$stderr" == *"capture: $ROOT/tests/tools/dmx-camera: the exec camera failed (exit 1) for the frame of 1/50 s"* ]]
  [ ! -e capture.json ] && [ ! -e images/0.exr ] && [ ! -e shots/0/bracket.json ]
}

@test "rig over olad: killed mid-capture, a re-run resumes; no bracket is taken twice, and the images are the virtual rig's" {
  netns_ok
  cd "$BATS_FILE_TMPDIR"
  # the rig calibrated as before (the calibration through olad is the test above): this one is about the captures
  mkdir -p k && cp -r ola/rig ola/calibration ola/calibration.json k/
  ola=(unshare -n "$ROOT/tests/tools/olad-netns" ola env DMXCAM_SOURCE=olad DMXCAM_LOG="$PWD/kill-shots.log"
       ./adaptive SESSION=k DMX=ola:1 RIG_CAMERA="exec:$ROOT/tests/tools/dmx-camera" FISHEYE_CAMERA="exec:$ROOT/tests/tools/dmx-camera")
  # killed (SIGKILL to its whole process group, olad too, as a power cut) twice, at different points, then run to the end
  for t in 5 11; do
    run timeout -s KILL "$t" "${ola[@]}"
  done
  [ -s kill-shots.log ]
  run --separate-stderr "${ola[@]}"
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  same_images k sim
  # each direction's first frame was taken once, except at most the one bracket each kill cut short
  # (the log: a line per frame, the bracket's folder and the frame's number)
  twice=$(awk '$2 == 0 {n[$1]++} END {for (b in n) if (n[b] > 1) print b}' kill-shots.log | wc -l)
  echo "brackets begun twice: $twice of $(awk '$2 == 0' kill-shots.log | sort -u | wc -l)"
  [ "$twice" -le 2 ]
  [ "$(awk '$2 == 0' kill-shots.log | sort -u | wc -l)" -eq $(( $(ls k/images | wc -l) + $(ls k/ref/images | wc -l) )) ]
}

@test "rig: what stops a session is one line, nothing is half-written, and a re-run after the fix resumes" {
  cd "$BATS_FILE_TMPDIR"
  mkdir -p bad && cd bad
  cp -r ../sim/rig ../sim/calibration.json ../sim/response.json .
  fixed-pattern -n 3 --seed 5 -o set.json
  # olad not running
  run --separate-stderr capture set.json --dmx ola:1 --camera sim:board --plan plan.json -o capture.json
  [ "$status" -eq 1 ]
  assert_one_line_error capture ola:1 "olad is not running (nothing answers on localhost:9010): start it"
  [ ! -e rig-state.json ] && [ ! -e capture.json ] && [ ! -e plan.json ]
  # a head that cannot reach a direction (below the horizon)
  jq '.directions += [{"id": 9, "theta_rad": 2.6, "phi_rad": 0.5, "kernel": "narrow"}]' set.json > low.json
  run --separate-stderr capture low.json --camera sim:board --plan plan.json -o low-capture.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == "capture: low.json: "*"no head reaches"* ]]
  [ ! -e plan.json ] && [ ! -e low-capture.json ] && [ ! -e images/9.exr ]
  # a camera that fails mid-session (unplugged): the images before it are kept, the manifest is not written ...
  cat > flaky <<SH
#!/bin/sh
[ "\$RF_ID" != 2 ] || [ -e plugged ] || { echo "camera: not found on the USB bus" >&2; exit 1; }
"$ROOT/bin/hdr-shoot" --camera sim:board --rig rig/rig.json --rig-state rig-state.json --id "\$RF_ID" --first-frame "\$RF_FRAME" \
  --exposures-ms "\$(python3 -c 'import sys; print(float(sys.argv[1]) * 1000)' "\$RF_EXPOSURE_S")" --min-exposure-ms 1000000 \
  --width 24 --height 24 --out-dir .flaky 2>/dev/null && mv .flaky/frame-\$RF_FRAME.png "\$RF_OUT"
SH
  chmod +x flaky
  rm -rf images shots rig-state.json
  run --separate-stderr capture set.json --camera exec:./flaky --plan plan.json -o capture.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"camera: not found on the USB bus"* ]]
  [[ "$stderr" == *"capture: ./flaky: the exec camera failed (exit 1) for the frame of "* ]]
  [ ! -e capture.json ] && [ ! -e shots/2/bracket.json ]
  [ "$(ls images | wc -l)" -eq "$(jq '[.shots[].id] | index(2)' plan.json)" ]   # those before it in the plan's order
  # ... and after the fix the re-run takes only what is missing
  touch plugged
  ls shots/*/bracket.json > taken.txt 2>/dev/null || true
  cp -r shots shots.before
  run --separate-stderr capture set.json --camera exec:./flaky --plan plan.json -o capture.json
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  jq -e '.images | length == 3' capture.json
  for b in $(cat taken.txt); do cmp "$b" "shots.before/${b#shots/}"; done
}

@test "capture: a step with nothing left to shoot needs no receiver (a stopped session carried on, a re-run after the last bracket)" {
  cd "$BATS_FILE_TMPDIR"
  mkdir -p done && cd done
  cp -r ../sim/rig ../sim/calibration.json ../sim/response.json .
  fixed-pattern -n 3 --seed 5 -o set.json
  capture set.json --camera sim:board --plan plan.json -o first.json 2>/dev/null  # through the sim DMX: every image
  cp images/1.exr one.exr
  # olad is not running: with every image there the step sends no frame, so it needs none ...
  run --separate-stderr capture set.json --dmx ola:1 --camera sim:board --plan plan.json -o again.json
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  cmp <(jq -S .images first.json) <(jq -S .images again.json)
  # ... nor with every bracket taken and one still to merge (killed between the last bracket and its merge)
  rm images/1.exr
  run --separate-stderr capture set.json --dmx ola:1 --camera sim:board --plan plan.json -o merged.json
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  cmp one.exr images/1.exr
  # ... and with a bracket to take it does: the one line, and nothing written
  rm -r images/2.exr shots/2
  run --separate-stderr capture set.json --dmx ola:1 --camera sim:board --plan plan.json -o shot.json
  [ "$status" -eq 1 ]
  assert_one_line_error capture ola:1 "olad is not running (nothing answers on localhost:9010): start it"
  [ ! -e shot.json ] && [ ! -e images/2.exr ] && [ ! -e shots/2 ]
}

@test "capture: no arguments print usage and exit 2; --help exits 0; olad with nothing patched is one line" {
  run --separate-stderr capture
  [ "$status" -eq 2 ]
  run capture --help
  [ "$status" -eq 0 ]
  netns_ok
  cd "$BATS_FILE_TMPDIR"
  mkdir -p unpatched && cd unpatched
  cp -r ../sim/rig ../sim/calibration.json ../sim/response.json .
  fixed-pattern -n 2 --seed 5 -o set.json
  run --separate-stderr unshare -n "$ROOT/tests/tools/olad-netns" ola-unpatched \
    capture set.json --camera sim:board --dmx ola:1 -o capture.json
  [ "$status" -ne 0 ]
  [[ "$stderr" == "capture: ola:1: olad has no output port patched to universe 1 ("*"): the heads would see no frame; patch an output to it"* ]]
  [ ! -e rig-state.json ] && [ ! -e capture.json ] && [ ! -e images/0.exr ]
}

@test "rig: DRY_RUN=1 plans and aims the first set and prints each aim; nothing is photographed" {
  cd "$BATS_FILE_TMPDIR"
  run --separate-stderr make -s --no-print-directory -f "$ROOT/pipelines/fixed.mk" SESSION=dry CAMERA=rig \
    RIG="$BATS_FILE_TMPDIR/fast-rig.json" N=8 CAL_STEP_DEG=30 CAL_SIZE=96 SCENE=board DRY_RUN=1
  [ "$status" -eq 0 ] || { echo "$stderr"; false; }
  [ "$(grep -c '^capture: id [0-9]*: theta .* (dry run: no shutter)$' <<<"$output")" -eq 8 ]
  [ -e dry/calibration.json ] && [ -e dry/rig-state.json ]
  [ ! -e dry/images ] || [ -z "$(ls dry/images)" ]
  [ ! -e dry/response.json ] && [ ! -e dry/iter/000/capture.json ]
  ! ls dry/shots/*/bracket.json 2>/dev/null
}
