# Sourced by the benchmarks. plateau_stop P K ERRORS...: where refine-next's plateau rule (--plateau P --patience K)
# would have stopped a session run with it off, from the estimates its iterations' errors.json record (in order):
# the number of directions of the iteration that stops, or "none".
plateau_stop() {
  local p=$1 k=$2
  shift 2
  jq -n -r --argjson p "$p" --argjson k "$k" '[inputs | [(.directions | length), .estimated_relative_error]]
    | . as $e | reduce range(1; length) as $j ({c: 0, stop: null};
        if .stop then . else (if ($e[$j - 1][1] - $e[$j][1]) / $e[$j - 1][1] < $p then .c + 1 else 0 end) as $c
        | {c: $c, stop: (if $c >= $k then $e[$j][0] else null end)} end) | "\(.stop // "none")"' "$@"
}
# The plateau rule's defaults, as adaptive.mk sets them: "PLATEAU PATIENCE".
plateau_defaults() {
  echo "$(awk '$1 == "PLATEAU" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk") $(awk '$1 == "PATIENCE" && $2 == "?=" { print $3 }' "$ROOT/pipelines/adaptive.mk")"
}
