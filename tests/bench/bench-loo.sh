#!/usr/bin/env bash
# make bench-loo: the leave-one-out error of a capture (sse-eval --loo) against its anchor, reading the capture's
# images once (sse-eval of the same field at one direction: it reads every image and predicts one), and against
# the old way, one process per light (the set without it triangulated anew and evaluated at it). The real RTI
# capture in tests/data (60 lights, 64x43, imported by lp-import). Runs paired A B A B, 5 of each; medians;
# CPU time (user + sys) beside wall time. The error is the same in all three (the test checks it to 1e-9).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
W=${BENCH_WORK:-$ROOT/build/bench/work}/loo
mkdir -p "$W"
cd "$W"
[ -s imp/set.json ] || "$B/lp-import" "$ROOT/tests/data/rti/loewenkopf/dirs.lp" -o imp 2>/dev/null
"$B/triangulate" imp/set.json -o imp/tri.json
jq '.directions |= .[:1]' imp/set.json > one.json
timed() {  # prints "wall cpu" of the command (GNU time: scripts/install-deps bench)
  /usr/bin/time -o t.txt -f '%e %U %S' "$@" >/dev/null 2>&1
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' t.txt
}
per_light() {
  for id in $(jq '.directions[].id' imp/set.json); do
    jq --argjson id "$id" '.directions |= map(select(.id != $id))' imp/set.json > w.json
    jq --argjson id "$id" '.directions |= map(select(.id == $id))' imp/set.json > o.json
    "$B/triangulate" w.json -o wt.json
    "$B/sse-eval" wt.json --images imp/images --reference o.json --reference-images imp/images -o e.json 2>/dev/null
  done
}
export -f per_light; export B
: > runs.txt
for k in 1 2 3 4 5; do
  echo "loo $(timed "$B/sse-eval" imp/tri.json --images imp/images --loo -o loo.json)" >> runs.txt
  echo "read $(timed "$B/sse-eval" imp/tri.json --images imp/images --reference one.json --reference-images imp/images -o r.json)" >> runs.txt
done
for k in 1 2; do echo "old $(timed bash -c per_light)" >> runs.txt; done
err=$(jq .relative_sse loo.json)
printf "%-52s %8s %8s %12s %14s\n" "60-light RTI capture, 64x43" "wall s" "CPU s" "ratio (CPU)" "relative SSE"
med() { awk -v k="$1" -v c="$2" '$1 == k {print $c}' runs.txt | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
rl=$(med read 3)
for k in read loo old; do
  case $k in read) name="read every image once (the anchor)" ;; loo) name="sse-eval --loo, one process" ;;
             old) name="one process per light (60 x triangulate, sse-eval)" ;; esac
  printf "%-52s %8s %8s %12s %14s\n" "$name" "$(med $k 2)" "$(med $k 3)" "$(awk -v a="$(med $k 3)" -v b="$rl" 'BEGIN {printf "%.2fx", a / (b > 0 ? b : 1e-9)}')" "$err"
done
