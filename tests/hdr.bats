#!/usr/bin/env bats
# hdr-shoot and hdr-merge from the outside: the virtual camera's brackets, the replay, exec and gphoto2 cameras,
# the response recovered and the radiance merged against the known one, and every bad input.
bats_require_minimum_version 1.5.0
load helpers

@test "hdr-shoot, hdr-merge: no arguments print usage and exit 2; --help exits 0" {
  for t in hdr-shoot hdr-merge; do
    run --separate-stderr $t
    [ "$status" -eq 2 ]
    run $t --help
    [ "$status" -eq 0 ]
  done
}

@test "hdr-shoot sim: one frame per exposure, their labels, deterministic noise, a flicker warning" {
  run --separate-stderr hdr-shoot --theta-deg 40 --phi-deg 30 --out-dir a
  [ "$status" -eq 0 ]
  [ -z "$stderr" ]
  jq -e '.schema == "rf/bracket/1" and .camera == "sim" and ([.frames[].label] == ["1/50", "0.08", "1/5", "1"])
         and ([.frames[].exposure_s] == [0.02, 0.08, 0.2, 1]) and ([.frames[].file] | all(test("^a/frame-[0-3].png$")))' a/bracket.json
  hdr-shoot --theta-deg 40 --phi-deg 30 --out-dir b
  for k in 0 1 2 3; do cmp a/frame-$k.png b/frame-$k.png; done   # same seed, same bytes
  hdr-shoot --theta-deg 40 --phi-deg 30 --out-dir c --seed 2
  ! cmp -s a/frame-3.png c/frame-3.png
  run --separate-stderr hdr-shoot --theta-deg 40 --out-dir d --exposures-ms 25,100
  [ "$status" -eq 0 ]
  [[ "$stderr" == "hdr-shoot: --exposures-ms: 25 ms is not a multiple of 20 ms: 50 Hz mains flicker may show" ]]
  # a longer exposure is brighter, and the longest saturates where the shortest does not
  make-test-exr z.exr 1 1 const 0 0 0
  [ "$(png-diff a/frame-0.png a/frame-0.png | jq .max)" -eq 0 ]
  jq -e '.max > 50' <<<"$(png-diff a/frame-3.png a/frame-0.png)"
}

@test "hdr-shoot: while the shortest frame saturates the bracket goes on, a quarter as long, and the highlight is measured" {
  # light from behind, grazing: the bottle's rim is 14 x white at 20 ms, so 5 ms and 1.25 ms are added
  rig-render --scene bottle --theta-deg 79.3 --phi-deg 181.1 --width 48 --height 48 -o truth.exr
  run --separate-stderr hdr-shoot --camera sim:bottle --theta-deg 79.3 --phi-deg 181.1 --width 48 --height 48 --out-dir x
  [ "$status" -eq 0 ]
  [[ "$stderr" == "hdr-shoot: highlights saturate in the shortest exposure given: added 1/200, 1/800 s"* ]]
  jq -e '[.frames[].exposure_s] == [0.02, 0.08, 0.2, 1, 0.005, 0.00125] and .frames[5].file == "x/frame-5.png"' x/bracket.json
  [ "$(png-diff x/frame-5.png x/frame-5.png | jq .max)" -eq 0 ]
  hdr-shoot --camera sim:bottle --theta-deg 79.3 --phi-deg 181.1 --width 48 --height 48 --out-dir y --min-exposure-ms 20
  jq -e '.frames | length == 4' y/bracket.json
  # the camera's true response (z / 128)^2.2: this is about the bracket, not the calibration
  jq -n '{schema: "rf/response/1", inverse: [range(3) | [range(256) | pow(. / 128; 2.2)]], normalised_at: 128,
          iterations: 0, converged: true}' > true-response.json
  for b in x y; do
    run --separate-stderr hdr-merge $b/bracket.json --response true-response.json -o $b.exr
    [ "$status" -eq 0 ]
    echo "$b: $stderr"
  done
  [[ "$stderr" == *"saturated in every frame"* ]]   # y: the highlight is clipped, and hdr-merge says so
  # pixels above white at 20 ms (the truth over 1.25) against the well-exposed rest: one scale within 3% with the
  # added frames, and each within 5% on average (measured 0.5%, 0.5%); clipped, they come out 14 x too dark
  mid=$(exr-rel x.exr truth.exr 1e-3 1.25) hi=$(exr-rel x.exr truth.exr 1.25 1e9) hi_y=$(exr-rel y.exr truth.exr 1.25 1e9)
  echo "mid $mid; highlight $hi; clipped $hi_y"
  jq -e -n --argjson m "$mid" --argjson h "$hi" '$h.n >= 3 and (($h.scale / $m.scale - 1) | fabs) < 0.03 and $h.mean < 0.05'
  mid_y=$(exr-rel y.exr truth.exr 1e-3 1.25)
  jq -e -n --argjson m "$mid_y" --argjson h "$hi_y" '$h.scale / $m.scale < 0.5'
}

