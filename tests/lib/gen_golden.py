#!/usr/bin/env python3
"""Golden vectors for the C library, from an independent numpy reference.

The reference below is written from the paper, not from the C code: it
evaluates eq. (6), (12), (17), (30), (31) literally in float64, with the
filtered-difference rate estimate the library documents. The C tests run
both the f32 and the fixed-point variant over the same inputs and compare
against these values within the LSB tolerances stated in the header.

Inputs sit on grids that both variants represent exactly: theta on
multiples of 2^-20 rad (exact in float32 and Q3.28), forces on the Q21.10
grid (exact in float32 below 2^14 N). Parameters are the Q-format values, so
the reference sees the same gains as the fixed-point code and the comparison
measures arithmetic, not parameter rounding.

Usage: gen_golden.py OUT.h
"""

from __future__ import annotations

import math
import sys

import numpy as np

EPISODES = 20
STEPS = 500
SEED = 20261212
LIMIT_EPISODES = 12  # with saturation, anti-windup, the integrator clamp and the fall latches enabled
SEED_LIMITS = 20261214
# flags (upr_common.h), as documented there
SATURATED, INT_FROZEN, INT_CLAMPED, FALL, CONTACT_LOSS, TILT = 1 << 0, 1 << 1, 1 << 2, 1 << 6, 1 << 7, 1 << 8
MARGIN_TAU = 1e-4  # N m: a freeze decision is never closer than this to the limit (6.6 LSB of Q15.16:
# above the 4-LSB budget of the fixed path and the 2e-5 N m of float)
MARGIN_E = 0.02  # N: nor is the integrand closer than this to 0 where its sign decides
AMBIGUOUS_SAT = 1 << 31  # in a row's flags: SATURATED is not compared (|tau| within rounding of the limit)


def q(x: float, frac: int) -> int:
    return int(round(x * (1 << frac)))


def make_def(rng: np.random.Generator, negative_kf: bool = False) -> dict:
    toe = rng.uniform(0.03, 0.12)
    heel = rng.uniform(0.03, 0.12)
    d = {
        "kp": q(rng.uniform(1.0, 6.0), 16),
        "kd": q(rng.uniform(0.2, 3.0), 16),
        "kf": q(rng.uniform(0.001, 0.05) * (-1.0 if negative_kf else 1.0), 24),  # (11) is K_f < 0
        "theta_d": q(rng.uniform(-0.1, 0.1), 28),
        "dt_us": int(rng.choice([500, 1000, 2000])),
        "cutoff": q(rng.uniform(5.0, 60.0), 16),
        "toe": q(toe, 16),
        "heel": q(heel, 16),
        "com": q(rng.uniform(-0.5 * heel, 0.5 * toe), 16),
        "mass": q(rng.uniform(0.1, 1.5), 16),
        "g": q(9.81, 16),
        "comp": int(rng.integers(0, 2)),
    }
    return d


def reference(d: dict, theta: np.ndarray, ft: np.ndarray, fh: np.ndarray) -> np.ndarray:
    kp = d["kp"] / 2**16
    kd = d["kd"] / 2**16
    kf = d["kf"] / 2**24
    th_d = d["theta_d"] / 2**28
    dt = d["dt_us"] * 1e-6
    fc = d["cutoff"] / 2**16
    lt, lh, lg = d["toe"] / 2**16, d["heel"] / 2**16, d["com"] / 2**16
    m, g = d["mass"] / 2**16, d["g"] / 2**16
    m_t = (lh + lg) / (lt + lh) * m  # (6)
    m_h = (lt - lg) / (lt + lh) * m  # (6)
    wc_dt = 2 * math.pi * fc * dt
    alpha = wc_dt / (1 + wc_dt)
    out = np.zeros((len(theta), 5))
    tau_f = 0.0
    rate = 0.0
    prev = None
    for k in range(len(theta)):
        if prev is not None:
            rate += alpha * ((theta[k] - prev) / dt - rate)
        prev = theta[k]
        if d["comp"]:
            fbar_y = fh[k] + ft[k] - (m_t + m_h) * g  # (31)
            e = fh[k] - ft[k] - (m_h - m_t) * g - (lt - lh) / (lt + lh) * fbar_y  # (30)
        else:
            e = fh[k] - ft[k]  # (16)
        tau_theta = -kd * rate + kp * (th_d - theta[k])  # (12)
        tau_f += e * dt
        out[k] = (tau_theta + kf * tau_f, tau_theta, kf * tau_f, rate, e)  # (17)
    return out


