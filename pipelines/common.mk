# What every session pipeline shares: settings, the capture back end, and the steps after a field is captured
# (the target light's weights, the relit image, the dense reference and the error against it).
# The including pipeline sets FIELD_TRI and FIELD_CAPTURE (the final field) before including this file.
SHELL := bash
.DEFAULT_GOAL := all
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
# No bare .SECONDARY: it would make every target intermediate, and a lost intermediate file (a deleted tri.json)
# would then not be rebuilt while the final files exist. There are no pattern rules here, so nothing is deleted.

RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= session
SEED ?= 1
SCENE ?= bottle
KERNEL ?= narrow
# sim: the virtual rig renders SCENE; replay:PATH answers from a dense data set (a folder with set.json and images/,
# or an RTI .lp file) with the nearest recorded direction; hdr-sim: the virtual rig's camera takes a bracket of 8-bit
# frames per direction (response curve, noise, saturation; EXPOSURES_MS), merged with the response that
# hdr-merge --calibrate recovered from CAL_N brackets first (response.json).
# rig: the whole rig, real or virtual alike: the capture tool aims the calibrated heads (RIG, calibrated first by
# calibrate.mk into calibration.json) over DMX (sim, sacn:HOST[:UNIVERSE], artnet:HOST[:UNIVERSE], ola[:UNIVERSE],
# udmx, enttec[:SERIAL]), takes a bracket with RIG_CAMERA (sim: the virtual rig photographs SCENE as the DMX side
# left it; gphoto2[:MODEL@PORT]; exec:CMD), merges it and divides the brightness out. rig-sim is CAMERA=rig with
# RIG_CAMERA=sim. The calibration photographs (calibrate.mk) go through the same DMX, with FISHEYE_CAMERA (sim,
# the virtual rig's fish-eye, exec:CMD, or gphoto2[:MODEL@PORT], which takes brackets of FISHEYE_EXPOSURES_MS merged
# with the fish-eye camera's own response; LENS_RADIUS: its circle's radius over the photograph's side). DRY_RUN=1: the first set planned and aimed, each aim printed, no shutter.
CAMERA ?= sim
RIG_CAMERA ?= sim
FISHEYE_CAMERA ?= sim
FISHEYE_EXPOSURES_MS ?=
LENS_RADIUS ?= 0.4
KEEP_ALIVE_S ?= 1
DRY_RUN ?=
EXPOSURES_MS ?= 20,80,200,1000
# hdr-shoot goes on below the shortest exposure while highlights saturate, down to this
MIN_EXPOSURE_MS ?= 0.25
CAL_N ?= 12
DMX ?= sim
RIG ?= $(RF_ROOT)/tests/data/rig.json
CAL_STEP_DEG ?= 10
CAL_SIZE ?= 192
WIDTH ?= 64
HEIGHT ?= 64
BOX ?= 1
SCHEME ?= solid-angle
MAP ?= $(RF_ROOT)/tests/data/envmaps/studio.exr
LIGHT ?= $(basename $(notdir $(MAP)))
ROTATE_DEG ?= 0
REF_N ?= 1000
REF_SEED ?= 1000

# Tools run inside the session folder, so the paths manifests record are relative to it. Each runs through
# pipelines/step, which also logs its time in SESSION/log/<target>.json (the report's timings).
in_session = $(patsubst $(SESSION)/%,%,$(1))
step = $(RF_ROOT)/pipelines/step $(SESSION) $(call in_session,$@) --
RENDER_FLAGS = --scene $(SCENE) --kernel $(KERNEL) --width $(WIDTH) --height $(HEIGHT)
# $(call capture,set,image folder,manifest): every image of the set not yet there, then the manifest (written
# last, so it means all images are there). The rig is one physical thing: captures take its lock. A pipeline whose
# analysis reads the field's images (adaptive.mk) sets ANALYSIS_ENTRIES: each new image of images/ is then stored
# as refine-next sees it, so that refine-next does not decode it again.
analysis_entries = $(if $(filter images,$(1)),$(ANALYSIS_ENTRIES))
ifeq ($(CAMERA),sim)
capture = flock rig.lock $(BIN)/rig-render $(RENDER_FLAGS) --set $(1) --out-dir $(2) $(call analysis_entries,$(2)) --record $(3)
else ifeq ($(CAMERA),hdr-sim)
# the virtual rig's camera alone (no heads: it lights each direction itself), brackets merged with response.json
hdr_capture = $(BIN)/capture $(1) --no-rig --images $(2) --shots $(if $(filter images,$(2)),shots,$(2)-shots) \
  --camera sim:$(SCENE) --exposures-ms $(EXPOSURES_MS) --min-exposure-ms $(MIN_EXPOSURE_MS) --width $(WIDTH) --height $(HEIGHT)
