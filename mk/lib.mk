# Upright's build, included by the Makefile: the library on the host and cross-built, and its tests.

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
TEST_HDR := $(wildcard tests/lib/*.h tests/support/*.h)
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

DEPS_cross := cross-lib $(BUILD)/m0plus/negative/uses_float.o $(BUILD)/bench_mcu/tick_m0.elf \
  $(BUILD)/bench_mcu/tick_m0_float.elf $(VENV)/.requirements.stamp
test-cross: $(DEPS_cross)
	@echo "== tier cross: Cortex-M0+ objects contain no float instruction and no float helper"
	tools/check_nofloat.sh $(M0_OBJ) $(BUILD)/m0plus/example/minimal_q.o
	@echo "cross: negative control: the check must reject an object that uses float"
	@if tools/check_nofloat.sh $(BUILD)/m0plus/negative/uses_float.o >/dev/null; then \
	  echo "check_nofloat accepted a float object: the check is broken"; exit 1; \
	else echo "cross: negative control rejected, as it must be"; fi
	@echo "cross: the fixed-point firmware's hot path on the Cortex-M0 (a tick over MAVLink and CAN) calls no float helper"
	$(PY) tools/check_hot_nofloat.py $(BUILD)/bench_mcu/tick_m0.elf
	$(PY) tools/check_hot_nofloat.py --expect-float $(BUILD)/bench_mcu/tick_m0_float.elf
	@echo "cross: a CMake consumer project (tests/consumer): add_subdirectory, FetchContent,"
	@echo "cross: make install + find_package and pkg-config, the M4 and the M0+"
	tests/consumer/check.sh $(BUILD)