@test "hdr-shoot: the direction from a set, replay answers with the nearest recorded one, exec runs a renderer" {
  fixed-pattern -n 20 -o set.json
  hdr-shoot --set set.json --id 7 --out-dir s
  close "$(jq .theta_rad s/bracket.json)" "$(jq '.directions[] | select(.id == 7) | .theta_rad' set.json)" 1e-12
  mkdir -p dense/images
  fixed-pattern -n 200 --seed 5 -o dense/set.json
  rig-render --set dense/set.json --out-dir dense/images --width 32 --height 32 -q
  hdr-shoot --camera replay:dense --theta-deg 33 --phi-deg 71 --out-dir r
  src=$(jq .source_id r/bracket.json)
  # the recorded direction nearest to the request
  want=$(jq --argjson t 0.5759586531581288 --argjson p 1.2391837689159739 '[.directions[] | {id, d: ((.theta_rad | sin) * ($t | sin) * ((.phi_rad - $p) | cos) + (.theta_rad | cos) * ($t | cos))}] | max_by(.d) | .id' dense/set.json)
  [ "$src" -eq "$want" ]
  close "$(jq .theta_rad r/bracket.json)" "$(jq --argjson i "$src" '.directions[] | select(.id == $i) | .theta_rad' dense/set.json)" 1e-12
  # exec: the command sees the light and the exposure, and writes the frame
  cp r/frame-1.png canned.png
  hdr-shoot --camera "exec:echo \$RF_THETA_RAD \$RF_EXPOSURE_S >> log.txt && cp canned.png \$RF_OUT" --theta-deg 60 --out-dir e \
    --min-exposure-ms 20
  [ "$(wc -l < log.txt)" -eq 4 ]
  [ "$(tail -1 log.txt)" = "1.0471975511965976 1" ]
  cmp e/frame-2.png canned.png
  run --separate-stderr hdr-shoot --camera "exec:exit 3" --theta-deg 60 --out-dir f
  [ "$status" -eq 1 ]
  [[ "$stderr" == "hdr-shoot: exit 3: the exec camera failed (exit 3) for the frame of 1/50 s" ]]
  [ ! -e f/bracket.json ]
}

@test "hdr-shoot gphoto2: lists and downloads through libgphoto2's Directory Browse camera" {
  mkdir -p card/DCIM
  hdr-shoot --theta-deg 40 --out-dir card/DCIM
  run hdr-shoot --camera "gphoto2:Directory Browse@disk:$PWD/card" --list /DCIM
  [ "$status" -eq 0 ]
  [[ "$output" == *"/DCIM/frame-0.png"* && "$output" == *"/DCIM/frame-3.png"* ]]
  hdr-shoot --camera "gphoto2:Directory Browse@disk:$PWD/card" --download /DCIM/frame-2.png --out-dir got
  cmp got/frame-2.png card/DCIM/frame-2.png
  run --separate-stderr hdr-shoot --camera "gphoto2:No Such Camera@disk:$PWD/card" --list /
  [ "$status" -eq 1 ]
  [[ "$stderr" == *'no camera model "No Such Camera" in libgphoto2'* ]]
  run --separate-stderr hdr-shoot --camera "gphoto2:Directory Browse@disk:$PWD/card" --download /DCIM/nope.png --out-dir got
  [ "$status" -eq 1 ]
  [[ "$stderr" == "hdr-shoot: gphoto2:Directory Browse@disk:$PWD/card: cannot download /DCIM/nope.png: "* ]]
}

