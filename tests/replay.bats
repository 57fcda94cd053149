#!/usr/bin/env bats
# replay (the replay camera) and lp-export, with the real RTI capture in tests/data/rti and our own dense sets.
bats_require_minimum_version 1.5.0
load helpers

LP="$ROOT/tests/data/rti/loewenkopf/dirs.lp"

@test "replay: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr replay
  [ "$status" -eq 2 ]
  # what only the mode makes required is a usage error too
  run --separate-stderr replay --set x.json
  [ "$status" -eq 2 ] && [ "$stderr" = "replay: SOURCE is required (see replay --help)" ]
  run --separate-stderr replay "$LP"
  [ "$status" -eq 2 ] && [ "$stderr" = "replay: --set is required (see replay --help)" ]
  run replay --help
  [ "$status" -eq 0 ]
}

# The greedy answer, computed here with jq from the .lp: each request in the set's order takes the nearest light no
# earlier request took. Prints the source index of each request.
greedy_lp() {  # set.json
  tail -n +2 "$LP" | jq -R -s --slurpfile set "$1" '
    split("\n") | map(select(length > 0) | split(" ") | map(select(length > 0)) | .[1:] | map(tonumber)) as $d
    | reduce ($set[0].directions[] | [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)]) as $r
        ([]; . as $used | . + [[range($d | length) | select(. as $i | $used | index([$i]) | not)]
                                | max_by(. as $i | $d[$i][0] * $r[0] + $d[$i][1] * $r[1] + $d[$i][2] * $r[2])])
    | .[]'
}

@test "replay: answers from an RTI capture with the nearest light not used yet, and records it" {
  fixed-pattern -n 20 -o set.json
  replay "$LP" --set set.json --out-dir images --record capture.json  # the folder is made
  [ "$(ls images | wc -l)" -eq 20 ]
  jq -e '.kernel == "rti" and .width == 64 and .height == 43' capture.json
  # independent check of the answer: the greedy choice, by brute force over the .lp with jq
  [ "$(jq '.images[].source_id' capture.json)" = "$(greedy_lp set.json)" ]
  [ "$(jq '[.images[].source_id] | unique | length' capture.json)" -eq 20 ]  # each light once
  # each image filed under the direction lit: the capture manifest and the image's own attributes say it
  jq -e 'all(.images[]; .angle_to_request_rad < 0.6)' capture.json
}

@test "replay split: a held-out reference and a pool, disjoint, the whole source, the same for the same seed" {
  replay split "$LP" --ref-fraction 0.25 --seed 3 --pool pool.json -o ref.json
  [ "$(jq '.directions | length' ref.json)" -eq 15 ]   # round(0.25 * 60)
  [ "$(jq '.directions | length' pool.json)" -eq 45 ]
  jq -n -e --slurpfile a pool.json --slurpfile b ref.json '
    ([$a[0].directions[].source_id] + [$b[0].directions[].source_id] | sort) == [range(60)]'
  replay split "$LP" --ref-fraction 0.25 --seed 3 --pool pool2.json -o ref2.json
  cmp <(jq .directions ref.json) <(jq .directions ref2.json)
  replay split "$LP" --ref-fraction 0.25 --seed 4 --pool pool3.json -o ref3.json
  ! cmp -s <(jq .directions ref.json) <(jq .directions ref3.json)
  # the reference answers at its own directions, exactly
  replay "$LP" --set ref.json --out-dir refimg --record refcap.json
  jq -e 'all(.images[]; .angle_to_request_rad < 1e-12)' refcap.json
  run --separate-stderr replay split "$LP" --ref-fraction 0.96 --pool p.json -o r.json
  [ "$status" -eq 2 ]
}

