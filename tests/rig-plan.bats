#!/usr/bin/env bats
# rig-plan: the capture order that shortens the heads' travel, and the rig time as given and ordered.
bats_require_minimum_version 1.5.0
load helpers

setup_file() {
  cd "$BATS_FILE_TMPDIR"
  make -s -f "$ROOT/pipelines/calibrate.mk" SESSION=. STEP_DEG=15 PAN_DEG=0,345 TILT_DEG=135,255 SIZE=128 >/dev/null 2>&1
  cp -r "$ROOT/tests/data/fixtures" "$ROOT/tests/data/rig.json" .
}
setup() { cd "$BATS_FILE_TMPDIR"; }

@test "rig-plan: no arguments print usage and exit 2; --help exits 0" {
  run --separate-stderr rig-plan
  [ "$status" -eq 2 ]
  run rig-plan --help
  [ "$status" -eq 0 ]
}

@test "rig-plan: every direction once, ordered travel no longer than as given, the times add up" {
  fixed-pattern -n 120 -o set.json
  rig-plan set.json --exposures-ms 20,80,200,1000 --download-s 4 -o plan.json
  [ "$(jq '[.shots[].id] | sort' plan.json)" = "$(jq '[.directions[].id] | sort' set.json)" ]
  jq -e '.ordered.move_s <= .as_given.move_s and .ordered.move_s < 0.6 * .as_given.move_s' plan.json
  close "$(jq .ordered.exposure_s plan.json)" "$(jq -n '120 * 1.3')" 1e-9
  close "$(jq .ordered.download_s plan.json)" 480 1e-12
  close "$(jq .ordered.total_s plan.json)" "$(jq '.ordered | .move_s + .exposure_s + .download_s' plan.json)" 1e-12
  close "$(jq '[.shots[].move_s] | add' plan.json)" "$(jq .ordered.move_s plan.json)" 1e-9
  jq -e '[.shots[].move_s] | all(. >= 0.3 - 1e-12)' plan.json   # every shot waits at least the settle
  echo "120 directions: moves $(jq .as_given.move_s plan.json) s as given, $(jq .ordered.move_s plan.json) s ordered" >&3
}

@test "rig-plan: an adaptive set iteration by iteration, or one iteration's new directions" {
  fixed-pattern -n 120 -o set.json
  jq '.directions |= (to_entries | map(.value + {iteration: (if .key < 40 then 0 elif .key < 60 then 1 else 2 end)}))
      | .iteration = 2' set.json > adaptive.json
  rig-plan adaptive.json --by-iteration -o by.json
  jq -e '.groups == 3 and (.shots | length) == 120' by.json
  jq -e '[.shots[].iteration] == ([.shots[].iteration] | sort)' by.json   # each iteration after the one before
  rig-plan adaptive.json --iteration 1 -o one.json
  jq -e '(.shots | length) == 20 and all(.shots[].iteration; . == 1)' one.json
  run --separate-stderr rig-plan adaptive.json --iteration 7 -o x.json
  [ "$status" -eq 1 ]
  assert_one_line_error rig-plan adaptive.json "has none of iteration 7"
}
