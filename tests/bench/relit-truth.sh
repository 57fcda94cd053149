# Sourced by the benchmarks. relit_truth DIR SCENE RES N SEED: N rendered directions of SCENE (RES x RES) in DIR
# (set.json, images/, tri.json) relit in each map of MAPS turned by each angle of ROTS, DIR/env-<map>-<rot>.exr: the
# environment-light reference a field is compared with. Made once (DIR/done). Needs ROOT, B, W, ENVMAPS, MAPS, ROTS.
# evaluate SCENE TRI IMAGES: a field's errors against W/ref-SCENE-RES (its references and that truth; needs RES, ENV_KEY),
# then each map's geometric mean over its rotations, in the order of MAPS;
# stats: mean, min and max of the values on stdin; median: their median.
# pattern N SEED OUT: fixed-pattern -n N --seed SEED -o OUT, optimised once per build tree (build/bench/patterns, shared
# by every BENCH_WORK) and per version of the code that makes a pattern (a checksum of its sources and the compiler,
# not of the binary, whose version string changes with every commit): the charges take more than half an hour of CPU
# at 8000, and every scene's references use the same sets
pattern() {
  local c key t
  key=$(cat "$ROOT"/lib/sphere/*.cpp "$ROOT"/lib/sphere/*.hpp "$ROOT/tools/fixed-pattern/main.cpp" "$ROOT/lib/core/manifest.cpp" \
    <(g++ --version) | cksum | cut -d' ' -f1)
  c=$ROOT/build/bench/patterns/$1-$2-$key.json
  if [ ! -s "$c" ]; then
    mkdir -p "${c%/*}"
    t=$(mktemp "$c.XXXXXX")  # two benches making the same pattern at once each write their own, then rename
    "$B/fixed-pattern" -n "$1" --seed "$2" -o "$t" || { rm -f "$t"; return 1; }
    mv "$t" "$c"
  fi
  cp "$c" "$3"
}
relit_truth() {
  local D=$1 scene=$2 res=$3 n=$4 seed=$5 m r
  [ -e "$D/done" ] && return 0
  rm -rf "$D"; mkdir -p "$D/images"
  pattern "$n" "$seed" "$D/set.json"
  "$B/rig-render" --scene "$scene" --set "$D/set.json" --out-dir "$D/images" --width "$res" --height "$res" -q
  "$B/triangulate" "$D/set.json" -o "$D/tri.json"
  for m in $MAPS; do for r in $ROTS; do
    "$B/weights" "$D/tri.json" --map "$ENVMAPS/$m.exr" --rotate-deg "$r" -q -o "$D/w.json"
    "$B/relight" "$D/w.json" --images "$D/images" -q -o "$D/env-$m-$r.exr"
  done; done
  touch "$D/done"
}
# point: relative SSE against the references; env: "geometric arithmetic" means over the 24 lights; median: the
# median reference direction's SSE on the same scale as the relative SSE (relative SSE x median / mean of the
# per-direction SSEs): the error of a typical light direction, where the relative SSE is ruled by the worst ones
point_errors() {  # scene tri images -> "relative median"
  local R=$W/ref-$1-$RES e
  e=$("$B/sse-eval" "$2" --images "$3" --reference "$R/set.json" --reference-images "$R/images" -q)
  jq .closest_reference_deg <<<"$e" >> "$W/closest.txt"
  jq -r '.relative_sse as $r | [.per_direction[].sse] | sort as $s | "\($r) \($r * $s[length / 2 | floor] / (add / length))"' <<<"$e"
}
evaluate() {  # scene tri images -> "point env_geo env_mean median" and the geometric mean of each map's rotations
  local R=$W/ref-$1-$RES T=$2 I=$3 X p med es="" e
  X=$(mktemp -d "$W/eval.XXXXXX")
  read -r p med <<<"$(point_errors "$1" "$T" "$I")"
  for m in $MAPS; do for r in $ROTS; do
    "$B/weights" "$T" --map "$ENVMAPS/$m.exr" --rotate-deg "$r" -q -o "$X/w.json"
    "$B/relight" "$X/w.json" --images "$I" -q -o "$X/r.exr"
    es="$es $m $("$B/sse-eval" --render "$X/r.exr" --against "$R/$ENV_KEY/env-$m-$r.exr" | jq .relative_sse)"
  done; done
  rm -rf "$X"
  # es: "map sse map sse ...": all the lights together, then each map's own
  echo "$p $(awk '{ for (i = 2; i <= NF; i += 2) { l += log($i); s += $i; n++ } } END { printf "%.6g %.6g", exp(l / n), s / n }' <<<"$es") $med" \
    "$(awk '{ for (i = 1; i < NF; i += 2) { if (!($i in l)) o[++k] = $i; l[$i] += log($(i + 1)); c[$i]++ } }
      END { for (j = 1; j <= k; j++) printf "%s%.6g", (j > 1 ? " " : ""), exp(l[o[j]] / c[o[j]]) }' <<<"$es")"
}
median() { sort -g | awk '{ a[NR] = $1 } END { print NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }  # of the values on stdin
stats() {  # values on stdin -> "mean min max"
  awk '{ s += $1; if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 } END { printf "%.4g %.4g %.4g", s / NR, lo, hi }'
}
