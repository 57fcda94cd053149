#!/usr/bin/env bats
# pipelines/fixed.mk: a session from scratch, a no-op re-run, and a run killed mid-way that resumes to the same bytes.
bats_require_minimum_version 1.5.0
load helpers

fixed() { make --no-print-directory -f "$ROOT/pipelines/fixed.mk" WIDTH=24 HEIGHT=24 REF_N=150 "$@"; }

@test "fixed.mk: builds a session, prints its summary, and a re-run does nothing" {
  run fixed SESSION=s N=64 summary
  [ "$status" -eq 0 ]
  [[ "$output" == *"pattern    64 directions (hemisphere mode, 128 charges, seed 1): nearest neighbour min "*", Coulomb energy "* ]]
  [[ "$output" == *"weights    studio.exr"* ]]
  [[ "$output" == *"error      against 150 reference directions"* ]]
  for f in iter/000/set.json iter/000/tri.json iter/000/capture.json light/studio.json maps/studio.exr \
           renders/studio.exr eval/ref.json ref/capture.json; do [ -s "s/$f" ]; done
  [ "$(ls s/images | wc -l)" -eq 64 ]
  jq -e '.set == "iter/000/set.json"' s/iter/000/tri.json  # paths are relative to the session
  run fixed SESSION=s N=64
  [[ "$output" == *"Nothing to be done"* ]]
  # a spiral has no charges, seed or energy: its summary says what it has
  run fixed SESSION=sp N=24 MODE=spiral summary
  [ "$status" -eq 0 ]
  [[ "$output" == *"pattern    24 directions (spiral mode): nearest neighbour min "*"°, mean "*"°"$'\n'* ]]
}

@test "fixed.mk: an empty scene's relative error is printed as undefined" {
  # every reference black: the relative SSE (over the reference's energy, 0) is undefined, and the summary says so
  run --separate-stderr fixed -s SESSION=e SCENE=empty N=32 summary
  [ "$status" -eq 0 ]
  [[ "$output" == *"error      against 150 reference directions: total SSE 0, relative undefined (the references are all black), worst direction 0"* ]]
}

@test "fixed.mk: a lost step is redone alone and the result is byte-identical" {
  fixed SESSION=a N=64 >/dev/null 2>&1
  cp -r a ref
  rm a/light/studio.json
  run fixed SESSION=a N=64
  [[ "$output" != *"fixed-pattern"* && "$output" != *"triangulate"* && "$output" != *"rig-render"* ]]
  [[ "$output" == *"bin/weights"* && "$output" == *"bin/relight"* ]]  # only the weights and what needs them
  diff -r --exclude=log a ref
  rm a/images/7.exr a/iter/000/capture.json
  run fixed SESSION=a N=64
  [[ "$output" == *"rig-render"* && "$output" != *"fixed-pattern"* ]]  # the capture re-takes the lost image
  diff -r --exclude=log a ref
}

@test "fixed.mk: killed while running, a re-run resumes and ends identical to an uninterrupted run" {
  fixed SESSION=ref N=600 >/dev/null 2>&1
  for delay in 0.2 0.5 0.9 1.3; do
    rm -rf k
    (fixed SESSION=k N=600 >/dev/null 2>&1 &
     pid=$!; sleep "$delay"; pkill -KILL -P "$pid" || true; kill -KILL "$pid" 2>/dev/null || true; wait) || true
    # nothing half-written: every manifest present parses
    for f in $(find k -name '*.json' 2>/dev/null); do jq -e . "$f" >/dev/null; done
    fixed SESSION=k N=600 >/dev/null 2>&1
    [ -z "$(find k -name '*.tmp.*')" ]  # the re-run swept the temporaries the kill left
    diff -r --exclude=log k ref
  done
}

@test "fixed.mk: a re-run with other settings stops, naming them, and changes nothing" {
  fixed SESSION=s N=32 >/dev/null 2>&1
  jq -e '.schema == "rf/session/1" and .parameters.N == "32"' s/session.json
  cp -r s before
  run fixed SESSION=s N=40
  [ "$status" -ne 0 ]
  [[ "$output" == *"s/session.json: the session was started with N=32 (now 40); use another SESSION or the same settings"* ]]
  diff -r --exclude=log s before
  run fixed SESSION=s N=32 ROTATE_DEG=30 LIGHT=turned   # another light in the same session is fine
  [ "$status" -eq 0 ]
  [ -s s/light/turned.json ]
  # a session an older build started (it recorded no LENS_RADIUS): the default goes on, another value is refused
  jq 'del(.parameters.LENS_RADIUS)' s/session.json > old.json && mv old.json s/session.json
  rm -rf before && cp -r s before
  run fixed SESSION=s N=32 LENS_RADIUS=0.3
  [ "$status" -ne 0 ]
  [[ "$output" == *"s/session.json: the session was started by an older build, which did not record LENS_RADIUS=0.3 and ran with the default; use another SESSION or leave it at the default"* ]]
  diff -r --exclude=log s before
  run fixed SESSION=s N=32
  [ "$status" -eq 0 ]
}

