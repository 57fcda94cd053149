#!/usr/bin/env bats
# refine-next from the outside: its choices checked against the triangulation, reuse of inner products,
# the stopping rules, bad input.
bats_require_minimum_version 1.5.0
load helpers

# the solid angle of each triangle of a tri.json, keyed "a,b,c" by its ids (Van Oosterom and Strackee)
omega_by_ids='(.vertices | map({(.id | tostring): .dir}) | add) as $d
  | [.triangles[] | (.ids | map($d[tostring])) as [$a, $b, $c]
     | ($a[0] * ($b[1] * $c[2] - $b[2] * $c[1]) - $a[1] * ($b[0] * $c[2] - $b[2] * $c[0]) + $a[2] * ($b[0] * $c[1] - $b[1] * $c[0])) as $num
     | (1 + ($a[0] * $b[0] + $a[1] * $b[1] + $a[2] * $b[2]) + ($b[0] * $c[0] + $b[1] * $c[1] + $b[2] * $c[2]) + ($c[0] * $a[0] + $c[1] * $a[1] + $c[2] * $a[2])) as $den
     | {key: (.ids | map(tostring) | join(",")), value: (2 * atan2($num; $den))}] | from_entries'

setup() {
  cd "$BATS_TEST_TMPDIR"
  fixed-pattern -n 64 -o set.json
  triangulate set.json -o tri.json
  mkdir images
  rig-render --scene bottle --set set.json --out-dir images --width 24 --height 24
}

@test "refine-next: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr refine-next
  [ "$status" -eq 2 ]
  run refine-next --help
  [ "$status" -eq 0 ]
}

@test "refine-next: m circumcentres of the worst triangles, with new ids, explained" {
  refine-next set.json --tri tri.json -m 8 --error loo -o next.json --errors e.json --inner inner.json
  [ "$(jq '.directions | length' next.json)" -eq 72 ]
  jq -e '[.directions[] | select(.iteration == 1) | .id] == [range(64; 72)]' next.json
  jq -e '.iteration == 1 and (has("stopped") | not)' next.json
  # triangle error = the sum of its corners' errors (step 3)
  jq -e '(.directions | map({(.id | tostring): .error}) | add) as $e
         | all(.triangles[]; (.error - ($e[.ids[0] | tostring] + $e[.ids[1] | tostring] + $e[.ids[2] | tostring]) | fabs) <= 1e-12 * (.error + 1e-300))' e.json
  # every insertion is the circumcentre of its triangle in tri.json (or that point moved onto the horizon)
  for k in 0 3 7; do
    tri=$(jq -c ".inserted[$k].triangle" e.json)
    cc=$(jq -c --argjson t "$tri" '.triangles[] | select(.ids == $t) | .circumcentre' tri.json)
    th=$(jq ".inserted[$k].theta_rad" e.json); ph=$(jq ".inserted[$k].phi_rad" e.json)
    jq -en --argjson c "$cc" --argjson t "$th" --argjson p "$ph" \
      '(($t | sin) * ($p | cos) - $c[0] | fabs) < 1e-9 or ($c[2] < 0)' >/dev/null
  done
  # the worst triangle comes first; ranks increase
  jq -e '[.inserted[].rank] | . == sort' e.json
  jq -e '.inserted[0].triangle_error == ([.triangles[].error] | max)' e.json
}

@test "refine-next: leave-one-out errors equal sse-eval of the set without the direction, at that direction" {
  refine-next set.json --tri tri.json -m 8 -o next.json --errors e.json
  jq -e '.error == "loo-area2"' e.json
  # the field without id i, evaluated by sse-eval against the one reference direction i (its own image): the squared
  # error of the interpolation's prediction, summed in double over the same pixels (tolerance 1e-6 relative:
  # sse-eval rounds the predicted image to float, 6e-8 per pixel; measured 3e-8). Ids: on the boundary (the arc rule), and inside.
  b=$(jq '.boundary[0]' tri.json)
  for i in 0 17 "$b"; do
    jq --argjson i "$i" '.directions |= map(select(.id != $i))' set.json > without.json
    jq --argjson i "$i" '.directions |= map(select(.id == $i))' set.json > one.json
    triangulate without.json -o without-tri.json
    got=$(sse-eval without-tri.json --images images --reference one.json --reference-images images -q | jq .total_sse)
    jq -e --argjson i "$i" --argjson g "$got" '(.directions[] | select(.id == $i) | .error) as $e
      | ($e - $g | fabs) <= 1e-6 * $g and $g > 0' e.json
    # and the directions that predicted it are the corners sse-eval used
    jq -e --argjson i "$i" '.directions[] | select(.id == $i) | (.predicted_from | length) >= 2 and ((.lambda | add) - 1 | fabs) < 1e-12' e.json
  done
  # loo-area2 ranks triangles by the corners' sum times the squared solid angle (Van Oosterom and Strackee)
  refine-next set.json --tri tri.json -m 8 --error loo -o n2.json --errors e-loo.json
  jq -e --slurpfile l e-loo.json --argjson om "$(jq "$omega_by_ids" tri.json)" \
    '[$l[0].triangles[] | .error * $om[.ids | map(tostring) | join(",")] * $om[.ids | map(tostring) | join(",")]] as $want
    | .triangles as $got | [range(0; $got | length) | ($got[.].error - $want[.]) | fabs] | max < 1e-12 * ($want | max)' e.json
}

