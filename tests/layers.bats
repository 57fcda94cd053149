#!/usr/bin/env bats
# The library's rooms and their order (the Makefile's LAYERS): no room includes one above it or beside it, and every
# room of lib/ has its place in the order.
bats_require_minimum_version 1.5.0
load helpers

@test "lib: every #include goes to the same room or one below it (LAYERS), tests aside" {
  layers=$(make -s -C "$ROOT" --no-print-directory print-layers)
  declare -A level
  k=0
  for group in $layers; do
    for r in ${group//|/ }; do level[$r]=$k; done
    k=$((k + 1))
  done
  bad=()
  for dir in "$ROOT"/lib/*/; do
    room=$(basename "$dir")
    [ -n "${level[$room]:-}" ] || { bad+=("lib/$room is not in LAYERS"); continue; }
    for f in "$dir"*.hpp "$dir"*.cpp; do
      case "$f" in *_test.cpp) continue ;; esac
      for inc in $(grep -o '^#include "[a-z_]*/' "$f" | sed 's/#include "//; s/\///' | sort -u); do
        [ "$inc" = "$room" ] && continue
        [ -n "${level[$inc]:-}" ] || { bad+=("${f#"$ROOT"/}: includes $inc/, not a room of LAYERS"); continue; }
        [ "${level[$inc]}" -lt "${level[$room]}" ] || bad+=("${f#"$ROOT"/}: $room includes $inc/, which is not below it")
      done
    done
  done
  printf '%s\n' "${bad[@]}"
  [ "${#bad[@]}" -eq 0 ]
}

@test "lib: the check finds an include that goes up" {
  # the same test on a copy with one upward include: it must fail, naming the file
  cp -r "$ROOT/lib" "$ROOT/Makefile" "$BATS_TEST_TMPDIR/"
  mkdir -p "$BATS_TEST_TMPDIR/tests" && cp "$ROOT/tests/layers.bats" "$ROOT/tests/helpers.bash" "$BATS_TEST_TMPDIR/tests/"
  sed -i '1a #include "capture/shoot.hpp"' "$BATS_TEST_TMPDIR/lib/device/dmx.cpp"
  run bats -f "every #include" "$BATS_TEST_TMPDIR/tests/layers.bats"
  [ "$status" -ne 0 ]
  [[ "$output" == *"lib/device/dmx.cpp: device includes capture/, which is not below it"* ]]
}
