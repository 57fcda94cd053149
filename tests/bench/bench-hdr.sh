#!/usr/bin/env bash
# make bench-hdr: hdr-merge against OpenCV 4.6 (CalibrateRobertson + MergeRobertson, python3-opencv) and pfstools
# (pfsinhdrgen | pfshdrcalibrate -c robertson | pfsoutexr) on the same frames; time beside error.
#   1. a virtual-rig bracket of known radiance (the board, 128x128, noise on): the error of each against the truth
#   2. the Memorial Church sequence (Debevec & Malik 1997), 4 frames 1 s ... 1/32 s, when it is there
#      (../shared/data/hdr/memorial, or $MEMORIAL): the agreement with OpenCV, the speed, and a held-out check of
#      the responses on the 12 frames not used (no ground truth there)
# Compute times are medians with the frames decoded (OpenCV's are the same); "process" times are whole commands.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
W=${BENCH_WORK:-$ROOT/build/bench/work}/hdr
mkdir -p "$W"
cd "$W"
CV=$ROOT/tests/tools/opencv-robertson
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc; }
printf "%-34s %-26s %10s %9s %s\n" case method seconds "ours is" error
row() { printf "%-34s %-26s %10.4f %9s %s\n" "$1" "$2" "$3" "$4" "$5"; }

# 1. known radiance
"$B/hdr-shoot" --camera sim:board --theta-deg 35 --phi-deg 200 --width 128 --height 128 --out-dir rig >/dev/null
"$B/rig-render" --scene board --theta-deg 35 --phi-deg 200 --width 128 --height 128 -o truth.exr
"$B/hdr-merge" --calibrate rig/bracket.json -o rig-response.json 2>/dev/null
"$B/hdr-merge" rig/bracket.json --response rig-response.json -o rig-ours.exr 2>/dev/null
cv=$("$CV" rig/bracket.json rig-ours.exr rig-response.json 30 rig-opencv.exr)
read -r tc tm _ <<<"$("$ROOT/build/bench-hdr" rig/bracket.json)"
e_ours=$("$ROOT/build/exr-rel" rig-ours.exr truth.exr 1.2e-3 1.05 | jq -r '"mean \(.mean * 1e4 | round / 100)%, p90 \(.p90 * 1e4 | round / 100)%"')
e_cv=$("$ROOT/build/exr-rel" rig-opencv.exr truth.exr 1.2e-3 1.05 | jq -r '"mean \(.mean * 1e4 | round / 100)%, p90 \(.p90 * 1e4 | round / 100)%"')
cvc=$(jq .opencv_calibrate_s <<<"$cv") cvm=$(jq .opencv_merge_s <<<"$cv")
row "virtual rig, board 128x128, 4 fr" "ours calibrate" "$tc" "$(echo "scale=1; $cvc / $tc" | bc)x" "merged vs known radiance: $e_ours"
row "" "OpenCV CalibrateRobertson" "$cvc" "" "merged vs known radiance: $e_cv"
row "" "ours merge" "$tm" "$(echo "scale=1; $cvm / $tm" | bc)x" ""
row "" "OpenCV MergeRobertson" "$cvm" "" ""
# one 128x128 bracket of other scenes and lights: the error of each calibration + merge against the truth
for c in "bottle 20 40" "figure 50 120" "diffuse-sphere 30 300" "board 60 10"; do
  read -r sc th ph <<<"$c"
  d=one-$sc-$th
  "$B/hdr-shoot" --camera sim:$sc --theta-deg $th --phi-deg $ph --width 128 --height 128 --out-dir $d >/dev/null 2>&1
  "$B/rig-render" --scene $sc --theta-deg $th --phi-deg $ph --width 128 --height 128 -o $d/truth.exr
  "$B/hdr-merge" --calibrate $d/bracket.json -o $d/r.json 2>/dev/null
  "$B/hdr-merge" $d/bracket.json --response $d/r.json -o $d/ours.exr 2>/dev/null
  "$CV" $d/bracket.json $d/ours.exr $d/r.json 30 $d/cv.exr >/dev/null
  eo=$("$ROOT/build/exr-rel" $d/ours.exr $d/truth.exr 1.2e-3 1.05 | jq -r '.mean * 1e4 | round / 100')
  ec=$("$ROOT/build/exr-rel" $d/cv.exr $d/truth.exr 1.2e-3 1.05 | jq -r '.mean * 1e4 | round / 100')
  printf "%-34s %-26s %10s %9s %s\n" "one bracket: $sc, light $th/$ph" "ours / OpenCV" "" "" "merged vs known radiance: mean $eo% / $ec%"
done
# the intended use: one calibration from many brackets (24: four scenes, six directions each), then every merge
i=0
for s in bottle board figure diffuse-sphere; do
  for k in 0 1 2 3 4 5; do
    "$B/hdr-shoot" --camera sim:$s --theta-deg $((10 + 12 * k)) --phi-deg $((50 * k)) --id $i --out-dir cal/$i --width 48 --height 48 >/dev/null
    i=$((i + 1))
  done