capture = $(call hdr_capture,$(1),$(2)) $(call analysis_entries,$(2)) -o $(3)
CAPTURE_NEEDS := $(SESSION)/response.json
else ifneq ($(filter rig rig-sim,$(CAMERA)),)
RIG_CAMERA_ARG := $(if $(filter sim,$(RIG_CAMERA)),sim:$(SCENE),$(RIG_CAMERA))
# the capture tool takes the rig's lock itself; the field's brackets in shots/<id>/, another folder's beside it
rig_capture = $(BIN)/capture $(1) --images $(2) --shots $(if $(filter images,$(2)),shots,$(2)-shots) --rig rig/rig.json \
  --camera '$(RIG_CAMERA_ARG)' --dmx $(DMX) --keep-alive-s $(KEEP_ALIVE_S) --exposures-ms $(EXPOSURES_MS) \
  --min-exposure-ms $(MIN_EXPOSURE_MS) --width $(WIDTH) --height $(HEIGHT)
capture = $(call rig_capture,$(1),$(2)) --plan $(patsubst %capture.json,%plan.json,$(3)) $(call analysis_entries,$(2)) -o $(3)
CAPTURE_NEEDS := $(SESSION)/response.json $(SESSION)/calibration.json $(SESSION)/rig/rig.json
else ifneq ($(filter replay:%,$(CAMERA)),)
# replay: the source is split once into a pool the field is captured from and a held-out reference (REF_FRACTION
# of it; 0: none, the field is evaluated leave-one-out). The first set is moved onto pool directions (replay snap),
# refine-next chooses among the unused ones, so every image is filed under the direction it was lit from, and no
# source image is used twice or both in the field and in the reference.
REPLAY_SOURCE := $(abspath $(patsubst replay:%,%,$(CAMERA)))
REF_FRACTION ?= 0.5
POOL := $(SESSION)/source/pool.json
POOL_FLAG := --pool source/pool.json
capture = flock rig.lock $(BIN)/replay $(REPLAY_SOURCE) --set $(1) --out-dir $(2) $(call analysis_entries,$(2)) --record $(3)
else
$(error CAMERA=$(CAMERA): expected sim, hdr-sim, rig, rig-sim or replay:PATH)
endif
# The first set as the pipeline's pattern writes it; with a replay source, moved onto the pool by replay snap.
ifdef REPLAY_SOURCE
FIRST_PATTERN = $(dir $(FIRST_SET))request.json
$(FIRST_SET): $(FIRST_PATTERN) $(POOL)
	$(step) $(BIN)/replay snap $(REPLAY_SOURCE) --set $(call in_session,$<) --pool source/pool.json -o $(call in_session,$@)
else
FIRST_PATTERN = $(FIRST_SET)
endif

ENV := $(SESSION)/maps/$(LIGHT).exr
WEIGHTS := $(SESSION)/light/$(LIGHT).json
RENDER := $(SESSION)/renders/$(LIGHT).exr
REF_SET := $(SESSION)/ref/set.json
REF_CAPTURE := $(SESSION)/ref/capture.json
EVAL := $(SESSION)/eval/ref.json

# The map is copied in, so the session is self-contained (copy_in: a temporary in the target's folder, renamed).
copy_in = mkdir -p $(@D) && cp $< $@.tmp.$$$$ && mv $@.tmp.$$$$ $@
$(ENV): $(MAP)
	$(copy_in)

# SCHEME=auto: beyond the paper, for sparse captures: the final field's own interpolating RBF, its width, ridge and
# degree chosen by leave-one-out on its images (scheme-fit, scheme.json), for the weights and the evaluation; its
# nested leave-one-out error beside barycentric's in the summary. Refinement stays barycentric (solid-angle).
ifeq ($(SCHEME),auto)
SCHEME_FIT := $(SESSION)/scheme.json
SCHEME_ARGS := --rbf scheme.json
REFINE_SCHEME := solid-angle
$(SCHEME_FIT): $(FIELD_TRI) $(FIELD_CAPTURE)
	$(step) $(BIN)/scheme-fit $(call in_session,$<) --images images --box $(BOX) -o scheme.json
