#!/usr/bin/env bats
# triangulate from the outside: topology checked with jq, every bad input rejected without touching outputs.
bats_require_minimum_version 1.5.0
load helpers

@test "triangulate: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr triangulate
  [ "$status" -eq 2 ]
  [[ "$stderr" == *"Usage: triangulate"* ]]
  run triangulate --help
  [ "$status" -eq 0 ]
}

@test "triangulate: Euler's formula, edge sharing and one-rings hold (checked with jq)" {
  fixed-pattern -n 256 | triangulate - -o tri.json
  V=$(jq '.vertices | length' tri.json)
  F=$(jq '.triangles | length' tri.json)
  E=$(jq '[.triangles[].ids | [[.[0],.[1]], [.[1],.[2]], [.[2],.[0]]][] | sort] | unique | length' tri.json)
  [ $((V - E + F)) -eq 1 ]
  # edges used once are the boundary loop; no edge is used more than twice
  jq -e '[.triangles[].ids | [[.[0],.[1]], [.[1],.[2]], [.[2],.[0]]][] | sort] | group_by(.) | map(length) | max == 2' tri.json
  B=$(jq '[.triangles[].ids | [[.[0],.[1]], [.[1],.[2]], [.[2],.[0]]][] | sort] | group_by(.) | map(select(length == 1)) | length' tri.json)
  [ "$B" -eq "$(jq '.boundary | length' tri.json)" ]
  # one-ring sizes sum to twice the edge count
  [ "$(jq '[.one_rings[].neighbours | length] | add' tri.json)" -eq $((2 * E)) ]
  jq -e '.set == "-"' tri.json
}

@test "triangulate: output records what produced it" {
  fixed-pattern -n 20 -o set.json
  triangulate set.json -o tri.json
  jq -e '.producer.tool == "triangulate" and .producer.inputs == ["set.json"]' tri.json
}

setup_bad() {
  fixed-pattern -n 20 -o good.json
  echo '{"old": true}' > out.json
  cp out.json before.json
}

expect_rejected() {  # file pattern
  run --separate-stderr triangulate "$1" -o out.json
  [ "$status" -eq 1 ]
  assert_one_line_error triangulate "$1" "$2"
  cmp out.json before.json  # the existing output is untouched
  [ -z "$(ls -A | grep '^\.')" ]  # and no temporary is left
}

@test "triangulate: malformed JSON" {
  setup_bad
  echo '{"schema": "rf/set/1", ' > bad.json
  expect_rejected bad.json "malformed JSON"
}

@test "triangulate: wrong and missing schema" {
  setup_bad
  jq '.schema = "rf/tri/1"' good.json > bad.json
  expect_rejected bad.json 'schema: is "rf/tri/1"; expected rf/set/1'
  jq 'del(.schema)' good.json > bad2.json
  expect_rejected bad2.json "schema: missing"
}

@test "triangulate: a field of the wrong type is named" {
  setup_bad
  jq '.directions[3].theta_rad = "north"' good.json > bad.json
  expect_rejected bad.json "directions[3].theta_rad"
}

@test "triangulate: missing file" {
  setup_bad
  expect_rejected nothing.json "cannot read"
}

@test "triangulate: direction below the horizon" {
  setup_bad
  jq '.directions[5].theta_rad = 2.0' good.json > bad.json
  expect_rejected bad.json "below the horizon"
}

@test "triangulate: near-duplicate directions name both ids" {
  setup_bad
  jq '.directions += [.directions[7] | .id = 99 | .phi_rad += 1e-9]' good.json > bad.json
  expect_rejected bad.json "ids 7 and 99"
}

@test "triangulate: duplicate ids, fewer than three, one great circle" {
  setup_bad
  jq '.directions[1].id = 0' good.json > bad.json
  expect_rejected bad.json "appears twice"
  jq '.directions |= .[0:2]' good.json > two.json
  expect_rejected two.json "at least 3"
  jq '.directions |= [range(0; 10) as $k | {id: $k, theta_rad: ($k * 0.15), phi_rad: 0}]' good.json > line.json
  expect_rejected line.json "great circle"
}

@test "triangulate: non-finite angle" {
  setup_bad
  sed 's/"theta_rad": [0-9.e-]*/"theta_rad": 1e999/' good.json > bad.json
  expect_rejected bad.json "malformed JSON"
}
