# The demo: an adaptive acquisition on the virtual rig (and its two-level field), the same refined for the lights it
# is relit in (city, studio and sunset), and a fixed pattern of the same count, all evaluated against the same dense reference
# and relit in real environment maps; then the report and a summary of both errors.
#   make -f pipelines/demo.mk SESSION=demo-session [SCENE=bottle] [N0=64] [ITERATIONS=8] [M=16] [CAMERA=rig-sim]
# CAMERA=rig-sim (the default) runs the whole virtual rig: calibration, DMX, brackets; CAMERA=sim renders each image
# directly (40 s instead of a few minutes).
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
SESSION ?= demo-session
SCENE ?= bottle
N0 ?= 64
ITERATIONS ?= 8
M ?= 16
RES ?= 48
REF_N ?= 1000
N_TOTAL := $(shell echo $$(($(N0) + $(ITERATIONS) * $(M))))
CAMERA ?= rig-sim
# the maps the report relights in, which the light-aware session refines for
DEMO_MAPS := $(foreach m,city studio sunset,$(RF_ROOT)/tests/data/envmaps/$(m).exr)
COMMON := SCENE=$(SCENE) WIDTH=$(RES) HEIGHT=$(RES) REF_N=$(REF_N) CAMERA=$(CAMERA)
share_rig = mkdir -p $(SESSION)/$(1) && for f in rig calibration calibration.json response.json ref; do \
	  if [ -e $(SESSION)/adaptive/$$f ] && [ ! -e $(SESSION)/$(1)/$$f ]; then \
	    rm -rf $(SESSION)/$(1)/.$$f.tmp && cp -a $(SESSION)/adaptive/$$f $(SESSION)/$(1)/.$$f.tmp && \
	    mv $(SESSION)/$(1)/.$$f.tmp $(SESSION)/$(1)/$$f; fi; done

summary:
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/adaptive.mk SESSION=$(SESSION)/adaptive $(COMMON) \
	  N0=$(N0) ITERATIONS=$(ITERATIONS) M=$(M) TOLERANCE=0 PLATEAU=0 PATIENCE=3 all two-level
	@# one rig, calibrated once, one reference measured once: the other runs start with the adaptive run's (copied
	@# whole with their times, then renamed, so a copy cut short is never taken for a finished one)
	@$(call share_rig,fixed)
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/fixed.mk SESSION=$(SESSION)/fixed $(COMMON) N=$(N_TOTAL) all
	@# the same adaptive session refined for the lights it is relit in (LIGHT_AWARE=1, the three maps)
	@$(call share_rig,light-aware)
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/adaptive.mk SESSION=$(SESSION)/light-aware $(COMMON) \
	  N0=$(N0) ITERATIONS=$(ITERATIONS) M=$(M) TOLERANCE=0 PLATEAU=0 PATIENCE=3 LIGHT_AWARE=1 REFINE_MAPS="$(DEMO_MAPS)" all
	@echo "demo: the $(SCENE) on the virtual rig, narrow kernel, $(RES)x$(RES), against $(REF_N) reference directions"
	@jq -r '"adaptive: \(.directions | length) directions, \([.directions[] | select(.iteration > 0)] | length) inserted in \(.iteration) iterations" + (if .stopped then " (stopped: \(.stopped))" else "" end)' \
	  $(SESSION)/adaptive/iter/$(shell printf %03d $(ITERATIONS))/set.json
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/report.mk SESSION=$(SESSION)
	@echo "relative SSE: in point light against the reference images; relit, against the reference relit in the same map"
	@printf "%-12s %7s %12s %12s %12s %12s\n" method images "point light" city studio sunset
	@rel() { v=$$(jq .relative_sse "$$1"); if [ "$$v" = null ]; then printf " %12s" undefined; else printf " %12.5f" "$$v"; fi; }; \
	for m in adaptive light-aware fixed; do \
	  e=$(SESSION)/$$m/eval/ref.json; \
	  n=$$(jq -r '.triangulation' $$e | sed 's|tri.json|set.json|'); \
	  printf "%-12s %7d" $$m "$$(jq '.directions | length' $(SESSION)/$$m/$$n)"; rel $$e; \
	  for l in city studio sunset; do rel $(SESSION)/$$m/report/compare/field-$$l.json; done; echo; \
	done
	@echo "(light-aware: the adaptive session refined for city, studio and sunset, LIGHT_AWARE=1 REFINE_MAPS=...)"
	@echo "files: $(SESSION)/report/index.html (the plots, timings and renders in three maps: open it in a browser),"
	@echo "       $(SESSION)/adaptive/iter/*/{set,tri,capture,errors}.json (the choices of each iteration and why),"
	@echo "       $(SESSION)/{adaptive,fixed}/{images,renders,eval,light}/, $(SESSION)/*/ref/ (the dense reference)"

.PHONY: summary
