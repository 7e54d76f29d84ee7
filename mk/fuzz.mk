# Upright's build, included by the Makefile: the fuzz targets and the fuzz tier.

# ---------------------------------------------------------------- fuzzing (libFuzzer, ASan + UBSan)
FUZZ_SECONDS ?=
FUZZ_CC := clang
FUZZ_FLAGS := -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Wno-address-of-packed-member \
  -fsanitize-coverage-ignorelist=firmware/fuzz/coverage_ignore.txt
define fuzz_target
$(BUILD)/fuzz/$(1): firmware/fuzz/$(1).c firmware/fuzz/fuzz_common.h firmware/fuzz/coverage_ignore.txt \
  $(wildcard firmware/tests/*.h) firmware/tests/test_support_fake_hal.c $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FW_INC) -Ifirmware/tests -o $$@ firmware/fuzz/$(1).c firmware/tests/test_support_fake_hal.c \
	  $(FW_APP_SRC) $(LIB_SRC) $(GEN)/can/upright.c -lm
endef
$(eval $(call fuzz_target,fuzz_can))
$(eval $(call fuzz_target,fuzz_mav))
# The same targets with source-based coverage (no sanitizers), to show what the corpus reaches.
define fuzz_cov_target
$(BUILD)/fuzzcov/$(1): firmware/fuzz/$(1).c firmware/fuzz/fuzz_common.h \
  $(wildcard firmware/tests/*.h) firmware/tests/test_support_fake_hal.c $(FW_APP_SRC) $(FW_APP_HDR) $(LIB_SRC) $(LIB_HDR) $(GEN)/stamp
	@mkdir -p $$(@D)
	$(FUZZ_CC) -std=c99 -g -O0 -fsanitize=fuzzer -fprofile-instr-generate -fcoverage-mapping -Wno-address-of-packed-member \
	  $(FW_INC) -Ifirmware/tests -o $$@ firmware/fuzz/$(1).c firmware/tests/test_support_fake_hal.c \
	  $(FW_APP_SRC) $(LIB_SRC) $(GEN)/can/upright.c -lm
endef
$(eval $(call fuzz_cov_target,fuzz_can))
$(eval $(call fuzz_cov_target,fuzz_mav))
# make test runs each target for exactly FUZZ_RUNS inputs, a count, not a time: a shared
# machine's load changes how long it takes, never what it proves; a target that stops short
# (a slow path, a hang: it meets the guard of 600 s plus a second per 250 inputs) fails, whatever
# its exit status. The long run by time: make fuzz FUZZ_SECONDS=1500 (then 500 executions a
# second at least).
FUZZ_RUNS ?= $(if $(FUZZ_SECONDS),,20000)
FUZZ_GUARD_S = $(shell echo $$(( 600 + $(FUZZ_RUNS) / 250 )))
FUZZ_LIMIT := $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS) -max_total_time=$(FUZZ_GUARD_S),-max_total_time=$(FUZZ_SECONDS))
FUZZ_MIN_EXECS ?= $(if $(FUZZ_RUNS),$(FUZZ_RUNS),$(shell echo $$(( $(FUZZ_SECONDS) * 500 ))))
FUZZ_CORPUS := firmware/fuzz/corpus
DEPS_fuzz := $(BUILD)/fuzz/fuzz_can $(BUILD)/fuzz/fuzz_mav $(BUILD)/fuzzcov/fuzz_can $(BUILD)/fuzzcov/fuzz_mav
test-fuzz: $(DEPS_fuzz)
	@echo "== tier fuzz: libFuzzer, $(if $(FUZZ_RUNS),$(FUZZ_RUNS) inputs,$(FUZZ_SECONDS) s) per target under ASan+UBSan,"
	@echo "fuzz: the torque finite and within its limit"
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
