# Two-level session (paper section 9): the adaptive session of adaptive.mk, then the sparse directions of S_0
# recorded again with the wide kernel, scaled into the narrow field, relit; WIDE_RULE=density for section 10.1.
#   make -f pipelines/two-level.mk SESSION=dir [all adaptive.mk variables] [WIDE_RULE=paper|density]
include $(dir $(lastword $(MAKEFILE_LIST)))adaptive.mk
.DEFAULT_GOAL := two-level
