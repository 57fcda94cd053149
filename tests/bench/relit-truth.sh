# Sourced by the benchmarks. relit_truth DIR SCENE RES N SEED: N rendered directions of SCENE (RES x RES) in DIR
# (set.json, images/, tri.json) relit in each map of MAPS turned by each angle of ROTS, DIR/env-<map>-<rot>.exr: the
# environment-light reference a field is compared with. Made once (DIR/done). Needs B, W, ENVMAPS, MAPS, ROTS.
# pattern N SEED OUT: fixed-pattern -n N --seed SEED -o OUT, optimised once per work folder and fixed-pattern binary (W/patterns):
# the charges take more than half an hour of CPU at 8000, and every scene's references use the same sets
pattern() {
  local c
  c=$W/patterns/$1-$2-$(cksum < "$B/fixed-pattern" | cut -d' ' -f1).json
  [ -s "$c" ] || { mkdir -p "$W/patterns" && "$B/fixed-pattern" -n "$1" --seed "$2" -o "$c.tmp" && mv "$c.tmp" "$c"; }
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
