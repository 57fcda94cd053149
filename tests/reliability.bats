#!/usr/bin/env bats
# Nothing lost, nothing silently wrong: a full disk, concurrent runs, outputs on failure. A full disk is simulated
# without root by a file-size limit (ulimit -f, in 1 KiB blocks, with SIGXFSZ ignored): every write past it fails
# as a write to a full disk does, with EFBIG in place of ENOSPC.
bats_require_minimum_version 1.5.0
load helpers

field() {  # 20 directions of the bottle at 20x20 (each EXR about 1.2 KB), triangulated, weights for studio
  fixed-pattern -n 20 --seed 1 -o set.json
  mkdir -p img
  rig-render --scene bottle --set set.json --out-dir img --width 20 --height 20 -q
  triangulate set.json -o tri.json
  weights tri.json --map "$MAP" -q -o w.json
}

full_disk() {  # KiB command...: the command with files limited to KiB
  run --separate-stderr bash -c 'trap "" XFSZ; ulimit -f "$1"; shift; "$@"' _ "$@"
}

@test "a full disk: every kind of output fails with one line and leaves the old file as it was" {
  field
  relight w.json --images img -q -o out.exr        # 2.0 KB
  cp out.exr keep.exr; cp w.json keep.json
  full_disk 1 relight w.json --images img -q -o out.exr
  [ "$status" -eq 1 ]
  assert_one_line_error relight out.exr "cannot write"
  cmp out.exr keep.exr
  full_disk 1 weights tri.json --map "$MAP" --scale 2 -q -o w.json   # about 3 KB of JSON
  [ "$status" -eq 1 ]
  assert_one_line_error weights w.json "cannot write"
  cmp w.json keep.json
  # no temporary left behind
  [ -z "$(find . -name '.*.tmp.*')" ]
}

