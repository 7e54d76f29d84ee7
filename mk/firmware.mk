# Upright's build, included by the Makefile: the protocol codecs, the firmware on the host and its images, and its tests.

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
$(BUILD)/host/$(1): $(FW_APP_SRC) $(FW_APP_HDR) $(wildcard firmware/ports/host/*.[ch]) $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS) \
  $(LIB_HDR) $(BUILD)/host/fw/upright_can.o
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

# ---------------------------------------------------------------- firmware as a host library (sim port)
# The same app sources with an in-memory HAL, loaded in-process by the harness (upright/hil/dut/fwsim.py).
define fw_sim
$(BUILD)/sim/$(1): $(FW_APP_SRC) $(FW_APP_HDR) $(wildcard firmware/ports/sim/*.[ch]) $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS) \
  $(LIB_HDR) $(BUILD)/host/fw/upright_can.o
	@mkdir -p $$(@D)
	$(CC) $(FW_WARN) -O2 -g -fPIC -shared $(2) $(FW_INC) -Ifirmware/ports/sim -o $$@ \
	  $(wildcard firmware/ports/sim/*.c) $(FW_APP_SRC) $(LIB_SRC_CORE) $(LIB_SRC_ANALYSIS) $(BUILD)/host/fw/upright_can.o -lm
endef
$(eval $(call fw_sim,libupright_fw_sim.so,))
$(eval $(call fw_sim,libupright_fw_sim_f32.so,-DUPR_APP_F32))
# The harness's side of its one-pass tick, in C (a CPython extension: upright/hil/native/fastlink.c).
PY_EXT_SUFFIX = $(shell $(PY) -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))")
PY_INCLUDE = $(shell $(PY) -c "import sysconfig; print(sysconfig.get_paths()['include'])")
$(BUILD)/sim/_fastlink.stamp: $(wildcard upright/hil/native/*.[ch]) firmware/ports/sim/upr_sim.h $(VENV)/.requirements.stamp
	@mkdir -p $(@D)
	$(CC) -std=c99 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Werror -Wconversion -Wshadow -O2 -g -fPIC -shared \
	  -isystem $(PY_INCLUDE) -Ifirmware/ports/sim -o $(@D)/_fastlink$(PY_EXT_SUFFIX) $(wildcard upright/hil/native/*.c) -lm
	@touch $@
fw-sim: $(BUILD)/sim/libupright_fw_sim.so $(BUILD)/sim/libupright_fw_sim_f32.so $(BUILD)/sim/_fastlink.stamp

# ---------------------------------------------------------------- firmware images (cross)
# Firmware images: the app and lib for each board (fixed point by default; FW_VARIANT=f32 for float).
FW_VARIANT ?= fixed
FW_VARIANT_FLAGS := $(if $(filter f32,$(FW_VARIANT)),-DUPR_APP_F32,)
FW_ARM_FLAGS = -std=c99 -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow -Wno-address-of-packed-member \
  -Os -g -ffunction-sections -fdata-sections -mthumb $(M4_FLAGS) $(FW_VARIANT_FLAGS) $(FW_INC) -Ifirmware/ports/cortex-m
FW_ARM_LINK := -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -lm
FW_M0_FLAGS = $(subst $(M4_FLAGS),$(M0_FLAGS),$(FW_ARM_FLAGS))
CORTEXM_SRC := firmware/ports/cortex-m/cortexm.c
# One pattern for every board's image, and its test build beside it:
#   $(1) build dir, $(2) port dir, $(3) compiler flags, $(4) sources,
#   $(5) the test build's suffix, $(6) its define, $(7) a check before the build
define fw_image
$(BUILD)/$(1)/upright_fw_$(2).elf: $(4) $(wildcard firmware/ports/$(2)/*.h firmware/ports/cortex-m/*.h) \
  firmware/ports/$(2)/linker.ld $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(7)
	$(ARM_CC) $(3) -c $(GEN)/can/upright.c -w -o $(BUILD)/$(1)/upright_can.o
	$(ARM_CC) $(3) -T firmware/ports/$(2)/linker.ld -o $$@ $(4) $(FW_APP_SRC) $(LIB_SRC) $(BUILD)/$(1)/upright_can.o \
	  -Wl,-Map=$(BUILD)/$(1)/upright_fw_$(2).map $(FW_ARM_LINK)
$(BUILD)/$(1)/upright_fw_$(2)_$(5).elf: $(BUILD)/$(1)/upright_fw_$(2).elf
	$(ARM_CC) $(3) $(6) -T firmware/ports/$(2)/linker.ld -o $$@ $(4) $(FW_APP_SRC) $(LIB_SRC) $(BUILD)/$(1)/upright_can.o \
	  $(FW_ARM_LINK)
endef
# the Cortex-M4 on QEMU's mps2-an386; its test build keeps the simulator's clock (UPR_SIM_TICK), for fault
# scenarios in PIL
MPS2_SRC := firmware/ports/mps2-an386/startup.c firmware/ports/mps2-an386/main.c $(CORTEXM_SRC)
$(eval $(call fw_image,mps2,mps2-an386,$(FW_ARM_FLAGS),$(MPS2_SRC),simclock,-DUPR_PORT_SIM_CLOCK,))
# an STM32F407 board; its test build is for QEMU's netduinoplus2 (STM32F405: no RCC, bxCAN or IWDG there)
STM32_SRC := $(wildcard firmware/ports/stm32f4/*.c) $(CORTEXM_SRC)
$(eval $(call fw_image,stm32f4,stm32f4,$(FW_ARM_FLAGS) -Ifirmware/ports/stm32f4,$(STM32_SRC),qemu,-DUPR_PORT_EMULATED,))
# the micro:bit (nRF51822, Cortex-M0): the fixed-point firmware on ARMv6-M, built for the M0+ like the library
MICROBIT_SRC := firmware/ports/microbit/startup.c firmware/ports/microbit/main.c $(CORTEXM_SRC)
$(eval $(call fw_image,microbit,microbit,$(FW_M0_FLAGS),$(MICROBIT_SRC),simclock,-DUPR_PORT_SIM_CLOCK,\
  @if [ -n "$(FW_VARIANT_FLAGS)" ]; then echo "microbit: the Cortex-M0 port is fixed point only (no FPU)"; exit 1; fi))
FW_IMAGES := $(BUILD)/mps2/upright_fw_mps2-an386.elf $(if $(STM32_SRC),$(BUILD)/stm32f4/upright_fw_stm32f4.elf,) \
  $(if $(FW_VARIANT_FLAGS),,$(BUILD)/microbit/upright_fw_microbit.elf)
cross-fw: $(FW_IMAGES)
	@echo "firmware images (flash = text + data, RAM = data + bss incl. the $(if $(FW_VARIANT_FLAGS),float,fixed-point) controller and stack):"
	@arm-none-eabi-size $(FW_IMAGES) | awk 'NR==1{printf "%-44s %9s %9s\n", "image", "flash_B", "ram_B"; next} \
	  {printf "%-44s %9d %9d\n", $$6, $$1+$$2, $$2+$$3}'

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
$(BUILD)/$(1)/test_fw$(3): $(FW_TEST_SRC) $(wildcard firmware/tests/*.h tests/support/*.h) $(FW_APP_SRC) $(FW_APP_HDR) \
  $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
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
