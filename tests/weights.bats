#!/usr/bin/env bats
# weights from the outside: conservation of light, lambda at vertices, directional lights, every bad input.
bats_require_minimum_version 1.5.0
load helpers

setup() {
  cd "$BATS_TEST_TMPDIR"
  fixed-pattern -n 128 -o set.json
  triangulate set.json -o tri.json
}

@test "weights: no arguments prints usage and exits 2; --help exits 0" {
  run --separate-stderr weights
  [ "$status" -eq 2 ]
  run weights --help
  [ "$status" -eq 0 ]
  [[ "$output" == *"--projection"* ]]
}

@test "weights: a real map: sum of k equals the light above the horizon; what is below is reported" {
  run --separate-stderr weights tri.json --map "$MAP" -o w.json
  [ "$status" -eq 0 ]
  [[ "$stderr" == *"% of the light comes from below the horizon and is dropped"* ]]
  for c in 0 1 2; do
    close "$(jq ".totals.sum_k[$c]" w.json)" "$(jq ".totals.upper[$c]" w.json)" 1e-12
    close "$(jq "[.weights[].k[$c]] | add" w.json)" "$(jq ".totals.upper[$c]" w.json)" 1e-12
  done
  jq -e 'all(.weights[].k[]; . >= 0)' w.json
  close "$(jq .totals.solid_angle_upper_sr w.json)" 6.283185307179586 1e-12
  jq -e '.totals.dropped_fraction[0] > 0.1 and .totals.dropped_fraction[0] < 0.3' w.json
}

@test "weights: a constant map gives 2 pi in total, rotated or not" {
  make-test-exr const.exr 256 128 const 1 1 1
  weights tri.json --map const.exr --scheme planar -o w.json
  close "$(jq '[.weights[].k[0]] | add' w.json)" 6.283185307179586 1e-12
  # rotating a constant map changes nothing
  weights tri.json --map const.exr --scheme planar --rotate-deg 33 -o r.json
  close "$(jq '[.weights[].k[0]] | add' r.json)" 6.283185307179586 1e-12
}

@test "weights: --at gives lambda 1 at every direction of the set itself" {
  weights tri.json --at set.json -o l.json
  [ "$(jq '.queries | length' l.json)" -eq 128 ]
  jq -e 'all(.queries[]; .in == "triangle" and (.lambda | add - 1 | fabs) < 1e-12)' l.json
  jq -e 'all(.queries[]; . as $q | [range(0; .ids | length) | select($q.ids[.] == $q.id) | $q.lambda[.]] | .[0] > 1 - 1e-12)' l.json
}

@test "weights: --at-deg on the horizon interpolates along the boundary arc" {
  weights tri.json --at-deg 90,123 -o l.json
  jq -e '.queries[0].in == "arc" and (.queries[0].ids | length) == 2 and ((.queries[0].lambda | add) - 1 | fabs) < 1e-12' l.json
}

@test "weights: a directional light on a direction lands on it alone" {
  jq '{schema: "rf/lights/1", lights: [{theta_rad: .directions[10].theta_rad, phi_rad: .directions[10].phi_rad, rgb: [1, 2, 3]}]}' set.json > lights.json
  weights tri.json --lights lights.json -o w.json
  id=$(jq '.directions[10].id' set.json)
  close "$(jq ".weights[] | select(.id == $id) | .k[2]" w.json)" 3 1e-12
  close "$(jq '[.weights[].k[2]] | add' w.json)" 3 1e-12
}

expect_rejected() {  # file pattern args...
  local file=$1 pattern=$2
  shift 2
  echo '{"old": true}' > out.json
  run --separate-stderr weights tri.json "$@" -o out.json
  [ "$status" -eq 1 ]
  assert_one_line_error weights "$file" "$pattern"
  [ "$(cat out.json)" = '{"old": true}' ]
}

@test "weights: not an EXR, truncated EXR, missing map" {
  echo "hello" > fake.exr
  expect_rejected fake.exr "not an OpenEXR file" --map fake.exr
  head -c 2000 "$MAP" > cut.exr
  expect_rejected cut.exr "cannot read OpenEXR" --map cut.exr
  expect_rejected none.exr "no such file" --map none.exr
}

@test "weights: NaN and Inf texels are named" {
  make-test-exr nan.exr 64 32 nan
  expect_rejected nan.exr "pixel (32, 10): is NaN in channel R" --map nan.exr
  make-test-exr inf.exr 64 32 inf
  expect_rejected inf.exr "is infinite" --map inf.exr
}

@test "weights: an angular map of the wrong shape" {
  make-test-exr wide.exr 64 32 const 1 1 1
  expect_rejected wide.exr "must be square" --map wide.exr --projection angular
}

@test "weights: a non-unit light direction and a malformed lights file" {
  echo '{"schema": "rf/lights/1", "lights": [{"dir": [1, 1, 1], "rgb": [1, 1, 1]}]}' > l.json
  expect_rejected l.json "lights[0].dir: is not a unit vector" --lights l.json
  echo '{"schema": "rf/lights/1", "lights": [' > m.json
  expect_rejected m.json "malformed JSON" --lights m.json
}

@test "weights: a triangulation with a wrong schema" {
  jq '.schema = "rf/set/1"' tri.json > bad.json
  echo '{"old": true}' > out.json
  run --separate-stderr weights bad.json --map "$MAP" -o out.json
  [ "$status" -eq 1 ]
  assert_one_line_error weights bad.json "expected rf/tri/1"
}