@test "refine-next --light: the new directions go where the target light is" {
  # a latlong map lit only in columns 16-31 of 64: phi from 0 to 90 degrees (phi = 180 - 360 (x + 0.5) / 64)
  make-test-exr quarter.exr 64 32 columns 16 32
  inside() {  # every inserted direction within 20 degrees of the sector [a, b] (circumcentres of 15-degree triangles
              # that straddle its edges lie outside it)
    jq -e --argjson a "$2" --argjson b "$3" '[.inserted[].phi_rad * 57.29577951308232] | length == 8 and
      all(. as $p | [0, 360, -360] | any(($p + .) >= $a - 20 and ($p + .) <= $b + 20))' "$1"
  }
  refine-next set.json --tri tri.json -m 8 --light quarter.exr -o lq.json --errors elq.json
  inside elq.json 0 90
  jq -e '.refinement.light.file == "quarter.exr"' lq.json
  refine-next set.json --tri tri.json -m 8 --light quarter.exr --light-rotate-deg 180 -o lr.json --errors elr.json
  inside elr.json 180 270
  # without the light the same iteration does not keep to that sector (so the checks above can fail)
  refine-next set.json --tri tri.json -m 8 -o ln.json --errors eln.json
  if inside eln.json 0 90; then false; fi
  # the estimate weighs each direction by the square of its share of the light, L_i = a third of its triangles' light
  # energies (each triangle's error is its corners' sum times its energy squared, so errors.json gives the energy):
  # sum(e_i L_i^2) / sum(|I_i|^2 L_i^2), only the lit sector's directions counting; the generic estimate differs
  jq -n -e --slurpfile l elq.json --slurpfile g eln.json '
    ($l[0].directions | map({(.id | tostring): .}) | add) as $d
    | ([$l[0].triangles[] | ([.ids[] | $d[tostring].error] | add) as $c
        | (if $c > 0 then (.error / $c | sqrt) / 3 else 0 end) as $w | .ids[] | {id: tostring, w: $w}]
       | group_by(.id) | map({(.[0].id): (map(.w) | add)}) | add) as $L
    | (([$l[0].directions[] | .error * $L[.id | tostring] * $L[.id | tostring]] | add)
       / ([$l[0].directions[] | .norm2 * $L[.id | tostring] * $L[.id | tostring]] | add)) as $want
    | ([$L[] | select(. == 0)] | length) > 0 and $want > 0
      and (($l[0].estimated_relative_error - $want) | fabs) <= 1e-9 * $want
      and (($g[0].estimated_relative_error - $want) | fabs) > 0.01 * $want'
  run --separate-stderr refine-next set.json --tri tri.json --error loo --light quarter.exr -o x.json --errors ex.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"give --error loo-area2"* ]]
  run --separate-stderr refine-next set.json --tri tri.json --light quarter.exr --light-rotate-deg nan -o x.json --errors ex.json
  [ "$status" -eq 2 ]
  [[ "$stderr" == *"--light-rotate-deg: nan is not a finite number"* ]]
  [ ! -e x.json ] && [ ! -e ex.json ]
}

