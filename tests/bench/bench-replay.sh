#!/usr/bin/env bash
# make bench-replay: adaptive against fixed on a replay camera, held out honestly (issue 15, part 3). A dense source
# of SOURCE_N rendered directions of SCENE (RES x RES) stands in for a dense light-stage capture; the pipelines split
# it (REF_FRACTION: SOURCE_N / 3 held out as the point-light reference, the rest the pool the camera answers from),
# fixed.mk and adaptive.mk capture from the pool, each source image at most once per field, each filed under the
# direction it was lit from. Each field is evaluated
#   point light: relative SSE against the held-out reference (none of its images in any field);
#   environment light: relit in 3 real maps x 8 rotations against a field of ENV_REF_N other rendered directions
#     relit in the same light (geometric mean of the 24 relative SSEs);
#   "at request": the same images placed at the directions asked for (what the replay camera did before it filed
#     each image where it was lit): the error the filing alone adds.
# Fixed over the pattern seeds and adaptive over the start seeds (SEEDS), mean [min, max]; session wall and CPU time
# and peak memory beside. Anchor: the prototype's numbers quoted in issue 15 (a 3000-image circuit board, 2000 as the
# source, 1000 as the reference: adaptive 128 at request 0.0232, where lit 0.0089; fixed 1024 0.0092).
set -euo pipefail
shopt -s inherit_errexit
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}/replay
RES=${RES:-48}
SCENE=${SCENE:-board}
SOURCE_N=${SOURCE_N:-3000}
ENV_REF_N=${ENV_REF_N:-8000}
SEEDS=${SEEDS:-1 2 3}
NS=${NS:-128 256 512 1024}
MAPS="city studio sunset"
ROTS="0 45 90 135 180 225 270 315"
ENVMAPS=$ROOT/tests/data/envmaps
FRACTION=0.3334  # SOURCE_N / 3 held out
mkdir -p "$OUT" "$W"
. "$ROOT/tests/bench/relit-truth.sh"
# with BENCH_WORK the CSV is kept there, so that runs in two work folders do not overwrite each other's
CSV=$OUT/replay.csv; [ -n "${BENCH_WORK:-}" ] && CSV=$BENCH_WORK/replay.csv
mkdir -p "${CSV%/*}"
echo "method,seed,n,point_relative_sse,env_geomean,point_at_request,env_at_request,wall_s,cpu_s,max_rss_mb" > "$CSV"

SRC=$W/source-$SCENE-$RES
if [ ! -e "$SRC/done" ]; then
  rm -rf "$SRC"; mkdir -p "$SRC/images"
  "$B/fixed-pattern" -n "$SOURCE_N" --seed 2000 -o "$SRC/set.json"
  "$B/rig-render" --scene "$SCENE" --set "$SRC/set.json" --out-dir "$SRC/images" --width "$RES" --height "$RES" -q
  touch "$SRC/done"
fi
T=$W/truth-$SCENE-$RES
relit_truth "$T" "$SCENE" "$RES" "$ENV_REF_N" 1001

# point and environment error of a field: set images ref -> "point env"
evaluate() {
  local set=$1 I=$2 ref=$3 X es="" p
  X=$(mktemp -d "$W/eval.XXXXXX")
  "$B/triangulate" "$set" -o "$X/t.json"
  p=$("$B/sse-eval" "$X/t.json" --images "$I" --reference "$ref/set.json" --reference-images "$ref/images" -q | jq .relative_sse)
  for m in $MAPS; do for r in $ROTS; do
    "$B/weights" "$X/t.json" --map "$ENVMAPS/$m.exr" --rotate-deg "$r" -q -o "$X/w.json"
    "$B/relight" "$X/w.json" --images "$I" -q -o "$X/r.exr"
    es="$es $("$B/sse-eval" --render "$X/r.exr" --against "$T/env-$m-$r.exr" | jq .relative_sse)"
  done; done
  rm -rf "$X"
  echo "$p $(tr ' ' '\n' <<<"$es" | awk 'NF { l += log($1); n++ } END { printf "%.6g", exp(l / n) }')"
}
# the same field at the directions asked for (replay snap's request, refine-next's circumcentre)
at_request() { jq '.directions |= map(if has("requested_theta_rad") then .theta_rad = .requested_theta_rad | .phi_rad = .requested_phi_rad else . end)' "$1" > "$2"; }
timed() {  # session command... -> "wall cpu rss_mb"
  /usr/bin/time -o "$W/t.txt" -f '%e %U %S %M' "$@" >/dev/null 2>"$W/err.txt" || { cat "$W/err.txt" >&2; return 1; }
  awk '{printf "%.2f %.2f %.0f", $1, $2 + $3, $4 / 1024}' "$W/t.txt"
}
run_make() { make --no-print-directory -f "$ROOT/pipelines/$1" "${@:2}" CAMERA="replay:$SRC" REF_FRACTION=$FRACTION \
  WIDTH="$RES" HEIGHT="$RES" SCENE="$SCENE" MAP="$ENVMAPS/studio.exr"; }
export -f run_make; export ROOT SRC FRACTION RES SCENE ENVMAPS

