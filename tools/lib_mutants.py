#!/usr/bin/env python3
"""Negative controls for the fixed-point controller: break one piece of
lib/src/upr_q.c at a time in a copy of the library, build the lib tests
against it, and require that the test written for it fails. Mostly the
step's arithmetic, whose agreement with plain int64 arithmetic
(test_step_matches_plain_int64) and with the float64 reference (the golden
vectors) is what lets it take short paths; and the step's safety rules.

usage: tools/lib_mutants.py BUILD_GOLDEN_DIR   (run by `make test-lib`)
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutants  # noqa: E402

ROOT = mutants.ROOT
SRC = "lib/src/upr_q.c"

# (text to replace, replacement, the test that must fail, what the mutant breaks)
MUTANTS = [
    (
        "return asr_i32((int32_t)asr_i64(p, 32u) + g.half, g.short_shift);",
        "return asr_i32((int32_t)asr_i64(p, 32u), g.short_shift);",
        "test_step_matches_plain_int64",
        "a product's short path without its rounding",
    ),
    (
        "    ctl->ready = true;\n    upr_controller_reset_q(ctl);",
        "    ctl->fast = ctl->fast || !def->compensate_slope;\n    ctl->ready = true;\n    upr_controller_reset_q(ctl);",
        "test_step_matches_plain_int64",
        "the short form for gains it cannot take",
    ),
    (
        "ctl->rate_fast_max = (int32_t)((1u << (31u - k)) - 1u);",
        "ctl->rate_fast_max = (int32_t)((1u << (31u - k)) * 2u - 1u);",
        "test_step_matches_plain_int64",
        "the rate's short path one bit too wide",
    ),
    (
        "        ctl->rate_pre = (uint8_t)k;",
        "        ctl->rate_pre = (uint8_t)(k - 1u);",
        "test_golden_vectors",
        "the rate pre-shifted one bit short",
    ),
    (
        "    return (int32_t)wide_round(mul_i64(g.m, diff), g.shift);",
        "    return gain_apply_in(g, diff, false);",
        "test_step_matches_plain_int64",
        "the rate filter's step saturated as a term",
    ),
    (
        "        if (is_term(raw) && is_term(ctl->theta_dot_radps)) {",
        "        if (1) {",
        "test_step_matches_plain_int64",
        "the 32-bit rate filter without its range test",
    ),
    (
        "            sum = ctl->tau_f_sum; /* conditional integration */",
        "            (void)0; /* conditional integration */",
        "test_saturation_and_anti_windup",
        "no anti-windup",
    ),
    (
        "        if (sum >= ctl->tau_f_max_sum) {",
        "        if (0) {",
        "test_integrator_clamp",
        "no integrator clamp",
    ),
    (
        "    if (!within(in->theta_rad, Q_PI_2_QANG) ||",
        "    if (0 ||",
        "test_bad_input_and_fall_latch",
        "no range check of theta",
    ),
]


def main() -> int:
    golden = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else ROOT / "build" / "golden"
    tests = sorted(str(p) for p in (ROOT / "tests/lib").glob("*.c"))

    def build(work: Path, exe: Path) -> list[str]:
        return [
            "cc",
            "-std=c99",
            "-O1",
            "-w",
            f"-I{work}/lib/include",
            f"-I{golden}",
            f"-I{ROOT}/tests/lib",
            "-o",
            str(exe),
            *tests,
            *sorted(str(p) for p in (work / "lib/src").glob("*.c")),
            "-lcmocka",
            "-lm",
        ]

    return mutants.run("lib-mutants", [(SRC, *m) for m in MUTANTS], ("lib",), build)


if __name__ == "__main__":
    sys.exit(main())
