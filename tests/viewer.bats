#!/usr/bin/env bats
# The live viewer (view-export + its WebGL page) in headless Chromium: the weights the page computes are the
# weights tool's, and a screenshot of the page is relight's output for the same light, tone-mapped like to-png.
bats_require_minimum_version 1.5.0
load helpers

chrome() {
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d -p "$BATS_FILE_TMPDIR")" --virtual-time-budget=20000 "$@" 2>/dev/null
}
# the page's status line (JSON) for a query string
status_of() { chrome --dump-dom "http://127.0.0.1:$(cat "$BATS_FILE_TMPDIR/port")/index.html?$1" | grep -o '<pre id="status"[^>]*>.*</pre>' | sed 's/<[^>]*>//g'; }
dom_of() { chrome --dump-dom "http://127.0.0.1:$(cat "$BATS_FILE_TMPDIR/port")/index.html?$1"; }
shot() { chrome --window-size=400,300 --screenshot="$2" "http://127.0.0.1:$(cat "$BATS_FILE_TMPDIR/port")/index.html?$1&scale=1" >/dev/null; }

setup_file() {
  cd "$BATS_FILE_TMPDIR"
  make -s -f "$ROOT/pipelines/two-level.mk" SESSION=s/adaptive N0=40 ITERATIONS=2 M=6 TOLERANCE=0 WIDTH=24 HEIGHT=24 \
    REF_N=60 two-level >/dev/null 2>&1
  make -s -f "$ROOT/pipelines/view.mk" SESSION=s MAPS="$ROOT/tests/data/envmaps/sunset.exr" REFERENCE=0 export >/dev/null 2>&1
  if command -v chromium >/dev/null; then
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])' > port
    python3 -m http.server "$(cat port)" --bind 127.0.0.1 --directory s/view >/dev/null 2>&1 &
    echo $! > server.pid
    for _ in $(seq 50); do (exec 3<>"/dev/tcp/127.0.0.1/$(cat port)") 2>/dev/null && break; sleep 0.1; done
  fi
}

teardown_file() { [ -f "$BATS_FILE_TMPDIR/server.pid" ] && kill "$(cat "$BATS_FILE_TMPDIR/server.pid")" || true; }

setup() {
  cd "$BATS_FILE_TMPDIR"
  command -v chromium >/dev/null || skip "chromium is not installed (scripts/install-deps installs it)"
}

@test "view-export: the folder holds the page, the manifest and the raw images, sized as stated" {
  jq -e '.schema == "rf/view/1" and .width == 24 and .height == 24 and (.fields | map(.name)) == ["adaptive", "adaptive-two-level"]' s/view/view.json
  n=$(jq '.fields[0].ids | length' s/view/view.json)
  [ "$n" -eq 52 ]
  [ "$(stat -c %s s/view/data/field-0.f32)" -eq $((n * 24 * 24 * 3 * 4)) ]
  jq -e '.maps[0] | .name == "sunset" and .width == 128 and .height == 64' s/view/view.json
  [ -s s/view/index.html ] && [ -s s/view/viewer.js ]
}

@test "viewer: a point light: the page's lambda is the weights tool's, and the screenshot is relight's" {
  st=$(status_of "theta=52&phi=110")
  jq -e '.ready and .terms == 3' <<<"$st"
  weights s/adaptive/iter/002/tri.json --at-deg 52,110 -o l.json
  # same formula, same order of operations in double precision: equal to 1e-12
  for i in 0 1 2; do
    id=$(jq ".queries[0].ids[$i]" l.json)
    close "$(jq ".k[\"$id\"][0]" <<<"$st")" "$(jq ".queries[0].lambda[$i]" l.json)" 1e-12
  done
  shot "theta=52&phi=110&exposure=1" page.png
  relight s/adaptive/iter/002/tri.json --images s/adaptive/images --sequence-deg 52,110,110,1 --out-dir . -q
  to-png frame_0000.exr --exposure 1 -o relit.png
  # the GPU sums in float32 (relight in double) and rounds to 8 bits itself: at most 1 code apart
  d=$(png-diff page.png relit.png 1 0 0)
  echo "point light: $d" >&3
  jq -e '.max <= 1 and .mean < 0.05' <<<"$d"
  # and the light matters: another direction gives another picture
  shot "theta=20&phi=300&exposure=1" other.png
  jq -e '.max > 20' <<<"$(png-diff other.png relit.png 1 0 0)"
}

