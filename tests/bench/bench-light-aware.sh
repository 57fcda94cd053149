#!/usr/bin/env bash
# make bench-light-aware: adaptive sessions refined for the light they will be relit in (adaptive.mk LIGHT_AWARE=1,
# refine-next --light), against the fixed patterns of make bench-adaptive in that same light. Per scene (SCENES), map
# (MAPS, unrotated) and start seed (SEEDS): one session to 1024 images, its relit image at n = 256, 512, 1024 against
# bench-adaptive's dense reference relit in that light. Uses bench-adaptive's work folder (its references and fixed
# fields): run make bench-adaptive first. CSV in build/bench/light-aware.csv (in BENCH_WORK when it is given).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}
RES=${RES:-48}
SCENES=${SCENES:-bottle board figure}
MAPS=${MAPS:-city studio sunset}
SEEDS=${SEEDS:-1 2 3}
NS="256 512 1024"
ENVMAPS=$ROOT/tests/data/envmaps
mkdir -p "$OUT"
# with BENCH_WORK the CSV is kept there, so that runs in two work folders do not overwrite each other's
CSV=$OUT/light-aware.csv; [ -n "${BENCH_WORK:-}" ] && CSV=$BENCH_WORK/light-aware.csv
mkdir -p "${CSV%/*}"
echo "method,scene,map,seed,n,env_relative_sse,session_s" > "$CSV"
in_light() {  # scene map tri images -> relative SSE against the dense reference relit in the map
  local X
  X=$(mktemp -d "$W/la.XXXXXX")
  "$B/weights" "$3" --map "$ENVMAPS/$2.exr" -q -o "$X/w.json"
  "$B/relight" "$X/w.json" --images "$4" -q -o "$X/r.exr"
  "$B/sse-eval" --render "$X/r.exr" --against "$W/ref-$1-$RES/env/env-$2-0.exr" | jq .relative_sse
  rm -rf "$X"
}
. "$ROOT/tests/bench/plateau.sh"
stats() { awk '{ s += $1; if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 } END { printf "%.3g [%.3g, %.3g]", s / NR, lo, hi }'; }
read -r pl pa <<<"$(plateau_defaults)"
for scene in $SCENES; do
  [ -e "$W/ref-$scene-$RES/done" ] || { echo "bench-light-aware: $W/ref-$scene-$RES: no reference; run make bench-adaptive first" >&2; exit 1; }
  for map in $MAPS; do
    for seed in $SEEDS; do
      for n in $NS; do
        F=$W/fixed-$scene-$RES-$n-$seed
        [ -s "$F/tri.json" ] || { echo "bench-light-aware: $F: no fixed field; run make bench-adaptive first" >&2; exit 1; }
        echo "fixed,$scene,$map,$seed,$n,$(in_light "$scene" "$map" "$F/tri.json" "$F/images")" >> "$CSV"
      done
      A=$W/light-aware-$scene-$RES-$map-$seed
      rm -rf "$A"
      t0=$(date +%s.%N)
      make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" SCENE="$scene" SEED="$seed" TOLERANCE=0 PLATEAU=0 PATIENCE=3 \
        WIDTH="$RES" HEIGHT="$RES" MAP="$ENVMAPS/$map.exr" LIGHT_AWARE=1 "$A/iter/060/capture.json" "$A/iter/060/tri.json" >/dev/null 2>&1
      secs=$(echo "$(date +%s.%N) - $t0" | bc)  # the whole session to 1024 images, capture included
      for j in 012 028 060; do  # 64 + 16 j = 256, 512, 1024
        [ -s "$A/iter/$j/tri.json" ] || "$B/triangulate" "$A/iter/$j/set.json" -o "$A/iter/$j/tri.json"
        echo "light-aware,$scene,$map,$seed,$(jq '.directions | length' "$A/iter/$j/set.json"),$(in_light "$scene" "$map" "$A/iter/$j/tri.json" "$A/images"),$secs" >> "$CSV"
      done
      # where the default plateau rule would have stopped it (the session ran with it off), and its relit error there
      stop=$(plateau_stop "$pl" "$pa" "$A"/iter/*/errors.json)
      for d in "$A"/iter/*/; do
        [ "$stop" != none ] && [ "$(jq '.directions | length' "$d/set.json")" = "$stop" ] || continue
        echo "stop,$scene,$map,$seed,$stop,$(in_light "$scene" "$map" "$d/tri.json" "$A/images"),$secs" >> "$CSV"
      done
    done
  done
  echo "# $scene, ${RES}x$RES, narrow: relative SSE in each map (unrotated), mean [min, max] over seeds: $SEEDS"
  printf "%-8s %5s  %-28s %-28s %-6s %s\n" map n fixed light-aware ratio "session s (to 1024, capture included)"
  for map in $MAPS; do
    for n in $NS; do
      f=$(awk -F, -v s="$scene" -v m="$map" -v n="$n" '$1 == "fixed" && $2 == s && $3 == m && $5 == n { print $6 }' "$CSV")
      a=$(awk -F, -v s="$scene" -v m="$map" -v n="$n" '$1 == "light-aware" && $2 == s && $3 == m && $5 == n { print $6 }' "$CSV")
      t=$(awk -F, -v s="$scene" -v m="$map" -v n="$n" '$1 == "light-aware" && $2 == s && $3 == m && $5 == n { print $7 }' "$CSV")
      printf "%-8s %5s  %-28s %-28s %-6.3f %s\n" "$map" "$n" "$(stats <<<"$f")" "$(stats <<<"$a")" \
        "$(paste <(echo "$a" | awk '{ s += $1 } END { print s / NR }') <(echo "$f" | awk '{ s += $1 } END { print s / NR }') | awk '{ print $1 / $2 }')" \
        "$(stats <<<"$t")"
    done
  done
  # when to stop: the plateau rule on the estimate weighted by the target light (refine-next --light)
  echo "  when to stop (PLATEAU=$pl, PATIENCE=$pa, the pipeline's defaults), relit error at the stop / at 1024 images:"
  for map in $MAPS; do
    line="    $map:"
    for seed in $SEEDS; do
      at=$(awk -F, -v s="$scene" -v m="$map" -v d="$seed" '$1 == "stop" && $2 == s && $3 == m && $4 == d { print $5, $6 }' "$CSV")
      last=$(awk -F, -v s="$scene" -v m="$map" -v d="$seed" '$1 == "light-aware" && $2 == s && $3 == m && $4 == d && $5 == 1024 { print $6 }' "$CSV")
      if [ -z "$at" ]; then line="$line seed $seed: no stop before 1024;"
      else line="$line seed $seed: at ${at%% *} images, $(awk -v a="${at#* }" -v b="$last" 'BEGIN { printf "%.2f", a / b }')x;"; fi
    done
    echo "$line"
  done
done
echo "CSV: $CSV"