else
SCHEME_ARGS = --scheme $(SCHEME)
REFINE_SCHEME = $(SCHEME)
endif

$(WEIGHTS): $(FIELD_TRI) $(ENV) $(SCHEME_FIT)
	@mkdir -p $(@D)
	$(step) $(BIN)/weights $(call in_session,$<) --map $(call in_session,$(ENV)) --rotate-deg $(ROTATE_DEG) \
	  $(SCHEME_ARGS) -o $(call in_session,$@)

$(RENDER): $(WEIGHTS) $(FIELD_CAPTURE)
	@mkdir -p $(@D)
	$(step) $(BIN)/relight $(call in_session,$<) --images images -q -o $(call in_session,$@)

# The dense reference: REF_N directions captured with the same scene, kernel and camera; with a replay source, the
# part of it held out (REF_FRACTION, drawn with REF_SEED), the rest the pool.
ifdef REPLAY_SOURCE
$(POOL) $(REF_SET) &: | $(SESSION_JSON)
	@mkdir -p $(SESSION)/source $(SESSION)/ref
	$(step) $(BIN)/replay split $(REPLAY_SOURCE) --ref-fraction $(REF_FRACTION) --seed $(REF_SEED) --pool source/pool.json \
	  -o ref/set.json
else
$(REF_SET):
	@mkdir -p $(@D)
	$(step) $(BIN)/fixed-pattern -n $(REF_N) --seed $(REF_SEED) --kernel $(KERNEL) -o $(call in_session,$@)
endif

$(REF_CAPTURE): $(REF_SET) $(CAPTURE_NEEDS)
	@mkdir -p $(SESSION)/ref/images
	$(step) $(call capture,$(call in_session,$<),ref/images,$(call in_session,$@))

ifeq ($(if $(REPLAY_SOURCE),$(REF_FRACTION)),0)
# nothing held out: each of the field's images against its prediction from the others
# EVAL_WHAT: what the summary's error line says the error is against (a jq string fragment)
$(EVAL): $(FIELD_TRI) $(FIELD_CAPTURE)
	@mkdir -p $(@D)
	$(step) $(BIN)/sse-eval $(call in_session,$<) --images images --loo --box $(BOX) --scheme $(REFINE_SCHEME) -o $(call in_session,$@)
EVAL_WHAT = leave-one-out over the \(.references) images of the field (REF_FRACTION=0: nothing held out$(if $(SCHEME_FIT),; barycentric))
else
$(EVAL): $(FIELD_TRI) $(FIELD_CAPTURE) $(REF_CAPTURE) $(SCHEME_FIT)
	@mkdir -p $(@D)
	$(step) $(BIN)/sse-eval $(call in_session,$<) --images images --reference $(call in_session,$(REF_SET)) \
	  --reference-images ref/images --box $(BOX) $(SCHEME_ARGS) -o $(call in_session,$@)
EVAL_WHAT = against \(.references) reference directions$(if $(REPLAY_SOURCE), held out of the source (REF_FRACTION=$(REF_FRACTION); none in the field))
endif

# the summary's line on the fitted scheme (SCHEME=auto)
SCHEME_LINE = jq -r '"scheme     auto: a Gaussian RBF over the \(.ids | length) directions, width \(.width_rad * 57.29577951308232 * 100 | round / 100)°, ridge \(.ridge), degree \(.degree), chosen by leave-one-out; nested leave-one-out relative error \(.loo.rbf_nested * 1e5 | round / 1e5) against barycentric \(.loo.barycentric * 1e5 | round / 1e5) (\(.loo.rbf_nested / .loo.barycentric * 1000 | round / 1000)x)"'
scheme_summary = @$(if $(SCHEME_FIT),$(SCHEME_LINE) $(SCHEME_FIT),true)

# hdr-sim: the camera's response, recovered once from CAL_N brackets of even directions (section 5.1)
$(SESSION)/calibration/set.json:
	@mkdir -p $(@D)
	$(step) $(BIN)/fixed-pattern -n $(CAL_N) --seed 7 -o calibration/set.json
