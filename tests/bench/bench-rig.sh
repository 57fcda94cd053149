#!/usr/bin/env bash
# make bench-rig: the rig time of a whole session (paper section 8.3: adaptive 1024 images took 245 min, fixed 1025
# 131 min, "mostly re-initialisation and unordered moves"), estimated by rig-plan on the virtual rig's calibrated
# heads: moves (the slower axis at 143 / 135 degrees per second, the Varyscan's; 0.3 s settle), a bracket of
# 20 + 80 + 200 + 1000 ms, 4 s of downloads per bracket. As given (set order, preferred head) and ordered.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
W=${BENCH_WORK:-$ROOT/build/bench/work}/rig
mkdir -p "$W"
cd "$W"
[ -s calibration.json ] || make -s -f "$ROOT/pipelines/calibrate.mk" SESSION=. >/dev/null
cp -r "$ROOT/tests/data/fixtures" "$ROOT/tests/data/rig.json" .
[ -s fixed.json ] || "$B/fixed-pattern" -n 1025 -o fixed.json
if [ ! -s adaptive/iter/048/set.json ]; then
  make -s -f "$ROOT/pipelines/adaptive.mk" SESSION=adaptive SCENE=bottle N0=256 ITERATIONS=48 M=16 TOLERANCE=0 \
    WIDTH=24 HEIGHT=24 REF_N=100 adaptive/iter/048/set.json >/dev/null 2>&1
fi
printf "%-30s %6s %12s %12s %10s %10s %12s %12s %8s\n" session images "moves given" "moves ordered" exposures downloads \
  "total given" "total ordered" paper
row() {  # name set flags paper
  local t0 t1 p
  t0=$(date +%s.%N)
  p=$("$B/rig-plan" "$2" $3)
  t1=$(date +%s.%N)
  jq -r --arg name "$1" --arg paper "$4" --argjson s "$(echo "$t1 - $t0" | bc)" '
    def m: . / 60 * 10 | round / 10 | tostring + " min";
    "\($name)|\(.shots | length)|\(.as_given.move_s | m)|\(.ordered.move_s | m)|\(.ordered.exposure_s | m)|\(.ordered.download_s | m)|\(.as_given.total_s | m)|\(.ordered.total_s | m)|\($paper)|\($s)"' <<<"$p" |
  awk -F'|' '{printf "%-30s %6s %12s %12s %10s %10s %12s %12s %8s  (planned in %.1f s)\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10}'
}
row "fixed 1025, one pass" fixed.json "" "131 min"
row "adaptive 256 + 48 x 16" adaptive/iter/048/set.json "--by-iteration" "245 min"

# Make's own cost: what `make -n` of a 48-iteration adaptive session takes before any rule runs (a finished session
# re-run costs the same): wall and CPU, median of 3, and the processes it starts.
echo "# make -n -f pipelines/adaptive.mk ITERATIONS=48 (a new session folder)"
M=$(mktemp -d)
for k in 1 2 3; do
  /usr/bin/time -f '%e %U %S' -o "$M/t$k" make -n -s -f "$ROOT/pipelines/adaptive.mk" SESSION="$M/s" ITERATIONS=48 >/dev/null
done
procs=$( { strace -f -qq -e trace=execve -o "$M/trace" make -n -s -f "$ROOT/pipelines/adaptive.mk" SESSION="$M/s" ITERATIONS=48 >/dev/null \
  && grep -c execve "$M/trace"; } 2>/dev/null || echo "n/a (no strace)")
cat "$M"/t? | sort -n | sed -n 2p | awk -v p="$procs" '{ printf "  %.3f s wall, %.3f s CPU (median of 3); processes started: %s\n", $1, $2 + $3, p }'
rm -rf "$M"
