#!/usr/bin/env bash
# make bench-patterns: what the fixed pattern has that refinement does not. bench-adaptive compares adaptive fields with
# the charges in equilibrium (fixed-pattern); this puts other patterns of the same n beside both, on bench-adaptive's
# references and environment truth (run make bench-adaptive first; it uses its work folder, fixed fields and sessions):
#   charges      fixed-pattern -n N --seed S (bench-adaptive's fixed fields)
#   jittered     the same directions, each moved JITTER_DEG in a random direction (an aiming error; awk's rand, seed S)
#   rim jittered the same, but only the directions within 17.5 degrees of the horizon (theta above 72.5 degrees)
#   spiral       fixed-pattern --mode spiral -n N (golden angle, evenly spread, no optimisation)
#   adaptive     bench-adaptive's session of start seed S at N images, and the same jittered
# For each: point-light relative SSE and the environment geometric mean over 3 maps x 8 rotations (as bench-adaptive),
# mean [min, max] over SEEDS, the ratio to the charges, and the CPU seconds the pattern took to make.
# CSV in build/bench/patterns.csv (in BENCH_WORK when it is given).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}
RES=${RES:-48}
SCENES=${SCENES:-bottle board figure}
SEEDS=${SEEDS:-1 2 3}
NS=${NS:-512 1024}
JITTER_DEG=${JITTER_DEG:-0.7}
MAPS="city studio sunset"
ROTS="0 45 90 135 180 225 270 315"
ENVMAPS=$ROOT/tests/data/envmaps
ENV_KEY=env
. "$ROOT/tests/bench/relit-truth.sh"
mkdir -p "$OUT"
# with BENCH_WORK the CSV is kept there, so that runs in two work folders do not overwrite each other's
CSV=$OUT/patterns.csv; [ -n "${BENCH_WORK:-}" ] && CSV=$BENCH_WORK/patterns.csv
mkdir -p "${CSV%/*}"
echo "pattern,scene,seed,n,point_relative_sse,env_geomean,cpu_s" > "$CSV"

jitter() {  # set deg seed min_theta_deg -> set: every direction with theta above min_theta moved deg away
  jq -r '.directions[] | "\(.theta_rad) \(.phi_rad)"' "$1" | awk -v a="$2" -v seed="$3" -v lo="$4" '
    BEGIN { srand(seed); pi = atan2(0, -1); a *= pi / 180; lo *= pi / 180 }
    { t = $1; p = $2; g = 2 * pi * rand()
      if (t > lo) {
        x = sin(t) * cos(p); y = sin(t) * sin(p); z = cos(t)
        # the tangent frame at (t, p): e1 along phi, e2 along theta
        u = cos(g); v = sin(g)
        x = cos(a) * x + sin(a) * (u * -sin(p) + v * cos(t) * cos(p))
        y = cos(a) * y + sin(a) * (u * cos(p) + v * cos(t) * sin(p))
        z = cos(a) * z + sin(a) * (v * -sin(t))
        if (z < 0) z = 0
        r = sqrt(x * x + y * y + z * z); t = atan2(sqrt(x * x + y * y) / r, z / r); p = atan2(y, x); if (p < 0) p += 2 * pi
      }
      printf "%.17g %.17g\n", t, p }' | jq -R -s --slurpfile s "$1" '
    [split("\n")[] | select(length > 0) | split(" ") | map(tonumber)] as $d
    | $s[0] | .directions |= [to_entries[] | .value + {theta_rad: $d[.key][0], phi_rad: $d[.key][1]}]'
}
field() {  # scene set -> "point env" of the set rendered, triangulated and evaluated (in a scratch folder)
  local D p e
  D=$(mktemp -d "$W/pattern.XXXXXX")
  mkdir -p "$D/images"
  cp "$2" "$D/set.json"
  "$B/rig-render" --scene "$1" --set "$D/set.json" --out-dir "$D/images" --width "$RES" --height "$RES" -q
  "$B/triangulate" "$D/set.json" -o "$D/tri.json"
  read -r p e _ <<<"$(evaluate "$1" "$D/tri.json" "$D/images")"
  rm -rf "$D"
  echo "$p $e"
}
cpu() {  # command... -> its CPU seconds (user + sys) on stdout, its output to /dev/null
  local t
  t=$( { TIMEFORMAT='%U %S'; time "$@" >/dev/null; } 2>&1 )
  awk '{ printf "%.2f", $1 + $2 }' <<<"$t"
}
row() { echo "$1,$2,$3,$4,$(tr ' ' , <<<"$5"),$6" >> "$CSV"; }
sel() {  # pattern column -> that column of the CSV rows of $scene and $n
  awk -F, -v p="$1" -v sc="$scene" -v n="$n" -v c="$2" '$1 == p && $2 == sc && $4 == n { print $c }' "$CSV"
}