@test "fixed.mk CAMERA=hdr-sim: every image merged from a bracket with the session's recovered response" {
  run fixed SESSION=h N=24 CAMERA=hdr-sim CAL_N=8 REF_N=30 WIDTH=32 HEIGHT=32
  [ "$status" -eq 0 ]
  [[ "$output" != *"pixels saturated in every frame"* ]]   # the brackets went on where they had to
  jq -e '.converged and .brackets == 8' h/response.json
  [ "$(ls h/shots | wc -l)" -eq 24 ] && [ "$(ls h/ref/images-shots | wc -l)" -eq 30 ]   # a bracket per direction
  jq -e '.camera == "hdr-sim:bottle" and (.images | length) == 24' h/iter/000/capture.json
  # the exposures given, then (where highlights saturate at 20 ms) each added one a quarter of the one before
  jq -e '([.frames[:4][].label] == ["1/50", "0.08", "1/5", "1"]) and
         ([.frames[].exposure_s] | . as $f | [range(4; length)] | all(. as $k | $f[$k] == (if $k == 4 then 0.02 else $f[$k - 1] end) / 4))' \
    h/shots/5/bracket.json
  jq -s -e 'map(.frames | length) | (min == 4) and (max <= 8)' h/shots/*/bracket.json
  # a merged image against the direct render of its direction: the same up to one scale, the camera's noise
  # (about 1%) and a response from only 8 small brackets (4% off at code 64): measured 3.9% on average
  t=$(jq '.directions[] | select(.id == 5) | .theta_rad * 57.29577951308232' h/iter/000/set.json)
  p=$(jq '.directions[] | select(.id == 5) | .phi_rad * 57.29577951308232' h/iter/000/set.json)
  rig-render --theta-deg "$t" --phi-deg "$p" --width 32 --height 32 -o direct.exr
  jq -e '.mean < 0.05' <<<"$(exr-rel h/images/5.exr direct.exr 1.2e-3 1.05)"
  run fixed SESSION=h N=24 CAMERA=hdr-sim CAL_N=8 REF_N=30 WIDTH=32 HEIGHT=32
  [[ "$output" == *"Nothing to be done"* ]]
  # with no exposure below 20 ms allowed, the directions whose bracket went on above stay clipped, and the capture
  # names them in one line (the same seeds: the same frames)
  run --separate-stderr fixed SESSION=c N=24 CAMERA=hdr-sim CAL_N=8 REF_N=30 WIDTH=32 HEIGHT=32 MIN_EXPOSURE_MS=20
  [ "$status" -eq 0 ]
  want=$(for f in h/shots/*/bracket.json; do jq -r 'select(.frames | length > 4) | .id' "$f"; done | sort -n | tr '\n' ' ')
  echo "extended: $want; stderr: $stderr"
  [ -n "$want" ]
  line=$(grep '^capture: .* of 24 images' <<<"$stderr")
  [[ "$line" == "capture: $(wc -w <<<"$want") of 24 images have pixels saturated in every frame (ids "* ]]
  got=$(sed 's/.*(ids \([0-9 ]*\).*/\1/' <<<"$line" | tr ' ' '\n' | sort -n | tr '\n' ' ')
  [ "$got" = "$want" ]
}

@test "fixed.mk CAMERA=rig-sim: calibrated heads aimed over DMX, brackets, merged, the brightness divided out" {
  run fixed SESSION=r N=24 CAMERA=rig-sim CAL_N=8 CAL_STEP_DEG=15 REF_N=30 WIDTH=32 HEIGHT=32
  [ "$status" -eq 0 ]
  jq -e '.converged and .brackets == 8' r/response.json
  jq -e '.heads == ["left", "right"]' r/calibration.json
  [ "$(ls r/shots | wc -l)" -eq 24 ]
  jq -e '.schema == "rf/aim/1" and (.head == "left" or .head == "right") and .dmx == "sim" and .brightness > 0.3' r/shots/3/aim.json
  # after dividing by the brightness factor, every image is the same multiple of the direct render of its
  # direction: the tent's fall-off (2x) is gone up to the calibration, the response and the noise (measured 3%)
  for i in 1 9 17; do
    t=$(jq ".directions[] | select(.id == $i) | .theta_rad * 57.29577951308232" r/iter/000/set.json)
    p=$(jq ".directions[] | select(.id == $i) | .phi_rad * 57.29577951308232" r/iter/000/set.json)
    rig-render --theta-deg "$t" --phi-deg "$p" --width 32 --height 32 -o d$i.exr
    exr-rel r/images/$i.exr d$i.exr 1.2e-3 1.05 | jq .scale
  done > scales.txt
  jq -s -e '(max / min) < 1.06' scales.txt
  run fixed SESSION=r N=24 CAMERA=rig-sim CAL_N=8 CAL_STEP_DEG=15 REF_N=30 WIDTH=32 HEIGHT=32
  [[ "$output" == *"Nothing to be done"* ]]
}
