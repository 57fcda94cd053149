# The live viewer: a session's fields down-sampled for the browser, then served on this machine.
#   make -f pipelines/view.mk SESSION=dir [PORT=8000] [MAX_SIZE=64] [MAPS="a.exr b.exr"] [REFERENCE=1]   (serve)
#   make -f pipelines/view.mk SESSION=dir export                                                         (files only)
# SESSION is a session folder or a folder of them (the demo's). Each run gives its final field, its two-level
# field if it has one, and (REFERENCE=1) the dense reference: the "field / kernel" menu switches between them.
# Open http://127.0.0.1:PORT/ and drag the light on the sky, or pick a map and turn it.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
.DEFAULT_GOAL := serve

RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= demo-session
PORT ?= 8000
MAX_SIZE ?= 64
REFERENCE ?= 1
MAPS ?= $(wildcard $(RF_ROOT)/tests/data/envmaps/*.exr)
OUT := $(SESSION)/view

include $(RF_ROOT)/pipelines/runs.mk

# NAME=TRI:IMAGES for view-export, paths absolute (view-export runs in the output folder's parent)
FIELDS := $(foreach r,$(RUNS),$(call run_name,$(r))=$(abspath $(call final_of,$(r)))/tri.json:$(abspath $(r))/images \
  $(if $(wildcard $(r)/two-level/set.json),$(call run_name,$(r))-two-level=$(abspath $(call final_of,$(r)))/tri.json:$(abspath $(r))/two-level/images))
ifeq ($(REFERENCE),1)
FIELDS += reference=$(abspath $(OUT))/ref-tri.json:$(abspath $(FIRST))/ref/images
REF_TRI := $(OUT)/ref-tri.json
endif
INPUTS := $(foreach r,$(RUNS),$(call final_of,$(r))capture.json $(wildcard $(r)/two-level/set.json))

$(OUT)/ref-tri.json: $(FIRST)/ref/set.json
	@mkdir -p $(@D)
	$(BIN)/triangulate $< -o $@

$(OUT)/view.json: $(INPUTS) $(REF_TRI) $(RF_ROOT)/tools/view-export/web/index.html $(RF_ROOT)/tools/view-export/web/viewer.js
	$(BIN)/view-export $(addprefix --field ,$(FIELDS)) $(addprefix --map ,$(MAPS)) --max-size $(MAX_SIZE) --out-dir $(OUT)

export: $(OUT)/view.json
serve: $(OUT)/view.json
	@echo "view: http://127.0.0.1:$(PORT)/ (serving $(OUT); Ctrl-C stops)"
	python3 -m http.server $(PORT) --bind 127.0.0.1 --directory $(OUT)
.PHONY: export serve
