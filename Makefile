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

.PHONY: check test-deps help setup lib cross cross-lib cross-fw gen fw-host test demo reproduce clean bench bench-mcu bench-check step-diff install format fuzz soak sweep \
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

# ---------------------------------------------------------------- lib (host)
LIB_OBJ := $(patsubst lib/src/%.c,$(BUILD)/host/lib/%.o,$(LIB_SRC))
$(BUILD)/host/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(WARN) -O2 -g -fPIC $(LIB_INC) -c $< -o $@
$(BUILD)/host/libupright.a: $(LIB_OBJ)
	@mkdir -p $(@D)
	ar rcs $@ $^
$(BUILD)/host/libupright.so: $(LIB_OBJ) lib/python/upr_abi.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(WARN) -O2 -g -fPIC -shared $(LIB_INC) -o $@ $(LIB_OBJ) lib/python/upr_abi.c -lm
lib: $(BUILD)/host/libupright.a $(BUILD)/host/libupright.so

# ---------------------------------------------------------------- lib tests
TEST_SRC := $(wildcard tests/lib/test_*.c)
TEST_HDR := $(wildcard tests/lib/*.h)
# The lib suite, built four ways: plain and under the sanitizers, each with
# the host's int64 products and with the step's products formed as ARMv6-M
# forms them (four 16 x 16 products for the high word, UPR_Q_SPLIT_MUL;
# under UBSan its int32 arithmetic is checked too).
ASAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
define lib_test_build
$(BUILD)/$(1): $(TEST_SRC) $(TEST_HDR) $(LIB_SRC) $(LIB_HDR) $(BUILD)/golden/golden.h
	@mkdir -p $$(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -O1 -g $(2) $(LIB_INC) -I$(BUILD)/golden -Itests/lib \
	  -o $$@ $(TEST_SRC) $(LIB_SRC) -lcmocka -lm
endef
$(eval $(call lib_test_build,host/test_lib,))
$(eval $(call lib_test_build,host/test_lib_split,-DUPR_Q_SPLIT_MUL))
$(eval $(call lib_test_build,asan/test_lib,$(ASAN_FLAGS)))
$(eval $(call lib_test_build,asan/test_lib_split,-DUPR_Q_SPLIT_MUL $(ASAN_FLAGS)))
$(BUILD)/golden/golden.h: tests/lib/gen_golden.py $(VENV)/.requirements.stamp
	@mkdir -p $(@D)
	$(PY) tests/lib/gen_golden.py $@

DEPS_lib := $(BUILD)/host/test_lib $(BUILD)/host/test_lib_split $(VENV)/.requirements.stamp
test-lib: $(DEPS_lib)
	@echo "== tier lib: cmocka unit tests (float, fixed point, analysis, closed loop)"
	$(BUILD)/host/test_lib
	@echo "lib: again with the products split as on ARMv6-M (UPR_Q_SPLIT_MUL)"
	$(BUILD)/host/test_lib_split
	@echo "lib: negative controls: the fixed-point step broken in turn must fail its test"
	$(PY) tools/lib_mutants.py $(BUILD)/golden
DEPS_asan := $(BUILD)/asan/test_lib $(BUILD)/asan/test_lib_split
test-asan: $(DEPS_asan)
	@echo "== tier asan: lib suite under -fsanitize=address,undefined"
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(BUILD)/asan/test_lib
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(BUILD)/asan/test_lib_split

# ---------------------------------------------------------------- cross
M0_OBJ := $(patsubst lib/src/%.c,$(BUILD)/m0plus/lib/%.o,$(LIB_SRC_FIXED))
M4_OBJ := $(patsubst lib/src/%.c,$(BUILD)/m4/lib/%.o,$(LIB_SRC_CORE))
$(BUILD)/m0plus/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M0_FLAGS) $(LIB_INC) -c $< -o $@
$(BUILD)/m4/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M4_FLAGS) $(LIB_INC) -c $< -o $@
$(BUILD)/m0plus/libupright_q.a: $(M0_OBJ)
	@mkdir -p $(@D)
	arm-none-eabi-ar rcs $@ $^
$(BUILD)/m4/libupright.a: $(M4_OBJ)
	@mkdir -p $(@D)
	arm-none-eabi-ar rcs $@ $^
$(BUILD)/m0plus/example/minimal_q.o: lib/examples/minimal_q.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M0_FLAGS) $(LIB_INC) -c $< -o $@
$(BUILD)/m0plus/negative/uses_float.o: tests/cross/uses_float.c
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M0_FLAGS) -c $< -o $@
$(BUILD)/m0plus/state_sizes.o: tools/state_sizes.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M0_FLAGS) $(LIB_INC) -fno-common -c $< -o $@
$(BUILD)/m4/state_sizes.o: tools/state_sizes.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_COMMON) $(M4_FLAGS) $(LIB_INC) -fno-common -c $< -o $@
cross-lib: $(BUILD)/m0plus/libupright_q.a $(BUILD)/m4/libupright.a $(BUILD)/m0plus/example/minimal_q.o \
           $(BUILD)/m0plus/state_sizes.o $(BUILD)/m4/state_sizes.o
	@tools/lib_sizes.sh $(BUILD)

DEPS_cross := cross-lib $(BUILD)/m0plus/negative/uses_float.o
test-cross: $(DEPS_cross)
	@echo "== tier cross: Cortex-M0+ objects contain no float instruction and no float helper"
	tools/check_nofloat.sh $(M0_OBJ) $(BUILD)/m0plus/example/minimal_q.o
	@echo "cross: negative control: the check must reject an object that uses float"
	@if tools/check_nofloat.sh $(BUILD)/m0plus/negative/uses_float.o >/dev/null; then \
	  echo "check_nofloat accepted a float object: the check is broken"; exit 1; \
	else echo "cross: negative control rejected, as it must be"; fi
	@echo "cross: a CMake consumer project (tests/consumer): add_subdirectory, FetchContent, make install + find_package and pkg-config, the M4 and the M0+"
	tests/consumer/check.sh $(BUILD)

# ---------------------------------------------------------------- protocol codecs (generated at build time)
GEN := $(BUILD)/gen
$(GEN)/stamp: firmware/proto/upright.dbc firmware/proto/upright.xml tools/gen_proto.py $(VENV)/.requirements.stamp
	$(PY) tools/gen_proto.py $(GEN)
gen: $(GEN)/stamp

# ---------------------------------------------------------------- firmware (host port)
FW_INC := -Ilib/include -Ifirmware/app -Ifirmware/hal -isystem $(GEN)/can -isystem $(GEN)/proto -isystem $(GEN)/mavlink
FW_WARN := -std=c99 -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow -Wno-address-of-packed-member
FW_APP_SRC := $(wildcard firmware/app/*.c)
FW_APP_HDR := $(wildcard firmware/app/*.h firmware/app/*.def firmware/hal/*.h)
$(BUILD)/host/fw/upright_can.o: $(GEN)/stamp
	@mkdir -p $(@D)
	$(CC) -std=c99 -O2 -g -fPIC -c $(GEN)/can/upright.c -I$(GEN)/can -o $@
define fw_host
$(BUILD)/host/$(1): $(FW_APP_SRC) $(FW_APP_HDR) $(wildcard firmware/ports/host/*.[ch]) $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS) $(LIB_HDR) $(BUILD)/host/fw/upright_can.o
	@mkdir -p $$(@D)
	$(CC) $(FW_WARN) -O2 -g $(2) $(FW_INC) -o $$@ $(wildcard firmware/ports/host/*.c) $(FW_APP_SRC) $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS) \
	  $(BUILD)/host/fw/upright_can.o -lm
endef
$(eval $(call fw_host,upright_fw_host,))
$(eval $(call fw_host,upright_fw_host_f32,-DUPR_APP_F32))
$(BUILD)/host/upr_socketcand: upright/hil/bridge/upr_socketcand.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -g -o $@ $<
fw-host: $(BUILD)/host/upright_fw_host $(BUILD)/host/upright_fw_host_f32 $(BUILD)/host/upr_socketcand

# ---------------------------------------------------------------- firmware images (cross)
# Firmware images: the app and lib for each board (fixed point by default; FW_VARIANT=f32 for float).
FW_VARIANT ?= fixed
FW_VARIANT_FLAGS := $(if $(filter f32,$(FW_VARIANT)),-DUPR_APP_F32,)
FW_ARM_FLAGS = -std=c99 -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow -Wno-address-of-packed-member \
  -Os -g -ffunction-sections -fdata-sections -mthumb $(M4_FLAGS) $(FW_VARIANT_FLAGS) $(FW_INC) -Ifirmware/ports/cortex-m
FW_ARM_LINK := -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -lm
CORTEXM_SRC := firmware/ports/cortex-m/cortexm.c
MPS2_SRC := firmware/ports/mps2-an386/startup.c firmware/ports/mps2-an386/main.c $(CORTEXM_SRC)
$(BUILD)/mps2/upright_fw_mps2-an386.elf: $(MPS2_SRC) firmware/ports/cortex-m/cortexm.h firmware/ports/mps2-an386/linker.ld $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $(@D)
	$(ARM_CC) $(FW_ARM_FLAGS) -c $(GEN)/can/upright.c -w -o $(BUILD)/mps2/upright_can.o
	$(ARM_CC) $(FW_ARM_FLAGS) -T firmware/ports/mps2-an386/linker.ld -o $@ $(MPS2_SRC) $(FW_APP_SRC) $(LIB_SRC) \
	  $(BUILD)/mps2/upright_can.o -Wl,-Map=$(BUILD)/mps2/upright_fw_mps2-an386.map $(FW_ARM_LINK)
# The same image on the simulator's clock (UPR_SIM_TICK): a test build, for fault scenarios in PIL.
$(BUILD)/mps2/upright_fw_mps2-an386_simclock.elf: $(BUILD)/mps2/upright_fw_mps2-an386.elf
	$(ARM_CC) $(FW_ARM_FLAGS) -DUPR_PORT_SIM_CLOCK -T firmware/ports/mps2-an386/linker.ld -o $@ $(MPS2_SRC) $(FW_APP_SRC) \
	  $(LIB_SRC) $(BUILD)/mps2/upright_can.o $(FW_ARM_LINK)
STM32_SRC := $(wildcard firmware/ports/stm32f4/*.c) $(CORTEXM_SRC)
$(BUILD)/stm32f4/upright_fw_stm32f4.elf: $(STM32_SRC) $(wildcard firmware/ports/stm32f4/*.h firmware/ports/cortex-m/*.h) firmware/ports/stm32f4/linker.ld $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $(@D)
	$(ARM_CC) $(FW_ARM_FLAGS) -c $(GEN)/can/upright.c -w -o $(BUILD)/stm32f4/upright_can.o
	$(ARM_CC) $(FW_ARM_FLAGS) -Ifirmware/ports/stm32f4 -T firmware/ports/stm32f4/linker.ld -o $@ $(STM32_SRC) $(FW_APP_SRC) $(LIB_SRC) \
	  $(BUILD)/stm32f4/upright_can.o -Wl,-Map=$(BUILD)/stm32f4/upright_fw_stm32f4.map $(FW_ARM_LINK)
# The same port for QEMU's netduinoplus2 (STM32F405): no RCC, bxCAN or IWDG there (see the port's header).
$(BUILD)/stm32f4/upright_fw_stm32f4_qemu.elf: $(BUILD)/stm32f4/upright_fw_stm32f4.elf
	$(ARM_CC) $(FW_ARM_FLAGS) -DUPR_PORT_EMULATED -Ifirmware/ports/stm32f4 -T firmware/ports/stm32f4/linker.ld -o $@ \
	  $(STM32_SRC) $(FW_APP_SRC) $(LIB_SRC) $(BUILD)/stm32f4/upright_can.o $(FW_ARM_LINK)
# The micro:bit (nRF51822, Cortex-M0): the fixed-point firmware on ARMv6-M, built for the M0+ like the library.
FW_M0_FLAGS = $(subst $(M4_FLAGS),$(M0_FLAGS),$(FW_ARM_FLAGS))
MICROBIT_SRC := firmware/ports/microbit/startup.c firmware/ports/microbit/main.c $(CORTEXM_SRC)
$(BUILD)/microbit/upright_fw_microbit.elf: $(MICROBIT_SRC) firmware/ports/cortex-m/cortexm.h firmware/ports/microbit/linker.ld $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $(@D)
	@if [ -n "$(FW_VARIANT_FLAGS)" ]; then echo "microbit: the Cortex-M0 port is fixed point only (no FPU)"; exit 1; fi
	$(ARM_CC) $(FW_M0_FLAGS) -c $(GEN)/can/upright.c -w -o $(BUILD)/microbit/upright_can.o
	$(ARM_CC) $(FW_M0_FLAGS) -T firmware/ports/microbit/linker.ld -o $@ $(MICROBIT_SRC) $(FW_APP_SRC) $(LIB_SRC) \
	  $(BUILD)/microbit/upright_can.o -Wl,-Map=$(BUILD)/microbit/upright_fw_microbit.map $(FW_ARM_LINK)
$(BUILD)/microbit/upright_fw_microbit_simclock.elf: $(BUILD)/microbit/upright_fw_microbit.elf
	$(ARM_CC) $(FW_M0_FLAGS) -DUPR_PORT_SIM_CLOCK -T firmware/ports/microbit/linker.ld -o $@ $(MICROBIT_SRC) $(FW_APP_SRC) \
	  $(LIB_SRC) $(BUILD)/microbit/upright_can.o $(FW_ARM_LINK)
FW_IMAGES := $(BUILD)/mps2/upright_fw_mps2-an386.elf $(if $(STM32_SRC),$(BUILD)/stm32f4/upright_fw_stm32f4.elf,) \
  $(if $(FW_VARIANT_FLAGS),,$(BUILD)/microbit/upright_fw_microbit.elf)
cross-fw: $(FW_IMAGES)
	@echo "firmware images (flash = text + data, RAM = data + bss incl. the $(if $(FW_VARIANT_FLAGS),float,fixed-point) controller and stack):"
	@arm-none-eabi-size $(FW_IMAGES) | awk 'NR==1{printf "%-44s %9s %9s\n", "image", "flash_B", "ram_B"; next} {printf "%-44s %9d %9d\n", $$6, $$1+$$2, $$2+$$3}'

cross: cross-lib cross-fw

# The library for host users: headers, the static library, CMake package files and a
# pkg-config file, built by lib/CMakeLists.txt (the way firmware projects take it in).
PREFIX ?= /usr/local
install:
	cmake -S lib -B $(BUILD)/cmake-install -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=$(PREFIX)
	cmake --build $(BUILD)/cmake-install
	cmake --install $(BUILD)/cmake-install

# ---------------------------------------------------------------- firmware tests
FW_TEST_SRC := $(wildcard firmware/tests/test_fw*.c) firmware/tests/fw_test.c firmware/tests/test_support_fake_hal.c
define fw_test
$(BUILD)/$(1)/test_fw$(3): $(FW_TEST_SRC) $(wildcard firmware/tests/*.h) $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -Wno-address-of-packed-member -O1 -g $(2) $(FW_INC) -Ifirmware/tests -o $$@ \
	  $(FW_TEST_SRC) $(FW_APP_SRC) $(LIB_SRC) $(GEN)/can/upright.c -lcmocka -lm
endef
$(eval $(call fw_test,host,,))
$(eval $(call fw_test,host,-DUPR_APP_F32,_f32))
$(eval $(call fw_test,asan,-fsanitize=address$(COMMA)undefined -fno-sanitize-recover=all -fno-omit-frame-pointer,))
$(BUILD)/host/proto_vectors: firmware/tests/proto_vectors.c $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -Wno-address-of-packed-member -O1 -g $(FW_INC) -o $@ \
	  firmware/tests/proto_vectors.c firmware/app/upr_e2e.c $(GEN)/can/upright.c -lm

# ---------------------------------------------------------------- fuzzing (libFuzzer, ASan + UBSan)
FUZZ_SECONDS ?=
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Wno-address-of-packed-member \
  -fsanitize-coverage-ignorelist=firmware/fuzz/coverage_ignore.txt
define fuzz_target
$(BUILD)/fuzz/$(1): firmware/fuzz/$(1).c firmware/fuzz/fuzz_common.h firmware/fuzz/coverage_ignore.txt $(wildcard firmware/tests/*.h) firmware/tests/test_support_fake_hal.c $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FW_INC) -Ifirmware/tests -o $$@ firmware/fuzz/$(1).c firmware/tests/test_support_fake_hal.c \
	  $(FW_APP_SRC) $(LIB_SRC) $(GEN)/can/upright.c -lm
endef
$(eval $(call fuzz_target,fuzz_can))
$(eval $(call fuzz_target,fuzz_mav))
# The same targets with source-based coverage (no sanitizers), to show what the corpus reaches.
define fuzz_cov_target
$(BUILD)/fuzzcov/$(1): firmware/fuzz/$(1).c firmware/fuzz/fuzz_common.h $(wildcard firmware/tests/*.h) firmware/tests/test_support_fake_hal.c $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(FUZZ_CC) -std=c99 -g -O0 -fsanitize=fuzzer -fprofile-instr-generate -fcoverage-mapping -Wno-address-of-packed-member \
	  $(FW_INC) -Ifirmware/tests -o $$@ firmware/fuzz/$(1).c firmware/tests/test_support_fake_hal.c \
	  $(FW_APP_SRC) $(LIB_SRC) $(GEN)/can/upright.c -lm
endef
$(eval $(call fuzz_cov_target,fuzz_can))
$(eval $(call fuzz_cov_target,fuzz_mav))
# make test runs each target for exactly FUZZ_RUNS inputs, a count, not a time: a shared
# machine's load changes how long it takes, never what it proves; a target that stops short
# (a slow path, a hang: it meets the guard of 600 s plus a second per 250 inputs) fails, whatever its exit status. The long
# run by time: make fuzz FUZZ_SECONDS=1500 (then 500 executions a second at least).
FUZZ_RUNS ?= $(if $(FUZZ_SECONDS),,20000)
FUZZ_LIMIT := $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -max_total_time=$(shell echo $$(( 600 + $(FUZZ_RUNS) / 250 ))),-max_total_time=$(FUZZ_SECONDS))
FUZZ_MIN_EXECS ?= $(if $(FUZZ_RUNS),$(FUZZ_RUNS),$(shell echo $$(( $(FUZZ_SECONDS) * 500 ))))
FUZZ_CORPUS := firmware/fuzz/corpus
DEPS_fuzz := $(BUILD)/fuzz/fuzz_can $(BUILD)/fuzz/fuzz_mav $(BUILD)/fuzzcov/fuzz_can $(BUILD)/fuzzcov/fuzz_mav
test-fuzz: $(DEPS_fuzz)
	@echo "== tier fuzz: libFuzzer, $(if $(FUZZ_RUNS),$(FUZZ_RUNS) inputs,$(FUZZ_SECONDS) s) per target under ASan+UBSan, torque finite and within its limit"
	@for t in fuzz_can fuzz_mav; do \
	  mkdir -p $(BUILD)/fuzz/corpus_$$t; cp $(FUZZ_CORPUS)/$$t/* $(BUILD)/fuzz/corpus_$$t/; \
	  echo "fuzz: $$t for $(if $(FUZZ_RUNS),$(FUZZ_RUNS) inputs,$(FUZZ_SECONDS) s), at least $(FUZZ_MIN_EXECS) executions"; \
	  ASAN_OPTIONS=detect_leaks=1 $(BUILD)/fuzz/$$t $(FUZZ_LIMIT) -rss_limit_mb=2048 -print_final_stats=1 \
	    -artifact_prefix=$(BUILD)/fuzz/$$t- $(BUILD)/fuzz/corpus_$$t > $(BUILD)/fuzz/$$t.log 2>&1; rc=$$?; \
	  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|==|SUMMARY|torque|reported)" $(BUILD)/fuzz/$$t.log; \
	  test $$rc -eq 0 || exit 1; \
	  n=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(BUILD)/fuzz/$$t.log); \
	  if [ -z "$$n" ] || [ "$$n" -lt $(FUZZ_MIN_EXECS) ]; then \
	    echo "fuzz: $$t ran $${n:-no} executions, fewer than $(FUZZ_MIN_EXECS)"; exit 1; fi; \
	done
	@echo "fuzz: coverage of the corpus (llvm-cov): the paths the fuzzers must reach"
	$(PY) tools/fuzz_coverage.py $(BUILD)

# The long run, on demand: make fuzz FUZZ_SECONDS=3600, or make fuzz FUZZ_RUNS=10000000; it
# records what it ran in docs/reliability/results.json (docs/fuzzing.md renders it).
fuzz: test-fuzz
	$(PY) tools/record_results.py --command "make fuzz $(if $(FUZZ_RUNS),FUZZ_RUNS=$(FUZZ_RUNS),FUZZ_SECONDS=$(FUZZ_SECONDS))" \
	  fuzz $(BUILD)/fuzz fuzz_can fuzz_mav

# ---------------------------------------------------------------- lint
PY_SRC := upright tools tests
C_FORMAT_SRC := $(wildcard lib/src/*.c lib/include/upright/*.h lib/python/*.c lib/examples/*.c firmware/app/*.c \
  firmware/app/*.h firmware/hal/*.h firmware/ports/*/*.c firmware/ports/*/*.h firmware/tests/*.c firmware/tests/*.h \
  firmware/fuzz/*.c firmware/fuzz/*.h bench/mcu/*.c bench/mcu/*.h tests/lib/*.c tests/lib/*.h tests/cross/*.c \
  tests/consumer/*.c tools/*.c upright/hil/bridge/*.c bench/host/*.c)
TIDY_HOST_SRC := $(wildcard lib/src/*.c firmware/app/*.c firmware/ports/host/*.c upright/hil/bridge/*.c)
TIDY_MCU_SRC := $(wildcard firmware/ports/cortex-m/*.c firmware/ports/mps2-an386/*.c firmware/ports/stm32f4/*.c \
  firmware/ports/microbit/*.c)
TIDY_INC := $(FW_INC)
TIDY_MCU := --target=arm-none-eabi -mcpu=cortex-m4 -mthumb -isystem /usr/lib/arm-none-eabi/include \
  -Ifirmware/ports/cortex-m -Ifirmware/ports/stm32f4
DEPS_lint := $(VENV)/.requirements.stamp $(GEN)/stamp
test-lint: $(DEPS_lint)
	@echo "== tier lint: ruff and clang-format (format checks), clang-tidy and cppcheck on lib/ and firmware/"
	$(VENV)/bin/ruff check $(PY_SRC)
	$(VENV)/bin/ruff format --check $(PY_SRC)
	$(VENV)/bin/mypy -p upright
	clang-format --dry-run --Werror $(C_FORMAT_SRC)
	@for f in $(TIDY_HOST_SRC); do clang-tidy --quiet $$f -- -std=c99 $(TIDY_INC) 2>/dev/null || exit 1; done
	@for f in $(TIDY_MCU_SRC); do clang-tidy --quiet $$f -- -std=c99 $(TIDY_MCU) $(TIDY_INC) 2>/dev/null || exit 1; done
	@echo "lint: clang-tidy clean on $(words $(TIDY_HOST_SRC) $(TIDY_MCU_SRC)) files (.clang-tidy)"
	@echo "lint: negative controls: a misformatted file with a missing brace must fail clang-format and clang-tidy, an unused import ruff, an untyped function mypy"
	@if clang-format --dry-run --Werror tests/lint/negative.c 2>/dev/null; then echo "clang-format accepted it"; exit 1; fi
	@if clang-tidy --quiet tests/lint/negative.c -- -std=c99 >/dev/null 2>&1; then echo "clang-tidy accepted it"; exit 1; fi
	@if printf 'import os\n' | $(VENV)/bin/ruff check --stdin-filename negative.py - >/dev/null 2>&1; then \
	  echo "ruff accepted an unused import"; exit 1; fi
	@if printf 'def f(x):\n    return x\n' > $(BUILD)/lint_negative.py && $(VENV)/bin/mypy --strict $(BUILD)/lint_negative.py \
	  >/dev/null 2>&1; then echo "mypy accepted an untyped function"; exit 1; fi
	@echo "lint: negative controls rejected, as they must be"
	cppcheck --quiet --error-exitcode=1 --enable=warning,style,performance,portability \
	  --std=c99 --inline-suppr --suppress=missingIncludeSystem --suppress=unusedFunction \
	  -Ilib/include lib/src
	cppcheck --quiet --error-exitcode=1 --enable=warning,style,performance,portability \
	  --std=c99 --inline-suppr --suppress=missingIncludeSystem --suppress=missingInclude --suppress=unusedFunction \
	  --suppress=unusedStructMember:firmware/ports/* -Ilib/include -Ifirmware/app -Ifirmware/hal firmware/app firmware/ports

# Rewrite the code in place to the project's format (the lint tier checks it).
format: $(VENV)/.requirements.stamp
	$(VENV)/bin/ruff format $(PY_SRC)
	$(VENV)/bin/ruff check --fix $(PY_SRC)
	clang-format -i $(C_FORMAT_SRC)

# ---------------------------------------------------------------- python
DEPS_py := $(VENV)/.requirements.stamp lib $(GEN)/stamp $(BUILD)/host/proto_vectors
test-py: $(DEPS_py)
	@echo "== tier py: pytest (binding, rig simulator, protocol golden vectors C <-> Python)"
	$(PY) -m pytest -q -p no:cacheprovider tests/py
	@echo "py: the package as a user installs it: the wheel, a fresh venv, upright run outside the checkout"
	tests/package/check.sh $(BUILD)

# ---------------------------------------------------------------- firmware unit tests
DEPS_fw := $(BUILD)/host/test_fw $(BUILD)/host/test_fw_f32 $(BUILD)/asan/test_fw fw-host
test-fw: $(DEPS_fw)
	@echo "== tier fw: firmware app tests (fixed, float, and fixed under ASan+UBSan)"
	$(BUILD)/host/test_fw
	$(BUILD)/host/test_fw_f32
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 $(BUILD)/asan/test_fw
	@echo "fw: negative controls: each safety check broken in turn must fail its test"
	$(PY) tools/fw_mutants.py $(GEN)

# ---------------------------------------------------------------- HIL on the host
HIL_DEPS := $(VENV)/.requirements.stamp lib fw-host $(GEN)/stamp
DEPS_pil := $(HIL_DEPS) $(BUILD)/microbit/upright_fw_microbit.elf $(BUILD)/microbit/upright_fw_microbit_simclock.elf
test-pil: $(DEPS_pil)
	@echo "== tier pil: the micro:bit port (nRF51822, Cortex-M0, fixed point) on QEMU's microbit, lockstep over its UART: every shipped"
	@echo "pil: scenario with its criterion, the refusal of unsafe gains, a trace bit-identical to SIL's; a fault scenario on its sim-clock image"
	UPRIGHT_HIL=pil-microbit $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_scenarios.py -k "not dead_controller"
	UPRIGHT_HIL=pil-microbit $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_faults.py -k "test_fault_scenario and not without and stream_stop"
DEPS_pil-m4 := $(HIL_DEPS) $(BUILD)/mps2/upright_fw_mps2-an386.elf $(BUILD)/mps2/upright_fw_mps2-an386_simclock.elf \
  $(BUILD)/stm32f4/upright_fw_stm32f4.elf $(BUILD)/stm32f4/upright_fw_stm32f4_qemu.elf
test-pil-m4: $(DEPS_pil-m4)
	@echo "== tier pil-m4: the Cortex-M4 images in QEMU, lockstep over each board's UART. mps2-an386: a trace bit-identical to SIL's,"
	@echo "pil-m4: a scenario that falls on time, its hardware watchdog, the fault scenarios that judge the node's timing with the sim-clock"
	@echo "pil-m4: test image (every scenario: PIL_SCENARIOS=all, every fault: PIL_FAULTS=all); the STM32F4 port on netduinoplus2"
	UPRIGHT_HIL=pil $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_scenarios.py \
	  -k "not dead_controller$(if $(filter all,$(PIL_SCENARIOS)),, and (agree or force_only or pil_setup))"
	UPRIGHT_HIL=pil $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_faults.py \
	  -k "hardware_watchdog or (test_fault_scenario and not without$(if $(filter all,$(PIL_FAULTS)),, and (stream_stop or stuck_loadcell or unloaded_foot or bad_values)))"
	@echo "pil-m4: the STM32F4 port on QEMU's netduinoplus2: a trace bit-identical to SIL's, and the production image's clock fault"
	UPRIGHT_HIL=pil-stm32 $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_scenarios.py tests/hil/test_faults.py \
	  -k "agree or missing_clock"

DEPS_vcan := $(HIL_DEPS)
test-vcan: $(DEPS_vcan)
	@echo "== tier vcan: every shipped scenario, SIL firmware over SocketCAN vcan0 (in a guest kernel when the host has no CAN)"
	tools/vcan_tier.sh

DEPS_hil := $(HIL_DEPS)
test-hil: $(DEPS_hil)
	@echo "== tier hil: every shipped scenario, in-process and SIL over a pty (MAVLink); real time on the host"
	UPRIGHT_HIL=inproc,sil-serial $(PY) -m pytest -q -p no:cacheprovider tests/hil

demo: $(HIL_DEPS)
	@tools/demo.sh

# The full reproduction (about 10 minutes on 2 cores); make test runs the quick one
# and the negative controls (tests/hil/test_reproduce.py).
REPRO_OUT ?= docs/reproduction
reproduce: $(VENV)/.requirements.stamp lib
	$(PY) -m upright reproduce --out $(REPRO_OUT)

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

# Long runs, on demand (make test runs a quick version of each).
SOAK_S ?= 3600
SOAK_SEED ?= 1
soak: $(HIL_DEPS)
	$(PY) -m upright soak --seconds $(SOAK_S) --seed $(SOAK_SEED) --out out/soak
	$(PY) tools/record_results.py --command "make soak SOAK_S=$(SOAK_S) SOAK_SEED=$(SOAK_SEED)" soak out/soak

# Seeded Monte Carlo: the declared robustness envelope (docs/reliability.md, "Sweeps and soak"). The
# controller keeps the nominal robot as its model; the rig's robot varies around it. Both
# sweeps take the in-process fast path (dut.link = direct): thousands of runs, and the codec
# is the default placement's and the link tiers' to exercise.
SWEEP_ENVELOPE := --set dut.link=direct --set controller.model.body_mass_kg=0.62 --set controller.model.body_com_m=0.275 \
  --set controller.model.body_inertia_kgm2=0.052 --set controller.model.foot_mass_kg=0.49 \
  --vary robot.body_mass_kg=+-5% --vary robot.body_com_m=+-3% --vary robot.body_inertia_kgm2=0.055:0.062 \
  --vary robot.foot_mass_kg=+-20% --vary robot.loadcell.gain_error=+-0.02 --vary robot.loadcell.noise_n=0.005:0.02 \
  --vary robot.motor.coulomb_nm=0.005:0.015
SWEEP_RUNS ?= 300
SWEEP_NOMINAL_RUNS ?= 1000
SWEEP_JOBS ?= 2
SWEEP_SEED ?= 1
# The envelope's edge: the same with body mass +-10 %, beyond what it declares.
SWEEP_WIDE := $(subst robot.body_mass_kg=+-5%,robot.body_mass_kg=+-10%,$(SWEEP_ENVELOPE))
SWEEP_NOMINAL := --set dut.link=direct --set scenario.duration_s=12.0 --vary robot.loadcell.noise_n=0.005:0.02 \
  --vary robot.encoder.noise_rad=0:0.0002
# each sweep is recorded whatever it found (the docs show what was measured), then fails the target if it failed
sweep_one = $(PY) -m upright sweep --config $(SWEEP_CONFIG_$(1)) --runs $(SWEEP_N_$(1)) --seed $(SWEEP_SEED) --jobs $(SWEEP_JOBS) \
  $(SWEEP_ARGS_$(1)) --out out/sweep_$(1); \
  r=$$?; $(PY) tools/record_results.py --command "make sweep SWEEP_SEED=$(SWEEP_SEED)" sweep $(1) out/sweep_$(1) && [ $$r -eq 0 ]
# make sweep SWEEPS=wide_mass: one of them; the edge is beyond the envelope by design, so its
# failures are recorded, not a failure of the target
SWEEPS ?= envelope wide_mass false_falls
SWEEP_CONFIG_envelope := paper_slope
SWEEP_N_envelope = $(SWEEP_RUNS)
SWEEP_ARGS_envelope = $(SWEEP_ENVELOPE)
SWEEP_CONFIG_wide_mass := paper_slope
SWEEP_N_wide_mass = $(SWEEP_RUNS)
SWEEP_ARGS_wide_mass = $(SWEEP_WIDE)
SWEEP_CONFIG_false_falls := push_recovery
SWEEP_N_false_falls = $(SWEEP_NOMINAL_RUNS)
SWEEP_ARGS_false_falls = $(SWEEP_NOMINAL)
sweep: $(HIL_DEPS)
	@rc=0; $(foreach s,$(SWEEPS),$(call sweep_one,$(s)) $(if $(filter wide_mass,$(s)),|| true,|| rc=1);) exit $$rc

# ---------------------------------------------------------------- benchmarks (they report, they assert nothing)
# The step benchmark's bare-metal programs: the library compiled exactly as make cross ships it
# (plus GCC's call graph with frame sizes, for the static stack bound), and a harness around it.
BENCH_MCU := $(BUILD)/bench_mcu
BENCH_MCU_SRC := $(wildcard bench/mcu/*.c)
BENCH_MCU_HDR := $(wildcard bench/mcu/*.h)
BENCH_LIB := $(basename $(notdir $(LIB_SRC)))
BENCH_FW := $(patsubst firmware/app/%.c,%,$(FW_APP_SRC))
define bench_mcu_core
$(BENCH_MCU)/$(1)/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $$(@D)
	$(ARM_CC) $(ARM_COMMON) $(2) $(LIB_INC) -g -fstack-usage -fcallgraph-info=su -c $$< -o $$@
$(BENCH_MCU)/bench_$(1).elf: bench/mcu/bench_step.c bench/mcu/pid_baseline.c bench/mcu/startup.c $(BENCH_MCU_HDR) bench/mcu/linker.ld $(patsubst %,$(BENCH_MCU)/$(1)/lib/%.o,$(BENCH_LIB))
	$(ARM_CC) -std=c99 -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow -Os -g -ffunction-sections \
	  -fdata-sections -mthumb $(2) $(LIB_INC) -Ibench/mcu -nostartfiles --specs=nano.specs --specs=nosys.specs \
	  -Wl,--gc-sections -T bench/mcu/linker.ld -o $$@ bench/mcu/bench_step.c bench/mcu/pid_baseline.c bench/mcu/startup.c \
	  $(patsubst %,$(BENCH_MCU)/$(1)/lib/%.o,$(BENCH_LIB)) -lm
# the firmware tick: the app compiled as the board images compile it
$(BENCH_MCU)/$(1)/fw/%.o: firmware/app/%.c $(FW_APP_HDR) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(ARM_CC) $(3) -fstack-usage -fcallgraph-info=su -c $$< -o $$@
$(BENCH_MCU)/$(1)/fw/upright_can.o: $(GEN)/stamp
	@mkdir -p $$(@D)
	$(ARM_CC) $(3) -w -fstack-usage -fcallgraph-info=su -c $(GEN)/can/upright.c -o $$@
$(BENCH_MCU)/tick_$(1).elf: bench/mcu/bench_tick.c bench/mcu/startup.c $(BENCH_MCU_HDR) bench/mcu/linker.ld \
  $(patsubst %,$(BENCH_MCU)/$(1)/lib/%.o,$(BENCH_LIB)) $(patsubst %,$(BENCH_MCU)/$(1)/fw/%.o,$(BENCH_FW) upright_can)
	$(ARM_CC) $(3) -Ibench/mcu -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections \
	  -T bench/mcu/linker.ld -o $$@ bench/mcu/bench_tick.c bench/mcu/startup.c \
	  $(patsubst %,$(BENCH_MCU)/$(1)/fw/%.o,$(BENCH_FW) upright_can) $(patsubst %,$(BENCH_MCU)/$(1)/lib/%.o,$(BENCH_LIB)) -lm
endef
$(eval $(call bench_mcu_core,m4,$(M4_FLAGS),$(FW_ARM_FLAGS)))
$(eval $(call bench_mcu_core,m0,$(M0_FLAGS),$(FW_M0_FLAGS)))
bench-mcu: $(BENCH_MCU)/bench_m4.elf $(BENCH_MCU)/bench_m0.elf $(BENCH_MCU)/tick_m4.elf $(BENCH_MCU)/tick_m0.elf

BENCH_ARGS ?=
BENCH_OUT ?= bench/results.json
$(BUILD)/bench/pty_echo: bench/host/pty_echo.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -o $@ $<
BENCH_DEPS := $(HIL_DEPS) bench-mcu cross-lib $(FW_IMAGES) \
  $(BUILD)/bench/pty_echo
bench: $(BENCH_DEPS)
	$(PY) tools/bench.py --out $(BENCH_OUT) $(BENCH_ARGS)

# Before a merge: a new run against the committed figures, within each figure's noise band.
bench-check: $(BENCH_DEPS)
	$(PY) tools/bench.py --out $(BUILD)/bench/results.json --check bench/results.json

# Before a merge of a change to the fixed-point step meant to leave every bit
# as it was: this tree's step against REV's, output for output and state for state.
REV ?= HEAD
STEP_DIFF_CONTROLLERS ?= 20000
step-diff:
	sh tools/step_diff.sh $(REV) $(STEP_DIFF_CONTROLLERS)

# make test's check of the benchmarks: the quick run works and writes valid JSON (no figure is judged).
DEPS_bench := $(BENCH_DEPS)
test-bench: $(DEPS_bench)
	@echo "== tier bench: make bench --quick runs and writes valid JSON (figures are reported, never asserted)"
	$(PY) tools/bench.py --quick --out $(BUILD)/bench/quick.json
	$(PY) -c "import json,sys; d=json.load(open('$(BUILD)/bench/quick.json')); \
	  miss=[k for k in ('schema','date','machine','mcu','rig','loops','realtime','sweep','profile','vcan') if k not in d]; \
	  err=[k for k,v in d.items() if isinstance(v,dict) and 'error' in v]; \
	  sys.exit('bench: results lack %s, failed %s' % (miss, err) if miss or err else 0)"

clean:
	rm -rf $(BUILD)

# What the tiers of make test need built, all of it, before any tier runs (make test does
# this with -j2, so that two lanes never build the same file at once).
test-deps: $(foreach t,$(filter-out $(SKIP),$(TIERS)),$(DEPS_$(t)))
