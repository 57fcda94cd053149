# Adaptive session (paper section 8): S_0 of N0 even directions, then ITERATIONS rounds of: capture S_j,
# triangulate, refine-next -> S_j+1 (M new directions at the circumcentres of the worst triangles), until a stopping
# rule holds (budget, no refinable triangle, error tolerance, plateau); then relight and evaluate the final field.
#   make -f pipelines/adaptive.mk SESSION=dir [N0=64] [ITERATIONS=60] [M=16] [SCENE=bottle] [KERNEL=narrow] ...
# Each iteration is a set of real files; kill it anywhere and re-run: it resumes, captures nothing twice, and ends
# byte-identical. Capture steps take the rig lock (rig.lock in the session); analysis may run under make -j.
SESSION ?= session
# The schedule, measured by make bench-adaptive: an even start of 64 and 16 per iteration reach 1024 images in 60
# iterations (the paper started from 256; from 64 the error measure has room to place the images: the bottle at 1024
# images, relit in 24 real lights, 0.0011 relative SSE from 64, 0.0014 from 128, 0.0027 from 256; README).
N0 ?= 64
ITERATIONS ?= 60
M ?= 16
MIN_RADIUS_DEG ?= 2
# RING: the start set also has the ring even charges of RING directions put half a row above the horizon (the
# session's budget; fixed-pattern --horizon-ring, its count a multiple of M), 0: none
RING ?= 0
TOLERANCE ?= 0.005
BUDGET ?= 0
# stop when the field's estimated relative error (refine-next's, from its own images) fell by less than 0.5% in each
# of 5 iterations in a row: measured on bench-adaptive's 9 sessions (TOLERANCE=0), the board stops at 560-640 images
# with 1.03-1.06x the error it has at 1024, the bottle and the figure, still improving, never before 1024; with
# LIGHT_AWARE=1 the estimate is weighted by the target light, and on bench-light-aware's 27 sessions 14 stop, at 288-1008
# images with at most 1.13x the relit error they have at 1024 (docs/results.md).
PLATEAU ?= 0.005
PATIENCE ?= 5
# how refine-next ranks the triangles: loo-area2 | loo-fit (fitted to what the session's insertions found) | loo-area | loo (leave-one-out) | projection (Eq. 7)
ERROR_MEASURE ?= loo-area2
# LIGHT_AWARE=1: refine for the target light (MAP turned by ROTATE_DEG): loo-area2 with the light's energy over each
# triangle in place of its solid angle (refine-next --light). REFINE_MAPS: the maps to refine for when there are
# several (default MAP), copied into the session, each turned by each of REFINE_ROTATE_DEG (default ROTATE_DEG):
#   LIGHT_AWARE=1 REFINE_MAPS="a.exr b.exr" REFINE_ROTATE_DEG="0 90 180 270"   eight lights, each counting alike
LIGHT_AWARE ?= 0
# EXPLORE: of the M, this many go first to the largest triangles, whatever their error (refine-next --explore):
# leave-one-out is measured at the corners and cannot see what lies inside a large triangle. auto (the default): M/4
# at first, then one more or one fewer each iteration (1 to M/2) as the previous iteration's explored insertions found
# more or less than its ranked ones; measured by bench-adaptive (docs/results.md). Light-aware sessions were measured
# without it. A session goes on with the EXPLORE it began with (read from its session.json; one started before the
# option existed names none, and goes on without it).
# recorded(name): the value session.json records for a setting ("" when the session or the setting is not there);
# session.json is read once, each space inside a value kept as %20 while Make splits the words
session_recorded := $(if $(wildcard $(SESSION)/session.json),$(shell jq -r '.parameters | to_entries[] | "\(.key)=\(.value | gsub(" "; "%20"))"' $(SESSION)/session.json))
recorded = $(subst %20, ,$(patsubst $(1)=%,%,$(filter $(1)=%,$(session_recorded))))
EXPLORE ?= $(if $(filter 1,$(LIGHT_AWARE)),0,$(if $(wildcard $(SESSION)/session.json),$(or $(call recorded,EXPLORE),0),auto))
# The lights a LIGHT_AWARE=1 session refines for: REFINE_MAPS (their copies in the session, maps/NAME.exr) turned by
# REFINE_ROTATE_DEG when it starts, then the ones session.json records, so that the session goes on refining for them
# while MAP and ROTATE_DEG relight it elsewhere (refining the rest of a session for other lights is refused, as any
# other change of a setting); "" without LIGHT_AWARE. A REFINE_MAP given as an absolute path is used as given.
# (REFINE_MAPS given on a later run is a setting like the others: other maps than the session's are refused)
REFINE_MAPS ?= $(MAP)
refine_copies = $(foreach m,$(REFINE_MAPS),maps/$(basename $(notdir $(m))).exr)
REFINE_MAP ?= $(if $(filter 1,$(LIGHT_AWARE)),$(if $(filter command line environment,$(origin REFINE_MAPS)),$(refine_copies),$(or $(call recorded,REFINE_MAP),$(refine_copies))))
REFINE_ROTATE_DEG ?= $(if $(filter 1,$(LIGHT_AWARE)),$(or $(call recorded,REFINE_ROTATE_DEG),$(ROTATE_DEG)))
refine_light = $(if $(filter 1,$(LIGHT_AWARE)),--light $(REFINE_MAP) --light-rotate-deg $(REFINE_ROTATE_DEG))
# the refinement's maps must be there (copied in by the run that started the session); order-only, so that a newer
# source map does not redo the iterations
refine_light_file = $(if $(filter 1,$(LIGHT_AWARE)),| $(foreach m,$(REFINE_MAP),$(if $(filter /%,$(m)),$(m),$(SESSION)/$(m))))
# ERROR_MEASURE=loo-fit: each iteration after the first reads the previous one's errors.json (the model's rows)
refine_history = $(if $(filter loo-fit,$(ERROR_MEASURE)),$(if $(filter -01,$(1)),,$(2)iter/$(1)/errors.json))
# Iteration numbers and their three-digit names from two shells for the whole session, not one per iteration (a
# finished session's make answers at once): NAMES is -01 000 001 ... so that word k of NAMES, CUR and NEXT is the
# name of iteration k - 2, k - 1 and k.
ITERS := $(shell seq 0 $(ITERATIONS))
NAMES := $(shell seq -f %03.0f -1 $(words $(ITERS)))
CUR := $(wordlist 2,$(words $(NAMES)),$(NAMES))
NEXT := $(wordlist 3,$(words $(NAMES)),$(NAMES))
LAST := $(word $(words $(ITERS)),$(CUR))
# ITERATIONS may grow (the session goes on from its last set) but not shrink: the session's renders and evaluations
# are of its last iteration, and would be printed beside the smaller count.
RUN_SETS := $(sort $(wildcard $(SESSION)/iter/[0-9][0-9][0-9]/set.json))
RUN_LAST := $(patsubst 0%,%,$(patsubst 0%,%,$(notdir $(patsubst %/set.json,%,$(lastword $(RUN_SETS))))))
ifneq ($(wildcard $(SESSION)/iter/$(word $(words $(ITERS)),$(NEXT))/set.json),)
$(error $(lastword $(RUN_SETS)): the session has run $(RUN_LAST) iterations; use ITERATIONS=$(RUN_LAST) or more, or another SESSION)
endif
FINAL_SET := $(SESSION)/iter/$(LAST)/set.json
FINAL_TRI := $(SESSION)/iter/$(LAST)/tri.json
FINAL_CAPTURE := $(SESSION)/iter/$(LAST)/capture.json
PIPELINE := adaptive
SESSION_VARS := N0 M EXPLORE ERROR_MEASURE LIGHT_AWARE REFINE_MAP REFINE_ROTATE_DEG MIN_RADIUS_DEG RING TOLERANCE BUDGET PLATEAU PATIENCE SEED SCENE KERNEL CAMERA RIG_CAMERA FISHEYE_CAMERA FISHEYE_EXPOSURES_MS LENS_RADIUS EXPOSURES_MS MIN_EXPOSURE_MS CAL_N DMX CAL_STEP_DEG CAL_SIZE WIDTH HEIGHT BOX SCHEME \
  REF_N REF_SEED REF_FRACTION
