# Sourced by capture-hdr and capture-rig: the merge of one bracket, and the one line that says which images are
# clipped (a highlight saturated in every frame: its value is only a lower bound).
clipped=() merged=0

# merge_bracket ID BIN BRACKET RESPONSE OUT [SCALE]: hdr-merge; its message goes to stderr only if it fails
merge_bracket() {
  local msg
  if ! msg=$("$2/hdr-merge" "$3" --response "$4" ${6:+--scale "$6"} -o "$5" 2>&1 >/dev/null); then
    printf '%s\n' "$msg" >&2
    return 1
  fi
  merged=$((merged + 1))
  if [[ $msg =~ :\ [1-9][0-9]*\ pixels\ saturated ]]; then clipped+=("$1"); fi
}

# report_clipped TOOL: one line on stderr when some image merged in this run is clipped
report_clipped() {
  [ ${#clipped[@]} -eq 0 ] && return 0
  local ids="${clipped[*]:0:10}"
  [ ${#clipped[@]} -gt 10 ] && ids="$ids ..."
  echo "$1: ${#clipped[@]} of $merged images have pixels saturated in every frame (ids $ids): their highlights are" \
    "clipped; allow shorter exposures (MIN_EXPOSURE_MS) or stop the lens down" >&2
}
