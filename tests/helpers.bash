# Shared set-up for the bats suites: the project's bin/ first on PATH, a fresh folder per test.
ROOT="$(cd "$(dirname "${BATS_TEST_FILENAME}")/.." && pwd)"
export PATH="$ROOT/bin:$ROOT/build:$PATH"
MAP="$ROOT/tests/data/envmaps/studio.exr"

setup() {
  cd "$BATS_TEST_TMPDIR"
}

# The message must be exactly one line on stderr, starting "tool: file: ".
assert_one_line_error() {  # tool file pattern
  local lines
  lines=$(printf '%s\n' "$stderr" | grep -c . || true)
  [ "$lines" -eq 1 ] || { echo "expected one line on stderr, got $lines: $stderr"; return 1; }
  [[ "$stderr" == "$1: $2: "* ]] || { echo "stderr does not start with '$1: $2: ': $stderr"; return 1; }
  [[ "$stderr" == *"$3"* ]] || { echo "stderr lacks '$3': $stderr"; return 1; }
}

# |a - b| <= tol * max(1, |b|)
close() { jq -en --argjson a "$1" --argjson b "$2" --argjson t "$3" '(($a - $b) | fabs) <= $t * ([1, ($b | fabs)] | max)' >/dev/null; }