@test "refine-next --light with several lights: each light counts relative to its own estimated relit error" {
  make-test-exr quarter.exr 64 32 columns 16 32
  make-test-exr bright.exr 64 32 const 1000 1000 1000
  refine-next set.json --tri tri.json -m 8 --light quarter.exr -o l0.json --errors e0.json
  refine-next set.json --tri tri.json -m 8 --light quarter.exr --light-rotate-deg 180 -o l1.json --errors e1.json
  refine-next set.json --tri tri.json -m 8 --light bright.exr -o lb.json --errors eb.json
  # one light: a triangle's weight is L_t / sqrt(E), E = sum_t e_t L_t^2, so its triangles' errors sum to 1 whatever
  # the light's brightness
  for e in e0 e1 eb; do jq -e '([.triangles[].error] | add - 1 | fabs) < 1e-9' $e.json; done
  # each map at each angle: the lights' terms add, triangle by triangle
  refine-next set.json --tri tri.json -m 8 --light quarter.exr --light-rotate-deg 0 180 -o l2.json --errors e2.json
  refine-next set.json --tri tri.json -m 8 --light quarter.exr --light-rotate-deg 0,180 -o l5.json --errors e5.json
  cmp <(jq -c 'del(.producer)' e2.json) <(jq -c 'del(.producer)' e5.json)  # the angles with commas alike
  jq -e '.refinement.light | length == 2 and .[0].file == "quarter.exr" and .[0].rotate_rad == 0
    and (.[1].rotate_rad - 3.141592653589793 | fabs) < 1e-12' l2.json
  jq -n -e --slurpfile a e0.json --slurpfile b e1.json --slurpfile c e2.json '
    def by_ids($e): $e.triangles | map({(.ids | map(tostring) | join(",")): .error}) | add;
    by_ids($a[0]) as $x | by_ids($b[0]) as $y
    | all($c[0].triangles[]; (.error - ($x[.ids | map(tostring) | join(",")] + $y[.ids | map(tostring) | join(",")]) | fabs) <= 1e-12)'
  # so a light a thousand times brighter does not take every insertion from a dim one: the bright light alone puts
  # none in the dim one's sector (phi 0 to 90 degrees, 20 either side; so the check can fail), both together at least 3
  refine-next set.json --tri tri.json -m 8 --light quarter.exr bright.exr -o l3.json --errors e3.json
  jq -e '.refinement.light | length == 2' l3.json
  in_sector() { jq '[.inserted[].phi_rad * 57.29577951308232 | select(. >= -20 and . <= 110 or . >= 340)] | length' "$1"; }
  [ "$(in_sector eb.json)" -eq 0 ] && [ "$(in_sector e3.json)" -ge 3 ]
  # a black light has no relit error to lower: it adds nothing (the ranking is the other light's alone)
  make-test-exr black.exr 64 32 const 0 0 0
  refine-next set.json --tri tri.json -m 8 --light quarter.exr black.exr -o l4.json --errors e4.json
  cmp <(jq -c '[.triangles[].error, .inserted]' e0.json) <(jq -c '[.triangles[].error, .inserted]' e4.json)
  run --separate-stderr refine-next set.json --tri tri.json --light quarter.exr missing.exr -o x.json --errors ex.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"missing.exr"* ]]
  [ ! -e x.json ] && [ ! -e ex.json ]
}

@test "refine-next: a second iteration reuses the inner products and gives the same bytes as without them" {
  refine-next set.json --tri tri.json -m 8 -o s1.json --errors e0.json --inner i0.json
  rig-render --scene bottle --set s1.json --out-dir images --width 24 --height 24
  triangulate s1.json -o t1.json
  refine-next s1.json --tri t1.json -m 8 --cache i0.json -o a.json --errors ea.json --inner ia.json --stats sa.json
  refine-next s1.json --tri t1.json -m 8 -o b.json --errors eb.json --inner ib.json --stats sb.json
  jq -e '.pairs_reused > 0 and .images_read < 72' sa.json
  jq -e '.pairs_reused == 0 and .images_read == 72' sb.json
  cmp <(jq 'del(.producer)' a.json) <(jq 'del(.producer)' b.json)
  cmp <(jq 'del(.producer)' ea.json) <(jq 'del(.producer)' eb.json)
  cmp ia.json ib.json
  # a cache of other images (here another box filter) is not used, and a note says so
  run --separate-stderr refine-next s1.json --tri t1.json -m 8 --box 2 --cache i0.json -o c.json --errors ec.json --stats sc.json
  [ "$status" -eq 0 ]
  [[ "$stderr" == "refine-next: i0.json: note: its inner products are of other images ({"*'"box":1'*", not {"*'"box":2'*"}); computing them again" ]]
  jq -e '.pairs_reused == 0' sc.json
}

