# The demo: an adaptive acquisition on the virtual rig (and its two-level field) against a fixed pattern of the
# same count, both evaluated against the same dense reference and relit in real environment maps; then the report.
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
COMMON := SCENE=$(SCENE) WIDTH=$(RES) HEIGHT=$(RES) REF_N=$(REF_N) CAMERA=$(CAMERA)

summary:
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/adaptive.mk SESSION=$(SESSION)/adaptive $(COMMON) \
	  N0=$(N0) ITERATIONS=$(ITERATIONS) M=$(M) TOLERANCE=0 all two-level
	@# one rig, calibrated once, one reference measured once: the fixed run starts with the adaptive run's (copied
	@# whole with their times, then renamed, so a copy cut short is never taken for a finished one)
	@mkdir -p $(SESSION)/fixed && for f in rig calibration calibration.json response.json ref; do \
	  if [ -e $(SESSION)/adaptive/$$f ] && [ ! -e $(SESSION)/fixed/$$f ]; then \
	    rm -rf $(SESSION)/fixed/.$$f.tmp && cp -a $(SESSION)/adaptive/$$f $(SESSION)/fixed/.$$f.tmp && \
	    mv $(SESSION)/fixed/.$$f.tmp $(SESSION)/fixed/$$f; fi; done
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/fixed.mk SESSION=$(SESSION)/fixed $(COMMON) N=$(N_TOTAL) all
	@echo "demo: the $(SCENE) on the virtual rig, narrow kernel, $(RES)x$(RES), against $(REF_N) reference directions"
	@printf "%-10s %7s %14s %12s %s\n" method images "total SSE" relative "relit image"
	@for m in adaptive fixed; do \
	  e=$(SESSION)/$$m/eval/ref.json; \
	  n=$$(jq -r '.triangulation' $$e | sed 's|tri.json|set.json|'); \
	  printf "%-10s %7d %14.3f %12.5f %s\n" $$m "$$(jq '.directions | length' $(SESSION)/$$m/$$n)" \
	    "$$(jq .total_sse $$e)" "$$(jq .relative_sse $$e)" "$(SESSION)/$$m/renders/studio.exr"; \
	done
	@jq -r '"adaptive: \(.directions | length) directions, \([.directions[] | select(.iteration > 0)] | length) inserted in \(.iteration) iterations" + (if .stopped then " (stopped: \(.stopped))" else "" end)' \
	  $(SESSION)/adaptive/iter/$(shell printf %03d $(ITERATIONS))/set.json
	@$(MAKE) --no-print-directory -s -f $(RF_ROOT)/pipelines/report.mk SESSION=$(SESSION)
	@echo "files: $(SESSION)/report/index.html (the plots, timings and renders in three maps: open it in a browser),"
	@echo "       $(SESSION)/adaptive/iter/*/{set,tri,capture,errors}.json (the choices of each iteration and why),"
	@echo "       $(SESSION)/{adaptive,fixed}/{images,renders,eval,light}/, $(SESSION)/*/ref/ (the dense reference)"

.PHONY: summary
