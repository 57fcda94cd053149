# Sourced by the benchmarks. relit_truth DIR SCENE RES N SEED: N rendered directions of SCENE (RES x RES) in DIR
# (set.json, images/, tri.json) relit in each map of MAPS turned by each angle of ROTS, DIR/env-<map>-<rot>.exr: the
# environment-light reference a field is compared with. Made once (DIR/done). Needs B, ENVMAPS, MAPS, ROTS.
relit_truth() {
  local D=$1 scene=$2 res=$3 n=$4 seed=$5 m r
  [ -e "$D/done" ] && return 0
  rm -rf "$D"; mkdir -p "$D/images"
  "$B/fixed-pattern" -n "$n" --seed "$seed" -o "$D/set.json"
  "$B/rig-render" --scene "$scene" --set "$D/set.json" --out-dir "$D/images" --width "$res" --height "$res" -q
  "$B/triangulate" "$D/set.json" -o "$D/tri.json"
  for m in $MAPS; do for r in $ROTS; do
    "$B/weights" "$D/tri.json" --map "$ENVMAPS/$m.exr" --rotate-deg "$r" -q -o "$D/w.json"
    "$B/relight" "$D/w.json" --images "$D/images" -q -o "$D/env-$m-$r.exr"
  done; done
  touch "$D/done"
}