@test "refine-next: stopping rules: budget, tolerance, minimum radius, and a stopped set carries on" {
  refine-next set.json --tri tri.json -m 16 --budget 70 -o b.json --errors eb.json
  [ "$(jq '.directions | length' b.json)" -eq 70 ]
  jq -e '.stopped | startswith("budget of 70 images")' b.json
  # a leave-one-out error may exceed the corners' own energy (a dark image between bright ones): 1e6 is past any
  refine-next set.json --tri tri.json --tolerance 1e6 -o t.json --errors et.json
  jq -e '(.directions | length) == 64 and (.stopped | startswith("no triangle left"))' t.json
  refine-next set.json --tri tri.json --min-radius-deg 60 -o r.json --errors er.json
  jq -e '.stopped | startswith("no triangle left")' r.json
  refine-next t.json --tri tri.json -o t2.json --errors et2.json
  jq -e '.iteration == 2 and (.directions | length) == 64 and .stopped' t2.json
}

@test "refine-next: a triangulation of another set, a missing image" {
  fixed-pattern -n 30 -o other.json
  triangulate other.json -o other-tri.json
  run --separate-stderr refine-next set.json --tri other-tri.json -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next set.json "is not the triangulation of this set"
  [ ! -e n.json ] && [ ! -e e.json ]
  rm images/5.exr
  run --separate-stderr refine-next set.json --tri tri.json -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next images/5.exr "no such file"
  [ ! -e n.json ]
}

@test "refine-next: a region or a box that does not fit the images is one line naming the sizes, and nothing written" {
  run --separate-stderr refine-next set.json --tri tri.json --box 25 -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next images/0.exr "box: is 25; it must be between 1 and the shorter side of the 24x24 region analysed (a smaller --box or BOX)"
  run --separate-stderr refine-next set.json --tri tri.json --roi 4,4,20,8 --box 9 -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next images/0.exr "box: is 9; it must be between 1 and the shorter side of the 20x8 region analysed"
  run --separate-stderr refine-next set.json --tri tri.json --roi 10,0,20,24 -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next images/0.exr "roi: does not fit in the 24x24 image"
  [ ! -e n.json ] && [ ! -e e.json ]
  # the largest box that fits is accepted
  refine-next set.json --tri tri.json --roi 4,4,20,8 --box 8 -m 4 -o n.json --errors e.json
  [ "$(jq '.directions | length' n.json)" -eq 68 ]
}

