#!/usr/bin/env bats
# pipelines/adaptive.mk: a session from S_0 to the final field; killed at several points it resumes, captures
# nothing twice, and ends byte-identical; make -j gives the same; the diffuse sphere stops far earlier than the bottle.
bats_require_minimum_version 1.5.0
load helpers

adaptive() { make --no-print-directory -f "$ROOT/pipelines/adaptive.mk" WIDTH=20 HEIGHT=20 REF_N=80 "$@"; }

@test "adaptive.mk: runs, summarises, and a re-run does nothing" {
  run adaptive SESSION=s N0=48 ITERATIONS=3 M=8 TOLERANCE=0 summary
  [ "$status" -eq 0 ]
  [[ "$output" == *"adaptive   72 directions after 3 iterations from 48"* ]]
  # the field's own estimate of its error, that of iteration 2's errors.json (64 directions), as the set records it
  est=$(jq '.estimated_relative_error * 1e5 | round / 1e5' s/iter/002/errors.json)
  [[ "$output" == *"estimate   relative error $est, estimated from its own images (no reference) over the 64 directions before the last iteration"* ]]
  [ "$(ls s/images | wc -l)" -eq 72 ]
  for j in 000 001 002; do [ -s s/iter/$j/errors.json ] && [ -s s/iter/$j/inner.json ]; done
  run adaptive SESSION=s N0=48 ITERATIONS=3 M=8 TOLERANCE=0
  [[ "$output" == *"Nothing to be done"* ]]
  # a side output deleted is written again by its step (refine-next, one grouped target with the next set), and
  # the session ends byte-identical; no image is captured again
  md5sum s/iter/*/set.json s/iter/*/tri.json s/iter/*/inner.json s/iter/*/errors.json s/renders/*.exr s/eval/*.json > sums
  rm s/iter/001/errors.json s/iter/002/inner.json
  touch -d '2000-01-01' s/images/0.exr
  run adaptive SESSION=s N0=48 ITERATIONS=3 M=8 TOLERANCE=0
  [ "$status" -eq 0 ]
  [ "$(grep -c 'refine-next iter/001/set.json' <<<"$output")" -eq 1 ]
  md5sum -c --quiet sums
  [ "$(stat -c %Y s/images/0.exr)" -eq "$(date -d '2000-01-01' +%s)" ]
}

@test "adaptive.mk: every step logs its time; each iteration prints progress with the time left" {
  RF_PROGRESS=1 run --separate-stderr adaptive SESSION=s N0=32 ITERATIONS=3 M=4 TOLERANCE=0
  [ "$status" -eq 0 ]
  # one line per finished iteration, the estimate from the mean iteration time so far
  [ "$(grep -c '^progress: iteration [1-3] of 3 done' <<<"$stderr")" -eq 3 ]
  [[ "$stderr" == *"progress: iteration 1 of 3 done, "*" s in iterations so far, about "*" s left"* ]]
  [[ "$stderr" == *"progress: iteration 3 of 3 done, "*"capture of the last set next"* ]]
  # a log per target, with the command; the times are positive and below the whole run's
  for t in iter/000/set.json iter/000/capture.json iter/002/tri.json iter/003/set.json eval/ref.json renders/studio.exr; do
    jq -e --arg t "$t" '.target == $t and .seconds > 0 and .seconds < 600 and (.command | length) > 0' "s/log/$t.json"  # the log of TARGET is log/TARGET.json
  done
  jq -e '.command | test("rig-render")' s/log/iter/001/capture.json.json
}

@test "adaptive.mk: killed anywhere, it resumes without re-capturing and ends byte-identical" {
  adaptive SESSION=ref N0=64 ITERATIONS=5 M=8 TOLERANCE=0 >/dev/null 2>&1
  for delay in 0.3 0.8 1.5 2.5; do
    rm -rf k
    (adaptive SESSION=k N0=64 ITERATIONS=5 M=8 TOLERANCE=0 >/dev/null 2>&1 &
     pid=$!; sleep "$delay"; pkill -KILL -P "$pid" || true; kill -KILL "$pid" 2>/dev/null || true; wait) || true
    before=$(find k/images -name '*.exr' -printf '%f %T@\n' 2>/dev/null | sort)
    adaptive SESSION=k N0=64 ITERATIONS=5 M=8 TOLERANCE=0 >/dev/null 2>&1
    after=$(find k/images -name '*.exr' -printf '%f %T@\n' | sort)
    # images captured before the kill were not captured again
    [ -z "$(comm -23 <(echo "$before") <(echo "$after"))" ]
    [ -z "$(find k -name '*.tmp.*')" ]  # the re-run swept the temporaries the kill left
    diff -r --exclude=rig.lock --exclude=log --exclude=cache k ref
  done
}

@test "adaptive.mk ERROR_MEASURE=loo-fit: each iteration reads the one before; deleted or killed, it ends byte-identical" {
  adaptive SESSION=f N0=32 ITERATIONS=5 M=4 TOLERANCE=0 ERROR_MEASURE=loo-fit >/dev/null 2>&1
  # iteration 0 has no history; each later one names the previous errors.json, whose rows it carries on (4 per
  # iteration), and from three iterations' insertions (12 rows) a model ranks the triangles
  jq -e '.command | test("--history") | not' f/log/iter/001/set.json.json
  for j in 1 2 3 4; do
    jq -e --arg p "$(printf 'iter/%03d/errors.json' $((j - 1)))" '.command | contains("--history " + $p)' "f/log/iter/$(printf %03d $((j + 1)))/set.json.json"
    jq -e --argjson j "$j" '(.fit.rows | length) == 4 * $j' "f/iter/$(printf %03d "$j")/errors.json"
  done
  jq -e '.fit.coefficients == null' f/iter/002/errors.json
  jq -e '.fit.coefficients | length == 4' f/iter/003/errors.json f/iter/004/errors.json
  jq -e '.refinement.error == "loo-fit"' f/iter/005/set.json
  md5sum f/iter/*/set.json f/iter/*/errors.json f/iter/*/inner.json f/eval/*.json > sums
  rm f/iter/002/errors.json
  adaptive SESSION=f N0=32 ITERATIONS=5 M=4 TOLERANCE=0 ERROR_MEASURE=loo-fit >/dev/null 2>&1
  md5sum -c --quiet sums
  for delay in 0.5 1.5; do
    rm -rf k
    (adaptive SESSION=k N0=32 ITERATIONS=5 M=4 TOLERANCE=0 ERROR_MEASURE=loo-fit >/dev/null 2>&1 &
     pid=$!; sleep "$delay"; pkill -KILL -P "$pid" || true; kill -KILL "$pid" 2>/dev/null || true; wait) || true
    adaptive SESSION=k N0=32 ITERATIONS=5 M=4 TOLERANCE=0 ERROR_MEASURE=loo-fit >/dev/null 2>&1
    diff -r --exclude=rig.lock --exclude=log --exclude=cache k f
  done
}

@test "adaptive.mk: make -j2 gives the same session" {
  adaptive SESSION=a N0=48 ITERATIONS=3 M=8 TOLERANCE=0 >/dev/null 2>&1
  adaptive -j2 SESSION=b N0=48 ITERATIONS=3 M=8 TOLERANCE=0 >/dev/null 2>&1
  diff -r --exclude=rig.lock --exclude=log --exclude=cache a b
}

@test "adaptive.mk: models only what the scene needs: the diffuse sphere stops far earlier than the bottle" {
  adaptive SESSION=d SCENE=diffuse-sphere N0=256 ITERATIONS=30 TOLERANCE=0.005 WIDTH=32 HEIGHT=32 >/dev/null 2>&1
  adaptive SESSION=b SCENE=bottle N0=256 ITERATIONS=30 TOLERANCE=0.005 WIDTH=32 HEIGHT=32 >/dev/null 2>&1
  nd=$(jq '.directions | length' d/iter/030/set.json)
  nb=$(jq '.directions | length' b/iter/030/set.json)
  jq -e '.stopped | startswith("no triangle left")' d/iter/030/set.json
  echo "diffuse sphere: $nd directions, bottle: $nb" >&3
  [ $((nd - 256)) -lt $(((nb - 256) / 3)) ]  # fewer than a third of the bottle's additions
  # the summary counts the iterations that added directions, not the ones that carried the stopped set on
  last=$(jq '[.directions[].iteration] | max' d/iter/030/set.json)
  [ "$last" -lt 30 ]
  run adaptive -s SESSION=d SCENE=diffuse-sphere N0=256 ITERATIONS=30 TOLERANCE=0.005 WIDTH=32 HEIGHT=32 summary
  [[ "${lines[0]}" == "adaptive   $nd directions after $last iterations from 256 (the set carried on unchanged to iteration 30), stopped: no triangle left"* ]]
}

@test "adaptive.mk: an empty scene stops at its start, and the summary and the report say its relative error is undefined" {
  # every image black: each is its neighbours' interpolation exactly, so no triangle is worth an image; the relative
  # error (over the reference's energy, 0) is undefined, and is printed so, not as a number or a jq error
  run --separate-stderr adaptive -s SESSION=e SCENE=empty N0=32 ITERATIONS=4 M=8 summary
  [ "$status" -eq 0 ]
  [[ "${lines[0]}" == "adaptive   32 directions after 0 iterations from 32 (the set carried on unchanged to iteration 4), stopped: no triangle left"* ]]
  [[ "$output" == *"error      against 80 reference directions: total SSE 0, relative undefined (the references are all black)"* ]]
  [[ "$stderr" == *"sse-eval: the references are all black: relative error undefined"* ]]
  [ "$(ls e/images | wc -l)" -eq 32 ]
  # the report: the error curve has no point above 0 for a log scale; the tables say undefined
  run make --no-print-directory -s -f "$ROOT/pipelines/report.mk" SESSION=e MAPS="$ROOT/tests/data/envmaps/city.exr"
  [ "$status" -eq 0 ]
  [ -s e/report/plots/curve.png ]
  [ "$(grep -c 'relative SSE undefined (a black reference)' e/report/index.html)" -ge 1 ]
  grep -q '<td class=n>undefined (black references)</td>' e/report/index.html
}

@test "adaptive.mk LIGHT_AWARE=1: the iterations refine where the target light is" {
  # lit only in columns 16-31 of 64: phi from 0 to 90 degrees (latlong, phi = 180 - 360 (x + 0.5) / 64)
  make-test-exr quarter.exr 64 32 columns 16 32
  adaptive SESSION=l N0=48 ITERATIONS=2 M=8 TOLERANCE=0 MAP="$PWD/quarter.exr" LIGHT_AWARE=1 >/dev/null 2>&1
  # the plateau rule is on by default for a light-aware session too: its estimate is weighted by the target light
  jq -e '.parameters.LIGHT_AWARE == "1" and .parameters.PLATEAU == "0.005" and .parameters.PATIENCE == "5"' l/session.json
  jq -n -e --slurpfile e l/iter/001/errors.json --slurpfile s l/iter/002/set.json \
    '$e[0].estimated_relative_error > 0 and $s[0].refinement.estimated_relative_error == $e[0].estimated_relative_error'
  jq -e '.refinement.light.file | endswith("quarter.exr")' l/iter/002/set.json
  # every inserted direction within 20 degrees of the lit sector (circumcentres of triangles across its edges)
  jq -e '[.directions[] | select(.iteration > 0) | .phi_rad * 57.29577951308232] | length == 16 and
    all(. as $p | [0, 360, -360] | any(($p + .) >= -20 and ($p + .) <= 110))' l/iter/002/set.json
  # the session records the light it refines for; extended and relit in another map, it goes on refining for its own
  # (its copy in the session: a manifest's path stays inside the session folder)
  jq -e '.parameters.REFINE_MAP == "maps/quarter.exr" and .parameters.REFINE_ROTATE_DEG == "0"' l/session.json
  jq -e '.refinement.light.file == "maps/quarter.exr"' l/iter/002/set.json
  cmp quarter.exr l/maps/quarter.exr
  adaptive SESSION=l N0=48 ITERATIONS=3 M=8 TOLERANCE=0 MAP="$ROOT/tests/data/envmaps/city.exr" LIGHT_AWARE=1 >/dev/null 2>&1
  jq -e '.refinement.light.file | endswith("quarter.exr")' l/iter/003/set.json
  [ -s l/renders/city.exr ]
  # refining the rest for another light is a change of setting: refused, naming it, and nothing made
  run --separate-stderr adaptive SESSION=l N0=48 ITERATIONS=4 M=8 TOLERANCE=0 LIGHT_AWARE=1 REFINE_MAP="$ROOT/tests/data/envmaps/city.exr"
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"l/session.json: the session was started with REFINE_MAP=maps/quarter.exr (now $ROOT/tests/data/envmaps/city.exr); use another SESSION or the same settings"* ]]
  [ ! -e l/iter/004 ]
}

@test "adaptive.mk LIGHT_AWARE=1 REFINE_MAPS: several maps, each at each angle, copied in and recorded" {
  # lit in columns 16-31 of 64: phi 0 to 90 degrees; turned by 180 degrees: phi 180 to 270
  make-test-exr quarter.exr 64 32 columns 16 32
  make-test-exr other.exr 64 32 columns 16 32
  adaptive SESSION=m N0=48 ITERATIONS=2 M=8 TOLERANCE=0 LIGHT_AWARE=1 MAP="$ROOT/tests/data/envmaps/city.exr" \
    REFINE_MAPS="$PWD/quarter.exr $PWD/other.exr" REFINE_ROTATE_DEG="0 180" >/dev/null 2>&1
  jq -e '.parameters.REFINE_MAP == "maps/quarter.exr maps/other.exr" and .parameters.REFINE_ROTATE_DEG == "0 180"' m/session.json
  cmp quarter.exr m/maps/quarter.exr && cmp other.exr m/maps/other.exr
  jq -e '[.refinement.light[] | [.file, .rotate_rad]] == [["maps/quarter.exr", 0], ["maps/quarter.exr", 3.141592653589793],
    ["maps/other.exr", 0], ["maps/other.exr", 3.141592653589793]]' m/iter/002/set.json
  # the 16 insertions within 20 degrees of one of the two lit sectors, and both sectors refined
  jq -e '[.directions[] | select(.iteration > 0) | .phi_rad * 57.29577951308232 | (. + 360) % 360]
    | length == 16 and all(. <= 110 or . >= 160 and . <= 290 or . >= 340)
    and any(. <= 110) and any(. >= 160 and . <= 290)' m/iter/002/set.json
  # resumed without REFINE_MAPS, it goes on refining for the lights it recorded
  adaptive SESSION=m N0=48 ITERATIONS=3 M=8 TOLERANCE=0 LIGHT_AWARE=1 MAP="$ROOT/tests/data/envmaps/city.exr" >/dev/null 2>&1
  jq -e '.refinement.light | length == 4' m/iter/003/set.json
  run --separate-stderr adaptive SESSION=m N0=48 ITERATIONS=4 M=8 TOLERANCE=0 LIGHT_AWARE=1 MAP="$ROOT/tests/data/envmaps/city.exr" REFINE_ROTATE_DEG=0
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"m/session.json: the session was started with REFINE_ROTATE_DEG=0 180 (now 0)"* ]]
  run --separate-stderr adaptive SESSION=m N0=48 ITERATIONS=4 M=8 TOLERANCE=0 LIGHT_AWARE=1 MAP="$ROOT/tests/data/envmaps/city.exr" REFINE_MAPS="$PWD/quarter.exr"
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"m/session.json: the session was started with REFINE_MAP=maps/quarter.exr maps/other.exr (now maps/quarter.exr)"* ]]
  [ ! -e m/iter/004 ]
  # two maps of one name are refused before anything is made
  mkdir sub && cp quarter.exr sub/
  run --separate-stderr adaptive SESSION=n N0=48 ITERATIONS=1 LIGHT_AWARE=1 REFINE_MAPS="$PWD/quarter.exr $PWD/sub/quarter.exr"
  [ "$status" -ne 0 ]
  [[ "$stderr" == *"REFINE_MAPS: two maps have the same name"* ]]
  [ ! -e n ]
}

@test "adaptive.mk EXPLORE: auto by default (M/4 first, then moved by what was found); none refining for a light; a session goes on as it began" {
  adaptive SESSION=x N0=48 ITERATIONS=3 M=8 TOLERANCE=0 >/dev/null 2>&1
  jq -e '.parameters.EXPLORE == "auto"' x/session.json
  jq -e '.exploration.k == 2 and .exploration.previous_k == null' x/iter/000/errors.json
  # each iteration's count is the previous one's moved by one toward the kind that found more (between 1 and M/2),
  # and its first k insertions are the explored ones
  for j in 000 001 002; do
    jq -e '.exploration.k as $k | [.inserted[] | .explored // false] == [range($k) | true] + [range(8 - $k) | false]' x/iter/$j/errors.json
  done
  for j in 001 002; do
    jq -e '.exploration | .k == ([1, ([4, .previous_k + (if .found.explored > .found.ranked then 1 elif .found.explored < .found.ranked then -1 else 0 end)] | min)] | max)' x/iter/$j/errors.json
  done
  adaptive SESSION=l N0=48 ITERATIONS=1 M=8 TOLERANCE=0 MAP="$ROOT/tests/data/envmaps/sunset.exr" LIGHT_AWARE=1 >/dev/null 2>&1
  jq -e '.parameters.EXPLORE == "0"' l/session.json
  jq -e '([.inserted[] | select(.explored)] | length) == 0 and (.inserted | length) == 8 and (has("exploration") | not)' l/iter/000/errors.json
  # a session started with a count goes on with it (its session.json names EXPLORE = 4, as the previous build's default)
  jq '.parameters.EXPLORE = "4"' x/session.json > old.json && mv old.json x/session.json
  rm x/iter/003/set.json
  adaptive SESSION=x N0=48 ITERATIONS=3 M=8 TOLERANCE=0 >/dev/null 2>&1
  jq -e '.command | contains("--explore 4 ")' x/log/iter/003/set.json.json
  jq -e '[.inserted[] | .explored // false] == [true, true, true, true, false, false, false, false]' x/iter/002/errors.json
  # one whose session.json does not name EXPLORE (started before the option existed) goes on without it
  jq 'del(.parameters.EXPLORE)' x/session.json > old.json && mv old.json x/session.json
  adaptive SESSION=x N0=48 ITERATIONS=4 M=8 TOLERANCE=0 >/dev/null 2>&1
  jq -e '.command | contains("--explore 0 ")' x/log/iter/004/set.json.json
  jq -e '([.inserted[] | select(.explored)] | length) == 0 and (.inserted | length) == 8' x/iter/003/errors.json
}

@test "adaptive.mk RING: the start has the horizon ring of the budget, a multiple of M" {
  adaptive SESSION=x N0=48 ITERATIONS=1 M=8 TOLERANCE=0 RING=512 >/dev/null 2>&1
  jq -e '.parameters.RING == "512"' x/session.json
  # 512 even directions put 53 in their ring (z 0.0515), rounded up to 56, a multiple of M; the 48 charges first
  jq -e '(.directions | length) == 104 and .pattern.horizon_ring.count == 56 and .pattern.count == 48' x/iter/000/set.json
  jq -e '(.directions | length) == 112' x/iter/001/set.json
  # the default: none
  adaptive SESSION=d N0=48 ITERATIONS=1 M=8 TOLERANCE=0 >/dev/null 2>&1
  jq -e '.parameters.RING == "0"' d/session.json
  jq -e '(.directions | length) == 48 and (.pattern | has("horizon_ring") | not)' d/iter/000/set.json
}

@test "adaptive.mk two-level: sparse S_0 directions recorded wide, scaled to their narrow neighbourhood" {
  adaptive SESSION=t N0=48 ITERATIONS=3 M=8 TOLERANCE=0 two-level >/dev/null 2>&1
  n=$(jq '.directions | length' t/two-level/wide.json)
  [ "$n" -gt 0 ]
  jq -e 'all(.directions[]; .iteration == 0 and .kernel == "wide")' t/two-level/wide.json
  jq -e '.kernel == "per direction" and all(.images[]; .kernel == "wide")' t/two-level/wide-capture.json
  jq -e --argjson n "$n" '.two_level.wide == $n and ([.directions[] | select(.kernel == "wide")] | length) == $n' t/two-level/set.json
  [ "$(ls t/two-level/images | wc -l)" -eq 72 ]
  [ -s t/renders/studio-two-level.exr ]
  # Images are normalised to unit source power, so the scales that match each wide image to its narrow
  # neighbourhood centre on 1 (single ones stray where the field changes fast: 0.1 to 5 here).
  jq -e '[.two_level.scales[].scale[1]] | sort | .[length / 2 | floor] | . > 0.85 and . < 1.15' t/two-level/set.json
  cd t
  mkdir g
  "$ROOT/bin/two-level" combine iter/003/set.json --tri iter/003/tri.json --wide two-level/wide.json \
    --wide-images two-level/wide-images --out-dir g --scale global -o g.json
  jq -e '[.two_level.scales[].scale[0]] | unique | length == 1' g.json   # one factor for all
  jq -e '.two_level.scales[0].scale[0] > 0.85 and .two_level.scales[0].scale[0] < 1.15' g.json
}

@test "two-level select: the paper's rule takes S_0 directions far from all neighbours; density any sparse one" {
  adaptive SESSION=u N0=48 ITERATIONS=2 M=8 TOLERANCE=0 u/iter/002/tri.json >/dev/null 2>&1
  two-level select u/iter/002/set.json --tri u/iter/002/tri.json --threshold-deg 0.1 -o all0.json
  [ "$(jq '.directions | length' all0.json)" -eq 48 ]   # every S_0 direction is farther than 0.1 deg from all
  two-level select u/iter/002/set.json --tri u/iter/002/tri.json --rule density --threshold-deg 0.1 -o all.json
  [ "$(jq '.directions | length' all.json)" -eq 64 ]
  two-level select u/iter/002/set.json --tri u/iter/002/tri.json --threshold-deg 90 -o none.json
  [ "$(jq '.directions | length' none.json)" -eq 0 ]
}

@test "two-level: several kernels in one field, each direction's from its local sampling density" {
  adaptive SESSION=v N0=48 ITERATIONS=3 M=8 TOLERANCE=0 v/iter/003/capture.json v/iter/003/tri.json >/dev/null 2>&1
  cd v
  frost="$ROOT/tests/data/kernel-frost.json"
  "$ROOT/bin/two-level" select iter/003/set.json --tri iter/003/tri.json --rule density \
    --kernels "narrow:22,$frost:25,wide" -o k.json
  # directions whose longest one-ring edge exceeds 22 degrees are in k.json: the frost kernel up to 25, wide beyond
  # (48 + 24 directions: local spacings of 15 to 35 degrees, so all three kernels occur)
  jq -e --arg f "$frost" '[.directions[].kernel] | unique == ([$f, "wide"] | sort)' k.json
  n=$(jq '.directions | length' k.json)
  [ "$n" -gt 0 ]
  mkdir kimg out
  "$ROOT/bin/rig-render" --scene bottle --kernel set --set k.json --out-dir kimg --width 20 --height 20 --record kc.json
  jq -e 'all(.images[]; .kernel != null)' kc.json
  "$ROOT/bin/two-level" combine iter/003/set.json --tri iter/003/tri.json --wide k.json --wide-images kimg \
    --out-dir out -o combined.json
  jq -e --argjson n "$n" '([.directions[] | select(.kernel != "narrow")] | length) == $n' combined.json
  run --separate-stderr "$ROOT/bin/two-level" select iter/003/set.json --tri iter/003/tri.json --rule density \
    --kernels "narrow:5,wide:4" -o bad.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"limits must grow from narrow to wide"* ]]
  # a kernel file that is not there, and a combined field written over the images it is made from
  run --separate-stderr "$ROOT/bin/two-level" select iter/003/set.json --tri iter/003/tri.json --rule density \
    --kernels "narrow:22,nowhere.json:25,wide" -o bad.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == "two-level: nowhere.json: cannot read"* ]]
  [ ! -e bad.json ]
  sum0=$(cat images/*.exr | md5sum)
  for d in images kimg ./images/; do
    run --separate-stderr "$ROOT/bin/two-level" combine iter/003/set.json --tri iter/003/tri.json --wide k.json \
      --wide-images kimg --out-dir "$d" -o bad.json
    [ "$status" -eq 2 ]
    [[ "$stderr" == "two-level: --out-dir: is the "*" images' folder"* ]]
  done
  [ "$(cat images/*.exr | md5sum)" = "$sum0" ]
  [ ! -e bad.json ]
}

@test "adaptive.mk: the capture step stores each new image as refine-next sees it; none is decoded twice, the session the same" {
  adaptive SESSION=c N0=32 ITERATIONS=3 M=8 TOLERANCE=0 BOX=2 >/dev/null 2>&1
  adaptive SESSION=n N0=32 ITERATIONS=3 M=8 TOLERANCE=0 BOX=2 ANALYSIS_ENTRIES= >/dev/null 2>&1
  # with the entries every image refine-next reads comes from the cache (no EXR decoded); without them, iteration 0
  # decodes every image it reads, later ones their new images
  for j in 000 001 002; do
    jq -e '.images_read > 0 and .images_from_cache == .images_read' c/cache/stats/$j.json
    jq -e '.images_from_cache < .images_read' n/cache/stats/$j.json
  done
  [ "$(jq .images_from_cache n/cache/stats/000.json)" -eq 0 ]
  [ "$(ls c/cache/analysis | wc -l)" -eq 56 ]
  # the same analysis, byte for byte
  for f in c/iter/*/set.json c/iter/*/errors.json c/iter/*/inner.json c/iter/*/tri.json c/eval/ref.json; do cmp "$f" "n/${f#c/}"; done
  # the entry a capture stored is the one the analysis would write (its first 40 bytes are the image file's identity: compare the rest)
  id=$(jq '[.directions[] | select(.iteration == 2) | .id] | last' c/iter/003/set.json)
  cmp <(tail -c +41 c/cache/analysis/$id.exr.f32) <(tail -c +41 n/cache/analysis/$id.exr.f32)
}

@test "adaptive.mk CAMERA=rig-sim: iterations and the two-level wide set captured through the rig, each in its plan's order" {
  run make --no-print-directory -f "$ROOT/pipelines/two-level.mk" SESSION=r CAMERA=rig-sim CAL_N=6 CAL_STEP_DEG=15 \
    N0=24 ITERATIONS=2 M=4 TOLERANCE=0 WIDTH=16 HEIGHT=16 REF_N=20 all two-level
  [ "$status" -eq 0 ]
  # each capture step's plan holds exactly the directions it had to take, and the shots follow it
  jq -e '(.shots | length) == 4' r/iter/001/plan.json
  [ "$(jq '.directions | length' r/two-level/wide.json)" -eq "$(jq '.shots | length' r/two-level/wide-plan.json)" ]
  jq -e '.ordered.move_s <= .as_given.move_s' r/iter/000/plan.json
  [ "$(ls r/two-level/wide-images | wc -l)" -eq "$(jq '.directions | length' r/two-level/wide.json)" ]
  jq -e '.kernel == "wide" and .frost' "r/two-level/wide-images-shots/$(jq '.directions[0].id' r/two-level/wide.json)/aim.json"
  # the capture tool stored each merged image of the field for the analysis (not those of the wide set)
  jq -e '.images_read > 0 and .images_from_cache == .images_read' r/cache/stats/001.json
  [ "$(ls r/cache/analysis | wc -l)" -eq "$(ls r/images | wc -l)" ]
}

@test "demo.mk: adaptive against fixed at the same count, on one reference measured once, then the report" {
  run make --no-print-directory -f "$ROOT/pipelines/demo.mk" SESSION=d CAMERA=sim N0=16 ITERATIONS=2 M=4 RES=16 REF_N=40
  [ "$status" -eq 0 ]
  # the fixed run starts from the adaptive run's reference: the same files, not captured again
  for f in set.json capture.json images/7.exr; do cmp d/adaptive/ref/$f d/fixed/ref/$f; done
  [ ! -e d/fixed/log/ref/capture.json.json ] && [ -e d/adaptive/log/ref/capture.json.json ]
  for f in set.json capture.json images/7.exr; do cmp d/adaptive/ref/$f d/light-aware/ref/$f; done
  # the light-aware session refined for the three maps it is relit in, each its copy in the session
  jq -e '[.refinement.light[].file] == ["maps/city.exr", "maps/studio.exr", "maps/sunset.exr"]' d/light-aware/iter/002/set.json
  for m in city studio sunset; do cmp "$ROOT/tests/data/envmaps/$m.exr" d/light-aware/maps/$m.exr; done
  # the summary's rows are the evaluations, all at 24 images: point light, then relit in the three maps
  for m in adaptive light-aware fixed; do
    row=$(grep "^$m " <<<"$output")
    [ "$(awk '{print $2}' <<<"$row")" -eq 24 ]
    close "$(awk '{print $3}' <<<"$row")" "$(jq .relative_sse d/$m/eval/ref.json)" 1e-4
    close "$(awk '{print $5}' <<<"$row")" "$(jq .relative_sse d/$m/report/compare/field-studio.json)" 1e-4
  done
  [ -s d/report/index.html ]
}

@test "adaptive.mk and fixed.mk on a replay source: filed where lit, each source image once, the reference held out" {
  mkdir -p dense/images
  fixed-pattern -n 500 --seed 11 -o dense/set.json
  rig-render --scene board --set dense/set.json --out-dir dense/images --width 12 --height 12
  run --separate-stderr adaptive SESSION=a CAMERA=replay:dense REF_FRACTION=0.3 N0=32 ITERATIONS=4 M=8 TOLERANCE=0 summary
  [ "$status" -eq 0 ] || { echo "$stderr"; return 1; }
  [[ "$output" == *"error      against 150 reference directions held out of the source (REF_FRACTION=0.3; none in the field)"* ]]
  jq -e '.images_read > 0 and .images_from_cache == .images_read' a/cache/stats/002.json  # replay stored them
  # every image is where the set says it was lit: the final capture moved no request, and its directions are the set's
  jq -n -e --slurpfile c a/iter/004/capture.json --slurpfile s a/iter/004/set.json --slurpfile t a/iter/004/tri.json '
    ($s[0].directions | length) == 64 and all($c[0].images[]; .angle_to_request_rad < 1e-12)
    and ([$c[0].images[] | [.id, .source_id]] == [$s[0].directions[] | [.id, .source_id]])
    and all(range(64) as $i | $t[0].vertices[$i].dir[2] - ($s[0].directions[$i].theta_rad | cos) | fabs; . < 1e-12)'
  # each source image once; none of the field's in the reference; the reference the whole held-out part
  jq -n -e --slurpfile s a/iter/004/set.json --slurpfile r a/ref/set.json --slurpfile p a/source/pool.json '
    [$s[0].directions[].source_id] as $f | [$r[0].directions[].source_id] as $ref
    | ($f | unique | length) == 64 and ($f - $ref | length) == 64 and ($ref | length) == 150
    and ($f - [$p[0].directions[].source_id] | length) == 0'
  # the held-out error, recomputed: sse-eval of the final field against the reference taken straight from the source
  jq '.directions |= map(.id = .source_id)' a/ref/set.json > refdirect.json
  sse-eval a/iter/004/tri.json --images a/images --reference refdirect.json --reference-images dense/images -o direct.json
  close "$(jq .total_sse direct.json)" "$(jq .total_sse a/eval/ref.json)" 1e-12
  # killed after the first iteration's capture and resumed: byte-identical
  rm -rf a2 && cp -r a a2 && rm -rf a2/iter/00[2-4] a2/eval a2/renders a2/light
  for id in $(jq '.directions[] | select(.iteration >= 2) | .id' a/iter/004/set.json); do rm a2/images/$id.exr; done
  adaptive SESSION=a2 CAMERA=replay:dense REF_FRACTION=0.3 N0=32 ITERATIONS=4 M=8 TOLERANCE=0 >/dev/null 2>&1
  diff -r --exclude=rig.lock --exclude=log --exclude=cache a a2
  # fixed.mk with nothing held out: the error is leave-one-out, and the summary says so
  run --separate-stderr make --no-print-directory -f "$ROOT/pipelines/fixed.mk" SESSION=f N=40 WIDTH=20 HEIGHT=20 CAMERA=replay:dense REF_FRACTION=0 summary
  [ "$status" -eq 0 ] || { echo "$stderr"; return 1; }
  [[ "$output" == *"replay     the pattern moved onto 40 directions of the source (each used once): up to "* ]]
  [[ "$output" == *"error      leave-one-out over the 40 images of the field (REF_FRACTION=0: nothing held out)"* ]]
  jq -e '.mode == "loo" and .references == 40' f/eval/ref.json
  [ "$(jq '.directions | length' f/source/pool.json)" -eq 500 ] && [ "$(jq '.directions | length' f/ref/set.json)" -eq 0 ]
}