max_n=$(tr ' ' '\n' <<<"$NS" | sort -n | tail -1)
n0=$(awk '$1 == "N0" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")
m=$(awk '$1 == "M" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")
iters=$(( (max_n - n0 + m - 1) / m ))
: > "$W/closest.txt"
for seed in $SEEDS; do
  for n in $NS; do
    S=$W/fixed-$n-$seed; rm -rf "$S"
    t=$(timed bash -c "run_make fixed.mk SESSION=$S N=$n SEED=$seed")
    at_request "$S/iter/000/set.json" "$W/req.json"
    e=$(evaluate "$S/iter/000/set.json" "$S/images" "$S/ref"); q=$(evaluate "$W/req.json" "$S/images" "$S/ref")
    echo "fixed,$seed,$n,${e/ /,},${q/ /,},${t// /,}" >> "$CSV"
  done
  A=$W/adaptive-$seed; rm -rf "$A"
  t=$(timed bash -c "run_make adaptive.mk SESSION=$A SEED=$seed ITERATIONS=$iters TOLERANCE=0 PLATEAU=0 PATIENCE=3")
  for n in $NS; do
    j=$(printf %03d $(( (n - n0) / m )))
    [ "$(jq '.directions | length' "$A/iter/$j/set.json")" -eq "$n" ] || { echo "bench-replay: $A/iter/$j/set.json: not $n directions" >&2; exit 1; }
    at_request "$A/iter/$j/set.json" "$W/req.json"
    e=$(evaluate "$A/iter/$j/set.json" "$A/images" "$A/ref"); q=$(evaluate "$W/req.json" "$A/images" "$A/ref")
    echo "adaptive,$seed,$n,${e/ /,},${q/ /,},${t// /,}" >> "$CSV"
  done
  # the held-out reference and the field share no image; the closest pair of directions, for the record
  jq -r -n --slurpfile f "$A/iter/$j/set.json" --slurpfile r "$A/ref/set.json" '
    def v: [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)];
    ([$f[0].directions[].source_id] - ([$f[0].directions[].source_id] - [$r[0].directions[].source_id]) | length) as $shared
    | [$f[0].directions[] | v] as $a | [$r[0].directions[] | v]
    | [.[] as $b | $a[] | .[0] * $b[0] + .[1] * $b[1] + .[2] * $b[2]] | [max, 1] | min | acos * 57.29577951308232 | "\(.) \($shared)"' >> "$W/closest.txt"
done

col() {  # method n column -> "mean [min, max]"
  awk -F, -v m="$1" -v n="$2" -v c="$3" '$1 == m && $3 == n { v = $c; s += v; if (!k || v < lo) lo = v; if (!k || v > hi) hi = v; k++ }
    END { printf "%.4g [%.3g, %.3g]", s / k, lo, hi }' "$CSV"
}
mean() { awk -F, -v m="$1" -v n="$2" -v c="$3" '$1 == m && $3 == n { s += $c; k++ } END { printf "%.6g", s / k }' "$CSV"; }
echo
echo "bench-replay: $SCENE, $RES x $RES, a source of $SOURCE_N rendered directions, $(jq '.directions | length' "$A/ref/set.json") held out as the reference, the rest the pool; seeds $SEEDS"
printf "%-6s | %-28s %-28s %6s | %-26s %-26s %6s | %-12s %-12s | %s\n" n "point: fixed" "point: adaptive" "ad/fx" \
  "env geomean: fixed" "env geomean: adaptive" "ad/fx" "at request" "(adaptive)" "fixed session (median)"
for n in $NS; do
  pr=$(awk -v a="$(mean adaptive "$n" 4)" -v f="$(mean fixed "$n" 4)" 'BEGIN { printf "%.2f", a / f }')
  er=$(awk -v a="$(mean adaptive "$n" 5)" -v f="$(mean fixed "$n" 5)" 'BEGIN { printf "%.2f", a / f }')
  printf "%-6s | %-28s %-28s %6s | %-26s %-26s %6s | %-12s %-12s | fixed %.1f s wall %.1f s CPU\n" "$n" \
    "$(col fixed "$n" 4)" "$(col adaptive "$n" 4)" "$pr" "$(col fixed "$n" 5)" "$(col adaptive "$n" 5)" "$er" \
    "$(mean fixed "$n" 6)" "$(mean adaptive "$n" 6)" "$(awk -F, -v n="$n" '$1 == "fixed" && $3 == n { print $8 }' "$CSV" | median)" \
    "$(awk -F, -v n="$n" '$1 == "fixed" && $3 == n { print $9 }' "$CSV" | median)"
done
echo "at request: the point-light error of the same images placed at the directions asked for (fixed, adaptive)"
echo "adaptive sessions to $max_n images (median of $(wc -w <<<"$SEEDS")): $(awk -F, '$1 == "adaptive" && $3 == '"$max_n"' { print $8 }' "$CSV" | median) s wall, $(awk -F, '$1 == "adaptive" && $3 == '"$max_n"' { print $9 }' "$CSV" | median) s CPU, peak $(awk -F, '$1 == "adaptive" { print $10 }' "$CSV" | sort -n | tail -1) MB"
echo "held-out reference against the last field: closest pair of directions $(awk '{ if (NR == 1 || $1 < lo) lo = $1; s += $2 } END { printf "%.3f deg, images shared: %d", lo, s }' "$W/closest.txt")"
echo "anchor (issue 15's prototype, a circuit board, 2000 source / 1000 reference): adaptive 128 at request 0.0232, where lit 0.0089; fixed 1024 0.0092"
echo "CSV: $CSV"
