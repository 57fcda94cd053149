# Calibration of the rig (paper section 5.2): the fish-eye camera at the object photographs each head's spot for pan
# and tilt in STEP_DEG steps; each photograph gives the light's direction and brightness factor; calibration.json
# then maps a direction to the preferred head with its pan and tilt (dmx-aim) and divides the brightness out.
#   make -f pipelines/calibrate.mk SESSION=dir [STEP_DEG=10] [PAN_DEG=0,350] [TILT_DEG=135,265] [SIZE=192]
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
step = $(RF_ROOT)/pipelines/step $(SESSION) $(patsubst $(SESSION)/%,%,$@) --

$(SESSION)/calibration/fisheye/photos.json:
	@mkdir -p $(@D)
	$(step) flock rig.lock $(BIN)/rig-calibrate shoot --step-deg $(STEP_DEG) --pan-deg $(PAN_DEG) --tilt-deg $(TILT_DEG) \
	  --size $(SIZE) --out-dir calibration/fisheye

$(SESSION)/calibration.json: $(SESSION)/calibration/fisheye/photos.json
	$(step) $(BIN)/rig-calibrate fit calibration/fisheye/photos.json --threshold $(THRESHOLD) -o calibration.json

all: $(SESSION)/calibration.json
.PHONY: all