@test "refine-next --pool: each new direction is the unused source direction nearest the circumcentre, inside the circumcircle" {
  mkdir -p dense/images
  fixed-pattern -n 400 --seed 9 -o dense/set.json
  rig-render --scene bottle --set dense/set.json --out-dir dense/images --width 12 --height 12
  replay split dense --ref-fraction 0.25 --seed 1 --pool pool.json -o ref.json
  fixed-pattern -n 40 --seed 2 -o req.json
  replay snap dense --set req.json --pool pool.json -o s.json
  replay dense --set s.json --out-dir img --record c.json
  triangulate s.json -o t.json
  refine-next s.json --tri t.json --images img -m 12 --pool pool.json -o n.json --errors e.json
  [ "$(jq '.inserted | length' e.json)" -eq 12 ]
  # every new direction is a pool direction (its source_id and its angles), not used by the set, none twice, none in
  # the reference; inside its triangle's circumcircle
  jq -n -e --slurpfile e e.json --slurpfile p pool.json --slurpfile s s.json --slurpfile r ref.json '
    ($p[0].directions | map({(.source_id | tostring): .}) | add) as $pool
    | [$s[0].directions[].source_id] as $used | [$r[0].directions[].source_id] as $ref
    | [$e[0].inserted[].source_id] as $new
    | ($new | unique | length) == 12
    and all($e[0].inserted[]; . as $x | $pool[$x.source_id | tostring] as $d
        | ($d.theta_rad - $x.theta_rad | fabs) < 1e-12 and ($d.phi_rad - $x.phi_rad | fabs) < 1e-12
        and ($used | index([$x.source_id]) | not) and ($ref | index([$x.source_id]) | not))'
  # inside the circumcircle: closer to its triangle's circumcentre (tri.json) than the circumradius
  jq -n -e --slurpfile e e.json --slurpfile t t.json '
    def v: [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)];
    all($e[0].inserted[]; . as $x | ($t[0].triangles[] | select(.ids == $x.triangle)) as $tr | ($x | v) as $d
        | ([$d[0] * $tr.circumcentre[0] + $d[1] * $tr.circumcentre[1] + $d[2] * $tr.circumcentre[2], 1] | min | acos) < $tr.circumradius_rad)'
  # the first choice, by brute force: of the unused pool directions, the nearest to its triangle's circumcentre (on
  # the horizon if below it)
  tri=$(jq -c '.inserted[0].triangle' e.json)
  cc=$(jq -c --argjson t "$tri" '.triangles[] | select(.ids == $t) | .circumcentre' t.json)
  jq -n -e --argjson cc "$cc" --slurpfile p pool.json --slurpfile s s.json --slurpfile e e.json '
    def v: [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)];
    (if $cc[2] < 0 then ($cc[0] * $cc[0] + $cc[1] * $cc[1] | sqrt) as $l | [$cc[0] / $l, $cc[1] / $l, 0] else $cc end) as $c
    | [$s[0].directions[].source_id] as $used
    | [$p[0].directions[] | select(.source_id as $i | $used | index([$i]) | not)]
    | max_by(v as $a | $a[0] * $c[0] + $a[1] * $c[1] + $a[2] * $c[2]) | .source_id == $e[0].inserted[0].source_id'
  # the next set keeps each direction's source, so the camera answers it with that image and no other
  jq -e '[.directions[] | select(.iteration == 1) | .source_id] | length == 12' n.json
  run --separate-stderr replay dense --set n.json --out-dir img --record c1.json
  [ "$status" -eq 0 ] && [ -z "$stderr" ]
  jq -e 'all(.images[]; .angle_to_request_rad < 1e-12)' c1.json
  # a pool with nothing left: no triangle can be refined from it
  jq '.directions = []' pool.json > empty.json
  refine-next s.json --tri t.json --images img -m 12 --pool empty.json -o n2.json --errors e2.json
  jq -e '.stopped | startswith("no triangle left to refine from this source")' n2.json
  jq -e 'all(.skipped[]; .reason == "no unused source direction inside its circumcircle" or .reason == "circumradius below the minimum" or .reason == "error below the tolerance")' e2.json
  # a pool without source ids is refused
  jq 'del(.directions[3].source_id)' pool.json > bad.json
  run --separate-stderr refine-next s.json --tri t.json --images img --pool bad.json -o n3.json --errors e3.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next bad.json "directions[3].source_id: is missing"
  [ ! -e n3.json ]
}