FIRST_SET = $(SESSION)/iter/000/set.json
FIELD_TRI = $(FINAL_TRI)
FIELD_CAPTURE = $(FINAL_CAPTURE)
ANALYSIS_ENTRIES = --analysis-cache cache/analysis --box $(BOX)
include $(dir $(lastword $(MAKEFILE_LIST)))common.mk

ifneq ($(words $(REFINE_MAP)),$(words $(sort $(REFINE_MAP))))
$(error REFINE_MAPS: two maps have the same name ($(REFINE_MAP)); the session keeps its maps by name: rename one)
endif
# REFINE_MAPS other than MAP are copied in as MAP is (common.mk), each under its own name
define refine_map_copy
$(SESSION)/maps/$(basename $(notdir $(1))).exr: $(1)
	$$(copy_in)
endef
$(foreach m,$(filter-out $(MAP),$(REFINE_MAPS)),$(if $(filter $(LIGHT),$(basename $(notdir $(m)))),\
  $(error REFINE_MAPS: $(m) has the name of MAP ($(MAP)); the session keeps its maps by name: rename one),\
  $(eval $(call refine_map_copy,$(m)))))

# every iteration's side outputs are part of the session
SIDE_OUTPUTS := $(foreach j,$(wordlist 1,$(ITERATIONS),$(CUR)),$(SESSION)/iter/$(j)/errors.json $(SESSION)/iter/$(j)/inner.json)
all: $(RENDER) $(EVAL) $(SIDE_OUTPUTS)