@test "viewer: it opens at the report's exposure (to-png --auto 99.5 of relight's picture), says what is on screen, hides its state" {
  dom=$(dom_of "theta=52&phi=110")
  st=$(grep -o '<pre id="status"[^>]*>.*</pre>' <<<"$dom" | sed 's/<[^>]*>//g')
  jq -e '.ready and .auto == true' <<<"$st"
  relight s/adaptive/iter/002/tri.json --images s/adaptive/images --sequence-deg 52,110,110,1 --out-dir . -q
  auto=$(to-png frame_0000.exr --auto 99.5 -o auto.png)
  # the same sum in double rounded to float32, the same percentile; to-png prints 6 significant digits
  close "$(jq .exposure <<<"$st")" "$auto" 1e-5
  # the state is there for tests but out of sight; the caption says what is shown
  [[ "$dom" == *'<pre id="status" hidden="">'* ]]
  [[ "$dom" == *"The adaptive field ($(jq '.directions | length' s/adaptive/iter/002/set.json) images) lit by a point light at θ 52.0°, φ 110.0°; exposure "*" stops (auto: the 99.5th percentile at white)"* ]]
  # ?debug shows it; a given exposure is kept as given
  [[ "$(dom_of "theta=52&phi=110&exposure=1.5&debug")" == *'<pre id="status">'* ]]
  jq -e '.exposure == 1.5 and .auto == false' <<<"$(status_of "theta=52&phi=110&exposure=1.5")"
}

@test "viewer: an environment map turned 75 degrees: the page's k is the weights tool's, the picture relight's" {
  st=$(status_of "mode=map&map=sunset&rotate=75")
  jq -e '.ready and .map == "sunset" and .rotate == 75' <<<"$st"
  weights s/adaptive/iter/002/tri.json --map s/view/data/map-0.exr --rotate-deg 75 -o w.json 2>/dev/null
  # every vertex's k: the texels are summed in another order than the tool's blocks, so 1e-9 relative
  jq -e -n --argjson p "$st" --slurpfile w w.json \
    '[$w[0].weights[] | . as $x | range(3) | (($p.k[$x.id | tostring][.] - $x.k[.]) | fabs) / ($x.k[.] + 1e-300)] | max < 1e-9'
  stops=$(to-png "$(relight w.json --images s/adaptive/images -q -o map.exr && echo map.exr)" --auto 99 -o relit.png)
  shot "mode=map&map=sunset&rotate=75&exposure=$stops" page.png
  d=$(png-diff page.png relit.png 1 0 0)
  echo "sunset turned 75 degrees: $d" >&3
  jq -e '.max <= 1 and .mean < 0.05' <<<"$d"
}

@test "viewer: dragging on the sky sets the light: half way up the disc is theta 45, phi 90" {
  # drag=U,V: the page itself sends a pointerdown at (U, V) of the sky disc, in units of its radius from the centre
  st=$(status_of "drag=0,0.5")
  jq -e '.mode == "point" and (.theta - 45 | fabs) < 1e-9 and (.phi - 90 | fabs) < 1e-9 and .terms >= 2' <<<"$st"
  st=$(status_of "drag=-0.7071067811865476,-0.7071067811865476")
  jq -e '(.theta - 90 | fabs) < 1e-9 and (.phi - 225 | fabs) < 1e-9' <<<"$st"
}

@test "viewer: switching kernels shows the two-level field: relight's output with its images" {
  weights s/adaptive/iter/002/tri.json --map s/view/data/map-0.exr -o w.json 2>/dev/null
  relight w.json --images s/adaptive/two-level/images -q -o two.exr
  relight w.json --images s/adaptive/images -q -o narrow.exr
  stops=$(to-png two.exr --auto 99 -o two.png)
  to-png narrow.exr --exposure "$stops" -o narrow.png
  shot "field=adaptive-two-level&mode=map&map=sunset&exposure=$stops" page.png
  jq -e '.max <= 1' <<<"$(png-diff page.png two.png 1 0 0)"
  jq -e '.max > 1' <<<"$(png-diff page.png narrow.png 1 0 0)"
}

@test "view-export: bad input is one line naming what is wrong, and no manifest is written" {
  run --separate-stderr view-export --field nonsense --out-dir bad
  [ "$status" -eq 2 ]
  [[ "$stderr" == 'view-export: --field: "nonsense" is not NAME=TRI[:IMAGES] (see view-export --help)' ]]
  run --separate-stderr view-export --field a=s/adaptive/iter/002/tri.json:nowhere --out-dir bad
  [ "$status" -eq 1 ]
  assert_one_line_error view-export nowhere/0.exr "no such file"
  make-test-exr sq.exr 64 64 const 1 1 1
  run --separate-stderr view-export --field a=s/adaptive/iter/002/tri.json:s/adaptive/images --map sq.exr --out-dir bad
  [ "$status" -eq 1 ]
  assert_one_line_error view-export sq.exr "not a latlong map"
  [ ! -e bad/view.json ]
  run --separate-stderr view-export
  [ "$status" -eq 2 ]
}
