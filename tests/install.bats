#!/usr/bin/env bats
# make install: the tools, their man pages and their data under PREFIX (DESTDIR honoured), and an installed toolkit
# that works with no source tree: a tool finds its schemas, a pipeline its tools, view-export its page.
bats_require_minimum_version 1.5.0
load helpers

@test "make install DESTDIR PREFIX: tools, man pages and data; the installed pipelines run with the installed tools alone" {
  D=$BATS_TEST_TMPDIR/root
  make -C "$ROOT" --no-print-directory -s install DESTDIR="$D" PREFIX=/opt/rf >/dev/null
  for t in "$ROOT"/tools/*/; do
    t=$(basename "$t")
    [ -x "$D/opt/rf/bin/$t" ]
    grep -q "^\.TH ${t^^} \"1\"" "$D/opt/rf/share/man/man1/$t.1"   # help2man, from the tool's own --help
  done
  grep -q '^\.TH RF 7' "$D/opt/rf/share/man/man7/rf.7"
  [ "$(readlink "$D/opt/rf/share/rf/bin")" = ../../bin ]
  # outside the source tree, with only the installed tools on the PATH and no schema folder given
  mkdir elsewhere && cd elsewhere
  run env -u RF_SCHEMA_DIR PATH="$D/opt/rf/bin:/usr/bin:/bin" bash -c '
    fixed-pattern -n 20 -o s.json && triangulate s.json -o t.json &&
    make -s -f '"$D"'/opt/rf/share/rf/pipelines/fixed.mk SESSION=s N=20 WIDTH=12 HEIGHT=12 REF_N=30 summary &&
    make -s -f '"$D"'/opt/rf/share/rf/pipelines/view.mk SESSION=s REFERENCE=0 export && weights --version'
  [ "$status" -eq 0 ] || { echo "$output"; return 1; }
  [[ "$output" == *"error      against 30 reference directions"* ]]
  [ -s s/view/index.html ] && [ -s s/view/view.json ]
  # the version: the release and the commit, in --version and in the producer records
  v=$(jq -r .producer.version s/iter/000/tri.json)
  [[ "$v" == 0.1.0* ]]
  [[ "$output" == *"weights (rf toolkit) $v"* ]]
  jq -e '.producer.tool == "triangulate"' s/iter/000/tri.json
  # the session's tools were the installed ones
  jq -e --arg b "$D/opt/rf/share/rf/bin" '.command | test($b)' s/log/iter/000/tri.json.json
}