for scene in $SCENES; do
  [ -e "$W/ref-$scene-$RES/done" ] || { echo "bench-patterns: $W/ref-$scene-$RES: no reference; run make bench-adaptive first" >&2; exit 1; }
  : > "$W/closest.txt"
  X=$(mktemp -d "$W/patterns.XXXXXX")
  for n in $NS; do
    c=$(cpu "$B/fixed-pattern" --mode spiral -n "$n" -o "$X/spiral.json")
    row spiral "$scene" - "$n" "$(field "$scene" "$X/spiral.json")" "$c"
    for seed in $SEEDS; do
      F=$W/fixed-$scene-$RES-$n-$seed
      [ -s "$F/tri.json" ] || { echo "bench-patterns: $F: no fixed field; run make bench-adaptive first" >&2; exit 1; }
      c=$(cpu "$B/fixed-pattern" -n "$n" --seed "$seed" -o "$X/charges.json")
      cmp -s <(jq -c .directions "$X/charges.json") <(jq -c .directions "$F/set.json") ||
        { echo "bench-patterns: $F/set.json: not fixed-pattern -n $n --seed $seed of this build; run make bench-adaptive again" >&2; exit 1; }
      read -r p e _ <<<"$(evaluate "$scene" "$F/tri.json" "$F/images")"
      row charges "$scene" "$seed" "$n" "$p $e" "$c"
      jitter "$F/set.json" "$JITTER_DEG" "$seed" 0 > "$X/j.json"
      row jittered "$scene" "$seed" "$n" "$(field "$scene" "$X/j.json")" -
      jitter "$F/set.json" "$JITTER_DEG" "$seed" 72.5 > "$X/j.json"
      row "rim jittered" "$scene" "$seed" "$n" "$(field "$scene" "$X/j.json")" -
      A=$W/adaptive-$scene-$RES-$seed
      S=$A/iter/$(jq -r '.parameters | (('"$n"' - (.N0 | tonumber)) / (.M | tonumber)) as $j | if $j == ($j | floor) then $j else -1 end' "$A/session.json" | xargs printf %03d)/set.json
      [ -s "$S" ] && [ "$(jq '.directions | length' "$S")" = "$n" ] ||
        { echo "bench-patterns: $A: no iteration of $n directions; run make bench-adaptive first" >&2; exit 1; }
      T=${S%set.json}tri.json
      [ -s "$T" ] || "$B/triangulate" "$S" -o "$T"
      read -r p e _ <<<"$(evaluate "$scene" "$T" "$A/images")"
      row adaptive "$scene" "$seed" "$n" "$p $e" -
      jitter "$S" "$JITTER_DEG" "$seed" 0 > "$X/j.json"
      row "adaptive jittered" "$scene" "$seed" "$n" "$(field "$scene" "$X/j.json")" -
    done
  done
  rm -rf "$X"
  echo "# $scene, ${RES}x$RES, narrow: other patterns of n directions beside the charges; jitter $JITTER_DEG degrees; seeds: $SEEDS; mean [min, max] over seeds"
  echo "# the references are at least $(sort -g "$W/closest.txt" | head -1) degrees from every field direction; environment light: geometric mean over $MAPS x 8 rotations"
  printf "%-5s | %-18s | %-30s %-6s | %-30s %-6s | %s\n" n pattern "point light" ratio "environment light" ratio "pattern CPU s"
  for n in $NS; do
    for pat in charges jittered "rim jittered" spiral adaptive "adaptive jittered"; do
      read -r pm plo phi <<<"$(sel "$pat" 5 | stats)"
      read -r em elo ehi <<<"$(sel "$pat" 6 | stats)"
      read -r pc _ _ <<<"$(sel charges 5 | stats)"
      read -r ec _ _ <<<"$(sel charges 6 | stats)"
      cs=$(sel "$pat" 7 | head -1)
      [ "$pat" != charges ] || cs=$(sel "$pat" 7 | stats | awk '{ printf "%.2f [%.2f, %.2f]", $1, $2, $3 }')
      printf "%-5s | %-18s | %-30s %-6s | %-30s %-6s | %s\n" "$n" "$pat" "$pm [$plo, $phi]" "$(awk -v a="$pm" -v b="$pc" 'BEGIN { printf "%.2f", a / b }')" \
        "$em [$elo, $ehi]" "$(awk -v a="$em" -v b="$ec" 'BEGIN { printf "%.2f", a / b }')" "$cs"
    done
  done
done