class Limited:
    """The law with its limits, as upr_f32.h / upr_q.h document them, in float64:
    fall latch (|theta| > theta_limit: TILT; F_T or F_H < contact_min for
    contact_loss_ticks in a row: CONTACT_LOSS), zero torque and a held
    integrator once latched (the rate filter and e still update), conditional
    integration (hold the integrator when the new value would push |tau| past
    the limit in the direction K_f e pushes), the clamp |tau_f| <= limit/|K_f|,
    and the output clipped to +-limit."""

    def __init__(self, d: dict, lim: dict):
        self.kp, self.kd, self.kf = d["kp"] / 2**16, d["kd"] / 2**16, d["kf"] / 2**24
        self.th_d, self.dt = d["theta_d"] / 2**28, d["dt_us"] * 1e-6
        wc_dt = 2 * math.pi * (d["cutoff"] / 2**16) * self.dt
        self.alpha = wc_dt / (1 + wc_dt)
        lt, lh, lg = d["toe"] / 2**16, d["heel"] / 2**16, d["com"] / 2**16
        m, g = d["mass"] / 2**16, d["g"] / 2**16
        self.m_t, self.m_h = (lh + lg) / (lt + lh) * m, (lt - lg) / (lt + lh) * m
        self.r, self.g, self.comp = (lt - lh) / (lt + lh), g, d["comp"]
        self.limit, self.th_lim = lim["torque_limit"] / 2**16, lim["theta_limit"] / 2**28
        self.c_min, self.c_ticks = lim["contact_min"] / 2**10, lim["contact_ticks"]
        self.f_max = self.limit / abs(self.kf)
        self.tau_f, self.rate, self.prev, self.low, self.latched = 0.0, 0.0, None, 0, 0

    def integrand(self, ft: float, fh: float) -> float:
        if self.comp:
            fbar_y = fh + ft - (self.m_t + self.m_h) * self.g  # (31)
            return fh - ft - (self.m_h - self.m_t) * self.g - self.r * fbar_y  # (30)
        return fh - ft  # (16)

    def step(self, th: float, ft: float, fh: float, commit: bool = True):
        """(tau, tau_theta, tau_force, rate, e, flags, margins ok)"""
        latched, low = self.latched, self.low
        if not latched:
            if abs(th) > self.th_lim:
                latched = FALL | TILT
            elif ft < self.c_min or fh < self.c_min:
                low += 1
                if low >= self.c_ticks:
                    latched = FALL | CONTACT_LOSS
            else:
                low = 0
        rate = self.rate + self.alpha * ((th - self.prev) / self.dt - self.rate) if self.prev is not None else 0.0
        e = self.integrand(ft, fh)
        ok = True
        if latched:
            out = (0.0, 0.0, 0.0, rate, e, latched)
            tau_f = self.tau_f
        else:
            flags = 0
            tau_theta = -self.kd * rate + self.kp * (self.th_d - th)  # (12)
            tau_f = self.tau_f + e * self.dt
            cand = tau_theta + self.kf * tau_f
            ok &= abs(abs(cand) - self.limit) >= MARGIN_TAU and abs(e) >= MARGIN_E
            if abs(cand) > self.limit and (self.kf * e) * cand > 0:
                tau_f = self.tau_f
                flags |= INT_FROZEN
            if abs(tau_f) >= self.f_max:
                tau_f = math.copysign(self.f_max, tau_f)
                flags |= INT_CLAMPED
            ok &= (
                abs(abs(tau_f) - self.f_max) >= 1e-3 * self.f_max
                or flags & INT_CLAMPED == 0
                and abs(tau_f) < 0.999 * self.f_max
            )
            tau_force = self.kf * tau_f  # (17)
            unsat = tau_theta + tau_force
            tau = max(-self.limit, min(self.limit, unsat))
            if tau != unsat:
                flags |= SATURATED
            # the output clip needs no margin: clipping is 1-Lipschitz, so the torque agrees either way;
            # only the SATURATED flag may differ when unsat sits within rounding of the limit
            if abs(abs(unsat) - self.limit) < MARGIN_TAU:
                flags |= AMBIGUOUS_SAT
            out = (tau, tau_theta, tau_force, rate, e, flags)
        if commit:
            self.latched, self.low, self.rate, self.prev, self.tau_f = latched, low, rate, th, tau_f
        return (*out, ok)


