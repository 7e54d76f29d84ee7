#!/usr/bin/env python3
"""Negative controls for the controller library: break one piece of it at a
time in a copy, build the lib tests against it, and require that the test
written for it fails. In lib/src/upr_q*.c mostly the fixed-point step's
arithmetic, whose agreement with plain int64 arithmetic
(test_step_matches_plain_int64) and with the float64 reference (the golden
vectors) is what lets it take short paths, and its safety rules; in
lib/src/upr_f32.c the float step's safety rules and equations; in
lib/src/upr_analysis.c Theorem 1's conditions (18)-(20) and (29); in
lib/src/upr_discrete.c each part of the discrete loop's model and its test.
(Dropping
(20) or (29) alone from the verdict is an equivalent mutant, not a test:
for the plant of (26), p1 p2 - p0 of (29) is (20)'s margin times a
positive constant, 6163.7 for the default robot; so the (20) mutant breaks
its formula instead.)

The mutants' builds form the step's products as ARMv6-M does
(UPR_Q_SPLIT_MUL: the high word from four 16 x 16 products), the least
obvious of its arithmetic; the host's own int64 form is one expression.

usage: tools/lib_mutants.py BUILD_GOLDEN_DIR   (run by `make test-lib`)
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutants  # noqa: E402

ROOT = mutants.ROOT
SRC = "lib/src/upr_q.c"
# the fixed-point variant's units: a mutant's site is in the one that holds its text once
FIXED = ("lib/src/upr_q.c", "lib/src/upr_q_init.c", "lib/src/upr_q_arith.c", "lib/src/upr_q_internal.h")


def src_of(text: str) -> str:
    """The unit that holds text exactly once; upr_q.c when none does, so that a lost
    site is reported there (the runner fails naming the mutant)."""
    hits = [f for f in FIXED if (ROOT / f).read_text().count(text) == 1]
    return hits[0] if len(hits) == 1 else SRC


# (text to replace, replacement, the test that must fail, what the mutant breaks)
MUTANTS = [
    (
        "return asr_i32(mul_hi(g.m, x) + g.half, g.short_shift);",
        "return asr_i32(mul_hi(g.m, x), g.short_shift);",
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
        "        if (Q_USUAL((raw_is_term || is_term(raw)) && is_term(rate))) {",
        "        if (1) {",
        "test_step_matches_plain_int64",
        "the 32-bit rate filter without its range test",
    ),
    (
        "                    sum = held; /* conditional integration */",
        "                    (void)0; /* conditional integration */",
        "test_saturation_and_anti_windup",
        "no anti-windup",
    ),
    (
        "            if (mag_u32(sum) >= (uint32_t)ctl->tau_f_max_sum) {",
        "            if (0) {",
        "test_integrator_clamp",
        "no integrator clamp",
    ),
    (
        "    if (Q_RARE(!within(theta, Q_PI_2_QANG) ||",
        "    if (Q_RARE(0 ||",
        "test_bad_input_and_fall_latch",
        "no range check of theta",
    ),
    (
        "            raw_is_term = false; /* tested below, after any division */",
        "            raw_is_term = true; /* tested below, after any division */",
        "test_step_matches_plain_int64",
        "the wide rate taken for a term untested",
    ),
    (
        "if (Q_RARE(beyond || mag_u32(summed) >= (uint32_t)ctl->tau_f_max_sum)) {",
        "if (Q_RARE(beyond)) {",
        "test_integrator_clamp",
        "the clamp only where the torque is beyond its limit",
    ),
    (
        "            if (sum != summed) {",
        "            if (0) {",
        "test_step_matches_plain_int64",
        "the torque's force part not recomputed for a held sum",
    ),
    (
        "            tau = saturate(tau_theta + tau_force, lim->torque_limit_nm, &flags);",
        "            tau = tau_theta + tau_force;",
        "test_saturation_and_anti_windup",
        "no saturation",
    ),
    (
        "ctl->kf_dt.shift > 32u && def->kf != 0 && !def->compensate_slope",
        "ctl->kf_dt.shift > 32u && !def->compensate_slope",
        "test_step_matches_plain_int64",
        "the short form for K_f = 0 (its clamp of 0 flags every step)",
    ),
    (
        "    below += (uint32_t)cross2 & 0xFFFFu;",
        "    below += 0u;",
        "test_step_matches_plain_int64",
        "the split product's carry without one cross term",
    ),
    (
        "    return hi + (int32_t)(below >> 16);",
        "    return hi;",
        "test_step_matches_plain_int64",
        "the split product without its carry",
    ),
    (
        "        if (ctl->asym_g.m != 0) { /* r = 0 (a symmetric foot): the product is 0 */",
        "        if (0) {",
        "test_step_matches_plain_int64",
        "the asymmetry's product skipped for any foot",
    ),
    (
        "    ctl->lim.theta_d_rad = def->theta_d_rad;",
        "    ctl->lim.theta_d_rad = 0;",
        "test_limits_at_their_boundaries",
        "theta_d not copied to the step's limits",
    ),
    (
        "    ctl->lim.torque_limit_nm = def->torque_limit_nm;",
        "    ctl->lim.torque_limit_nm = Q_TERM_MAX;",
        "test_limits_at_their_boundaries",
        "the torque limit not copied to the step's limits",
    ),
    (
        "    ctl->lim.theta_limit_rad = def->theta_limit_rad;",
        "    ctl->lim.theta_limit_rad = Q_PI_2_QANG;",
        "test_limits_at_their_boundaries",
        "the tilt limit not copied to the step's limits",
    ),
    (
        "    ctl->lim.force_max_n = def->force_max_n;",
        "    ctl->lim.force_max_n = Q_FORCE_MAX_LIMIT;",
        "test_limits_at_their_boundaries",
        "the force range not copied to the step's limits",
    ),
    (
        "    ctl->lim.contact_min_n = def->contact_min_n;",
        "    ctl->lim.contact_min_n = 0;",
        "test_limits_at_their_boundaries",
        "the contact threshold not copied to the step's limits",
    ),
    (
        "    ctl->lim.max_age_ticks = def->max_age_ticks;",
        "    ctl->lim.max_age_ticks = def->max_age_ticks + 1u;",
        "test_limits_at_their_boundaries",
        "the sample age limit not copied to the step's limits",
    ),
    (
        "    return mul_hi_split(a, b, 0x8000u);",
        "    return mul_hi_split(a, b, 0u);",
        "test_step_matches_plain_int64",
        "the split rate not rounded",
    ),
]


# (file, text to replace, replacement, the test that must fail, what the mutant breaks)
OTHER_MUTANTS = [
    (
        "lib/src/upr_convert.c",
        "    if (nearest && v < 8388608.0f && v > -8388608.0f) { /* beyond, v is whole */",
        "    if (nearest) {\n        i = (int32_t)(v < 0.0f ? v - 0.5f : v + 0.5f);\n    }\n    if (0) {",
        "test_convert_agrees_with_double_scaling",
        "conversion: rounding by v + 0.5 in float (wrong just below a half, and from 2^23 up)",
    ),
    (
        "lib/src/upr_convert.c",
        "    if (!q_of(def->torque_limit_nm, UPR_QTORQUE_FRAC, false, &q.torque_limit_nm)) {",
        "    if (!q_of(def->torque_limit_nm, UPR_QTORQUE_FRAC, true, &q.torque_limit_nm)) {",
        "test_convert_rounds_halves_away_and_the_limit_down",
        "conversion: the torque limit rounded to nearest (a command above the limit)",
    ),
    (
        "lib/src/upr_f32.c",
        "            ctl->latched = UPR_FLAG_FALL | UPR_FLAG_TILT;",
        "            (void)0;",
        "test_fall_latch_tilt",
        "float: no fall latch on tilt",
    ),
    (
        "lib/src/upr_f32.c",
        "                ctl->latched = UPR_FLAG_FALL | UPR_FLAG_CONTACT_LOSS;",
        "                (void)0;",
        "test_fall_latch_contact_loss",
        "float: no fall latch on contact loss",
    ),
    (
        "lib/src/upr_f32.c",
        "        tau_f = ctl->tau_f_ns; /* conditional integration",
        "        (void)0; /* conditional integration",
        "test_anti_windup_freezes_into_saturation_only",
        "float: no anti-windup",
    ),
    (
        "lib/src/upr_f32.c",
        "    } else if (abs_f(tau_f) >= ctl->tau_f_max_ns) {",
        "    } else if (0) {",
        "test_integrator_clamp",
        "float: no integrator clamp",
    ),
    (
        "lib/src/upr_f32.c",
        "    if (!is_finite_f(in->theta_rad) || !is_finite_f(in->f_toe_n) || !is_finite_f(in->f_heel_n)) {",
        "    if (0) {",
        "test_bad_input_zero_torque_state_kept",
        "float: NaN and Inf inputs not rejected",
    ),
    (
        "lib/src/upr_f32.c",
        "    out.tau_nm = clamp_f(tau_unsat, d->torque_limit_nm);",
        "    out.tau_nm = tau_unsat;",
        "test_saturation",
        "float: no torque limit",
    ),
    (
        "lib/src/upr_f32.c",
        "        e -= ctl->asym_ratio * (f_heel_n + f_toe_n - mass_sum); /* (31) */",
        "        (void)0; /* (31) */",
        "test_eq30_asymmetric_by_hand",
        "float: no asymmetric-foot compensation (30)",
    ),
    (
        "lib/src/upr_f32.c",
        "(d->dt_s * (float)(1u + ctl->skipped_ticks))",
        "(d->dt_s)",
        "test_skip_differentiates_over_the_gap",
        "float: a gap differentiated as one period",
    ),
    (
        "lib/src/upr_analysis.c",
        "    margin->m18 = kp - mlg; ",
        "    margin->m18 = kp; ",
        "test_gain_check_theorem1",
        "(18) without M L g",
    ),
    (
        "lib/src/upr_analysis.c",
        "positive_finite(margin->m19_lower) && positive_finite(margin->m20)",
        "positive_finite(margin->m20)",
        "test_gain_check_theorem1",
        "(19) without 0 < K_f",
    ),
    (
        "lib/src/upr_analysis.c",
        "margin->m20 = (kd * ell - kf * robot->body_inertia_kgm2) * kp - kd * ell * mlg;",
        "margin->m20 = (kd * ell - kf * robot->body_inertia_kgm2) * kp;",
        "test_gain_check_theorem1",
        "(20) without its K_d l M L g term",
    ),
    (
        "lib/src/upr_discrete.c",
        "        gam[2] = 1.0;     /* by the command",
        "        gam[2] = 0.0;     /* by the command",
        "test_discrete_pinned_by_the_reference",
        "discrete: the loadcells blind to the held torque",
    ),
    (
        "lib/src/upr_discrete.c",
        "    poly_mul(binom, delay + 1u, ddc, 4u + nd - 1u, p);",
        "    poly_mul(binom, 1u, ddc, 4u + nd - 1u, p);",
        "test_discrete_pinned_by_the_reference",
        "discrete: the delay left out",
    ),
    (
        "lib/src/upr_discrete.c",
        "    const double kdr = (double)l->kd * alpha / dt;",
        "    const double kdr = (double)l->kd / dt;",
        "test_discrete_pinned_by_the_reference",
        "discrete: the rate filter left out of the K_d path",
    ),
    (
        "lib/src/upr_discrete.c",
        "        aug[2][2] = -dt / lag;",
        "        aug[2][2] = 0.0;",
        "test_discrete_pinned_by_the_reference",
        "discrete: a motor that integrates instead of lagging",
    ),
    (
        "lib/src/upr_discrete.c",
        "        if (n1 == 0u || !(r1[0] > 0.0) || !isfinite(r1[0])) {",
        "        if (n1 == 0u || !isfinite(r1[0])) {",
        "test_discrete_pinned_by_the_reference",
        "discrete: Routh's first column not checked for sign",
    ),
    (
        "lib/src/upr_discrete.c",
        "                tmp[i][j] = 2.0 * out[i][j] + s;",
        "                tmp[i][j] = out[i][j] + s;",
        "test_discrete_pinned_by_the_reference",
        "discrete: exp(A dt) - I squared as if it were exp(A dt)",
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
            "-DUPR_Q_SPLIT_MUL",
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

    return mutants.run("lib-mutants", [(src_of(m[0]), *m) for m in MUTANTS] + OTHER_MUTANTS, ("lib",), build)


if __name__ == "__main__":
    sys.exit(main())
