#!/usr/bin/env bats
# fixed-pattern from the outside: usage, output checked by triangulate and by known Thomson minima.
bats_require_minimum_version 1.5.0
load helpers

@test "fixed-pattern: no arguments prints usage and exits 2" {
  run --separate-stderr fixed-pattern
  [ "$status" -eq 2 ]
  [[ "$stderr" == *"Usage: fixed-pattern"* ]]
}

@test "fixed-pattern: --help and --version exit 0 on stdout" {
  run fixed-pattern --help
  [ "$status" -eq 0 ]
  [[ "$output" == *"--mode"* ]]
  run fixed-pattern --version
  [ "$status" -eq 0 ]
  [[ "$output" == "fixed-pattern (rf toolkit) "* ]]
}

@test "fixed-pattern: exactly N above the horizon, stats agree with the triangulation" {
  fixed-pattern -n 100 -o set.json
  [ "$(jq '.directions | length' set.json)" -eq 100 ]
  [ "$(jq '[.directions[].id] | unique | length' set.json)" -eq 100 ]
  jq -e 'all(.directions[]; .theta_rad < 1.5707963267948966)' set.json
  jq -e '.pattern.charges == 200 and .pattern.min_nn_rad <= .pattern.mean_nn_rad' set.json
  # The nearest neighbour of a direction is always a Delaunay neighbour: the shortest edge is the minimum.
  triangulate set.json -o tri.json
  close "$(jq .stats.min_edge_rad tri.json)" "$(jq .pattern.min_nn_rad set.json)" 1e-12
}

@test "fixed-pattern: the paper's sphere mode reaches the Thomson minimum for 100 charges" {
  fixed-pattern -n 50 --mode sphere --charges 100 -o set.json
  # Best known minimum (Wales' Cambridge Cluster Database) 4448.350634331; 1e-4 relative.
  close "$(jq .pattern.energy set.json)" 4448.350634331 1e-4
  n=$(jq '.directions | length' set.json)
  [ "$n" -gt 35 ] && [ "$n" -lt 65 ]  # about half of the charges are above the horizon
}

@test "fixed-pattern: spiral mode, N at once for dense references: even, above the horizon, stats true" {
  fixed-pattern -n 2000 --mode spiral -o set.json
  [ "$(jq '.directions | length' set.json)" -eq 2000 ]
  jq -e 'all(.directions[]; .theta_rad < 1.5707963267948966) and (.pattern | has("charges") | not)' set.json
  triangulate set.json -o tri.json
  close "$(jq .stats.min_edge_rad tri.json)" "$(jq .pattern.min_nn_rad set.json)" 1e-12
  # equal-area rings: the mean nearest neighbour within 10% of the Thomson pattern's for the same N (measured: 6% closer)
  fixed-pattern -n 2000 --max-iterations 300 -o thomson.json
  jq -en --argjson s "$(jq .pattern.mean_nn_rad set.json)" --argjson t "$(jq .pattern.mean_nn_rad thomson.json)" \
    '$s / $t > 0.9 and $s / $t < 1.05'
  # and no two directions much closer than the Thomson pattern's closest pair (the spiral has no clumps)
  jq -en --argjson s "$(jq .pattern.min_nn_rad set.json)" --argjson t "$(jq .pattern.min_nn_rad thomson.json)" '$s / $t > 0.8'
}

@test "fixed-pattern --horizon-ring: after the N, the ring even charges of that many put half a row above the horizon" {
  fixed-pattern -n 64 --horizon-ring 1024 --ring-multiple 16 -o set.json
  # 1024 even directions: spacing 4.82 degrees, the ring at sqrt(3)/4 of it (z 0.0364; the charges': 0.037), 75 fit,
  # rounded up to 80
  jq -e '.pattern.horizon_ring | .for == 1024 and .count == 80 and (.z - 0.03644 | fabs) < 1e-4' set.json
  jq -e '(.directions | length) == 144 and ([.directions[].id] == [range(144)]) and .pattern.count == 64' set.json
  jq -e '.pattern.horizon_ring.z as $z | all(.directions[64:][]; ((.theta_rad | cos) - $z | fabs) < 1e-12)' set.json
  # the first 64 are the plain pattern's
  fixed-pattern -n 64 -o plain.json
  jq -e --slurpfile p plain.json '.directions[:64] == $p[0].directions' set.json
  # evenly round: every neighbour pair in azimuth 4.5 degrees apart (360 / 80)
  jq -e '[.directions[64:][].phi_rad] | sort | [range(1; length) as $i | .[$i] - .[$i - 1]] | all(. - 0.0785398 | fabs < 1e-6)' set.json
  triangulate set.json -o tri.json
  run --separate-stderr fixed-pattern -n 64 --horizon-ring -5
  [ "$status" -eq 2 ]
  # a ring for fewer directions than the set has would sit above the set's own lowest row: refused, nothing written
  run --separate-stderr fixed-pattern -n 64 --horizon-ring 32 -o set.json
  [ "$status" -eq 2 ]
  [ "$stderr" = "fixed-pattern: --horizon-ring: is 32, fewer than the 64 directions: give the budget the set grows to (at least N), or 0 (see fixed-pattern --help)" ]
  jq -e '.pattern.horizon_ring.for == 1024' set.json
}

@test "fixed-pattern: byte-identical for a seed, with one thread or two" {
  RF_THREADS=1 fixed-pattern -n 300 --seed 5 > a.json
  RF_THREADS=2 fixed-pattern -n 300 --seed 5 > b.json
  cmp a.json b.json
  fixed-pattern -n 300 --seed 6 > c.json
  ! cmp -s <(jq .directions a.json) <(jq .directions c.json)
}

@test "fixed-pattern: bad count and unwritable output: one line, no file" {
  run --separate-stderr fixed-pattern -n 1 -o set.json
  [ "$status" -eq 2 ]
  [[ "$stderr" == "fixed-pattern: --count: "* ]]
  [ ! -e set.json ]
  run --separate-stderr fixed-pattern -n 10 -o missing/set.json
  [ "$status" -eq 1 ]
  assert_one_line_error fixed-pattern missing/set.json "temporary"
}