@test "replay snap: each request moves onto the nearest pool direction not used yet; the request is kept beside it" {
  replay split "$LP" --ref-fraction 0.5 --seed 1 --pool pool.json -o ref.json
  fixed-pattern -n 12 --seed 2 -o req.json
  replay snap "$LP" --set req.json --pool pool.json -o set.json
  # every direction is a pool direction, none twice, none in the reference
  jq -n -e --slurpfile s set.json --slurpfile p pool.json --slurpfile r ref.json '
    [$s[0].directions[].source_id] as $ids | ($ids | unique | length) == 12
    and all($ids[]; . as $i | [$p[0].directions[].source_id] | index([$i]))
    and all($ids[]; . as $i | [$r[0].directions[].source_id] | index([$i]) | not)'
  # the requests kept beside, and the angle between them and the direction lit, recomputed here
  jq -n -e --slurpfile s set.json --slurpfile q req.json '
    def v: [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)];
    [range(12) as $i | $s[0].directions[$i] as $d | $q[0].directions[$i] as $r
     | ($r.theta_rad - $d.requested_theta_rad | fabs) < 1e-12 and
       ((($d | v) as $a | ($r | v) as $b | $a[0] * $b[0] + $a[1] * $b[1] + $a[2] * $b[2] | acos) - $d.requested_angle_rad | fabs) < 1e-6]
    | all'
  # the first request takes the nearest pool direction of all (brute force)
  jq -n -e --slurpfile s set.json --slurpfile q req.json --slurpfile p pool.json '
    def v: [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)];
    ($q[0].directions[0] | v) as $r
    | ($p[0].directions | max_by(v as $a | $a[0] * $r[0] + $a[1] * $r[1] + $a[2] * $r[2]) | .source_id) == $s[0].directions[0].source_id'
  # captured, each image is where the set says: no request moves
  run --separate-stderr replay "$LP" --set set.json --out-dir images --record capture.json
  [ "$status" -eq 0 ] && [ -z "$stderr" ]
  jq -n -e --slurpfile c capture.json --slurpfile s set.json '
    [$c[0].images[].source_id] == [$s[0].directions[].source_id] and all($c[0].images[]; .angle_to_request_rad < 1e-12)'
}

@test "replay: a set that names its source images gets them; one named twice, or another source's, is refused" {
  replay split "$LP" --ref-fraction 0.5 --seed 1 --pool pool.json -o ref.json
  fixed-pattern -n 4 --seed 2 -o req.json
  replay snap "$LP" --set req.json --pool pool.json -o set.json
  jq '.directions[1].source_id = .directions[0].source_id | .directions[1].theta_rad = .directions[0].theta_rad
      | .directions[1].phi_rad = .directions[0].phi_rad' set.json > twice.json
  run --separate-stderr replay "$LP" --set twice.json --out-dir o1
  [ "$status" -eq 1 ]
  assert_one_line_error replay twice.json "directions[1].source_id: is $(jq '.directions[0].source_id' set.json), as for id 0: a source image answers one direction of a field"
  [ ! -e o1/0.exr ]
  jq '.directions[2].source_id = 999' set.json > other.json
  run --separate-stderr replay "$LP" --set other.json --out-dir o2
  [ "$status" -eq 1 ]
  assert_one_line_error replay other.json "directions[2].source_id: is 999, which $ROOT/tests/data/rti/loewenkopf does not hold: the set was made for another source"
  jq '.directions[3].theta_rad += 0.1' set.json > moved.json
  run --separate-stderr replay "$LP" --set moved.json --out-dir o3
  [ "$status" -eq 1 ]
  assert_one_line_error replay moved.json "degrees from this one: the set was made for another source"
  # more requests than the pool holds
  fixed-pattern -n 31 -o many.json
  run --separate-stderr replay snap "$LP" --set many.json --pool pool.json -o s.json
  [ "$status" -eq 1 ]
  assert_one_line_error replay many.json "asks for 31 directions; the source has 30 of its 60 to answer from (the rest held out), each used once: ask for fewer or hold less out (REF_FRACTION)"
  [ ! -e s.json ]
}

@test "replay: answers from one of our dense sets exactly at its own directions" {
  mkdir -p dense/images images
  fixed-pattern -n 30 -o dense/set.json
  rig-render --scene board --set dense/set.json --out-dir dense/images --width 12 --height 12
  replay dense --set dense/set.json --out-dir images --record capture.json
  jq -e 'all(.images[]; .angle_to_request_rad < 1e-12 and .source_id == .id)' capture.json
  close "$(sse-eval --render images/7.exr --against dense/images/7.exr | jq .total_sse)" 0 0
}