done
t24=$(wall "$B/hdr-merge" --calibrate cal/*/bracket.json -o cal-response.json)
"$B/hdr-merge" rig/bracket.json --response cal-response.json -o rig-cal.exr 2>/dev/null
e_cal=$("$ROOT/build/exr-rel" rig-cal.exr truth.exr 1.2e-3 1.05 | jq -r '"mean \(.mean * 1e4 | round / 100)%, p90 \(.p90 * 1e4 | round / 100)%"')
row "" "ours, calibrated on 24 brackets" "$t24" "" "merged vs known radiance: $e_cal (process time)"

# 2. Memorial Church
M=${MEMORIAL:-$ROOT/../shared/data/hdr/memorial}
if [ ! -f "$M/memorial0066.png" ]; then
  echo "Memorial Church sequence not found ($M): skipped"
  exit 0
fi
jq -n --arg m "$M" '{schema: "rf/bracket/1", camera: "memorial", frames: [["memorial0066.png", 1], ["memorial0068.png", 0.25],
  ["memorial0070.png", 0.0625], ["memorial0071.png", 0.03125]] | map({file: ($m + "/" + .[0]), exposure_s: .[1]})}' > mem.json
t_ours=$(wall bash -c "'$B/hdr-merge' --calibrate mem.json -o mem-response.json && '$B/hdr-merge' mem.json --response mem-response.json -o mem-ours.exr")
cv=$("$CV" mem.json mem-ours.exr mem-response.json)
read -r tc tm it <<<"$("$ROOT/build/bench-hdr" mem.json)"
printf '%s 1 1 100 0\n%s 4 1 100 0\n%s 16 1 100 0\n%s 32 1 100 0\n' "$M/memorial0066.png" "$M/memorial0068.png" \
  "$M/memorial0070.png" "$M/memorial0071.png" > mem.hdrgen
t_pfs=$(wall bash -c "pfsinhdrgen mem.hdrgen | pfshdrcalibrate -c robertson | pfsoutexr mem-pfs.exr")
cvc=$(jq .opencv_calibrate_s <<<"$cv") cvm=$(jq .opencv_merge_s <<<"$cv")
agree=$(jq -r '"against OpenCV: mean \(.mean * 1e4 | round / 100)%, p90 \(.p90 * 1e4 | round / 100)% of \(.pixels) pixels"' <<<"$cv")
row "Memorial, 512x768, 4 frames" "ours calibrate ($it updates)" "$tc" "$(echo "scale=1; $cvc / $tc" | bc)x" "$agree"
row "" "OpenCV CalibrateRobertson" "$cvc" "" "(30 iterations, its default)"
row "" "ours merge" "$tm" "$(echo "scale=1; $cvm / $tm" | bc)x" ""
row "" "OpenCV MergeRobertson" "$cvm" "" ""
row "" "ours, both as processes" "$t_ours" "$(echo "scale=1; $t_pfs / $t_ours" | bc)x" "reading PNGs, writing the EXR"
row "" "pfstools end to end" "$t_pfs" "" ""
echo "responses at codes 16/32/64/192/240 (ours, OpenCV), f^-1(128) = 1: $(jq -c .response <<<"$cv")"
# no ground truth there, so a held-out check: the 12 frames the calibration did not see, in adjacent pairs, must give
# the same radiance where both expose well (mean |log ratio|; the film scans' registration and labels set a floor)
grep -v '^#' "$M/exposures.txt" | jq -R -s --arg m "$M" '{schema: "rf/bracket/1", camera: "memorial",
  frames: (split("\n") | map(select(length > 0) | split(" ") | {file: ($m + "/" + .[0]), exposure_s: (.[1] | tonumber)}))}' > mem-all.json
"$B/hdr-merge" --calibrate mem.json --smoothness 0 -o mem-response-plain.json 2>/dev/null
h=$("$ROOT/tests/tools/heldout-consistency" mem-all.json mem.json mem-response.json mem-response-plain.json opencv)
printf "%-34s %-26s %10s %9s %s\n" "Memorial, held-out frame pairs" "ours" "" "" "mean |log ratio| $(jq '.["mem-response.json"].mean' <<<"$h"), p90 $(jq '.["mem-response.json"].p90' <<<"$h")"
printf "%-34s %-26s %10s %9s %s\n" "" "ours, --smoothness 0" "" "" "mean |log ratio| $(jq '.["mem-response-plain.json"].mean' <<<"$h"), p90 $(jq '.["mem-response-plain.json"].p90' <<<"$h")"
printf "%-34s %-26s %10s %9s %s\n" "" "OpenCV" "" "" "mean |log ratio| $(jq .opencv.mean <<<"$h"), p90 $(jq .opencv.p90 <<<"$h")"
