# Upright's build, included by the Makefile: the benchmarks (they report, they assert nothing).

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
$(BENCH_MCU)/bench_$(1).elf: bench/mcu/bench_step.c bench/mcu/pid_baseline.c bench/mcu/startup.c $(BENCH_MCU_HDR) \
  bench/mcu/linker.ld $(patsubst %,$(BENCH_MCU)/$(1)/lib/%.o,$(BENCH_LIB))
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
# the cross tier's negative control: the Cortex-M0 tick with a float operation put back into the hot path
$(BENCH_MCU)/m0/fw_float/upr_variant.o: firmware/app/upr_variant.c $(FW_APP_HDR) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $(@D)
	$(ARM_CC) $(FW_M0_FLAGS) -DUPR_NEGATIVE_FLOAT_IN_HOT_PATH -c $< -o $@
$(BENCH_MCU)/tick_m0_float.elf: $(BENCH_MCU)/tick_m0.elf $(BENCH_MCU)/m0/fw_float/upr_variant.o
	$(ARM_CC) $(FW_M0_FLAGS) -Ibench/mcu -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections \
	  -T bench/mcu/linker.ld -o $@ bench/mcu/bench_tick.c bench/mcu/startup.c $(BENCH_MCU)/m0/fw_float/upr_variant.o \
	  $(patsubst %,$(BENCH_MCU)/m0/fw/%.o,$(filter-out upr_variant,$(BENCH_FW)) upright_can) \
	  $(patsubst %,$(BENCH_MCU)/m0/lib/%.o,$(BENCH_LIB)) -lm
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
