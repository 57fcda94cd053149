#!/usr/bin/env bats
# replay (the replay camera) and lp-export, with the real RTI capture in tests/data/rti and our own dense sets.
bats_require_minimum_version 1.5.0
load helpers

LP="$ROOT/tests/data/rti/loewenkopf/dirs.lp"

@test "replay: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr replay
  [ "$status" -eq 2 ]
  run replay --help
  [ "$status" -eq 0 ]
}

@test "replay: answers from an RTI capture with the nearest light, and records it" {
  fixed-pattern -n 20 -o set.json
  mkdir images
  replay "$LP" --set set.json --out-dir images --record capture.json
  [ "$(ls images | wc -l)" -eq 20 ]
  jq -e '.kernel == "rti" and .width == 64 and .height == 43' capture.json
  # independent check of "nearest" for one request: brute force over the .lp with jq
  t=$(jq '.directions[4].theta_rad' set.json); p=$(jq '.directions[4].phi_rad' set.json)
  best=$(tail -n +2 "$LP" | jq -R -s --argjson t "$t" --argjson p "$p" '
    split("\n") | map(select(length > 0) | split(" ") | map(select(length > 0))) | to_entries
    | map({i: .key, c: ((.value[1] | tonumber) * ($t | sin) * ($p | cos) + (.value[2] | tonumber) * ($t | sin) * ($p | sin)
                        + (.value[3] | tonumber) * ($t | cos))}) | max_by(.c) | .i')
  [ "$(jq '.images[4].source_id' capture.json)" -eq "$best" ]
  jq -e 'all(.images[]; .angle_to_request_rad < 0.5)' capture.json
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

lp_case() {  # content pattern
  mkdir -p case/jpg
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" case/jpg/a.jpg
  printf "$1" > case/dirs.lp
  fixed-pattern -n 3 -o set.json
  mkdir -p out
  run --separate-stderr replay case/dirs.lp --set set.json --out-dir out
  [ "$status" -eq 1 ]
  assert_one_line_error replay case/dirs.lp "$2"
  [ -z "$(ls out)" ]
}

@test "replay: a robust .lp reader" {
  lp_case '2\njpg/a.jpg 0 0 1\n' 'line 1: says 2 images, the file lists 1'
  lp_case '1\njpg/a.jpg 0 0 2\n' 'line 2: direction (0, 0, 2) is not a unit vector (length 2)'
  lp_case '1\njpg/b.jpg 0 0 1\n' 'line 2: image jpg/b.jpg does not exist'
  lp_case '1\njpg/a.jpg 0 zero 1\n' 'line 2: expected "file x y z"'
  lp_case 'many\n' 'line 1: expected the number of images'
  lp_case '' 'empty'
}

@test "replay: blank lines, trailing spaces and CRLF are fine" {
  mkdir -p ok/jpg out
  cp "$ROOT/tests/data/rti/loewenkopf/jpg/Loewenkopf_klein_0001.jpg" ok/jpg/a.jpg
  printf '\n1  \r\n\njpg/a.jpg 0.6 0 0.8   \r\n\n' > ok/dirs.lp
  fixed-pattern -n 3 -o set.json
  replay ok/dirs.lp --set set.json --out-dir out
  [ "$(ls out | wc -l)" -eq 3 ]
}