ifneq ($(filter rig rig-sim,$(CAMERA)),)
# the rig: its heads copied in (with their fixture files), its geometry calibrated (section 5.2), and the response
# from brackets taken through it
$(SESSION)/rig/rig.json: $(RIG)
	$(MAKE) --no-print-directory -f $(RF_ROOT)/pipelines/calibrate.mk SESSION=$(SESSION) RIG=$(RIG) $@
$(SESSION)/calibration.json: $(SESSION)/rig/rig.json
	$(MAKE) --no-print-directory -f $(RF_ROOT)/pipelines/calibrate.mk SESSION=$(SESSION) RIG=$(RIG) STEP_DEG=$(CAL_STEP_DEG) SIZE=$(CAL_SIZE) \
	  DMX=$(DMX) KEEP_ALIVE_S=$(KEEP_ALIVE_S) FISHEYE_CAMERA='$(FISHEYE_CAMERA)' LENS_RADIUS=$(LENS_RADIUS) \
	  $(if $(FISHEYE_EXPOSURES_MS),FISHEYE_EXPOSURES_MS=$(FISHEYE_EXPOSURES_MS))
$(SESSION)/response.json: $(SESSION)/calibration/set.json $(SESSION)/calibration.json $(SESSION)/rig/rig.json
	$(step) bash -c '$(call rig_capture,calibration/set.json,calibration/images) --no-merge && \
	  $(BIN)/hdr-merge --calibrate calibration/images-shots/*/bracket.json -o response.json'
# DRY_RUN=1: the first set, planned and aimed, each aim printed; nothing photographed
dry-run: $(FIRST_SET) $(SESSION)/calibration.json $(SESSION)/rig/rig.json
	cd $(SESSION) && $(call rig_capture,$(call in_session,$<),images) --dry-run
ifeq ($(DRY_RUN),1)
.DEFAULT_GOAL := dry-run
endif
.PHONY: dry-run
else
$(SESSION)/response.json: $(SESSION)/calibration/set.json
	$(step) bash -c '$(call hdr_capture,calibration/set.json,calibration/images) --no-merge && \
	  $(BIN)/hdr-merge --calibrate calibration/images-shots/*/bracket.json -o response.json'
endif

# session.json records the settings a session was started with; a later run with other settings (which Make
# would otherwise mix with the files already there) stops with one line saying which differ. SESSION_VARS: the
# settings that change results, set by the including pipeline. Lights (MAP, ROTATE_DEG) may differ per run, and
# ITERATIONS may grow to extend a session.
SESSION_JSON := $(SESSION)/session.json
# temporaries left by writers that were killed (SIGKILL, a power cut) go first
$(if $(wildcard $(SESSION)),$(shell $(RF_ROOT)/pipelines/sweep-temps $(SESSION)))
session_params := $(shell jq -cn '$$ARGS.named' $(foreach v,$(SESSION_VARS),--arg $(v) '$($(v))'))
ifneq ($(wildcard $(SESSION_JSON)),)
session_diff := $(shell jq -r --argjson now '$(session_params)' '.parameters | to_entries | map(select(.value != $$now[.key])) | map("\(.key)=\(.value) (now \($$now[.key]))") | join(", ")' $(SESSION_JSON) 2>&1)
ifneq ($(session_diff),)
$(error $(SESSION_JSON): the session was started with $(session_diff); use another SESSION or the same settings)
endif
# a session started by an older build lacks the settings added since; it ran with their defaults, so one given on the
# command line or in the environment is refused (a default, from the makefiles, goes on)
session_unrecorded := $(shell jq -r --argjson now '$(session_params)' '($$now | keys) - (.parameters | keys) | join(" ")' $(SESSION_JSON) 2>&1)
session_given := $(strip $(foreach v,$(session_unrecorded),$(if $(filter command environment override,$(origin $(v))),$(v)=$($(v)))))
ifneq ($(session_given),)
$(error $(SESSION_JSON): the session was started by an older build, which did not record $(session_given) and ran with the default; use another SESSION or leave it at the default)
endif
endif

# Written under a lock (two makes may start a new session at once); precious, so that a make stopped by it does not
# delete the settings the other one wrote.
.PRECIOUS: $(SESSION_JSON)
$(SESSION_JSON):
	$(RF_ROOT)/pipelines/session-settings $(SESSION) $(PIPELINE) '$(session_params)'
