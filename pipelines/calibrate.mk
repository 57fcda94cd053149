# Calibration of the rig (paper section 5.2): each head, aimed over the session's DMX at pan and tilt in STEP_DEG
# steps, lights its spot on the cloth, and the fish-eye camera at the object (FISHEYE_CAMERA: sim, the virtual rig's,
# or exec:CMD) photographs it; each photograph gives the light's direction and brightness factor; calibration.json
# then maps a direction to the preferred head with its pan and tilt (dmx-aim, capture) and divides the brightness out.
#   make -f pipelines/calibrate.mk SESSION=dir [RIG=rig.json] [DMX=sim] [FISHEYE_CAMERA=sim] [STEP_DEG=10]
#        [PAN_DEG=0,350] [TILT_DEG=135,265] [SIZE=192]
# Photographs are files: killed, a re-run takes only the missing ones.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DELETE_ON_ERROR:
.DEFAULT_GOAL := all
RF_ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
BIN ?= $(RF_ROOT)/bin
SESSION ?= session
STEP_DEG ?= 10
PAN_DEG ?= 0,350
TILT_DEG ?= 135,265
SIZE ?= 192
THRESHOLD ?= 0.05
RIG ?= $(RF_ROOT)/tests/data/rig.json
DMX ?= sim
KEEP_ALIVE_S ?= 1
FISHEYE_CAMERA ?= sim
step = $(RF_ROOT)/pipelines/step $(SESSION) $(patsubst $(SESSION)/%,%,$@) --

# the heads copied in, with their fixture files
$(SESSION)/rig/rig.json: $(RIG)
	@mkdir -p $(@D)
	cp -r $(dir $(RIG))fixtures $(@D)/ && jq '.heads[].fixture |= sub("^.*/fixtures/"; "fixtures/")' $< > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@

# rig-calibrate takes the rig's lock itself
$(SESSION)/calibration/fisheye/photos.json: $(SESSION)/rig/rig.json
	@mkdir -p $(@D)
	$(step) $(BIN)/rig-calibrate shoot --rig rig/rig.json --state rig-state.json --dmx $(DMX) --keep-alive-s $(KEEP_ALIVE_S) \
	  --camera '$(FISHEYE_CAMERA)' --step-deg $(STEP_DEG) --pan-deg $(PAN_DEG) --tilt-deg $(TILT_DEG) \
	  --size $(SIZE) --out-dir calibration/fisheye

$(SESSION)/calibration.json: $(SESSION)/calibration/fisheye/photos.json
	$(step) $(BIN)/rig-calibrate fit calibration/fisheye/photos.json --threshold $(THRESHOLD) -o calibration.json

all: $(SESSION)/calibration.json
.PHONY: all
