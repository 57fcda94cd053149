#!/usr/bin/env bash
# make bench-field: relight against bare OpenEXR reads and oiiotool; sse-eval against 10,000 references; the error
# table of fixed patterns (n = 256, 512, 1025; narrow and wide; bottle, board, figure). Time, memory and error
# side by side; CSV in build/bench/.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}
mkdir -p "$OUT" "$W"
T=$(nproc)
MAP=$ROOT/tests/data/envmaps/studio.exr

timed() {  # prints "seconds peak_MB" of a command
  /usr/bin/time -f '%e %M' -o "$W/time.txt" "$@" >/dev/null 2>"$W/stderr.txt" || { cat "$W/stderr.txt" >&2; return 1; }
  awk '{printf "%.3f %.1f", $1, $2 / 1024}' "$W/time.txt"
}

echo "# relight: 1025 images of 128x128 (float EXR), $T threads"
F=$W/field1025
if [ ! -s "$F/capture.json" ]; then
  mkdir -p "$F/images"
  "$B/fixed-pattern" -n 1025 -o "$F/set.json"
  "$B/triangulate" "$F/set.json" -o "$F/tri.json"
  read -r s m <<<"$(timed "$B/rig-render" --scene bottle --set "$F/set.json" --out-dir "$F/images" --width 128 --height 128 -q --record "$F/capture.json")"
  echo "rig-render: 1025 images of 128x128 in $s s ($m MB)"
fi
"$B/weights" "$F/tri.json" --map "$MAP" -o "$F/w.json" 2>/dev/null
read -r t_ours m_ours <<<"$(timed "$B/relight" "$F/w.json" --images "$F/images" -q -o "$W/ours.exr")"
read -r t_exr _ <<<"$("$ROOT/build/bench-exr-read" "$F/images" 0 1025 "$T")"
args=()
first=1
while read -r id k; do
  args+=("$F/images/$id.exr" --mulc "$k")
  [ $first -eq 1 ] && first=0 || args+=(--add)
done < <(jq -r '.weights[] | "\(.id) \(.k | map(tostring) | join(","))"' "$F/w.json")
read -r t_oiio m_oiio <<<"$(timed oiiotool "${args[@]}" -d float -o "$W/oiio.exr")"
rel=$("$B/sse-eval" --render "$W/oiio.exr" --against "$W/ours.exr" | jq .relative_sse)
printf "%-34s %9s %9s %12s %s\n" method seconds MB images/s "relative SSE vs relight"
printf "%-34s %9.3f %9.1f %12.0f %s\n" "relight" "$t_ours" "$m_ours" "$(echo "1025 / $t_ours" | bc -l)" 0
printf "%-34s %9.3f %9s %12.0f %s\n" "OpenEXR reads alone (anchor)" "$t_exr" "-" "$(echo "1025 / $t_exr" | bc -l)" "-"
printf "%-34s %9.3f %9.1f %12.0f %s\n" "oiiotool --mulc/--add (anchor)" "$t_oiio" "$m_oiio" "$(echo "1025 / $t_oiio" | bc -l)" "$rel"
printf "relight throughput / bare reads: %.2f (target >= 0.8); relight speed-up over oiiotool: %.1fx (target > 1)\n" \
  "$(echo "$t_exr / $t_ours" | bc -l)" "$(echo "$t_oiio / $t_ours" | bc -l)"
echo "method,seconds,MB,relative_sse" > "$OUT/relight.csv"
echo "relight,$t_ours,$m_ours,0" >> "$OUT/relight.csv"
echo "openexr-reads,$t_exr,,"  >> "$OUT/relight.csv"
echo "oiiotool,$t_oiio,$m_oiio,$rel" >> "$OUT/relight.csv"

echo
echo "# sse-eval: the 1025-image field against 10,000 references of 32x32"
R=$W/ref10k
if [ ! -s "$R/capture.json" ]; then
  mkdir -p "$R/images" "$W/f32/images"
  "$B/fixed-pattern" -n 10000 --mode sphere --charges 20000 --max-iterations 300 -o "$R/set.json"
  read -r s m <<<"$(timed "$B/rig-render" --scene bottle --set "$R/set.json" --out-dir "$R/images" --width 32 --height 32 -q --record "$R/capture.json")"
  echo "rig-render: $(jq '.directions | length' "$R/set.json") reference images of 32x32 in $s s ($m MB)"
fi
mkdir -p "$W/f32/images"
"$B/rig-render" --scene bottle --set "$F/set.json" --out-dir "$W/f32/images" --width 32 --height 32 -q
read -r s m <<<"$(timed "$B/sse-eval" "$F/tri.json" --images "$W/f32/images" --reference "$R/set.json" --reference-images "$R/images" -q -o "$W/e10k.json")"
printf "sse-eval: %d references in %s s (%s MB), total SSE %.4f, relative %.5f\n" \
  "$(jq .references "$W/e10k.json")" "$s" "$m" "$(jq .total_sse "$W/e10k.json")" "$(jq .relative_sse "$W/e10k.json")"

echo
echo "# fixed patterns against 2000 references (48x48, box 1): total SSE and relative SSE"
echo "scene,kernel,n,total_sse,relative_sse,capture_s,eval_s" > "$OUT/fixed-error.csv"
printf "%-8s %-7s %6s %14s %12s %10s %8s\n" scene kernel n "total SSE" relative capture_s eval_s
for scene in bottle board figure; do
  for kernel in narrow wide; do
    S=$W/err-$scene-$kernel
    for n in 256 512 1025; do
      make --no-print-directory -s -f "$ROOT/pipelines/fixed.mk" SESSION="$S/n$n" N=$n SCENE=$scene KERNEL=$kernel \
        WIDTH=48 HEIGHT=48 REF_N=2000 "$S/n$n/iter/000/set.json" >/dev/null
      # share one reference per scene and kernel
      if [ ! -s "$S/ref/capture.json" ]; then
        mkdir -p "$S/ref/images"
        "$B/fixed-pattern" -n 2000 --seed 1000 --kernel $kernel -o "$S/ref/set.json"
        "$B/rig-render" --scene $scene --kernel $kernel --set "$S/ref/set.json" --out-dir "$S/ref/images" --width 48 --height 48 -q --record "$S/ref/capture.json"
      fi
      mkdir -p "$S/n$n/images"
      read -r cs _ <<<"$(timed "$B/rig-render" --scene $scene --kernel $kernel --set "$S/n$n/iter/000/set.json" --out-dir "$S/n$n/images" --width 48 --height 48 -q)"
      "$B/triangulate" "$S/n$n/iter/000/set.json" -o "$S/n$n/tri.json"
      read -r es _ <<<"$(timed "$B/sse-eval" "$S/n$n/tri.json" --images "$S/n$n/images" --reference "$S/ref/set.json" --reference-images "$S/ref/images" -q -o "$S/n$n/eval.json")"
      tot=$(jq .total_sse "$S/n$n/eval.json"); rel=$(jq .relative_sse "$S/n$n/eval.json")
      printf "%-8s %-7s %6d %14.4f %12.5f %10s %8s\n" $scene $kernel $n "$tot" "$rel" "$cs" "$es"
      echo "$scene,$kernel,$n,$tot,$rel,$cs,$es" >> "$OUT/fixed-error.csv"
    done
  done
done
echo "CSV: $OUT/relight.csv $OUT/fixed-error.csv"
