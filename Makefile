# Upright: one entry point. `make demo` and `make test` come first (README).
#
# Tiers of `make test` (each also runs alone as make test-<tier>; docs/testing.md says what each proves):
#   lib     cmocka unit tests of lib/, float and fixed point, the numpy golden vectors; mutants of the step
#   asan    the same suite built with -fsanitize=address,undefined
#   cross   arm-none-eabi builds and the no-float check; a CMake consumer project built every way
#   lint    ruff, mypy, clang-format, clang-tidy and cppcheck, each with a negative control
#   fw      firmware app tests (cmocka, both variants, ASan+UBSan), and mutants of each safety check
#   fuzz    libFuzzer on the CAN and MAVLink input paths (FUZZ_RUNS inputs each), ASan+UBSan
#   py      Python unit tests; the generated docs; the package installed as users install it
#   bench   make bench --quick runs and writes valid JSON (benchmarks report; nothing is asserted)
#   hil     every shipped scenario in-process and SIL over a pty; faults; reproduction; real time; CLI
#   pil     every shipped scenario on the Cortex-M0 (QEMU's microbit), lockstep over its UART
#   pil-m4  the Cortex-M4 images (mps2-an386, the STM32F4 port): agreement, watchdog, timing faults
#   vcan    every shipped scenario, SIL over SocketCAN vcan0 (a virtme-ng guest kernel if the host has no CAN)
# Opt out of a tier with SKIP="tier ...": the summary lists what was skipped.

SHELL := /bin/bash
.DEFAULT_GOAL := help
VENV := .venv
PY := $(VENV)/bin/python
BUILD := build
SKIP ?=
COMMA := ,

CC ?= cc
WARN := -std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wdouble-promotion -Wshadow \
        -Wstrict-prototypes -Wmissing-prototypes -Wcast-qual -Wundef
LIB_INC := -Ilib/include
# the library's sources by part, from their one list (lib/sources.txt)
lib_part = $(addprefix lib/,$(shell awk '!/^\#/ && $$1 == "$(1)" {print $$2}' lib/sources.txt))
LIB_SRC_CORE := $(call lib_part,common) $(call lib_part,float) $(call lib_part,fixed)
LIB_SRC_FIXED := $(call lib_part,common) $(call lib_part,fixed)
LIB_SRC_ANALYSIS := $(call lib_part,analysis)
LIB_SRC := $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS)
LIB_HDR := $(wildcard lib/include/upright/*.h)

ARM_CC := arm-none-eabi-gcc
ARM_SIZE := arm-none-eabi-size
ARM_COMMON := -std=c99 -Wall -Wextra -Werror -pedantic -Wconversion -Wdouble-promotion -Wshadow \
              -Os -ffunction-sections -fdata-sections -mthumb
M0_FLAGS := -mcpu=cortex-m0plus -mfloat-abi=soft
M4_FLAGS := -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard

.PHONY: check test-deps help setup lib cross cross-lib cross-fw gen fw-host fw-sim test demo reproduce clean bench bench-mcu \
        bench-check step-diff install format fuzz soak sweep faults-report \
        test-lib test-asan test-cross test-lint test-fw test-fuzz test-py test-bench test-hil test-pil test-pil-m4 test-vcan

help:
	@echo "make demo    run the paper's slope experiment end to end"
	@echo "make test    run every test tier (SKIP=\"tier ...\" opts out, listed in the summary)"
	@echo "make lib     host build of the controller library"
	@echo "make cross   arm-none-eabi builds, with flash/RAM sizes"
	@echo "make reproduce  every claim of the paper on the simulated bench -> docs/reproduction/report.md"
	@echo "make bench   benchmarks (not tests) -> bench/results.json; make bench-check compares with it"

setup: $(VENV)/.requirements.stamp
$(VENV)/.requirements.stamp: requirements.lock requirements-nodeps.lock pyproject.toml setup.py tools/setup.sh
	SKIP="$(SKIP)" tools/setup.sh

# One file a family of targets, read in this order (later ones use what earlier ones define).
include mk/lib.mk mk/firmware.mk mk/fuzz.mk mk/tiers.mk mk/runs.mk mk/bench.mk

# ---------------------------------------------------------------- all
TIERS := lib asan cross lint fw fuzz py bench hil pil pil-m4 vcan
# The tiers run in two lanes side by side (tools/run_tiers.sh), each lane's tiers one after
# another: the emulated lockstep tiers in one, never two at once (each is a ping-pong between
# QEMU and the harness, slowed most by a busy core: the micro:bit set took 317 s alone and
# 950 s beside vcan and mps2), the rest in the other. LANES="..." to choose, JOBS=1 for one
# lane in TIERS' order. Every build the tiers need is made first, with -j2, so that the lanes
# never build the same file.
JOBS ?= 2
LANES ?= $(if $(filter 1,$(JOBS)),"$(TIERS)","vcan pil pil-m4" "hil py fw lib fuzz lint bench asan cross")
test:
	@start=$$(date +%s); $(MAKE) --no-print-directory setup SKIP="$(SKIP)" && \
	  $(MAKE) --no-print-directory -j$(JOBS) test-deps SKIP="$(SKIP)" && \
	  UPRIGHT_TEST_START=$$start tools/run_tiers.sh "$(SKIP)" $(LANES)
# Day to day: every tier but the emulated ones (pil, pil-m4, vcan and bench, whose counts and loops run in QEMU).
check:
	@$(MAKE) --no-print-directory test SKIP="pil pil-m4 vcan bench $(SKIP)" LANES='"hil" "py fw lib fuzz lint asan cross"'

clean:
	rm -rf $(BUILD)

# What the tiers of make test need built, all of it, before any tier runs (make test does
# this with -j2, so that two lanes never build the same file at once).
test-deps: $(foreach t,$(filter-out $(SKIP),$(TIERS)),$(DEPS_$(t)))
