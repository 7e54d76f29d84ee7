# Upright's build, included by the Makefile: what runs on demand: the demo, the reproduction, the soak and the sweeps.

demo: $(HIL_DEPS)
	@tools/demo.sh

# The full reproduction (a few minutes on 2 cores); make test runs the quick one
# and the negative controls (tests/hil/test_reproduce.py).
REPRO_OUT ?= docs/reproduction
REPRO_ARGS ?=
reproduce: $(VENV)/.requirements.stamp lib fw-sim
	$(PY) -m upright reproduce --out $(REPRO_OUT) $(REPRO_ARGS)

# Long runs, on demand (make test runs a quick version of each).
SOAK_S ?= 3600
SOAK_SEED ?= 1
soak: $(HIL_DEPS)
	$(PY) -m upright soak --seconds $(SOAK_S) --seed $(SOAK_SEED) --out out/soak
	$(PY) tools/record_results.py --command "make soak SOAK_S=$(SOAK_S) SOAK_SEED=$(SOAK_SEED)" soak out/soak

# Seeded Monte Carlo: the declared robustness envelope (docs/reliability.md, "Sweeps and soak"). The
# controller keeps the nominal robot as its model; the rig's robot varies around it. The
# sweeps take the bare library (dut.link = direct) by default, the control law alone;
# SWEEP_LINK=mavlink runs them on the firmware in-process, the node every board runs.
SWEEP_LINK ?= direct
SWEEP_ENVELOPE := --set dut.link=$(SWEEP_LINK) --set controller.model.body_mass_kg=0.62 --set controller.model.body_com_m=0.275 \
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
SWEEP_NOMINAL := --set dut.link=$(SWEEP_LINK) --set scenario.duration_s=12.0 --vary robot.loadcell.noise_n=0.005:0.02 \
  --vary robot.encoder.noise_rad=0:0.0002
# each sweep is recorded whatever it found (the docs show what was measured), then fails the target if it failed
sweep_one = $(PY) -m upright sweep --config $(SWEEP_CONFIG_$(1)) --runs $(SWEEP_N_$(1)) --seed $(SWEEP_SEED) --jobs $(SWEEP_JOBS) \
  $(SWEEP_ARGS_$(1)) --out out/sweep_$(1); \
  r=$$?; $(PY) tools/record_results.py --command "make sweep SWEEP_SEED=$(SWEEP_SEED) SWEEP_LINK=$(SWEEP_LINK)" \
  sweep $(1) out/sweep_$(1) && [ $$r -eq 0 ]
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

# What each shipped serial fault scenario measures, for docs/reliability.md: one SIL run each,
# recorded in docs/reliability/results.json (the CAN ones need the vcan guest; the vcan tier runs them).
FAULTS_SERIAL = $(filter-out can_%,$(basename $(notdir $(wildcard upright/hil/scenarios/faults/*.toml))))
faults-report: $(HIL_DEPS)
	@mkdir -p out/faults; rc=0; for f in $(FAULTS_SERIAL); do \
	  $(PY) -m upright run --config faults/$$f --out out/faults/$$f --no-progress --no-mcap > out/faults_$$f.log 2>&1 \
	    || { echo "faults-report: $$f failed (out/faults_$$f.log)"; rc=1; }; \
	done; $(PY) tools/record_results.py --command "make faults-report" faults $(addprefix out/faults/,$(FAULTS_SERIAL)); \
	exit $$rc
