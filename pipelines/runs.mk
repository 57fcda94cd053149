# The runs of a session folder, for the pipelines that read finished sessions (report.mk, view.mk): SESSION itself
# when it holds session.json, else the folders one level down that do (the demo's adaptive/ and fixed/).
RUNS := $(patsubst %/session.json,%,$(wildcard $(SESSION)/session.json $(SESSION)/*/session.json))
ifeq ($(RUNS),)
$(error $(SESSION): no session.json here or one level down; run a pipeline first (make demo))
endif
FIRST := $(firstword $(RUNS))
run_name = $(if $(filter $(SESSION),$(1)),$(notdir $(abspath $(SESSION))),$(notdir $(1)))
# a run's complete iterations (captured and triangulated), as iter/NNN/ folders, and the last of them
iters_of = $(sort $(filter $(dir $(wildcard $(1)/iter/*/tri.json)),$(dir $(wildcard $(1)/iter/*/capture.json))))
final_of = $(lastword $(call iters_of,$(1)))
