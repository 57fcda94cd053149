#!/usr/bin/env bash
# make bench-adaptive: the paper's Fig. 7 on the virtual rig, with honest statistics. On bottle, board and figure
# (narrow kernel, RES x RES):
#   fixed patterns of n = 256, 512, 1024 directions, one per pattern seed (SEEDS);
#   adaptive sessions (pipelines/adaptive.mk with its defaults: N0, M, EXPLORE, ERROR_MEASURE, RING; each may be given, e.g.
#   ERROR_MEASURE=loo-fit; RING=budget: a session per n, with the ring of n, run to n), one per start seed (SEEDS),
#   run to 1024 images and evaluated at every iteration;
# each field against REF_N reference directions of the same scene (point light, relative SSE, sse-eval), and relit in
# 3 real environment maps x 8 rotations against a field of ENV_REF_N directions relit in the same light (environment
# light: geometric and arithmetic mean of the 24 relative SSEs). That reference must be far denser than the fields:
# the 2000-direction field relit in studio.exr is itself 7.6e-4 off the 8000-direction one (the bottle), about the
# error of a fixed 1024 field. The references share no direction with any field (the closest pair is printed). Beside
# the relative SSE (the paper's measure, ruled by the worst directions) the median reference direction's error: what a
# typical light direction sees. Then refine-next + triangulate per new image at the paper's resolution, 453x224.
# MAPS and ENVMAPS name other maps (e.g. ENVMAPS=../shared/data/envmaps MAPS="courtyard forest interior night sunrise",
# maps no choice was made in); SPEED=0 leaves out the speed section. The sessions take adaptive.mk's settings from the
# environment too: LIGHT_AWARE=1 REFINE_MAPS="..." REFINE_ROTATE_DEG="$ROTS" refines for the very lights it is
# evaluated in (a user who knows what the field will be relit in).
# Under each table the sessions' wall and CPU time. Tables on stdout, CSV in build/bench/ (in BENCH_WORK when it is given).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
OUT=$ROOT/build/bench
W=${BENCH_WORK:-$ROOT/build/bench/work}
RES=${RES:-48}
REF_N=${REF_N:-2000}
ENV_REF_N=${ENV_REF_N:-8000}
SCENES=${SCENES:-bottle board figure}
SEEDS=${SEEDS:-1 2 3}
NS=${NS:-256 512 1024}
# the environment maps (MAPS from the folder ENVMAPS; others may be given, e.g. maps no choice was made in)
MAPS=${MAPS:-city studio sunset}
ROTS="0 45 90 135 180 225 270 315"
ENVMAPS=${ENVMAPS:-$ROOT/tests/data/envmaps}
# their truth is kept per reference folder: env/ for the default maps, env-<checksum of the folder and names> else
ENV_KEY=env
[ "$ENVMAPS $MAPS" = "$ROOT/tests/data/envmaps city studio sunset" ] || ENV_KEY=env-$(echo "$ENVMAPS $MAPS" | cksum | cut -d' ' -f1)
mkdir -p "$OUT" "$W"
. "$ROOT/tests/bench/relit-truth.sh"
. "$ROOT/tests/bench/plateau.sh"
# with BENCH_WORK the CSV is kept there, so that runs in two work folders do not overwrite each other's
CSV=$OUT/adaptive.csv; [ -n "${BENCH_WORK:-}" ] && CSV=$BENCH_WORK/adaptive.csv
mkdir -p "${CSV%/*}"
ring_count() {  # RING M -> the count of the start's horizon ring (0: none)
  if [ "$1" = 0 ]; then echo 0; else "$B/fixed-pattern" -n 2 --horizon-ring "$1" --ring-multiple "$2" | jq .pattern.horizon_ring.count; fi
}
session_timed() {  # "METHOD N" CMD...: CMD run, its "METHOD N wall user sys" (s, children included) added to times.txt
  local TIMEFORMAT="$1 %3R %3U %3S"
  shift
  { time "$@" 2>&3; } 3>&2 2>> "$W/times.txt"
}
echo "method,scene,seed,n,point_relative_sse,env_geomean,env_mean,point_median$(printf ',env_%s' $MAPS)" > "$CSV"