$(FIRST_PATTERN): | $(SESSION_JSON)
	@mkdir -p $(@D)
	$(step) $(BIN)/fixed-pattern -n $(N0) --seed $(SEED) --kernel $(KERNEL) $(if $(filter-out 0,$(RING)),--horizon-ring $(RING) --ring-multiple $(M)) -o $(call in_session,$@)

# Per iteration j: capture and triangulate S_j; refine-next writes errors and inner products of j, then S_j+1, as one
# grouped target: a side output deleted is written again by its step (and what follows is redone, byte-identical).
define iteration
$(SESSION)/iter/$(2)/capture.json: $(SESSION)/iter/$(2)/set.json $(CAPTURE_NEEDS)
	@mkdir -p $(SESSION)/images
	$$(step) $$(call capture,iter/$(2)/set.json,images,iter/$(2)/capture.json)

$(SESSION)/iter/$(2)/tri.json: $(SESSION)/iter/$(2)/set.json
	$$(step) $(BIN)/triangulate iter/$(2)/set.json -o iter/$(2)/tri.json

$(SESSION)/iter/$(4)/set.json $(SESSION)/iter/$(2)/errors.json $(SESSION)/iter/$(2)/inner.json &: $(SESSION)/iter/$(2)/tri.json $(SESSION)/iter/$(2)/capture.json $(POOL) $(call refine_history,$(3),$(SESSION)/) $(refine_light_file)
	@mkdir -p $(SESSION)/iter/$(4) $(SESSION)/cache/stats
	$(RF_ROOT)/pipelines/step $(SESSION) iter/$(4)/set.json $(1) $(ITERATIONS) -- $(BIN)/refine-next iter/$(2)/set.json --tri iter/$(2)/tri.json --images images \
	  -m $(M) --explore $(EXPLORE) --error $(ERROR_MEASURE) $(refine_light) $(POOL_FLAG) --scheme $(REFINE_SCHEME) --analysis-cache cache/analysis --min-radius-deg $(MIN_RADIUS_DEG) --tolerance $(TOLERANCE) --budget $(BUDGET) --plateau $(PLATEAU) \
	  --patience $(PATIENCE) --box $(BOX) --cache iter/$(3)/inner.json $(if $(call refine_history,$(3)),--history $(call refine_history,$(3))) \
	  --errors iter/$(2)/errors.json --inner iter/$(2)/inner.json -o iter/$(4)/set.json --stats cache/stats/$(2).json
endef
# iteration(number j, its name, the name of j - 1, of j + 1)
$(foreach k,$(wordlist 2,$(words $(ITERS)),$(ITERS)),\
  $(eval $(call iteration,$(word $(k),$(ITERS)),$(word $(k),$(CUR)),$(word $(k),$(NAMES)),$(word $(k),$(NEXT)))))

$(FINAL_CAPTURE): $(FINAL_SET) $(CAPTURE_NEEDS)
	@mkdir -p $(SESSION)/images
	$(step) $(call capture,$(call in_session,$<),images,$(call in_session,$@))