@test "lp-export: writes an .lp that replay reads back to the same directions" {
  mkdir -p d/images
  fixed-pattern -n 15 -o d/set.json
  rig-render --scene figure --set d/set.json --out-dir d/images --width 8 --height 8
  lp-export d/set.json -o d/dirs.lp
  [ "$(head -1 d/dirs.lp)" = 15 ]
  mkdir out
  replay d/dirs.lp --set d/set.json --out-dir out --record c.json
  jq -e 'all(.images[]; .angle_to_request_rad < 1e-7)' c.json  # 9 digits in the .lp
}

one_request() { jq -n '{schema: "rf/set/1", convention: "rf-zup", iteration: 0, directions: [{id: 0, theta_rad: 1.5, phi_rad: 0}]}' > set.json; }
lp_file() {  # content: case/dirs.lp with it, two real images beside it (one name with a space), 1 request, out/
  mkdir -p case/jpg
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" case/jpg/a.jpg
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0005.jpg" "case/jpg/b c.jpg"
  printf "$1" > case/dirs.lp
  one_request
  rm -rf out && mkdir -p out
}
lp_case() {  # content pattern [replay options]: refused with one line naming the .lp, nothing written
  lp_file "$1"
  run --separate-stderr replay case/dirs.lp --set set.json --out-dir out "${@:3}"
  [ "$status" -eq 1 ]
  assert_one_line_error replay case/dirs.lp "$2"
  [ -z "$(ls out)" ]
}
lp_note() {  # content note...: read, each note one line on stderr, the images written
  lp_file "$1"
  run --separate-stderr replay case/dirs.lp --set set.json --out-dir out --record c.json
  [ "$status" -eq 0 ] || { echo "$stderr"; return 1; }
  [ "$(ls out | wc -l)" -eq 1 ]
  # (the request is also lit from another direction, said in a line that is not a note of the .lp)
  [ "$(printf '%s\n' "$stderr" | grep -v 'requests were lit from another direction' | grep -c .)" -eq $(($# - 1)) ] || { echo "$stderr"; return 1; }
  for n in "${@:2}"; do [[ "$stderr" == *"replay: case/dirs.lp: $n"* ]] || { echo "no note '$n' in: $stderr"; return 1; }; done
}

@test "replay: .lp files as real domes write them: notes, not refusals; --strict refuses them" {
  # light positions, not unit vectors: normalised, said once for the file
  lp_note '2\njpg/a.jpg 0 0 0.8\njpg/b c.jpg 0.6 0 1.0\n' '2 of 2 light vectors normalised (lengths 0.8 to 1.17: light positions, not unit directions)'
  jq -e '[.images[].theta_rad] | all(. >= 0)' c.json
  # a light 0.06 degrees below the horizon goes onto it; a file name with a space; a UTF-8 BOM; no final newline
  lp_note '\xef\xbb\xbf2\njpg/a.jpg 0 0 1\njpg/b c.jpg 1 0 -0.001' '1 light up to 0.0573 degrees below the horizon put onto it'
  jq -e '[.images[].theta_rad] | max | . > 1.5707 and . <= 1.5707963267948966' c.json
  # the count says 3, two listed; a missing image: the entries that exist are used
  lp_note '3\njpg/a.jpg 0 0 1\njpg/b c.jpg 0.6 0 0.8\n' 'line 1 says 3 images, the file lists 2: the 2 listed are read'
  lp_note '2\njpg/a.jpg 0 0 1\njpg/x.jpg 0.6 0 0.8\n' '1 image missing (line 3 case/jpg/x.jpg): that light is left out'
  # an absolute path that exists is read
  lp_note "1\n$PWD/case/jpg/a.jpg 0 0 1\n" "1 image is outside the .lp's folder (an absolute path or ../): the capture is not in one folder"
  # --strict: each is an error
  lp_case '2\njpg/a.jpg 0 0 0.8\njpg/b c.jpg 0.6 0 0.8\n' 'line 2: direction (0, 0, 0.8) is not a unit vector (length 0.8)' --strict
  lp_case '2\njpg/a.jpg 0 0 1\njpg/b c.jpg 1 0 -0.001\n' 'line 3: the light is 0.0573 degrees below the horizon (z = -0.001): allowed without --strict' --strict
  lp_case '3\njpg/a.jpg 0 0 1\njpg/b c.jpg 0.6 0 0.8\n' 'line 1: says 3 images, the file lists 2' --strict
  lp_case '2\njpg/a.jpg 0 0 1\njpg/x.jpg 0.6 0 0.8\n' "line 3: image case/jpg/x.jpg does not exist" --strict
}

@test "replay: what a .lp cannot mean is refused, naming the line" {
  lp_case '2\njpg/a.jpg 0 0 1\njpg/b c.jpg 1 0 -0.1\n' 'line 3: the light is 5.711 degrees below the horizon (z = -0.1)'
  lp_case '2\njpg/a.jpg 0 0 1\njpg/b c.jpg 0 0 2\n' 'line 3: the same direction as line 2 (jpg/a.jpg)'
  lp_case '1\njpg/a.jpg 0 0 0\n' 'line 2: direction (0, 0, 0) has no length'
  lp_case '1\njpg/x.jpg 0 0 1\n' 'no entry with an image: nothing to read'
  lp_case "1\n/nowhere/a.jpg 0 0 1\n" 'no entry with an image'
  lp_case '1\njpg/a.jpg 0 zero 1\n' 'line 2: expected "file x y z"'
  lp_case 'many\n' 'line 1: expected the number of images'
  lp_case '' 'empty'
}

@test "replay: .lp images as 16-bit PNG and TIFF (linear), 8-bit PNG (sRGB), OpenEXR" {
  mkdir -p case out
  rig-render --theta-deg 30 --width 8 --height 8 -o case/truth.exr
  to-png case/truth.exr --linear16 -o case/a.png >/dev/null
  to-png case/truth.exr --linear16 -o case/b.tif >/dev/null
  to-png case/truth.exr -o case/c.png >/dev/null   # 8-bit sRGB, exposure 0
  cp case/truth.exr case/d.exr
  printf '4\na.png 0 0 1\nb.tif 0.6 0 0.8\nc.png -0.6 0 0.8\nd.exr 0 0.6 0.8\n' > case/dirs.lp
  printf '{"schema": "rf/set/1", "convention": "rf-zup", "iteration": 0, "directions": [%s]}\n' \
    '{"id": 0, "theta_rad": 0, "phi_rad": 0}, {"id": 1, "theta_rad": 0.6435, "phi_rad": 0}, {"id": 2, "theta_rad": 0.6435, "phi_rad": 3.14159265}, {"id": 3, "theta_rad": 0.6435, "phi_rad": 1.5707963}' > four.json
  replay case/dirs.lp --set four.json --out-dir out --record c.json
  jq -e '[.images[].source_id] == [0, 1, 2, 3]' c.json
  # 16-bit linear: to half a 16-bit step (7.6e-6, relative 7.6e-4 at the 1e-2 floor); 8-bit sRGB: to 8-bit steps
  # through the curve; OpenEXR exactly
  for i in 0 1; do jq -e '.worst < 1e-3' <<<"$(exr-rel out/$i.exr case/truth.exr 1e-2 0.999)"; done
  jq -e '.worst < 0.03' <<<"$(exr-rel out/2.exr case/truth.exr 1e-2 0.999)"
  jq -e '.worst == 0' <<<"$(exr-rel out/3.exr case/truth.exr 1e-9 1e9)"
}

@test "replay: images of another size than the first are refused, naming the odd one" {
  mkdir -p case/jpg out
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" case/jpg/a.jpg
  rig-render --theta-deg 40 --width 8 --height 8 -o case/b.exr
  printf '2\njpg/a.jpg 0 0 1\nb.exr 0.6 0 0.8\n' > case/dirs.lp
  fixed-pattern -n 2 | jq '.directions = [.directions[0] | .theta_rad = 0.6435 | .phi_rad = 0]' > one.json   # toward b.exr
  run --separate-stderr replay case/dirs.lp --set one.json --out-dir out
  [ "$status" -eq 1 ]
  assert_one_line_error replay case/b.exr "is 8x8, the first image (case/jpg/a.jpg) "
  [ -z "$(ls out)" ]
}

@test "replay: blank lines, trailing spaces and CRLF are fine" {
  mkdir -p ok/jpg out
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" ok/jpg/a.jpg
  printf '\n1  \r\n\njpg/a.jpg 0.6 0 0.8   \r\n\n' > ok/dirs.lp
  one_request
  replay ok/dirs.lp --set set.json --out-dir out
  [ "$(ls out | wc -l)" -eq 1 ]
}

@test "lp-import: an RTI capture becomes a dense set that replay, triangulate and sse-eval read" {
  run --separate-stderr lp-import "$LP" -o imp
  [ "$status" -eq 0 ]
  [ "$(jq '.directions | length' imp/set.json)" -eq 60 ] && [ "$(ls imp/images | wc -l)" -eq 60 ]
  jq -e '.convention == "rti-lp" and .producer.tool == "lp-import"' imp/set.json
  # the directions are the .lp's, normalised, in its own frame; the image is the JPEG through the sRGB curve
  want=$(sed -n 2p "$LP" | awk '{print $2, $3, $4}')
  got=$(jq -r '.directions[0] | [(.theta_rad | sin) * (.phi_rad | cos), (.theta_rad | sin) * (.phi_rad | sin), (.theta_rad | cos)] | map(tostring) | join(" ")' imp/set.json)
  jq -e -n --argjson a "[${want// /,}]" --argjson b "[${got// /,}]" '[range(3) as $i | ($a[$i] - $b[$i]) | fabs] | max < 1e-6'
  grep -q "^0  .*Loewenkopf_klein_0001.jpg$" imp/SOURCE.txt
  mkdir -p direct && replay "$LP" --set imp/set.json --id 0 --out-dir direct
  jq -e '.worst == 0' <<<"$(exr-rel imp/images/0.exr direct/0.exr 1e-9 1e9)"
  # the folder is a dense set like our own: replay answers from it exactly at its directions
  mkdir -p again && replay imp --set imp/set.json --out-dir again --record again.json
  jq -e 'all(.images[]; .angle_to_request_rad < 1e-9)' again.json
  triangulate imp/set.json -o imp/tri.json
  sse-eval imp/tri.json --images imp/images --reference imp/set.json --reference-images imp/images -o e.json
  jq -e '.totals.relative_sse < 1e-12' e.json   # its own directions: exact
  # and lp-export of the capture writes the directions that were lit
  lp-export again.json -o back.lp
  [ "$(head -1 back.lp)" -eq 60 ]
}

@test "sse-eval --loo: each light of a real capture predicted from the others, equal to leaving it out for real" {
  lp-import "$LP" -o imp 2>/dev/null
  triangulate imp/set.json -o imp/tri.json
  sse-eval imp/tri.json --images imp/images --loo -o loo.json
  jq -e '.mode == "loo" and .references == 60 and (.per_direction | length) == 60 and .relative_sse > 0.01' loo.json
  # independently: for every light, the set without it triangulated anew, and that field evaluated at the light
  for id in $(jq '.directions[].id' imp/set.json); do
    jq --argjson id "$id" '.directions |= map(select(.id != $id))' imp/set.json > without.json
    jq --argjson id "$id" '.directions |= map(select(.id == $id))' imp/set.json > only.json
    triangulate without.json -o without-tri.json
    sse-eval without-tri.json --images imp/images --reference only.json --reference-images imp/images -o one.json 2>/dev/null
    jq -n --argjson id "$id" --slurpfile a loo.json --slurpfile b one.json \
      '($a[0].per_direction[] | select(.id == $id) | .sse) as $x | $b[0].total_sse as $y | [$id, $x, $y, (($x - $y) | fabs) <= 1e-9 * ([1, $y] | max)]'
  done | jq -s -e 'map(select(.[3] | not)) as $bad | if ($bad | length) == 0 then true else error("differ: \($bad)") end'
  # the totals are the sums
  jq -e '((.per_direction | map(.sse) | add) - .total_sse | fabs) < 1e-9 * .total_sse' loo.json
}

@test "replay: requests answered from another direction are said in one line, with those farther than the source's spacing" {
  fixed-pattern -n 40 -o f40.json
  run --separate-stderr replay "$LP" --set f40.json --out-dir o40 --record c40.json
  [ "$status" -eq 0 ]
  # the dome's median nearest-neighbour spacing, computed here from the .lp
  spacing=$(tail -n +2 "$LP" | awk '{print $2, $3, $4}' | jq -R -s 'split("\n") | map(select(length > 0) | split(" ") | map(tonumber)) as $d
    | [range($d | length) as $i | [range($d | length) as $j | select($i != $j) | ($d[$i][0] * $d[$j][0] + $d[$i][1] * $d[$j][1] + $d[$i][2] * $d[$j][2])] | max | acos * 57.29577951308232] | sort | .[length / 2 | floor]')
  far=$(jq --argjson s "$spacing" '[.images[] | select(.angle_to_request_rad * 57.29577951308232 > $s)] | length' c40.json)
  worst=$(jq '[.images[].angle_to_request_rad] | max * 57.29577951308232 * 100 | round / 100' c40.json)
  [ "$far" -gt 0 ]
  [[ "$stderr" == "replay: $LP: 40 of 40 requests were lit from another direction, up to ${worst}"*" degrees away ($far farther than the source's spacing, $(printf %.2f "$spacing") degrees)"* ]]
  [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 1 ]
  # snap says the same of the requests it moves farther than the spacing
  run --separate-stderr replay snap "$LP" --set f40.json -o snapped.json
  [[ "$stderr" == "replay: $LP: $far of 40 requests moved farther than the source's spacing ($(printf %.2f "$spacing") degrees), up to ${worst}"* ]]
}

@test "lp-import and replay: a damaged JPEG is refused, not read as grey; an all-black capture is refused" {
  mkdir -p cut/jpg
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" cut/jpg/a.jpg
  head -c 2000 "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0005.jpg" > cut/jpg/b.jpg  # cut short
  printf '2\njpg/a.jpg 0 0 1\njpg/b.jpg 0.6 0 0.8\n' > cut/dirs.lp
  run --separate-stderr lp-import cut/dirs.lp -o imp
  [ "$status" -eq 1 ]
  assert_one_line_error lp-import cut/jpg/b.jpg "cannot read JPEG (damaged or not a JPEG file): Premature end of JPEG file"
  [ ! -e imp/set.json ] && [ -z "$(ls imp/images)" ]  # nothing written, not even the good first image
  # a folder imported before is left as it was when a new import of it is refused
  printf '2\njpg/a.jpg 0 0 1\njpg/a.jpg 0.6 0 0.8\n' > cut/good.lp
  lp-import cut/good.lp -o imp 2>/dev/null
  cp -r imp imp-before
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" cut/jpg/c.jpg
  printf '2\njpg/c.jpg 0 0 1\njpg/b.jpg 0.6 0 0.8\n' > cut/dirs.lp
  run --separate-stderr lp-import cut/dirs.lp -o imp
  [ "$status" -eq 1 ]
  diff -r imp imp-before
  jq -n '{schema: "rf/set/1", convention: "rf-zup", iteration: 0, directions: [{id: 0, theta_rad: 0.6, phi_rad: 0}]}' > one.json
  run --separate-stderr replay cut/dirs.lp --set one.json --out-dir out
  [ "$status" -eq 1 ]
  assert_one_line_error replay cut/jpg/b.jpg "Premature end of JPEG file"
  # every image black (the empty scene): nothing was recorded
  mkdir -p dark/images
  fixed-pattern -n 4 -o dark/set.json
  rig-render --scene empty --set dark/set.json --out-dir dark/images --width 8 --height 8
  lp-export dark/set.json --images images -o dark/dirs.lp  # the .lp names its images from its own folder
  run --separate-stderr lp-import dark/dirs.lp -o dimp
  [ "$status" -eq 1 ]
  assert_one_line_error lp-import dark/dirs.lp "every image of the capture is black: nothing was recorded"
  [ ! -e dimp/set.json ]
}
