# Fixed-pattern session (paper section 7) on the virtual rig:
#   pattern -> capture -> triangulation -> weights for a target light -> relit image, and the error against a
#   dense reference set captured the same way (section 8.3.1).
#   make -f pipelines/fixed.mk SESSION=dir [N=256] [SCENE=bottle] [KERNEL=narrow] [MAP=file.exr] [REF_N=1000] ...
# Every step is one tool call with a real file as its target, written atomically: a plain re-run resumes.
# Tools run inside the session folder, so the paths manifests record are relative to it; the map is copied in.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
# No bare .SECONDARY: it would make every target intermediate, and a lost intermediate file (a deleted tri.json)
# would then not be rebuilt while the final files exist. There are no pattern rules here, so nothing is deleted.

RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= session
N ?= 256
SEED ?= 1
MODE ?= hemisphere
SCENE ?= bottle
# sim: the virtual rig renders SCENE; replay:PATH answers from a dense data set (a folder with set.json and images/,
# or an RTI .lp file) with the nearest recorded direction.
CAMERA ?= sim
KERNEL ?= narrow
WIDTH ?= 64
HEIGHT ?= 64
SCHEME ?= solid-angle
MAP ?= $(RF_ROOT)/tests/data/envmaps/studio.exr
LIGHT ?= $(basename $(notdir $(MAP)))
ROTATE_DEG ?= 0
REF_N ?= 1000
REF_SEED ?= 1000
BOX ?= 1

SET := $(SESSION)/iter/000/set.json
TRI := $(SESSION)/iter/000/tri.json
CAPTURE := $(SESSION)/iter/000/capture.json
ENV := $(SESSION)/maps/$(LIGHT).exr
WEIGHTS := $(SESSION)/light/$(LIGHT).json
RENDER := $(SESSION)/renders/$(LIGHT).exr
REF_SET := $(SESSION)/ref/set.json
REF_CAPTURE := $(SESSION)/ref/capture.json
EVAL := $(SESSION)/eval/ref.json
in_session = $(patsubst $(SESSION)/%,%,$(1))
RENDER_FLAGS = --scene $(SCENE) --kernel $(KERNEL) --width $(WIDTH) --height $(HEIGHT)

all: $(RENDER) $(EVAL)

$(SET):
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/fixed-pattern -n $(N) --seed $(SEED) --mode $(MODE) --kernel $(KERNEL) -o $(call in_session,$@)

# Capture: every image of the set, then the manifest (written last, so it means all images are there).
# capture = $(call capture,set,image folder,manifest)
ifeq ($(CAMERA),sim)
capture = $(BIN)/rig-render $(RENDER_FLAGS) --set $(1) --out-dir $(2) -q --record $(3)
else
capture = $(BIN)/replay $(abspath $(patsubst replay:%,%,$(CAMERA))) --set $(1) --out-dir $(2) --record $(3)
endif
$(CAPTURE): $(SET)
	@mkdir -p $(SESSION)/images
	cd $(SESSION) && $(call capture,$(call in_session,$<),images,$(call in_session,$@))

$(TRI): $(SET)
	cd $(SESSION) && $(BIN)/triangulate $(call in_session,$<) -o $(call in_session,$@)

$(ENV): $(MAP)
	@mkdir -p $(@D)
	cp $< $@.tmp && mv $@.tmp $@

$(WEIGHTS): $(TRI) $(ENV)
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/weights $(call in_session,$<) --map $(call in_session,$(ENV)) --rotate-deg $(ROTATE_DEG) \
	  --scheme $(SCHEME) -o $(call in_session,$@)

$(RENDER): $(WEIGHTS) $(CAPTURE)
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/relight $(call in_session,$<) --images images -q -o $(call in_session,$@)

# The dense reference: REF_N directions captured with the same scene, kernel and camera.
$(REF_SET):
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/fixed-pattern -n $(REF_N) --seed $(REF_SEED) --kernel $(KERNEL) -o $(call in_session,$@)

$(REF_CAPTURE): $(REF_SET)
	@mkdir -p $(SESSION)/ref/images
	cd $(SESSION) && $(call capture,$(call in_session,$<),ref/images,$(call in_session,$@))

$(EVAL): $(TRI) $(CAPTURE) $(REF_CAPTURE)
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/sse-eval $(call in_session,$<) --images images --reference $(call in_session,$(REF_SET)) \
	  --reference-images ref/images --box $(BOX) --scheme $(SCHEME) -q -o $(call in_session,$@)

summary: all
	@jq -r '"pattern    \(.directions | length) directions (\(.pattern.mode) mode, \(.pattern.charges) charges, seed \(.pattern.seed)): " + "nearest neighbour min \(.pattern.min_nn_rad * 57.29577951308232 * 1000 | round / 1000)°, mean \(.pattern.mean_nn_rad * 57.29577951308232 * 1000 | round / 1000)°, Coulomb energy \(.pattern.energy * 1000 | round / 1000)"' $(SET)
	@jq -r '"capture    \(.images | length) images of \(.camera) with the \(.kernel) kernel, \(.width)x\(.height)"' $(CAPTURE)
	@jq -r '.stats | "triangles  \(.triangles) triangles, \(.boundary) boundary directions, covering \(.covered_sr * 10000 | round / 10000) of 6.2832 sr, largest circumradius \(.max_circumradius_rad * 57.29577951308232 * 100 | round / 100)°"' $(TRI)
	@jq -r '"weights    \(.light.file | split("/") | last) (\(.light.width)x\(.light.height) \(.light.projection), \(.scheme)): sum of k = \(.totals.sum_k | map(. * 10000 | round / 10000)), light from below the horizon dropped: \(.totals.dropped_fraction | map(. * 1000 | round / 10) | tostring)%"' $(WEIGHTS)
	@jq -r '"error      against \(.references) reference directions: total SSE \(.total_sse * 1000 | round / 1000), relative \(.relative_sse * 1e5 | round / 1e5), worst direction \(.max_sse * 1000 | round / 1000)"' $(EVAL)
	@echo "files      $(SET)"
	@echo "           $(CAPTURE) (images in $(SESSION)/images/)"
	@echo "           $(TRI)"
	@echo "           $(WEIGHTS)"
	@echo "           $(RENDER)"
	@echo "           $(EVAL)"

clean:
	rm -rf $(SESSION)

.PHONY: all summary clean