for scene in $SCENES; do
  R=$W/ref-$scene-$RES
  if [ ! -e "$R/done" ]; then
    rm -rf "$R"; mkdir -p "$R/images"
    pattern "$REF_N" 1000 "$R/set.json"
    "$B/rig-render" --scene "$scene" --set "$R/set.json" --out-dir "$R/images" --width "$RES" --height "$RES" -q
    touch "$R/done"
  fi
  relit_truth "$R/$ENV_KEY" "$scene" "$RES" "$ENV_REF_N" 1001
  : > "$W/closest.txt"
  : > "$W/times.txt"  # "method n wall user sys" per session: the tables' speed beside their error
  for seed in $SEEDS; do
    for n in $NS; do
      S=$W/fixed-$scene-$RES-$n-$seed
      rm -rf "$S"; mkdir -p "$S/images"
      session_timed "fixed $n" bash -c '"$1/fixed-pattern" -n "$2" --seed "$3" -o "$4/set.json" &&
        "$1/rig-render" --scene "$5" --set "$4/set.json" --out-dir "$4/images" --width "$6" --height "$6" -q &&
        "$1/triangulate" "$4/set.json" -o "$4/tri.json"' _ "$B" "$n" "$seed" "$S" "$scene" "$RES"
      echo "fixed,$scene,$seed,$n,$(evaluate "$scene" "$S/tri.json" "$S/images" | tr ' ' ,)" >> "$CSV"
    done
    n0=${N0:-$(awk '$1 == "N0" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")}
    m=${M:-$(awk '$1 == "M" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")}
    # RING: the start set's horizon ring (adaptive.mk) adds its count to the start. RING=budget: for each n of NS a
    # session of its own, started with the ring of n and run to n, evaluated there (the other lines below need a
    # session to 1024 and are left out)
    ring_opt=${RING:-$(awk '$1 == "RING" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")}
    if [ "$ring_opt" = budget ]; then
      for n in $NS; do
        A=$W/adaptive-$scene-$RES-$seed-ring$n
        rm -rf "$A"
        it=$(( (n - n0 - $(ring_count "$n" "$m")) / m ))
        L=$A/iter/$(printf %03d $it)
        session_timed "adaptive $n" make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" SCENE="$scene" SEED="$seed" N0="$n0" M="$m" RING="$n" ITERATIONS=$it \
          TOLERANCE=0 PLATEAU=0 PATIENCE=3 WIDTH="$RES" HEIGHT="$RES" "$L/capture.json" "$L/tri.json" >/dev/null 2>&1
        echo "adaptive,$scene,$seed,$n,$(evaluate "$scene" "$L/tri.json" "$A/images" | tr ' ' ,)" >> "$CSV"
      done
      continue
    fi
    # adaptive: the pipeline's own schedule, to 1024 images; evaluated at each iteration (point light) and at NS (both)
    A=$W/adaptive-$scene-$RES-$seed
    rm -rf "$A"
    k=$(ring_count "$ring_opt" "$m")
    iters=$(( (1024 - n0 - k) / m ))
    session_timed "adaptive 1024" make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" SCENE="$scene" SEED="$seed" N0="$n0" M="$m" ITERATIONS=$iters \
      TOLERANCE=0 PLATEAU=0 PATIENCE=3 WIDTH="$RES" HEIGHT="$RES" "$A/iter/$(printf %03d $iters)/capture.json" "$A/iter/$(printf %03d $iters)/tri.json" >/dev/null 2>&1
    for j in $(seq 0 $iters); do
      jj=$(printf %03d "$j")
      [ -s "$A/iter/$jj/tri.json" ] || "$B/triangulate" "$A/iter/$jj/set.json" -o "$A/iter/$jj/tri.json"
      n=$(jq '.directions | length' "$A/iter/$jj/set.json")
      if grep -qw "$n" <<<"$NS"; then
        echo "adaptive,$scene,$seed,$n,$(evaluate "$scene" "$A/iter/$jj/tri.json" "$A/images" | tr ' ' ,)" >> "$CSV"
      else
        read -r p med <<<"$(point_errors "$scene" "$A/iter/$jj/tri.json" "$A/images")"
        echo "adaptive,$scene,$seed,$n,$p,,,$med" >> "$CSV"
      fi
    done
  done
  first=$W/adaptive-$scene-$RES-${SEEDS%% *}
  [ "$ring_opt" = budget ] && first=$first-ring${NS##* }
  read -r em ex ring <<<"$(jq -r '.parameters | "\(.ERROR_MEASURE) \(.EXPLORE) \(.RING // 0)"' "$first/session.json")"
  [ "$ring_opt" = budget ] && ring="budget (the ring of each n, run to n)"
  # LIGHT_AWARE=1 (REFINE_MAPS, REFINE_ROTATE_DEG from the environment): sessions refined for the lights named
  aware=$(jq -r '.parameters | if .LIGHT_AWARE == "1" then ", LIGHT_AWARE=1 (refined for \(.REFINE_MAP | split(" ") | map(split("/")[-1]) | join(" ")) at \(.REFINE_ROTATE_DEG | split(" ") | length) angles)" else "" end' "$first/session.json")
  echo "# $scene, ${RES}x$RES, narrow; adaptive N0=$n0, M=$m, EXPLORE=$ex, ERROR_MEASURE=$em, RING=$ring$aware; seeds: $SEEDS; mean [min, max] over seeds"
  echo "# the $REF_N point-light references are at least $(sort -g "$W/closest.txt" | head -1) degrees from every field direction; environment light in $MAPS ($ENVMAPS) against $ENV_REF_N directions relit"
  printf "%-5s | %-27s %-27s %-18s | %-9s %-9s %-5s | %-27s %-27s %-7s | %-9s %-9s\n" n "point fixed" "point adaptive" "adaptive images" \
    "median f." "(ad.)" ratio "env geomean fixed" "env geomean adaptive" ratio "env mean" "(ad.)"
  for n in $NS; do
    row() { awk -F, -v me="$1" -v sc="$scene" -v n="$n" -v c="$2" '$1 == me && $2 == sc && $4 == n && $c != "" { print $c }' "$CSV"; }
    read -r fp fplo fphi <<<"$(row fixed 5 | stats)"
    read -r ap aplo aphi <<<"$(row adaptive 5 | stats)"
    read -r fe felo fehi <<<"$(row fixed 6 | stats)"
    read -r ae aelo aehi <<<"$(row adaptive 6 | stats)"
    read -r fm _ _ <<<"$(row fixed 7 | stats)"
    read -r am _ _ <<<"$(row adaptive 7 | stats)"
    read -r fd _ _ <<<"$(row fixed 8 | stats)"
    read -r ad _ _ <<<"$(row adaptive 8 | stats)"
    # the fewest adaptive images whose mean point-light error (over the seeds) is at most fixed n's mean
    need=$(awk -F, -v sc="$scene" -v f="$fp" '$1 == "adaptive" && $2 == sc { s[$4] += $5; k[$4]++ }
      END { best = ""; for (n in s) if (s[n] / k[n] <= f && (best == "" || n + 0 < best + 0)) best = n; print (best == "" ? "-" : best) }' "$CSV")
    needr=$([ "$need" = - ] && echo "> 1024" || awk -v a="$need" -v n="$n" 'BEGIN { printf "%d = %.2f n", a, a / n }')
    printf "%-5s | %-27s %-27s %-18s | %-9s %-9s %-5s | %-27s %-27s %-7s | %-9s %-9s\n" "$n" "$fp [$fplo, $fphi]" "$ap [$aplo, $aphi]" "$needr" \
      "$fd" "$ad" "$(awk -v a="$ad" -v f="$fd" 'BEGIN { printf "%.2f", a / f }')" "$fe [$felo, $fehi]" "$ae [$aelo, $aehi]" "$(awk -v a="$ae" -v f="$fe" 'BEGIN { printf "%.2f", a / f }')" "$fm" "$am"
  done
  # each map on its own (its rotations' geometric mean, the mean over the seeds): a low sun or a high one weighs there
  line="  per map, environment light adaptive / fixed at n = ${NS// / \/ }:"
  c=9
  for mp in $MAPS; do
    line="$line $mp"
    for n in $NS; do
      line="$line $(awk -F, -v sc="$scene" -v n="$n" -v c="$c" '$2 == sc && $4 == n && $c != "" { s[$1] += $c; k[$1]++ }
        END { printf "%.2f", (s["adaptive"] / k["adaptive"]) / (s["fixed"] / k["fixed"]) }' "$CSV")"
      [ "$n" = "${NS##* }" ] || line="$line /"
    done
    c=$((c + 1)); line="$line;"
  done
  echo "$line"
  # speed beside the error: each session's wall and CPU time (user + sys, the virtual capture included), the median
  # over the seeds
  line="  sessions, wall / CPU s (median over the seeds; rendering the images included):"
  while read -r what; do
    w=$(awk -v k="$what" '$1 " " $2 == k { print $3 }' "$W/times.txt" | median)
    c=$(awk -v k="$what" '$1 " " $2 == k { print $4 + $5 }' "$W/times.txt" | median)
    line="$line $what $(printf '%.1f / %.1f' "$w" "$c");"
  done < <(awk '!seen[$1 " " $2]++ { print $1, $2 }' "$W/times.txt")
  echo "${line%;}"
  [ "$ring_opt" = budget ] && continue
  # Fig. 15: Delaunay edge angles of the final adaptive set (first seed) and the fixed 1024 pattern
  for x in "adaptive $(( n0 + k + iters * m )):$W/adaptive-$scene-$RES-${SEEDS%% *}/iter/$(printf %03d $iters)/tri.json" \
           "fixed 1024:$W/fixed-$scene-$RES-1024-${SEEDS%% *}/tri.json"; do
    [ -e "${x#*:}" ] || continue  # NS without 1024
    jq -r --arg name "${x%%:*}" '
      (.vertices | map({(.id | tostring): .dir}) | add) as $d
      | [.triangles[].ids | [[.[0],.[1]], [.[1],.[2]], [.[2],.[0]]][] | sort] | unique
      | map([$d[.[0] | tostring], $d[.[1] | tostring]] | (.[0][0]*.[1][0] + .[0][1]*.[1][1] + .[0][2]*.[1][2]) | if . > 1 then 1 else . end | acos * 57.29577951308232)
      | sort | . as $a | [10, 50, 90] | map($a[(($a | length) * . / 100 | floor)] * 100 | round / 100)
      | "  edge angles, \($name) (first seed): p10 \(.[0])° p50 \(.[1])° p90 \(.[2])° (narrow kernel d10% 4.87°, d50% 8.18°)"' "${x#*:}"
  done
  # EXPLORE=auto: the count of explored insertions each iteration tried, per seed, the mean over each quarter of the
  # session (refine-next moves it by what the previous iteration's explored and ranked insertions found)
  if [ "$ex" = auto ]; then
    line="  explored per iteration of $m (EXPLORE=auto), mean over each quarter of the session:"
    for seed in $SEEDS; do
      line="$line seed $seed: $(jq -s -r '[.[] | .exploration.k // empty] as $k | ($k | length / 4 | ceil) as $q
        | [range(0; $k | length; $q) as $i | $k[$i:$i + $q] | add / length * 10 | round / 10] | map(tostring) | join(" ")' \
        "$W/adaptive-$scene-$RES-$seed"/iter/*/errors.json);"
    done
    echo "$line"
  fi
  # When to stop: where adaptive.mk's default plateau rule (PLATEAU, PATIENCE) would have stopped each session (they run
  # to 1024 with it off), from the estimate each iteration's errors.json records, and the point-light error there
  read -r pl pa <<<"$(plateau_defaults)"
  line="  when to stop (PLATEAU=$pl, PATIENCE=$pa, the pipeline's defaults), the estimate / the held-out error over the iterations from 192 images:"
  for seed in $SEEDS; do
    A=$W/adaptive-$scene-$RES-$seed
    stop=$(plateau_stop "$pl" "$pa" "$A"/iter/*/errors.json)
    at=$(awk -F, -v sc="$scene" -v sd="$seed" -v n="$stop" '$1 == "adaptive" && $2 == sc && $3 == sd && $4 == n { print $5 }' "$CSV")
    last=$(awk -F, -v sc="$scene" -v sd="$seed" '$1 == "adaptive" && $2 == sc && $3 == sd && $4 == 1024 { print $5 }' "$CSV")
    est=$(jq -r '"\(.directions | length) \(.estimated_relative_error)"' "$A"/iter/*/errors.json \
      | awk -F'[ ,]' -v sc="$scene" -v sd="$seed" -v csv="$CSV" 'BEGIN { while ((getline l < csv) > 0) { split(l, f, ","); if (f[1] == "adaptive" && f[2] == sc && f[3] == sd) t[f[4]] = f[5] } }
        $1 >= 192 && t[$1] > 0 { r = $2 / t[$1]; if (k == 0 || r < lo) lo = r; if (k == 0 || r > hi) hi = r; k++ } END { printf "%.2f-%.2f", lo, hi }')
    if [ "$stop" = none ]; then line="$line seed $seed: no stop before 1024 (estimate/error $est);"
    else line="$line seed $seed: at $stop images, $(awk -v a="$at" -v b="$last" 'BEGIN { printf "%.2f", a / b }')x the error at 1024 (estimate/error $est);"; fi
  done
  echo "$line"
done

# SPEED=0: the tables only
[ "${SPEED:-1}" = 0 ] && { echo "CSV: $CSV"; exit 0; }
# Speed at the paper's resolution: one adaptive bottle session at 453x224, refine-next + triangulate timed at its first,
# 48th (the issue's) and last iterations (wall and CPU), each run three times (A B A B A B) and the median of the three
# quoted: as the session runs them (the capture step stored each new image for the analysis), and without those
# entries (each new EXR decoded). Times are bash's `time` to the millisecond (GNU time's %U truncates to 10 ms, a
# quarter of iteration 1).
echo "# refine-next + triangulate at 453x224 (bottle), per new image; paper: 1.9 s per image for the analysis; anchor: bare OpenEXR reads"
A=$W/speed-453x224
# a session made by another build is made again: its caches (inner products, analysis) may be of another format, and
# refine-next would then recompute every pair, timing what this build never does
[ "$(cat "$A/built-by" 2>/dev/null)" = "$("$B/refine-next" --version)" ] || rm -rf "$A"
n0=${n0:-64} m=${m:-16}
# the pipeline's default start, whatever RING the tables had: the speed goal is the default's, and this session's
# folder is kept from run to run
export RING=0
iters=$(( (1024 - n0) / m ))
make -s --no-print-directory -C "$ROOT" build/bench-exr-read build/bench-analysis-store build/bench-analysis-touch
make -s --no-print-directory -f "$ROOT/pipelines/adaptive.mk" SESSION="$A" SCENE=bottle N0="$n0" M="$m" ITERATIONS=$iters TOLERANCE=0 PLATEAU=0 PATIENCE=3 WIDTH=453 HEIGHT=224 \
  "$A/iter/$(printf %03d $iters)/capture.json" >/dev/null 2>&1
"$B/refine-next" --version > "$A/built-by"
ex=$(jq -r '.parameters.EXPLORE // "0"' "$A/session.json")  # as the session ran
box=$(jq -r '.parameters.BOX // "1"' "$A/session.json")
# the iterations timed: the first, the issue's 48 (its goal: at most 2x the first) and the last
timed_its="1 48 $((iters - 1))"
[ "$iters" -gt 49 ] || timed_its="1 $((iters - 1))"
timed() {  # FILE CMD...: CMD run, its "wall user sys" seconds into FILE (its own stderr passes through)
  local out=$1 TIMEFORMAT='%3R %3U %3S'
  shift
  { time "$@" 2>&3; } 3>&2 2>"$out"
}
rm -f "$W"/speed.txt.*  # a run killed before its end leaves its rounds
for round in 1 2 3; do
  for j in $timed_its; do
    jj=$(printf %03d $j); pj=$(printf %03d $((j - 1))); nx=$(printf %03d $((j + 1)))
    T=$(mktemp -d "$W/speed.XXXXXX")
    refine() {  # refine-next as the session runs iteration j, timed into $T/$1.time, outputs in $T/$1.*
      ( cd "$A" && timed "$T/$1.time" "$B/refine-next" iter/$jj/set.json --tri iter/$jj/tri.json --images images \
          -m "$m" --explore "$ex" --box "$box" --cache "$2" --analysis-cache cache/analysis --errors "$T/$1.e.json" --inner "$T/$1.i.json" -o "$T/$1.s.json" --stats "$T/$1.st.json" )
    }
    # as in the session: the capture step stored the new images (a run below without them has stored them again)
    refine r iter/$pj/inner.json
    timed "$T/t.time" "$B/triangulate" "$A/iter/$nx/set.json" -o "$T/t.json"
    # without the capture's entries: refine-next decodes each new EXR (and stores its entry, as before)
    ids=$(jq -r --argjson j "$j" '.directions[] | select(.iteration == $j) | .id' "$A/iter/$jj/set.json")
    for id in $ids; do rm -f "$A/cache/analysis/$id.exr.f32"; done
    refine u iter/$pj/inner.json
    # the floor: the same iteration again with every pair it needs cached (its own inner products): no pixel is read,
    # what is left is the manifests (read, validated, written) and the analysis
    refine f "$T/r.i.json"
    # the anchor, in the same round: OpenEXR alone decoding the iteration's new images (their ids are consecutive);
    # and what the capture step paid to store them (each image in memory, stored into a folder of its own)
    first=$(jq --argjson j "$j" '[.directions[] | select(.iteration == $j) | .id] | min' "$A/iter/$jj/set.json")
    timed "$T/x.time" "$ROOT/build/bench-exr-read" "$A/images" "$first" "$m" 1 >/dev/null
    "$ROOT/build/bench-analysis-store" "$A/images" "$first" "$m" "$box" "$T/store" > "$T/c.time"
    # and the floor of the pixels: as many entries as the iteration read, mapped and passed over once, then again, and
    # then streamed
    "$ROOT/build/bench-analysis-touch" "$A/images" 0 "$(jq .images_read "$T/r.st.json")" "$A/cache/analysis" > "$T/p.time"
    echo "$j $(cat "$T/r.time") $(cat "$T/t.time") $(jq -r '"\(.pairs_computed) \(.pairs_reused) \(.images_read) \(.directions) \(.images_from_cache)"' "$T/r.st.json") $(cat "$T/x.time") $(cat "$T/f.time") $(cat "$T/u.time") $(jq -r '"\(.images_read) \(.images_from_cache)"' "$T/u.st.json") $(cat "$T/c.time") $(cat "$T/p.time")" >> "$W/speed.txt.$round"
    rm -rf "$T"
  done
done
pages=$(( ($(stat -c %s "$A/cache/analysis/0.exr.f32") + 4095) / 4096 ))  # of an entry
: > "$W/speed.cpu"
for j in $timed_its; do
  # each figure the median of its three rounds
  awk -v j=$j -v m="$m" -v pages="$pages" '
    function med(name,   i, k, t, v) {  # the median of the rounds values val[name, 1..k_]
      for (i = 1; i <= k_; i++) v[i] = val[name, i]
      for (i = 2; i <= k_; i++) for (k = i; k > 1 && v[k - 1] > v[k]; k--) { t = v[k]; v[k] = v[k - 1]; v[k - 1] = t }
      return k_ % 2 ? v[(k_ + 1) / 2] : (v[k_ / 2] + v[k_ / 2 + 1]) / 2
    }
    $1 == j { k_++; val["w", k_] = $2 + $5; val["c", k_] = $3 + $4 + $6 + $7; val["x", k_] = $14 + $15; val["f", k_] = $17 + $18
      val["u", k_] = $20 + $21 + $6 + $7; val["sc", k_] = $25; val["p", k_] = $26 + $27; val["p2", k_] = $28; val["ps", k_] = $29
      val["touch", k_] = ($27 - $28) / ($10 * pages); pc = $8; pr = $9; ir = $10; n = $11; ic = $12; uir = $22; uic = $23 }
    END { w = med("w"); c = med("c"); x = med("x"); f = med("f"); u = med("u"); print j, c >> cpu
          printf "  iteration %2d (%4d directions): %.3f s wall, %.3f s CPU (median of %d) = %.1f ms wall, %.1f ms CPU per new image; %d pairs computed, %d reused, %d images read (%d from the analysis cache); paper ratio %.0fx (wall)\n",
          j, n, w, c, k_, 1000 * w / m, 1000 * c / m, pc, pr, ir, ic, 1.9 / (w / m)
          printf "    without the entries the capture step stores: %.1f ms CPU per new image (%d images read, %d from the cache); the capture paid %.2f ms CPU per image to store them; anchor, OpenEXR alone decoding the %d new images: %.1f ms CPU per image (ratio to it: %.2f with the entries, %.2f without); floor, every pair cached: %.1f ms CPU per new image\n",
          1000 * u / m, uir, uic, 1000 * med("sc") / m, m, 1000 * x / m, c / x, u / x, 1000 * f / m
          printf "    the pixels alone: %d analysis entries (as many as it read) mapped and passed over once, %.1f ms CPU (%.1f ms per new image); the same pass again %.1f ms: a 4 KiB page first touched costs %.2f us here; read into one buffer instead (as refine-next reads all but the few images it holds), %.1f ms (%.1f ms per new image)\n",
          ir, 1000 * med("p"), 1000 * med("p") / m, 1000 * med("p2"), 1e6 * med("touch"), 1000 * med("ps"), 1000 * med("ps") / m }' cpu="$W/speed.cpu" "$W/speed.txt.1" "$W/speed.txt.2" "$W/speed.txt.3"
done
awk 'NR == 1 { first = $2; printf "  CPU against iteration 1:"; next } { printf " iteration %d %.2fx", $1, $2 / first }
  END { print " (the issue'"'"'s goal: iteration 48 at most 2x)" }' "$W/speed.cpu"
rm -f "$W/speed.txt.1" "$W/speed.txt.2" "$W/speed.txt.3" "$W/speed.cpu"
echo "CSV: $CSV"
