# Fixed-pattern session (paper section 7) on the virtual rig:
#   pattern -> capture -> triangulation -> weights for a target light -> relit image, and the error against a
#   dense reference set captured the same way (section 8.3.1).
#   make -f pipelines/fixed.mk SESSION=dir [N=256] [SCENE=bottle] [KERNEL=narrow] [MAP=file.exr] [REF_N=1000] ...
# Every step is one tool call with a real file as its target, written atomically: a plain re-run resumes.
# Settings, the capture back end and the steps after capture: common.mk.
N ?= 256
MODE ?= hemisphere
SESSION ?= session
SET := $(SESSION)/iter/000/set.json
TRI := $(SESSION)/iter/000/tri.json
CAPTURE := $(SESSION)/iter/000/capture.json
PIPELINE := fixed
SESSION_VARS := N SEED MODE SCENE KERNEL CAMERA RIG_CAMERA FISHEYE_CAMERA FISHEYE_EXPOSURES_MS LENS_RADIUS EXPOSURES_MS MIN_EXPOSURE_MS CAL_N DMX CAL_STEP_DEG CAL_SIZE WIDTH HEIGHT BOX SCHEME REF_N REF_SEED REF_FRACTION
FIRST_SET = $(SET)
FIELD_TRI = $(TRI)
FIELD_CAPTURE = $(CAPTURE)
include $(dir $(lastword $(MAKEFILE_LIST)))common.mk

all: $(RENDER) $(EVAL)

$(FIRST_PATTERN): | $(SESSION_JSON)
	@mkdir -p $(@D)
	$(step) $(BIN)/fixed-pattern -n $(N) --seed $(SEED) --mode $(MODE) --kernel $(KERNEL) -o $(call in_session,$@)

$(CAPTURE): $(SET) $(CAPTURE_NEEDS)
	@mkdir -p $(SESSION)/images
	$(step) $(call capture,$(call in_session,$<),images,$(call in_session,$@))

$(TRI): $(SET)
	$(step) $(BIN)/triangulate $(call in_session,$<) -o $(call in_session,$@)

summary: all
	@jq -r '.pattern as $$p | "pattern    \(.directions | length) directions (\($$p.mode) mode" + (if $$p.charges then ", \($$p.charges) charges, seed \($$p.seed)" else "" end) + "): nearest neighbour min \($$p.min_nn_rad * 57.29577951308232 * 1000 | round / 1000)°, mean \($$p.mean_nn_rad * 57.29577951308232 * 1000 | round / 1000)°" + (if $$p.energy then ", Coulomb energy \($$p.energy * 1000 | round / 1000)" else "" end)' $(SET)
	@jq -r '"capture    \(.images | length) images of \(.camera) with the \(.kernel) kernel, \(.width)x\(.height)"' $(CAPTURE)
	@jq -r '.stats | "triangles  \(.triangles) triangles, \(.boundary) boundary directions, covering \(.covered_sr * 10000 | round / 10000) of 6.2832 sr, largest circumradius \(.max_circumradius_rad * 57.29577951308232 * 100 | round / 100)°"' $(TRI)
	@jq -r '"weights    \(.light.file | split("/") | last) (\(.light.width)x\(.light.height) \(.light.projection), \(.scheme)): sum of k = \(.totals.sum_k | map(. * 10000 | round / 10000)), light from below the horizon dropped: \(.totals.dropped_fraction | map(. * 1000 | round / 10) | tostring)%"' $(WEIGHTS)
	@if [ -n "$(REPLAY_SOURCE)" ]; then jq -r '"replay     the pattern moved onto \(.directions | length) directions of the source (each used once): up to \([.directions[].requested_angle_rad] | max * 57.29577951308232 * 100 | round / 100)°, median \([.directions[].requested_angle_rad] | sort | .[length / 2 | floor] * 57.29577951308232 * 100 | round / 100)°"' $(SET); fi
	$(scheme_summary)
	@jq -r '"error      $(EVAL_WHAT): total SSE \(.total_sse * 1000 | round / 1000), relative \(if .relative_sse == null then "undefined (the references are all black)" else .relative_sse * 1e5 | round / 1e5 end), worst direction \(.max_sse * 1000 | round / 1000)"' $(EVAL)
	@echo "files      $(SET)"
	@echo "           $(CAPTURE) (images in $(SESSION)/images/)"
	@echo "           $(TRI)"
	@echo "           $(WEIGHTS)"
	@echo "           $(RENDER)"
	@echo "           $(EVAL)"

clean:
	rm -rf $(SESSION)

.PHONY: all summary clean
