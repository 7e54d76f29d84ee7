# Upright's build, included by the Makefile: the lint, py, fw and HIL tiers of make test.

# ---------------------------------------------------------------- lint
PY_SRC := upright tools tests
C_FORMAT_SRC := $(wildcard lib/src/*.c lib/include/upright/*.h lib/python/*.c lib/examples/*.c firmware/app/*.c \
  firmware/app/*.h firmware/hal/*.h firmware/ports/*/*.c firmware/ports/*/*.h firmware/tests/*.c firmware/tests/*.h \
  firmware/fuzz/*.c firmware/fuzz/*.h bench/mcu/*.c bench/mcu/*.h tests/lib/*.c tests/lib/*.h tests/support/*.h tests/cross/*.c \
  tests/consumer/*.c tools/*.c upright/hil/bridge/*.c upright/hil/native/*.c bench/host/*.c)
TIDY_HOST_SRC := $(wildcard lib/src/*.c firmware/app/*.c firmware/ports/host/*.c firmware/ports/sim/*.c upright/hil/bridge/*.c)
TIDY_MCU_SRC := $(wildcard firmware/ports/cortex-m/*.c firmware/ports/mps2-an386/*.c firmware/ports/stm32f4/*.c \
  firmware/ports/microbit/*.c)
TIDY_PYEXT_SRC := $(wildcard upright/hil/native/*.c)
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
	@for f in $(TIDY_PYEXT_SRC); do clang-tidy --quiet $$f -- -std=c99 -D_POSIX_C_SOURCE=200809L -isystem $(PY_INCLUDE) -Ifirmware/ports/sim \
	  2>/dev/null || exit 1; done
	@echo "lint: clang-tidy clean on $(words $(TIDY_HOST_SRC) $(TIDY_MCU_SRC) $(TIDY_PYEXT_SRC)) files (.clang-tidy)"
	@echo "lint: negative controls: a misformatted file with a missing brace must fail clang-format and clang-tidy,"
	@echo "lint: an unused import ruff, an untyped function mypy"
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
DEPS_py := $(VENV)/.requirements.stamp lib $(GEN)/stamp $(BUILD)/host/proto_vectors $(BUILD)/sim/_fastlink.stamp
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
HIL_DEPS := $(VENV)/.requirements.stamp lib fw-host fw-sim $(GEN)/stamp
DEPS_pil := $(HIL_DEPS) $(BUILD)/microbit/upright_fw_microbit.elf $(BUILD)/microbit/upright_fw_microbit_simclock.elf
test-pil: $(DEPS_pil)
	@echo "== tier pil: the micro:bit port (nRF51822, Cortex-M0, fixed point) on QEMU's microbit, lockstep over its UART: every shipped"
	@echo "pil: scenario with its criterion, the refusal of unsafe gains, a trace bit-identical to SIL's;"
	@echo "pil: a fault scenario on its sim-clock image"
	UPRIGHT_HIL=pil-microbit $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_scenarios.py -k "not dead_controller"
	UPRIGHT_HIL=pil-microbit $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_faults.py \
	  -k "test_fault_scenario and not without and stream_stop"
PIL_M4_FAULTS = $(if $(filter all,$(PIL_FAULTS)),, and (stream_stop or stuck_loadcell or unloaded_foot or bad_values))
DEPS_pil-m4 := $(HIL_DEPS) $(BUILD)/mps2/upright_fw_mps2-an386.elf $(BUILD)/mps2/upright_fw_mps2-an386_simclock.elf \
  $(BUILD)/stm32f4/upright_fw_stm32f4.elf $(BUILD)/stm32f4/upright_fw_stm32f4_qemu.elf
test-pil-m4: $(DEPS_pil-m4)
	@echo "== tier pil-m4: the Cortex-M4 images in QEMU, lockstep over each board's UART. mps2-an386: a trace bit-identical to SIL's,"
	@echo "pil-m4: a scenario that falls on time, its hardware watchdog, the fault scenarios that judge the node's timing with the sim-clock"
	@echo "pil-m4: test image (every scenario: PIL_SCENARIOS=all, every fault: PIL_FAULTS=all); the STM32F4 port on netduinoplus2"
	UPRIGHT_HIL=pil $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_scenarios.py \
	  -k "not dead_controller$(if $(filter all,$(PIL_SCENARIOS)),, and (agree or force_only or pil_setup))"
	UPRIGHT_HIL=pil $(PY) -m pytest -q -p no:cacheprovider tests/hil/test_faults.py \
	  -k "hardware_watchdog or (test_fault_scenario and not without$(PIL_M4_FAULTS))"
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
