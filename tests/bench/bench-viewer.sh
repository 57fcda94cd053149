#!/usr/bin/env bash
# make bench-viewer: the live viewer in headless Chromium (software WebGL, no GPU) on the demo's session: time per
# frame (the page's own weights and the GPU's weighted sum) beside the tools doing the same from disk (weights +
# relight), and the error of the page's picture against relight + to-png for the same light (8-bit codes).
# Headless Chromium's virtual time stops the page's clocks, so a frame's time is measured from outside:
# (run of 1 + N frames - run of 1 frame) / N.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
B=$ROOT/bin
W=${BENCH_WORK:-$ROOT/build/bench/work}
S=$W/viewer-session
N=100
mkdir -p "$W"
[ -s "$S/report/index.html" ] || make --no-print-directory -s -f "$ROOT/pipelines/demo.mk" SESSION="$S" summary >/dev/null 2>&1
make --no-print-directory -s -f "$ROOT/pipelines/view.mk" SESSION="$S" export >/dev/null
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$S/view" >/dev/null 2>&1 &
server=$!
trap 'kill $server' EXIT
for _ in $(seq 50); do (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && break; sleep 0.1; done
chrome() {
  timeout 300 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --user-data-dir="$(mktemp -d -p "$W")" --virtual-time-budget=600000 "$@" 2>/dev/null
}
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
url="http://127.0.0.1:$port/index.html"
printf "%-19s %6s %-15s %11s %11s %7s %10s\n" field images light "page ms" "tools ms" ratio "max diff"
for field in adaptive fixed reference; do
  case $field in
    adaptive) tri=$S/adaptive/iter/008/tri.json; images=$S/adaptive/images ;;
    fixed) tri=$S/fixed/iter/000/tri.json; images=$S/fixed/images ;;
    reference) tri=$S/view/ref-tri.json; images=$S/adaptive/ref/images ;;
  esac
  n=$(jq '.vertices | length' "$tri")
  for light in "point 40,30" "map studio"; do
    set -- $light
    if [ "$1" = point ]; then
      q="mode=point&theta=40&phi=30"
      t_tools=$(wall bash -c "'$B/relight' '$tri' --images '$images' --sequence-deg 40,30,30,1 --out-dir '$W' -q")
      relit=$W/frame_0000.exr
    else
      q="mode=map&map=studio"
      t_tools=$(wall bash -c "'$B/weights' '$tri' --map '$S/view/data/map-1.exr' -o '$W/vw.json' 2>/dev/null && '$B/relight' '$W/vw.json' --images '$images' -q -o '$W/vw.exr'")
      relit=$W/vw.exr
    fi
    t1=$(wall chrome --dump-dom "$url?field=$field&$q&bench=1")
    tn=$(wall chrome --dump-dom "$url?field=$field&$q&bench=$((N + 1))")
    stops=$("$B/to-png" "$relit" --auto 99 -o "$W/relit.png")
    chrome --window-size=400,300 --screenshot="$W/page.png" "$url?field=$field&$q&scale=1&exposure=$stops" >/dev/null
    d=$("$ROOT/build/png-diff" "$W/page.png" "$W/relit.png" 1 0 0 | jq .max)
    page_ms=$(echo "($tn - $t1) * 1000 / $N" | bc -l)
    tools_ms=$(echo "$t_tools * 1000" | bc -l)
    printf "%-19s %6d %-15s %11.1f %11.1f %7.2f %10s\n" "$field" "$n" "$light" "$page_ms" "$tools_ms" \
      "$(echo "$page_ms / $tools_ms" | bc -l)" "$d codes"
  done
done
echo "page ms: one frame in the browser (software WebGL); tools ms: weights + relight as processes, reading the EXRs"