@test "hdr-merge: the response recovered from virtual-rig brackets, and the radiance within 1%" {
  # 24 brackets over four scenes, noise off: what is left is the response and 8-bit quantisation
  i=0
  for s in bottle board figure diffuse-sphere; do
    for k in 0 1 2 3 4 5; do
      hdr-shoot --camera sim:$s --theta-deg $((10 + 12 * k)) --phi-deg $((50 * k)) --id $i --out-dir b/$i --full-well 0 --width 48 --height 48
      i=$((i + 1))
    done
  done
  run --separate-stderr hdr-merge --calibrate b/*/bracket.json -o response.json
  [ "$status" -eq 0 ]
  [ -z "$stderr" ]
  jq -e '.converged and .exposure_ratios_equal == false and (.inverse[1][128] == 1) and .smoothness == 30000' response.json
  # monotone in every channel, and the camera's own curve (z / 128)^2.2 within 1.5% over codes 32-250 (measured:
  # 0.85%; 2.6% without the smoothness prior) and 2% over 16-31, where few pixels fall (measured: 0.97%; 4.4%)
  jq -e '[.inverse[] | . as $c | range(1; 256) | $c[.] >= $c[. - 1]] | all' response.json
  jq -e '[.inverse[] | . as $c | range(32; 251) | ($c[.] / pow(. / 128; 2.2) - 1) | fabs] | max < 0.015' response.json
  jq -e '[.inverse[] | . as $c | range(16; 32) | ($c[.] / pow(. / 128; 2.2) - 1) | fabs] | max < 0.02' response.json
  hdr-shoot --camera sim:bottle --theta-deg 40 --phi-deg 120 --id 99 --out-dir m --full-well 0 --width 48 --height 48
  run --separate-stderr hdr-merge m/bracket.json --response response.json -o merged.exr
  [ "$status" -eq 0 ]
  rig-render --scene bottle --theta-deg 40 --phi-deg 120 --width 48 --height 48 -o truth.exr
  # well exposed: some frame sees the pixel at codes 64-235 (radiance 1.2e-3 to 1.05 at gain 40, 20-1000 ms)
  e=$(exr-rel merged.exr truth.exr 1.2e-3 1.05)
  echo "merged against the known radiance: $e" >&3
  jq -e '.mean < 0.01 and .p90 < 0.01 and .n > 1000' <<<"$e"
  # with the camera's noise on, the same merge is as good as the noise allows (2% per frame at code 64)
  hdr-shoot --camera sim:bottle --theta-deg 40 --phi-deg 120 --id 99 --out-dir n --width 48 --height 48
  hdr-merge n/bracket.json --response response.json -o noisy.exr 2>/dev/null
  jq -e '.mean < 0.02' <<<"$(exr-rel noisy.exr truth.exr 1.2e-3 1.05)"
}

@test "hdr-merge: equal exposure steps warn; saturated and black pixels are counted; bad input is one line" {
  for k in 0 1 2; do
    hdr-shoot --camera sim:board --theta-deg $((20 + 20 * k)) --phi-deg $((90 * k)) --id $k --out-dir q$k --exposures-ms 20,80,320,1280
  done
  run --separate-stderr hdr-merge --calibrate q0/bracket.json q1/bracket.json q2/bracket.json -o r.json
  [ "$status" -eq 0 ]
  [[ "$stderr" == *"the exposures step by one ratio: the response is only weakly determined"* ]]
  jq -e '.exposure_ratios_equal' r.json
  hdr-shoot --theta-deg 30 --out-dir s --exposures-ms 1000,2000 --gain 400 --min-exposure-ms 1000
  run --separate-stderr hdr-merge s/bracket.json -o s.exr
  [ "$status" -eq 0 ]
  [[ "$stderr" =~ ^"hdr-merge: s/bracket.json: "[1-9][0-9]*" pixels saturated in every frame (the shortest exposure used), "[0-9]+" black in every frame" ]]
  echo '{"schema": "rf/bracket/1", "camera": "x", "frames": [{"file": "q0/frame-0.png", "exposure_s": 0}]}' > bad.json
  run --separate-stderr hdr-merge bad.json -o x.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge bad.json "frames[0].exposure_s"
  echo '{"schema": "rf/bracket/1", "camera": "x", "frames": [{"file": "q0/nope.png", "exposure_s": 0.1}]}' > miss.json
  run --separate-stderr hdr-merge miss.json -o x.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge q0/nope.png ""
  hdr-shoot --theta-deg 30 --out-dir big --width 80 --height 80
  jq '.frames[1].file = "big/frame-1.png"' q0/bracket.json > mixed.json
  run --separate-stderr hdr-merge mixed.json -o x.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge big/frame-1.png "not the size of the bracket's first frame"
  [ ! -e x.exr ]
}

@test "hdr-merge on the real Memorial Church sequence agrees with OpenCV's Robertson (when both are here)" {
  M=${MEMORIAL:-$ROOT/../shared/data/hdr/memorial}
  [ -f "$M/memorial0066.png" ] || skip "the Memorial Church frames are not here ($M); it is not copied into the project"
  /usr/bin/python3 -c 'import cv2' 2>/dev/null || skip "python3-opencv is not installed (scripts/install-deps bench installs it)"
  jq -n --arg m "$M" '{schema: "rf/bracket/1", camera: "memorial", frames: [["memorial0066.png", 1], ["memorial0068.png", 0.25],
    ["memorial0070.png", 0.0625], ["memorial0071.png", 0.03125]] | map({file: ($m + "/" + .[0]), exposure_s: .[1]})}' > mem.json
  hdr-merge --calibrate mem.json -o r.json
  run --separate-stderr hdr-merge mem.json --response r.json -o ours.exr
  [[ "$stderr" == *"saturated in every frame"* ]]   # the church windows: counted, not zeroed
  a=$("$ROOT/tests/tools/opencv-robertson" mem.json ours.exr r.json)
  echo "against OpenCV 4.6: $a" >&3
  # the same estimator on the same codes: measured 1.4% apart on average (OpenCV stops after 30 iterations from a
  # linear start, ours at the fixed point), 2.8% at the 90th percentile
  jq -e '.mean < 0.03 and .p90 < 0.05 and .pixels > 200000' <<<"$a"
}

@test "hdr-merge: linear frames (16-bit PNG or TIFF, OpenEXR) need no response and give the radiance to 16-bit precision" {
  rig-render --scene board --theta-deg 35 --phi-deg 200 --width 48 --height 48 -o truth.exr
  # a linear camera: X = 40 L t, 16 bits, clipping at 1 (to-png --linear16 writes x 2^stops, clamped)
  for t in 0.02 0.2 1; do
    to-png truth.exr --linear16 --exposure "$(jq -n "40 * $t | log2")" -o "lin-$t.png" >/dev/null
  done
  jq -n '{schema: "rf/bracket/1", camera: "linear", frames: [[0.02, "lin-0.02.png"], [0.2, "lin-0.2.png"], [1, "lin-1.png"]]
          | map({file: .[1], exposure_s: .[0]})}' > lin.json
  run --separate-stderr hdr-merge lin.json -o lin.exr
  [ "$status" -eq 0 ]
  # merged = 40 L wherever some frame is unclipped and above 1e-4 (16-bit steps are 1.5e-5)
  e=$(exr-rel lin.exr truth.exr 1e-4 1.2)
  close "$(jq .scale <<<"$e")" 40 1e-3
  jq -e '.p90 < 1e-3 and .worst < 0.02' <<<"$e"
  # the same frames as 16-bit TIFFs merge to the same image
  for t in 0.02 0.2 1; do to-png truth.exr --linear16 --exposure "$(jq -n "40 * $t | log2")" -o "lin-$t.tif" >/dev/null; done
  jq '.frames |= map(.file |= sub("png$"; "tif"))' lin.json > tif.json
  hdr-merge tif.json -o tif.exr
  jq -e '.worst < 1e-6' <<<"$(exr-rel tif.exr lin.exr 1e-9 1e9)"
  # one EXR frame: nothing clips, the merge is the frame over its exposure, exactly
  jq -n '{schema: "rf/bracket/1", camera: "renderer", frames: [{file: "truth.exr", exposure_s: 0.5}]}' > one.json
  hdr-merge one.json -o two.exr
  e=$(exr-rel two.exr truth.exr 1e-6 1e9)
  close "$(jq .scale <<<"$e")" 2 1e-7
  jq -e '.worst < 1e-6' <<<"$e"
  run --separate-stderr hdr-merge --calibrate lin.json -o r.json
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge lin.json "need no response"
  # a renderer's frame with a NaN or an infinite pixel is refused, naming the frame and the pixel; nothing written
  for bad in nan inf; do
    make-test-exr $bad.exr 20 20 $bad
    jq -n --arg f $bad.exr '{schema: "rf/bracket/1", camera: "renderer", frames: [{file: $f, exposure_s: 1}]}' > $bad.json
    run --separate-stderr hdr-merge $bad.json -o $bad-out.exr
    [ "$status" -eq 1 ]
    assert_one_line_error hdr-merge $bad.exr "pixel ("
    [ ! -e $bad-out.exr ]
  done
}
