# Fixed-pattern session (paper section 7): pattern -> triangulation -> weights for a target light.
#   make -f pipelines/fixed.mk SESSION=dir [N=256] [SEED=1] [MODE=hemisphere] [MAP=file.exr] [SCHEME=solid-angle]
# Every step is one tool call with a real file as its target, written atomically: a plain re-run resumes.
# Tools run inside the session folder, so the paths manifests record are relative to it; the map is copied in.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
.SECONDARY:

RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= session
N ?= 256
SEED ?= 1
MODE ?= hemisphere
SCHEME ?= solid-angle
MAP ?= $(RF_ROOT)/tests/data/envmaps/studio.exr
LIGHT ?= $(basename $(notdir $(MAP)))
ROTATE_DEG ?= 0

SET := $(SESSION)/iter/000/set.json
TRI := $(SESSION)/iter/000/tri.json
ENV := $(SESSION)/maps/$(LIGHT).exr
WEIGHTS := $(SESSION)/light/$(LIGHT).json
in_session = $(patsubst $(SESSION)/%,%,$(1))

all: $(WEIGHTS)

$(SET):
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/fixed-pattern -n $(N) --seed $(SEED) --mode $(MODE) -o $(call in_session,$@)

$(TRI): $(SET)
	cd $(SESSION) && $(BIN)/triangulate $(call in_session,$<) -o $(call in_session,$@)

$(ENV): $(MAP)
	@mkdir -p $(@D)
	cp $< $@.tmp && mv $@.tmp $@

$(WEIGHTS): $(TRI) $(ENV)
	@mkdir -p $(@D)
	cd $(SESSION) && $(BIN)/weights $(call in_session,$<) --map $(call in_session,$(ENV)) --rotate-deg $(ROTATE_DEG) \
	  --scheme $(SCHEME) -o $(call in_session,$@)

summary: $(WEIGHTS)
	@jq -r '"pattern    \(.directions | length) directions (\(.pattern.mode) mode, \(.pattern.charges) charges, seed \(.pattern.seed)): " + "nearest neighbour min \(.pattern.min_nn_rad * 57.29577951308232 * 1000 | round / 1000)°, mean \(.pattern.mean_nn_rad * 57.29577951308232 * 1000 | round / 1000)°, Coulomb energy \(.pattern.energy * 1000 | round / 1000)"' $(SET)
	@jq -r '.stats | "triangles  \(.triangles) triangles, \(.boundary) boundary directions, covering \(.covered_sr * 10000 | round / 10000) of 6.2832 sr, largest circumradius \(.max_circumradius_rad * 57.29577951308232 * 100 | round / 100)°"' $(TRI)
	@jq -r '"weights    \(.light.file | split("/") | last) (\(.light.width)x\(.light.height) \(.light.projection), \(.scheme)): sum of k = \(.totals.sum_k | map(. * 10000 | round / 10000)), light from below the horizon dropped: \(.totals.dropped_fraction | map(. * 1000 | round / 10) | tostring)%"' $(WEIGHTS)
	@echo "files      $(SET)"
	@echo "           $(TRI)"
	@echo "           $(WEIGHTS)"

clean:
	rm -rf $(SESSION)

.PHONY: all summary clean