def limit_episode(rng: np.random.Generator, i: int) -> tuple:
    """An episode that drives the limits: a small torque limit, a force imbalance
    that winds the integrator into it, and (every third episode) a tilt or a
    contact loss that latches the fall. Each step's forces are redrawn until no
    decision lies closer to its threshold than the stated margins, so that both
    variants' rounding cannot take the other branch."""
    d = make_def(rng, negative_kf=(i % 4 == 3))
    d["kf"] = q(rng.uniform(0.1, 0.4) * (-1.0 if i % 4 == 3 else 1.0), 24)
    d["dt_us"] = 1000
    lim = {
        "torque_limit": q(rng.uniform(0.3, 1.2), 16),
        "theta_limit": q(0.35, 28) + (1 << 7),  # off the 2^-20 theta grid: never equal
        "contact_min": q(1.0, 10) + 0,  # compared on the Q21.10 grid both ways
        "contact_ticks": int(rng.integers(5, 30)),
    }
    ref = Limited(d, lim)
    t = np.linspace(0, rng.uniform(2, 5), STEPS)
    theta = 0.15 * np.sin(t) + 0.05 * np.sin(3.1 * t + rng.uniform(0, 6))
    if i % 3 == 2:  # tilt past the limit in the second half
        theta = theta + np.where(np.arange(STEPS) > STEPS // 2, np.linspace(0, 0.4, STEPS), 0.0)
    theta = np.round(np.clip(theta, -0.6, 0.6) * 2**20) / 2**20
    bias = rng.uniform(2.0, 6.0) * rng.choice([-1.0, 1.0])
    rows = []
    for k in range(STEPS):
        for _ in range(200):
            base = rng.uniform(3.0, 7.0)
            ft = base - 0.5 * bias + rng.normal(0, 1.0)
            fh = base + 0.5 * bias + rng.normal(0, 1.0)
            if i % 3 == 1 and k > STEPS * 2 // 3:
                ft = rng.uniform(0.0, 0.9)  # the toe unloads: contact loss after contact_ticks
            ft = round(min(max(ft, 0.0), 150.0) * 1024) / 1024
            fh = round(min(max(fh, 0.0), 150.0) * 1024) / 1024
            if abs(ft - ref.c_min) < 1 / 1024 or abs(fh - ref.c_min) < 1 / 1024:
                continue
            r = ref.step(float(theta[k]), ft, fh, commit=False)
            if r[-1]:
                break
        else:
            raise RuntimeError(f"limit episode {i} step {k}: no forces clear the decision margins")
        r = ref.step(float(theta[k]), ft, fh)
        rows.append((int(round(theta[k] * 2**20)) << 8, int(round(ft * 1024)), int(round(fh * 1024)), *r[:5], r[5]))
    return d, lim, rows


def main(path: str) -> None:
    rng = np.random.default_rng(SEED)
    defs, rows = [], []
    for i in range(EPISODES):
        d = make_def(rng, negative_kf=(i % 5 == 4))
        # theta: a smooth random walk within +-0.4 rad on the 2^-20 grid
        vel = np.cumsum(rng.normal(0, 0.02, STEPS))
        theta = np.clip(0.2 * np.sin(np.linspace(0, rng.uniform(1, 6), STEPS)) + 0.01 * vel, -0.4, 0.4)
        theta_i = np.round(theta * 2**20).astype(np.int64)
        theta = theta_i / 2**20
        base = rng.uniform(2.0, 8.0)
        ft = np.round((base + rng.normal(0, 1.5, STEPS)).clip(0.5, 150) * 1024) / 1024
        fh = np.round((base + rng.normal(0, 1.5, STEPS)).clip(0.5, 150) * 1024) / 1024
        ref = reference(d, theta, ft, fh)
        defs.append(d)
        for k in range(STEPS):
            rows.append((int(theta_i[k]) << 8, int(round(ft[k] * 1024)), int(round(fh[k] * 1024)), *ref[k]))
    rng_l = np.random.default_rng(SEED_LIMITS)
    ldefs, lrows = [], []
    for i in range(LIMIT_EPISODES):
        d, lim, rr = limit_episode(rng_l, i)
        ldefs.append((d, lim))
        lrows += rr
    with open(path, "w") as f:
        f.write("/* Generated by tests/lib/gen_golden.py: do not edit. */\n")
        f.write(f"#define GOLDEN_EPISODES {EPISODES}\n#define GOLDEN_STEPS {STEPS}\n")
        f.write(
            "typedef struct { int32_t kp, kd, kf, theta_d; uint32_t dt_us; int32_t cutoff, toe, heel, com, mass, g; int comp; } golden_def_t;\n"
        )
        f.write(
            "typedef struct { int32_t theta_q28, ft_q10, fh_q10; double tau, tau_theta, tau_force, rate, e; } golden_row_t;\n"
        )
        f.write("static const golden_def_t golden_defs[GOLDEN_EPISODES] = {\n")
        for d in defs:
            f.write(
                "  {%d,%d,%d,%d,%du,%d,%d,%d,%d,%d,%d,%d},\n"
                % (
                    d["kp"],
                    d["kd"],
                    d["kf"],
                    d["theta_d"],
                    d["dt_us"],
                    d["cutoff"],
                    d["toe"],
                    d["heel"],
                    d["com"],
                    d["mass"],
                    d["g"],
                    d["comp"],
                )
            )
        f.write("};\nstatic const golden_row_t golden_rows[GOLDEN_EPISODES * GOLDEN_STEPS] = {\n")
        for r in rows:
            f.write("  {%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g},\n" % r)
        f.write("};\n")
        f.write(f"#define GOLDEN_LIMIT_EPISODES {LIMIT_EPISODES}\n")
        f.write(
            "typedef struct { golden_def_t d; int32_t torque_limit, theta_limit, contact_min; uint32_t contact_ticks; } golden_limit_def_t;\n"
        )
        f.write("typedef struct { golden_row_t r; uint32_t flags; } golden_limit_row_t;\n")
        f.write("static const golden_limit_def_t golden_limit_defs[GOLDEN_LIMIT_EPISODES] = {\n")
        for d, lim in ldefs:
            f.write(
                "  {{%d,%d,%d,%d,%du,%d,%d,%d,%d,%d,%d,%d},%d,%d,%d,%du},\n"
                % (
                    d["kp"],
                    d["kd"],
                    d["kf"],
                    d["theta_d"],
                    d["dt_us"],
                    d["cutoff"],
                    d["toe"],
                    d["heel"],
                    d["com"],
                    d["mass"],
                    d["g"],
                    d["comp"],
                    lim["torque_limit"],
                    lim["theta_limit"],
                    lim["contact_min"],
                    lim["contact_ticks"],
                )
            )
        f.write("};\nstatic const golden_limit_row_t golden_limit_rows[GOLDEN_LIMIT_EPISODES * GOLDEN_STEPS] = {\n")
        for r in lrows:
            f.write("  {{%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g},%du},\n" % r)
        f.write("};\n")


if __name__ == "__main__":
    main(sys.argv[1])