@test "a full disk during a capture leaves no image that a re-run would take for captured" {
  fixed-pattern -n 6 --seed 2 -o set.json
  mkdir img
  full_disk 1 rig-render --scene bottle --set set.json --out-dir img --width 20 --height 20 -q
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"cannot write"* ]]
  for f in img/*.exr; do [ -e "$f" ] || continue; exr-rel "$f" "$f" -1 1e30 >/dev/null; done  # what is there reads
  # the re-run with room renders what is missing and every image reads back
  rig-render --scene bottle --set set.json --out-dir img --width 20 --height 20 -q
  [ "$(ls img/*.exr | wc -l)" -eq 6 ]
  for f in img/*.exr; do exr-rel "$f" "$f" -1 1e30 >/dev/null; done
}

@test "an image already there that is cut short or of another size is captured again, saying so" {
  fixed-pattern -n 6 --seed 2 -o set.json
  mkdir img
  rig-render --scene bottle --set set.json --out-dir img --width 20 --height 20 -q
  cp img/1.exr good.exr
  head -c $(($(stat -c %s good.exr) - 100)) good.exr > img/1.exr                # cut short
  rig-render --scene bottle --theta-deg 10 --width 16 --height 16 -o img/2.exr -q  # another size
  : > img/3.exr                                                                  # empty
  run --separate-stderr rig-render --scene bottle --set set.json --out-dir img --width 20 --height 20 -q
  [ "$status" -eq 0 ]
  [[ "$stderr" == *"rig-render: img/1.exr: is cut short"*"; captured again"* ]]
  [[ "$stderr" == *"rig-render: img/2.exr: is 16x16, not 20x20; captured again"* ]]
  [[ "$stderr" == *"rig-render: img/3.exr: is not a readable OpenEXR image; captured again"* ]]
  [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 3 ]
  cmp img/1.exr good.exr                       # the same render again, byte for byte
  exr-rel img/2.exr img/1.exr -1 1e30 >/dev/null  # 20x20 now (exr-rel refuses images of different sizes)
  # replay: the same check against the source's image size
  mkdir -p src && mv img src/images && cp set.json src/set.json
  mkdir out
  replay src --set set.json --out-dir out
  head -c $(($(stat -c %s out/4.exr) - 100)) out/4.exr > cut.exr && mv cut.exr out/4.exr
  run --separate-stderr replay src --set set.json --out-dir out
  [ "$status" -eq 0 ]
  [ "$stderr" = "replay: out/4.exr: is cut short (not all its pixels are there); captured again" ]
  exr-rel out/4.exr src/images/4.exr 1e-6 1e30 | jq -e ".worst < 1e-6" >/dev/null  # the source image again
}

fixed_mk() { make --no-print-directory -s -f "$ROOT/pipelines/fixed.mk" WIDTH=16 HEIGHT=16 REF_N=40 N=20 "$@"; }

@test "two makes started together on a new session: one settings record, and other settings are refused" {
  # the same settings: both finish, the session has its settings record, and no temporary is left
  for k in 1 2 3; do
    rm -rf s; fixed_mk SESSION=s s/session.json & fixed_mk SESSION=s s/session.json & wait
    [ -s s/session.json ]
    jq -e '.parameters.N == "20"' s/session.json >/dev/null
    [ -z "$(find s -name '.*.tmp.*')" ]
  done
  # other settings at once: one of them stops with one line, and the record the other wrote stays
  for k in 1 2 3; do
    rm -rf s
    (set +e; fixed_mk SESSION=s s/session.json 2>e1; echo $? > r1) &
    (set +e; fixed_mk SESSION=s N=30 s/session.json 2>e2; echo $? > r2) &
    wait
    [ -s s/session.json ]
    n=$(jq -r .parameters.N s/session.json)
    if [ "$n" = 20 ]; then loser=2; else loser=1; [ "$n" = 30 ]; fi
    [ "$(cat r$loser)" -ne 0 ]
    [ "$(cat r$((3 - loser)))" -eq 0 ]
    grep -q "session.json: the session was started with N=$n" e$loser
  done
  # and a later make with other settings is refused before any rule runs, the record untouched
  cp s/session.json keep.json
  run fixed_mk SESSION=s N=$((50 - n)) all
  [ "$status" -ne 0 ]
  [[ "$output" == *"the session was started with N=$n"* ]]
  cmp s/session.json keep.json
}

@test "refine-next with an output it cannot write changes none of its outputs" {
  field
  refine-next set.json --tri tri.json --images img -m 4 --errors e.json --inner i.json -o next.json
  cp e.json e0.json; cp i.json i0.json; cp next.json n0.json
  for bad in nowhere/next.json img; do
    run --separate-stderr refine-next set.json --tri tri.json --images img -m 5 --errors e.json --inner i.json -o "$bad"
    [ "$status" -eq 1 ]
    [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 1 ]
    [[ "$stderr" == "refine-next: $bad: "* ]]
    cmp e.json e0.json; cmp i.json i0.json; cmp next.json n0.json
  done
  # a disk that fills while the three are written: none of them changes either
  full_disk 2 refine-next set.json --tri tri.json --images img -m 5 --errors e.json --inner i.json -o next.json
  [ "$status" -eq 1 ]
  cmp e.json e0.json; cmp i.json i0.json; cmp next.json n0.json
  [ -z "$(find . -name '.*.tmp.*')" ]
}

@test "an adaptive session re-run with fewer ITERATIONS is refused; with as many or more it goes on" {
  adaptive_mk() { make --no-print-directory -s -f "$ROOT/pipelines/adaptive.mk" WIDTH=16 HEIGHT=16 REF_N=40 N0=20 M=4 "$@"; }
  adaptive_mk SESSION=a ITERATIONS=2 summary > first.txt
  grep -q "^adaptive   28 directions after 2 iterations" first.txt
  run --separate-stderr adaptive_mk SESSION=a ITERATIONS=1 summary
  [ "$status" -ne 0 ]
  [ "$output" = "" ]
  [[ "$stderr" == *"a/iter/002/set.json: the session has run 2 iterations; use ITERATIONS=2 or more, or another SESSION"* ]]
  [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 1 ]
  adaptive_mk SESSION=a ITERATIONS=2 summary > again.txt
  cmp first.txt again.txt
  adaptive_mk SESSION=a ITERATIONS=3 summary | grep -q "^adaptive   32 directions after 3 iterations"
}

@test "numbers: NaN and infinite options are usage errors, out-of-range ones too, and no output holds a non-finite number" {
  field
  for args in "weights tri.json --map $MAP --scale nan" "weights tri.json --map $MAP --rotate-deg inf" \
              "weights tri.json --at-deg nan,0" "weights tri.json --map $MAP --projection fisheye --fisheye-radius 0" \
              "weights tri.json --map $MAP --projection fisheye --fisheye-radius -5" \
              "triangulate set.json --min-separation-deg nan" "relight tri.json --sequence-deg nan,0,360,10 --out-dir f" \
              "refine-next set.json --tri tri.json --images img --errors e.json --tolerance nan" \
              "two-level select set.json --tri tri.json --threshold-deg -1" \
              "kernel-spectrum --image img/0.exr --projection fisheye --fisheye-radius 0"; do
    run --separate-stderr $args -o out.json
    [ "$status" -eq 2 ] || { echo "$args: exit $status"; false; }
    [ "$(printf '%s\n' "$stderr" | grep -c .)" -eq 1 ] || { echo "$args: $stderr"; false; }
    [ ! -e out.json ]
  done
  # finite options whose results overflow: the output is refused, naming the field
  run --separate-stderr weights tri.json --map "$MAP" --scale 1e308 -q -o out.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == "weights: out.json: /"*": is not a finite number"* ]]
  [ ! -e out.json ]
  jq '.weights[0].k = [1e308, 1e308, 1e308] | .weights[1].k = [1e308, 1e308, 1e308]' w.json > big.json
  run --separate-stderr relight big.json --images img -o out.exr
  [ "$status" -eq 1 ]
  [[ "$stderr" == "relight: out.exr: pixel ("*"is infinite"* ]]
  [ ! -e out.exr ]
  # frame sequences: too many frames, an infinite end, a decreasing range
  for s in 50,0,360,1e-9 50,360,0,10; do
    run --separate-stderr relight tri.json --images img --sequence-deg "$s" --out-dir f
    [ "$status" -eq 2 ]
    [[ "$stderr" == "relight: --sequence-deg: "* ]]
  done
  run relight tri.json --images img --sequence-deg 50,0,inf,1 --out-dir f
  [ "$status" -eq 2 ]
  [ ! -e f ] || [ -z "$(ls f)" ]
}

@test "bad data that used to pass: duplicate weights, an empty reference set, a mixed or a falling bracket" {
  field
  # a weights manifest listing one id twice
  jq '.weights[1].id = .weights[0].id' w.json > twice.json
  run --separate-stderr relight twice.json --images img -o r.exr
  [ "$status" -eq 1 ]
  assert_one_line_error relight twice.json "lists id $(jq '.weights[0].id' w.json) twice"
  [ ! -e r.exr ]
  # sse-eval against an empty reference set
  jq '.directions = []' set.json > empty.json
  run --separate-stderr sse-eval tri.json --images img --reference empty.json --reference-images img -o e.json
  [ "$status" -eq 1 ]
  assert_one_line_error sse-eval empty.json "directions: is empty"
  [ ! -e e.json ]
  # a bracket: 8-bit frames, then a 16-bit PNG (linear); the other order was refused already
  hdr-shoot --theta-deg 40 --width 16 --height 16 --out-dir b
  to-png img/0.exr --linear16 -o b/lin.png
  jq '.frames[1].file = "b/lin.png"' b/bracket.json > b/mixed.json
  jq -n '{schema: "rf/response/1", inverse: [range(3) | [range(256) | pow(. / 128; 2.2)]], normalised_at: 128,
          iterations: 0, converged: true}' > true.json
  run --separate-stderr hdr-merge b/mixed.json --response true.json -o m.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge b/lin.png "16-bit (linear) PNG among 8-bit frames"
  # responses that fall or are flat
  jq '.inverse[1][200] = 0.5' true.json > falling.json
  jq '.inverse = [range(3) | [range(256) | 0]]' true.json > zero.json
  run --separate-stderr hdr-merge b/bracket.json --response falling.json -o m.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge falling.json "inverse[1][200]: is below code 199's"
  run --separate-stderr hdr-merge b/bracket.json --response zero.json -o m.exr
  [ "$status" -eq 1 ]
  assert_one_line_error hdr-merge zero.json "inverse[0]: is flat"
  [ ! -e m.exr ]
  hdr-merge b/bracket.json --response true.json -o m.exr   # the good response still merges
}

@test "usage errors exit 2 and point to --help; a line break in input text stays on one line" {
  field
  run --separate-stderr sse-eval --render img/0.exr
  [ "$status" -eq 2 ]
  [ "$stderr" = "sse-eval: --render and --against go together (see sse-eval --help)" ]
  run --separate-stderr relight w.json --images img
  [ "$status" -eq 2 ]
  [ "$stderr" = "relight: give -o for the relit image (see relight --help)" ]
  hdr-shoot --theta-deg 40 --width 16 --height 16 --out-dir b1
  hdr-shoot --theta-deg 50 --width 16 --height 16 --out-dir b2
  run --separate-stderr hdr-merge b1/bracket.json b2/bracket.json -o m.exr
  [ "$status" -eq 2 ]
  [[ "$stderr" == "hdr-merge: merge one bracket at a time"*"(see hdr-merge --help)" ]]
  run --separate-stderr relight $'a\nb.json' -o x.exr
  [ "$status" -eq 1 ]
  [ "$stderr" = 'relight: a\nb.json: cannot read: No such file or directory' ]
}

@test "a pipeline starting sweeps the temporaries of killed writers, and keeps those of running ones" {
  fixed_mk SESSION=s s/session.json
  sleep 0 & dead=$!; wait $dead   # a process id that is gone
  sleep 60 & live=$!
  mkdir -p s/images s/iter/000
  touch "s/images/.3.exr.tmp.$dead.Ab12Cd" "s/iter/000/.set.json.tmp.$dead.x" "s/log.json.tmp.$dead" \
        "s/images/.4.exr.tmp.$live.Zz99Yy" "s/images/.5.exr.tmp.XXXXXX"
  fixed_mk SESSION=s s/session.json
  kill $live
  [ ! -e "s/images/.3.exr.tmp.$dead.Ab12Cd" ] && [ ! -e "s/iter/000/.set.json.tmp.$dead.x" ] && [ ! -e "s/log.json.tmp.$dead" ]
  [ -e "s/images/.4.exr.tmp.$live.Zz99Yy" ]   # its writer still runs
  [ -e "s/images/.5.exr.tmp.XXXXXX" ]         # no process id: not ours to judge
}

@test "a hand-edited triangulation (a triangle reversed, one missing, one twice) is refused with what is wrong" {
  field
  jq '.triangles[3].ids |= [.[0], .[2], .[1]]' tri.json > reversed.json
  jq 'del(.triangles[3])' tri.json > missing.json
  jq '.triangles += [.triangles[3]]' tri.json > twice.json
  for f in reversed missing twice; do
    run --separate-stderr weights $f.json --map "$MAP" -q -o w2.json
    [ "$status" -eq 1 ]
    assert_one_line_error weights $f.json "triangles: "
    [[ "$stderr" == *"run triangulate on the set again"* ]]
    [ ! -e w2.json ]
  done
  run --separate-stderr weights reversed.json --map "$MAP" -q -o w2.json
  [[ "$stderr" == *"is not counter-clockwise"* ]]
  run --separate-stderr refine-next set.json --tri missing.json --images img -o n.json --errors e.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"a triangle is missing"* ]]
  run --separate-stderr sse-eval twice.json --images img --reference set.json --reference-images img -o e.json
  [ "$status" -eq 1 ]
  [[ "$stderr" == *"in two triangles of the same orientation"* ]]
  # a set whose directions moved since it was triangulated
  jq '.directions[2].theta_rad += 0.01' set.json > moved.json
  run --separate-stderr refine-next moved.json --tri tri.json --images img -o n.json --errors e.json
  [ "$status" -eq 1 ]
  assert_one_line_error refine-next moved.json "direction $(jq '.directions[2].id' set.json) differs"
}

@test "refine-next does not reuse inner products computed from images of another size" {
  field
  refine-next set.json --tri tri.json --images img -m 4 --errors e.json --inner i.json -o next.json
  refine-next set.json --tri tri.json --images img -m 4 --cache i.json --errors e2.json --inner i2.json -o next2.json --stats s2.json
  jq -e '.pairs_computed == 0 and .pairs_reused > 0' s2.json
  # the same ids captured again at another size: the cache is of other images
  rm -r img; mkdir img
  rig-render --scene bottle --set set.json --out-dir img --width 24 --height 24 -q
  refine-next set.json --tri tri.json --images img -m 4 --cache i.json --errors e3.json --inner i3.json -o next3.json --stats s3.json
  jq -e '.pairs_reused == 0 and .pairs_computed > 0' s3.json
}
