# Calibration of the rig (paper section 5.2): each head, aimed over the session's DMX at pan and tilt in STEP_DEG
# steps, lights its spot on the cloth, and the fish-eye camera at the object (FISHEYE_CAMERA: sim, the virtual rig's,
# exec:CMD, or gphoto2[:MODEL@PORT]) photographs it; each photograph gives the light's direction and brightness
# factor; calibration.json then maps a direction to the preferred head with its pan and tilt (dmx-aim, capture) and
# divides the brightness out. A camera that takes brackets (FISHEYE_EXPOSURES_MS; gphoto2 always) takes every bracket
# first, its own response is recovered from them (calibration/fisheye/response.json), then each is merged.
#   make -f pipelines/calibrate.mk SESSION=dir [RIG=rig.json] [DMX=sim] [FISHEYE_CAMERA=sim] [STEP_DEG=10]
#        [PAN_DEG=0,350] [TILT_DEG=135,265] [SIZE=192] [FISHEYE_EXPOSURES_MS=ms,...] [LENS_RADIUS=0.4]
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
# a real camera's bracket (flicker-safe multiples of 20 ms; shorter frames are added while the spot saturates)
GPHOTO_EXPOSURES_MS := 20,80,320
FISHEYE_EXPOSURES_MS ?= $(if $(filter gphoto2%,$(FISHEYE_CAMERA)),$(GPHOTO_EXPOSURES_MS))
FISHEYE_MIN_EXPOSURE_MS ?= 0.25
LENS_RADIUS ?= 0.4
FISHEYE := calibration/fisheye
step = $(RF_ROOT)/pipelines/step $(SESSION) $(patsubst $(SESSION)/%,%,$@) --

# the heads copied in, with their fixture files
$(SESSION)/rig/rig.json: $(RIG)
	@mkdir -p $(@D)
	cp -r $(dir $(RIG))fixtures $(@D)/ && jq '.heads[].fixture |= sub("^.*/fixtures/"; "fixtures/")' $< > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@

# rig-calibrate takes the rig's lock itself
shoot = $(BIN)/rig-calibrate shoot --rig rig/rig.json --state rig-state.json --dmx $(DMX) --keep-alive-s $(KEEP_ALIVE_S) \
  --camera '$(FISHEYE_CAMERA)' --step-deg $(STEP_DEG) --pan-deg $(PAN_DEG) --tilt-deg $(TILT_DEG) --size $(SIZE) \
  --lens-radius $(LENS_RADIUS) --out-dir $(FISHEYE)
ifeq ($(FISHEYE_EXPOSURES_MS),)
$(SESSION)/$(FISHEYE)/photos.json: $(SESSION)/rig/rig.json
	@mkdir -p $(@D)
	$(step) $(shoot)
else
shoot += --exposures-ms $(FISHEYE_EXPOSURES_MS) --min-exposure-ms $(FISHEYE_MIN_EXPOSURE_MS)
# every bracket, then the fish-eye camera's response from them (section 5.1), then the photographs merged with it
$(SESSION)/$(FISHEYE)/response.json: $(SESSION)/rig/rig.json
	@mkdir -p $(@D)
	$(step) bash -c '$(shoot) && $(BIN)/hdr-merge --calibrate $(FISHEYE)/*/bracket.json -o $(FISHEYE)/response.json'
$(SESSION)/$(FISHEYE)/photos.json: $(SESSION)/$(FISHEYE)/response.json
	$(step) $(shoot) --response $(FISHEYE)/response.json
endif

$(SESSION)/calibration.json: $(SESSION)/$(FISHEYE)/photos.json
	$(step) $(BIN)/rig-calibrate fit $(FISHEYE)/photos.json --threshold $(THRESHOLD) -o calibration.json

all: $(SESSION)/calibration.json
.PHONY: all