$(FINAL_TRI): $(FINAL_SET)
	$(step) $(BIN)/triangulate $(call in_session,$<) -o $(call in_session,$@)

summary: all
	@jq -r '([.directions[].iteration] | max) as $$last | (if .stopped then $$last else .iteration end) as $$ran | "adaptive   \(.directions | length) directions after \($$ran) iterations from \([.directions[] | select(.iteration == 0)] | length)" + (if .iteration > $$ran then " (the set carried on unchanged to iteration \(.iteration))" else "" end) + (if .stopped then ", stopped: \(.stopped)" else "" end)' $(FINAL_SET)
	@jq -r '.iteration as $$j | if .refinement.estimated_relative_error then "estimate   relative error \(.refinement.estimated_relative_error * 1e5 | round / 1e5), estimated from its own images (no reference) over the \([.directions[] | select(.iteration < $$j)] | length) directions before the last iteration; PLATEAU reads it" + (if .refinement.light then " (each direction weighted by the square of its share of the target light: the error where the light is, not the relit error)" else "" end) else empty end' $(FINAL_SET)
	$(scheme_summary)
	@jq -r '"error      $(EVAL_WHAT): total SSE \(.total_sse * 1000 | round / 1000), relative \(if .relative_sse == null then "undefined (the references are all black)" else .relative_sse * 1e5 | round / 1e5 end)"' $(EVAL)
	@echo "files      $(FINAL_SET) (and iter/*/errors.json: the choices of every iteration)"
	@echo "           $(RENDER)"
	@echo "           $(EVAL)"

.PHONY: all summary

# Two-level field (section 9): the sparse directions of S_0 recorded again with the wide kernel, scaled into the
# final narrow field; relit in the same light. WIDE_RULE=density picks by local density instead (section 10.1).
WIDE_RULE ?= paper
WIDE_THRESHOLD_DEG ?= 9
# density rule: kernels narrow to wide, each with the largest local spacing it may sample: its own d50% (Fig. 14),
# measured by kernel-spectrum when the rule runs (8.18 degrees for the built-in narrow kernel; the paper's was 4.286)
KERNELS ?= $(KERNEL):$(shell $(BIN)/kernel-spectrum --kernel $(KERNEL) | jq .d50_deg),wide
WIDE_SET := $(SESSION)/two-level/wide.json
WIDE_CAPTURE := $(SESSION)/two-level/wide-capture.json
TWO_LEVEL := $(SESSION)/two-level/set.json
TWO_LEVEL_RENDER := $(SESSION)/renders/$(LIGHT)-two-level.exr

$(WIDE_SET): $(FINAL_SET) $(FINAL_TRI)
	@mkdir -p $(@D)
	$(step) $(BIN)/two-level select $(call in_session,$(FINAL_SET)) --tri $(call in_session,$(FINAL_TRI)) \
	  --rule $(WIDE_RULE) --threshold-deg $(WIDE_THRESHOLD_DEG) --kernels $(KERNELS) -o $(call in_session,$@)

$(WIDE_CAPTURE): $(WIDE_SET)
	@mkdir -p $(SESSION)/two-level/wide-images
	$(step) $(subst --kernel $(KERNEL),--kernel set,$(call capture,$(call in_session,$<),two-level/wide-images,$(call in_session,$@)))

$(TWO_LEVEL): $(FINAL_SET) $(FINAL_TRI) $(FINAL_CAPTURE) $(WIDE_SET) $(WIDE_CAPTURE)
	@mkdir -p $(SESSION)/two-level/images
	$(step) $(BIN)/two-level combine $(call in_session,$(FINAL_SET)) --tri $(call in_session,$(FINAL_TRI)) \
	  --wide $(call in_session,$(WIDE_SET)) --narrow-images images --wide-images two-level/wide-images \
	  --out-dir two-level/images -o $(call in_session,$@)

$(TWO_LEVEL_RENDER): $(WEIGHTS) $(TWO_LEVEL)
	@mkdir -p $(@D)
	$(step) $(BIN)/relight $(call in_session,$<) --images two-level/images -q -o $(call in_session,$@)

two-level: $(TWO_LEVEL_RENDER)
.PHONY: two-level
