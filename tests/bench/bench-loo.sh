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

# The RBF of scheme-fit against barycentric interpolation on sparse captures: the real 60-light capture (nested
# leave-one-out: the only honest error without a held-out set) and virtual ones (60 even directions of each scene,
# 48x48, three pattern seeds: nested leave-one-out, and the error against 500 held-out rendered directions). Time:
# scheme-fit (the grid of 98 width x ridge x degree fits, and the nested leave-one-out), median of 3, CPU.
echo
printf "%-34s %10s %14s %14s %8s %14s %14s %8s\n" "sparse capture" "fit CPU s" "nested: RBF" "barycentric" "ratio" \
  "held out: RBF" "barycentric" "ratio"
fit() {  # dir -> prints "cpu nested bary"
  local t=""
  for k in 1 2 3; do t="$t $(timed "$B/scheme-fit" "$1/tri.json" --images "$1/images" -o "$1/scheme.json" | awk '{print $2}')"; done
  echo "$(tr ' ' '\n' <<<"$t" | sort -n | awk 'NF {a[++n] = $1} END {print a[int((n + 1) / 2)]}') $(jq -r '"\(.loo.rbf_nested) \(.loo.barycentric)"' "$1/scheme.json")"
}
read -r c nr nb <<<"$(fit imp)"
printf "%-34s %10s %14.5g %14.5g %8.3f %14s %14s %8s\n" "real RTI dome (60 lights, 64x43)" "$c" "$nr" "$nb" "$(awk -v a="$nr" -v b="$nb" 'BEGIN {print a / b}')" - - -
: > ratios.txt
for scene in bottle board figure; do
  R=ref-$scene
  if [ ! -e "$R/done" ]; then
    rm -rf "$R"; mkdir -p "$R/images"
    "$B/fixed-pattern" -n 500 --seed 900 -o "$R/set.json"
    "$B/rig-render" --scene "$scene" --set "$R/set.json" --out-dir "$R/images" --width 48 --height 48 -q
    touch "$R/done"
  fi
  for seed in 1 2 3; do
    S=sparse-$scene-$seed
    rm -rf "$S"; mkdir -p "$S/images"
    "$B/fixed-pattern" -n 60 --seed "$seed" -o "$S/set.json"
    "$B/rig-render" --scene "$scene" --set "$S/set.json" --out-dir "$S/images" --width 48 --height 48 -q
    "$B/triangulate" "$S/set.json" -o "$S/tri.json"
    read -r c nr nb <<<"$(fit "$S")"
    hr=$("$B/sse-eval" "$S/tri.json" --images "$S/images" --rbf "$S/scheme.json" --reference "$R/set.json" --reference-images "$R/images" -q | jq .relative_sse)
    hb=$("$B/sse-eval" "$S/tri.json" --images "$S/images" --reference "$R/set.json" --reference-images "$R/images" -q | jq .relative_sse)
    echo "$nr $nb $hr $hb" >> ratios.txt
    printf "%-34s %10s %14.5g %14.5g %8.3f %14.5g %14.5g %8.3f\n" "$scene, 60 even, seed $seed" "$c" "$nr" "$nb" \
      "$(awk -v a="$nr" -v b="$nb" 'BEGIN {print a / b}')" "$hr" "$hb" "$(awk -v a="$hr" -v b="$hb" 'BEGIN {print a / b}')"
  done
done
awk '{ l += log($1 / $2); h += log($3 / $4); n++ } END { printf "virtual sparse captures, geometric mean of RBF / barycentric: nested leave-one-out %.3f, held out %.3f (%d captures)\n", exp(l / n), exp(h / n), n }' ratios.txt
