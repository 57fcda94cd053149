# A session report (paper Fig. 5, 6, 7, 14, 15; renders in several environment maps): one static HTML page.
#   make -f pipelines/report.mk SESSION=dir [MAPS="a.exr b.exr"] [PLOT_KERNELS="narrow wide"]
# SESSION is a session folder (it holds session.json) or a folder of them (the demo's adaptive/ and fixed/).
# For each run R the report derives, inside R/report/: the error of every iteration's field against R's dense
# reference (Fig. 7), the triangulation of the reference, and the field, its two-level field and the reference
# relit in each map. SESSION/report/ then gets the plot data, the plots (gnuplot) and index.html, which embeds
# every image: copy it anywhere, no server needed. A re-run redoes only what is missing or older than its inputs.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
.DEFAULT_GOAL := all

RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= demo-session
MAPS ?= $(wildcard $(RF_ROOT)/tests/data/envmaps/*.exr)
PLOT_KERNELS ?= narrow wide
OUT := $(SESSION)/report
GNUPLOT := gnuplot -e "set terminal pngcairo size 720,560 font ',11'"

include $(RF_ROOT)/pipelines/runs.mk
map_name = $(basename $(notdir $(1)))
MAP_NAMES := $(foreach m,$(MAPS),$(call map_name,$(m)))
step = $(RF_ROOT)/pipelines/step $(1) $(patsubst $(1)/%,%,$@) --

# One exposure per map for every PNG of it, from the first run's reference rendering (FIRST): renders compare by eye.

# --- per run ------------------------------------------------------------------------------------------------
# $(1) run folder, $(2) name, $(3) final iteration folder (with /)
# sse-eval's image flags for a run's report evaluations, as its session ran: its box, and its interpolation (a
# SCHEME=auto session's RBF is fitted to the final field only: every iteration is evaluated barycentric, solid-angle,
# and the report's Runs table says so)
eval_flags = --box $(shell jq -r '.parameters.BOX // 1' $(1)/session.json) --scheme $(shell jq -r \
  '.parameters.SCHEME // "solid-angle" | if . == "auto" then "solid-angle" else . end' $(1)/session.json)
define run_rules
$(1)/report/ref-tri.json: $(1)/ref/set.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/triangulate ref/set.json -o report/ref-tri.json

# Fig. 7: every complete iteration's field against the dense reference
$(foreach i,$(call iters_of,$(1)),
$(1)/report/eval/$(notdir $(i:%/=%)).json: $(i)tri.json $(i)capture.json $(1)/ref/capture.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/sse-eval $(patsubst $(1)/%,%,$(i))tri.json --images images --reference ref/set.json \
	  --reference-images ref/images $(call eval_flags,$(1)) -q \
	  -o $$(patsubst $(1)/%,%,$$@)
)
$(OUT)/data/$(2)-curve.dat: $(foreach i,$(call iters_of,$(1)),$(1)/report/eval/$(notdir $(i:%/=%)).json)
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/report-data curve $(1) $$^ > $$@.tmp && mv $$@.tmp $$@

# Fig. 7's two-level point: the combined field against the same reference, at the images captured (n + p)
$(1)/report/eval/two-level.json: $(3)tri.json $(1)/two-level/set.json $(1)/ref/capture.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/sse-eval $(patsubst $(1)/%,%,$(3))tri.json --images two-level/images --reference ref/set.json \
	  --reference-images ref/images $(call eval_flags,$(1)) -q \
	  --any-kernel -o report/eval/two-level.json
$(OUT)/data/$(2)-two-level-curve.dat: $(1)/report/eval/two-level.json $(1)/two-level/set.json
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/report-data two-level $$^ > $$@.tmp && mv $$@.tmp $$@

# Fig. 5: the directions by iteration of insertion (and kernel, in a two-level field)
$(OUT)/data/$(2)-set.dat: $(3)set.json $(wildcard $(1)/two-level/set.json)
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/report-data set $$^ > $$@.tmp && mv $$@.tmp $$@

# Fig. 6: the error of every reference direction, for the final field
$(OUT)/data/$(2)-errors.dat: $(1)/report/eval/$(notdir $(3:%/=%)).json
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/report-data errors $$< > $$@.tmp && mv $$@.tmp $$@

# Fig. 15: the Delaunay edge angles, sorted, with their percentile; "wide" where an end was recorded wide
$(OUT)/data/$(2)-edges.dat: $(3)tri.json $(wildcard $(1)/two-level/set.json)
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/edge-angles $$^ > $$@.tmp && mv $$@.tmp $$@
$(OUT)/data/$(2)-ref-edges.dat: $(1)/report/ref-tri.json
	@mkdir -p $$(@D)
	$(RF_ROOT)/pipelines/edge-angles $$< > $$@.tmp && mv $$@.tmp $$@

$(foreach m,$(MAPS),$(call map_rules,$(1),$(2),$(3),$(m),$(call map_name,$(m))))
endef

# $(4) map file, $(5) map name: the field, the two-level field and the reference relit, as EXR and PNG
define map_rules

$(1)/report/maps/$(5).exr: $(4)
	@mkdir -p $$(@D)
	cp $$< $$@.tmp && mv $$@.tmp $$@
$(1)/report/light/$(5).json: $(3)tri.json $(1)/report/maps/$(5).exr
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/weights $(patsubst $(1)/%,%,$(3))tri.json --map report/maps/$(5).exr -q -o report/light/$(5).json
$(1)/report/light/ref-$(5).json: $(1)/report/ref-tri.json $(1)/report/maps/$(5).exr
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/weights report/ref-tri.json --map report/maps/$(5).exr -q -o report/light/ref-$(5).json
$(1)/report/renders/$(5).exr: $(1)/report/light/$(5).json $(3)capture.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/relight report/light/$(5).json --images images -q -o report/renders/$(5).exr
$(1)/report/renders/ref-$(5).exr: $(1)/report/light/ref-$(5).json $(1)/ref/capture.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/relight report/light/ref-$(5).json --images ref/images -q -o report/renders/ref-$(5).exr
$(1)/report/renders/two-level-$(5).exr: $(1)/report/light/$(5).json $(1)/two-level/set.json
	@mkdir -p $$(@D)
	$$(call step,$(1)) $(BIN)/relight report/light/$(5).json --images two-level/images -q -o report/renders/two-level-$(5).exr
$(1)/report/compare/%-$(5).json: $(1)/report/renders/%-$(5).exr $(1)/report/renders/ref-$(5).exr
	@mkdir -p $$(@D)
	$(BIN)/sse-eval --render $$< --against $(1)/report/renders/ref-$(5).exr -o $$@
$(1)/report/compare/field-$(5).json: $(1)/report/renders/$(5).exr $(1)/report/renders/ref-$(5).exr
	@mkdir -p $$(@D)
	$(BIN)/sse-eval --render $$< --against $(1)/report/renders/ref-$(5).exr -o $$@
$(OUT)/img/$(2)-%-$(5).png: $(1)/report/renders/%-$(5).exr $(OUT)/img/$(5).stops
	@mkdir -p $$(@D)
	$(BIN)/to-png $$< --exposure $$$$(cat $(OUT)/img/$(5).stops) -o $$@ >/dev/null
$(OUT)/img/$(2)-field-$(5).png: $(1)/report/renders/$(5).exr $(OUT)/img/$(5).stops
	@mkdir -p $$(@D)
	$(BIN)/to-png $$< --exposure $$$$(cat $(OUT)/img/$(5).stops) -o $$@ >/dev/null
endef

$(foreach r,$(RUNS),$(eval $(call run_rules,$(r),$(call run_name,$(r)),$(call final_of,$(r)))))

$(OUT)/img/%.stops: $(FIRST)/report/renders/ref-%.exr
	@mkdir -p $(@D)
	$(BIN)/to-png $< --auto 99.5 -o $(@D)/$*.auto.png > $@.tmp && mv $@.tmp $@

# --- across runs --------------------------------------------------------------------------------------------
$(OUT)/data/spectrum-%.json:
	@mkdir -p $(@D)
	$(BIN)/kernel-spectrum --kernel $* -o $@
$(OUT)/data/spectrum-%.dat: $(OUT)/data/spectrum-%.json
	$(RF_ROOT)/pipelines/report-data spectrum $< > $@.tmp && mv $@.tmp $@

NAMES := $(foreach r,$(RUNS),$(call run_name,$(r)))
CURVES := $(foreach r,$(RUNS),$(call run_name,$(r)) $(if $(wildcard $(r)/two-level/set.json),$(call run_name,$(r))-two-level))
HAS_TWO_LEVEL := $(foreach r,$(RUNS),$(if $(wildcard $(r)/two-level/set.json),$(r)))
RENDER_PNGS := $(foreach r,$(RUNS),$(foreach m,$(MAP_NAMES),$(OUT)/img/$(call run_name,$(r))-field-$(m).png \
  $(OUT)/img/$(call run_name,$(r))-ref-$(m).png $(if $(filter $(r),$(HAS_TWO_LEVEL)),$(OUT)/img/$(call run_name,$(r))-two-level-$(m).png)))
COMPARES := $(foreach r,$(RUNS),$(foreach m,$(MAP_NAMES),$(r)/report/compare/field-$(m).json \
  $(if $(filter $(r),$(HAS_TWO_LEVEL)),$(r)/report/compare/two-level-$(m).json)))
SPECTRA := $(foreach k,$(PLOT_KERNELS),$(OUT)/data/spectrum-$(k).dat)
PLOTS := $(foreach n,$(NAMES),$(OUT)/plots/directions-$(n).png $(OUT)/plots/errors-$(n).png) \
  $(OUT)/plots/curve.png $(OUT)/plots/spectra.png $(OUT)/plots/edges.png

$(OUT)/plots/directions-%.png: $(OUT)/data/%-set.dat $(RF_ROOT)/pipelines/plots/directions.gp
	@mkdir -p $(@D)
	$(GNUPLOT) -e "in='$<'; out='$@.tmp'; name='$*'" $(RF_ROOT)/pipelines/plots/directions.gp && mv $@.tmp $@
$(OUT)/plots/errors-%.png: $(OUT)/data/%-errors.dat $(RF_ROOT)/pipelines/plots/errors.gp
	@mkdir -p $(@D)
	$(GNUPLOT) -e "in='$<'; out='$@.tmp'; name='$*'" $(RF_ROOT)/pipelines/plots/errors.gp && mv $@.tmp $@
$(OUT)/plots/curve.png: $(foreach n,$(CURVES),$(OUT)/data/$(n)-curve.dat) $(RF_ROOT)/pipelines/plots/curve.gp
	@mkdir -p $(@D)
	$(GNUPLOT) -e "names='$(CURVES)'; dir='$(OUT)/data'; out='$@.tmp'" $(RF_ROOT)/pipelines/plots/curve.gp && mv $@.tmp $@
$(OUT)/plots/spectra.png: $(SPECTRA) $(RF_ROOT)/pipelines/plots/spectra.gp
	@mkdir -p $(@D)
	$(GNUPLOT) -e "kernels='$(PLOT_KERNELS)'; dir='$(OUT)/data'; out='$@.tmp'" $(RF_ROOT)/pipelines/plots/spectra.gp && mv $@.tmp $@
$(OUT)/plots/edges.png: $(foreach n,$(NAMES),$(OUT)/data/$(n)-edges.dat) $(OUT)/data/$(firstword $(NAMES))-ref-edges.dat \
    $(SPECTRA) $(RF_ROOT)/pipelines/plots/edges.gp
	@mkdir -p $(@D)
	$(GNUPLOT) -e "names='$(NAMES)'; wides='$(foreach r,$(HAS_TWO_LEVEL),$(call run_name,$(r)))'; ref='$(firstword $(NAMES))-ref'; kernels='$(PLOT_KERNELS)'; dir='$(OUT)/data'; out='$@.tmp'; \
	  $(foreach k,$(PLOT_KERNELS),d10_$(k)=$$(jq .d10_deg $(OUT)/data/spectrum-$(k).json); d50_$(k)=$$(jq .d50_deg $(OUT)/data/spectrum-$(k).json);)" \
	  $(RF_ROOT)/pipelines/plots/edges.gp && mv $@.tmp $@

$(OUT)/index.html: $(PLOTS) $(RENDER_PNGS) $(COMPARES) $(RF_ROOT)/pipelines/report-html
	$(RF_ROOT)/pipelines/report-html "$(SESSION)" "$(MAP_NAMES)" "$(PLOT_KERNELS)" $(RUNS) > $@.tmp && mv $@.tmp $@
	@echo "report: $@"

# made by pattern rules, but results like any other: never deleted as intermediates
.PRECIOUS: $(OUT)/img/%.stops $(OUT)/data/spectrum-%.json $(OUT)/img/%.png %.json %.exr

all: $(OUT)/index.html
.PHONY: all