@test "refine-next: the field's estimated relative error weights each direction by its solid angle; the plateau rule reads it" {
  refine-next set.json --tri tri.json -m 8 -o s1.json --errors e0.json
  # sum(e_i A_i) / sum(|I_i|^2 A_i), A_i a third of the solid angle of i's triangles, computed here from tri.json
  jq -n -e --slurpfile t tri.json --slurpfile e e0.json '
    def dot(a; b): a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    def cross(a; b): [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    ($t[0].vertices | map({(.id | tostring): .dir}) | add) as $d
    | ([$t[0].triangles[] | [.ids[] | tostring] as $i | $d[$i[0]] as $a | $d[$i[1]] as $b | $d[$i[2]] as $c
        | (2 * atan2(dot($a; cross($b; $c)) | fabs; 1 + dot($a; $b) + dot($b; $c) + dot($c; $a)) / 3) as $w
        | $i[] | {id: ., w: $w}] | group_by(.id) | map({(.[0].id): (map(.w) | add)}) | add) as $A
    | (($e[0].directions | map(.error * $A[.id | tostring]) | add)
       / ($e[0].directions | map(.norm2 * $A[.id | tostring]) | add)) as $want
    | $want > 0 and (($e[0].estimated_relative_error - $want) | fabs) <= 1e-12 * $want'
  jq -n -e --slurpfile s s1.json --slurpfile e e0.json '$s[0].refinement.estimated_relative_error == $e[0].estimated_relative_error'
  rig-render --scene bottle --set s1.json --out-dir images --width 24 --height 24
  triangulate s1.json -o t1.json
  # any change counts as flat under a plateau of 10: the next iteration stops, saying why
  refine-next s1.json --tri t1.json -m 8 --plateau 10 --patience 1 -o s2.json --errors e1.json
  jq -e '(.stopped | startswith("error plateau: the field'"'"'s estimated relative error fell by less than 10")) and (.directions | length) == 72' s2.json
  jq -e '.plateau_count == 1' e1.json
  # a set from an older build records no estimate: the count starts again, nothing stops
  jq 'del(.refinement.estimated_relative_error)' s1.json > old.json
  refine-next old.json --tri t1.json -m 8 --plateau 10 --patience 1 -o s3.json --errors e3.json
  jq -e '(has("stopped") | not) and (.directions | length) == 80' s3.json
}

@test "refine-next --error loo-fit: a model fitted to the errors the session's insertions found ranks the triangles" {
  # iteration 0: no history, so no model: the ranking is loo-area2's, and each insertion records its triangle's
  # corner leave-one-out sum, solid angle and corner energy
  refine-next set.json --tri tri.json -m 16 --error loo-fit -o s1.json --errors e0.json --inner i0.json
  refine-next set.json --tri tri.json -m 16 --error loo-area2 -o a2.json --errors a2e.json
  jq -e '.fit == {rows: [], coefficients: null}' e0.json
  cmp <(jq '[.triangles, (.inserted | map(del(.features)))]' e0.json) <(jq '[.triangles, .inserted]' a2e.json)
  jq -e --argjson om "$(jq "$omega_by_ids" tri.json)" '(.directions | map({(.id | tostring): .}) | add) as $d
    | all(.inserted[]; .triangle as $t | .features as [$l, $o, $e]
        | ($l - ($t | map($d[tostring].error) | add) | fabs) <= 1e-12 * $l
        and ($e - ($t | map($d[tostring].norm2) | add) | fabs) <= 1e-12 * $e
        and ($o - $om[$t | map(tostring) | join(",")] | fabs) <= 1e-12 * $o)' e0.json
  # after the first iteration the previous errors.json is needed, and must be this session's previous iteration
  rig-render --scene bottle --set s1.json --out-dir images --width 24 --height 24
  triangulate s1.json -o t1.json
  run --separate-stderr refine-next s1.json --tri t1.json -m 16 --error loo-fit -o s2.json --errors e1.json
  [ "$status" -ne 0 ]
  [ "$stderr" = "refine-next: s1.json: is iteration 1; --error loo-fit needs --history, the previous iteration's errors.json" ]
  run --separate-stderr refine-next s1.json --tri t1.json -m 16 --error loo-fit --history a2e.json -o s2.json --errors e1.json
  [ "$status" -ne 0 ]
  [[ "$stderr" == "refine-next: a2e.json: is not the loo-fit analysis of iteration 0 "* ]]
  # another measure needs no history: a history given to it is a mistake, not ignored
  run --separate-stderr refine-next s1.json --tri t1.json -m 16 --error loo-area2 --history e0.json -o s2.json --errors e1.json
  [ "$status" -eq 2 ]
  [ "$stderr" = "refine-next: --history: is for --error loo-fit only (the other measures need no history) (see refine-next --help)" ]
  [ ! -e s2.json ] && [ ! -e e1.json ]
  # iterations 1-3: each adds a row per earlier insertion, its features then and the error its direction has now
  prev=e0.json
  for k in 1 2 3; do
    refine-next s$k.json --tri t$k.json -m 16 --error loo-fit --history $prev --cache i$((k - 1)).json -o s$((k + 1)).json --errors e$k.json --inner i$k.json
    jq -e --slurpfile p $prev '(.directions | map({(.id | tostring): .error}) | add) as $now
      | .fit.rows == $p[0].fit.rows + [$p[0].inserted[] | .features + [$now[.id | tostring]]]' e$k.json
    rig-render --scene bottle --set s$((k + 1)).json --out-dir images --width 24 --height 24
    triangulate s$((k + 1)).json -o t$((k + 1)).json
    prev=e$k.json
  done
  jq -e '(.fit.rows | length) == 32 and .fit.coefficients == null' e2.json  # fewer than three iterations' insertions
  # iteration 3: 48 rows, a model: slopes >= 0, and each triangle's error is exp(c0) loo^c1 Ω^c2 E^c3 Ω (1e-9)
  jq -e '(.fit.rows | length) == 48 and (.fit.coefficients | length == 4 and all(.[1:][]; . >= 0))' e3.json
  jq -e --argjson om "$(jq "$omega_by_ids" t3.json)" '(.directions | map({(.id | tostring): .}) | add) as $d | .fit.coefficients as [$c0, $c1, $c2, $c3]
    | all(.triangles[]; (.ids | map(tostring) | join(",")) as $k
        | (.ids | map($d[tostring].error) | add) as $l | (.ids | map($d[tostring].norm2) | add) as $e
        | (($c0 | exp) * pow($l; $c1) * pow($om[$k]; $c2) * pow($e; $c3) * $om[$k]) as $want
        | (.error - $want | fabs) <= 1e-9 * $want)' e3.json
  # and the fit is the least squares it says: on its rows it predicts log error better than loo-area2's model (slopes
  # 1, 1, 0) with its best intercept, and no worse than the fit moved by 0.05 in any slope that stays >= 0
  jq -e '.fit.coefficients as $c | [.fit.rows[] | select(all(.[]; . > 0)) | map(log)] as $r
    | def sse($k): [$r[] | (.[3] - $k[0] - $k[1] * .[0] - $k[2] * .[1] - $k[3] * .[2]) | . * .] | add;
      ([$r[] | .[3] - .[0] - .[1]] | add / length) as $b
    | sse($c) < sse([$b, 1, 1, 0])
      and all(range(1; 4) as $i | (-0.05, 0.05) as $s | $c | .[$i] += $s | select(.[$i] >= 0); sse($c) <= sse(.) + 1e-9)' e3.json
}

@test "refine-next --explore: the largest triangles are tried first, whatever their error; then the ranking" {
  refine-next set.json --tri tri.json -m 16 -o s1.json --errors e0.json
  rig-render --scene bottle --set s1.json --out-dir images --width 24 --height 24
  triangulate s1.json -o t1.json
  refine-next s1.json --tri t1.json -m 16 --explore 4 -o x.json --errors xe.json
  refine-next s1.json --tri t1.json -m 16 -o r.json --errors re.json
  # 16 new directions, the first 4 explored
  jq -e '[.inserted[] | .explored // false] == [true, true, true, true] + [range(12) | false]' xe.json
  # they are the 4 largest triangles (solid angle, computed here) of those at or above the 2 degree minimum circumradius
  jq -e --argjson om "$(jq "$omega_by_ids" t1.json)" '
    [.triangles[] | select(.circumradius_rad >= 2 * 3.141592653589793 / 180) | .ids | map(tostring) | join(",")]
    | sort_by(-$om[.]) | .[:4] as $largest
    | (input.inserted[:4] | map(.triangle | map(tostring) | join(","))) == $largest' xe.json xe.json
  # and far down the error ranking (their rank is their triangle's place in it, 1 = the worst)
  jq -e '[.triangles[].error] as $e
    | all(.inserted[:4][]; .triangle_error as $x | .rank == ([$e[] | select(. > $x)] | length) + 1 and .rank > 16)' xe.json
  # the other 12 follow the ranking: every triangle ranked above the last of them was inserted or passed over (why
  # is in skipped), as without exploration
  jq -e '[.inserted[4:][].rank] | . == sort' xe.json
  jq -e --slurpfile r re.json '((.inserted | map(.triangle)) + (.skipped | map(.triangle))) as $seen
    | .inserted[-1].rank as $last
    | all($r[0].triangles | to_entries | sort_by(-.value.error) | .[:$last][]; .value.ids as $t | $seen | index([$t]) != null)' xe.json
  # --explore 0 is the default
  refine-next s1.json --tri t1.json -m 16 --explore 0 -o z.json --errors ze.json
  cmp <(jq 'del(.producer)' z.json) <(jq 'del(.producer)' r.json)
  cmp <(jq 'del(.producer)' ze.json) <(jq 'del(.producer)' re.json)
  run --separate-stderr refine-next s1.json --tri t1.json --explore -1 -o z.json
  [ "$status" -eq 2 ]
}

@test "refine-next --explore auto: m/4 at first; then one more or one fewer as the explored insertions found more or less" {
  refine-next set.json --tri tri.json -m 16 -o s1.json --errors e0.json
  rig-render --scene bottle --set s1.json --out-dir images --width 24 --height 24
  triangulate s1.json -o t1.json
  # a set with no exploration recorded starts at m / 4: the same choice as --explore 4
  refine-next s1.json --tri t1.json -m 16 --explore auto -o a.json --errors ae.json
  refine-next s1.json --tri t1.json -m 16 --explore 4 -o x.json --errors xe.json
  jq -e '.exploration == {k: 4, previous_k: null, found: {explored: null, ranked: null}}' ae.json
  cmp <(jq '.inserted' ae.json) <(jq '.inserted' xe.json)
  # the set records each insertion's kind and its triangle's weight (the solid angle, computed here)
  jq -e --argjson om "$(jq "$omega_by_ids" t1.json)" --slurpfile e ae.json '.refinement.exploration
    | .k == 4 and ([.insertions[].id] == [$e[0].inserted[].id])
      and ([.insertions[].explored] == [$e[0].inserted[] | .explored // false])
      and ([range(16) as $k | (.insertions[$k].weight - $om[$e[0].inserted[$k].triangle | map(tostring) | join(",")]) | fabs]
           | max) <= 1e-12' a.json
  # the next iteration compares what each kind found: its leave-one-out error now times its triangle's weight squared
  # (loo-area2's power), the mean over each kind, and moves the count by one toward the larger
  rig-render --scene bottle --set a.json --out-dir images --width 24 --height 24
  triangulate a.json -o ta.json
  refine-next a.json --tri ta.json -m 16 --explore auto -o b.json --errors be.json
  jq -e --slurpfile a a.json '(.directions | map({(.id | tostring): .error}) | add) as $err
    | [$a[0].refinement.exploration.insertions[] | {explored, found: ($err[.id | tostring] * .weight * .weight)}] as $f
    | ([$f[] | select(.explored) | .found] | add / length) as $x
    | ([$f[] | select(.explored | not) | .found] | add / length) as $r
    | .exploration.previous_k == 4
      and ((.exploration.found.explored - $x) | fabs) <= 1e-12 * $x and ((.exploration.found.ranked - $r) | fabs) <= 1e-12 * $r
      and .exploration.k == (if $x > $r then 5 elif $x < $r then 3 else 4 end)
      and ([.inserted[] | .explored // false] == [range(.exploration.k) | true] + [range(16 - .exploration.k) | false])' be.json
  # between 1 and m / 2: the same set with the count recorded at a bound, and its insertions' kinds such that the
  # comparison pushes past it (the recorded kinds, or the opposite), stays at the bound
  up=$(jq '.exploration | if .found.explored > .found.ranked then "." else "not" end' -r be.json)
  jq --arg up "$up" '.refinement.exploration.k = 8 | .refinement.exploration.insertions[].explored |= (if $up == "." then . else not end)' a.json > hi.json
  jq --arg up "$up" '.refinement.exploration.k = 1 | .refinement.exploration.insertions[].explored |= (if $up == "." then not else . end)' a.json > lo.json
  refine-next hi.json --tri ta.json -m 16 --explore auto -o hs.json --errors he.json
  refine-next lo.json --tri ta.json -m 16 --explore auto -o ls.json --errors le.json
  jq -e '.exploration.k == 8 and .exploration.previous_k == 8 and .exploration.found.explored > .exploration.found.ranked' he.json
  jq -e '.exploration.k == 1 and .exploration.previous_k == 1 and .exploration.found.explored < .exploration.found.ranked' le.json
  # m = 1 leaves no room to explore; m = 2 starts at 1
  refine-next s1.json --tri t1.json -m 1 --explore auto -o m1.json --errors m1e.json
  refine-next s1.json --tri t1.json -m 2 --explore auto -o m2.json --errors m2e.json
  jq -e '.exploration.k == 0 and (.inserted | length) == 1 and (.inserted[0] | has("explored") | not)' m1e.json
  jq -e '.exploration.k == 1 and [.inserted[] | .explored // false] == [true, false]' m2e.json
  # without auto, errors.json has no exploration record and the set none
  jq -e 'has("exploration") | not' xe.json
  jq -e '.refinement | has("exploration") | not' x.json
  run --separate-stderr refine-next s1.json --tri t1.json --explore some -o z.json --errors ze.json
  [ "$status" -eq 2 ]
  [ "${#lines[@]}" -eq 0 ] && [ "$(echo "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == *"--explore"* ]]
  [ ! -e z.json ] && [ ! -e ze.json ]
  run --separate-stderr refine-next s1.json --tri t1.json --explore 99999999999 -o z.json --errors ze.json
  [ "$status" -eq 2 ] && [ "$(echo "$stderr" | wc -l)" -eq 1 ] && [[ "$stderr" == *"from 0 to 100000"* ]]
}
