"""The settle criteria (claims 1, 5, 6, 7), the RMS check against the reference, and the reference run."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .. import reference as R
from .. import scenario as scn
from .base import RATE_TOL, SETTLE_CONSTANTS, Check, RunOut
from .measure import bias_budget, fit_decay, fmt, mean_in, stiction_band, window, within


# ---------------------------------------------------------------- the settle criteria (claims 1, 5, 6, 7)
def settle_checks(
    r: RunOut, plan: scn.Plan, t0: float, t1: float, label: str, tail: bool = True, loads: bool = True
) -> tuple[list[Any], dict[str, Any]]:
    """theta -> theta_f, tau -> 0, K_f tau_f -> K_p (theta_f - theta_d), F_T - F_H -> 0
    and the tail's decay rate, over a hold [t0, t1] of constant plate and force."""
    plant, law = R.from_plan(plan)
    tm = 0.5 * (t0 + t1)
    th_f = plant.theta_f(tm)
    ev = R.poles(plant, law, tm)
    sigma = float(ev[0].real)
    omega = abs(float(ev[0].imag))
    b = bias_budget(plan, plant, law, tm)
    checks = []
    hold_ok = sigma < 0 and (t1 - t0) >= SETTLE_CONSTANTS / -sigma
    checks.append(
        Check(
            f"{label}: hold >= {SETTLE_CONSTANTS:g} slowest time constants",
            f">= {fmt(SETTLE_CONSTANTS / -sigma if sigma < 0 else math.inf, 's', 3)}",
            fmt(t1 - t0, "s", 3),
            hold_ok,
        )
    )
    if r.fell_at is not None and r.fell_at < t1:
        checks.append(Check(f"{label}: stands through the hold", "no fall", f"fell at {r.fell_at:.2f} s", False))
        return checks, {"theta_f": th_f, "sigma": sigma}
    # the residual the slowest pole leaves: the deviation at the start of the hold, decayed
    start = window(r, t0, t0 + 1.0)
    a0 = float(np.max(np.abs(r.theta[start] - th_f))) if start.any() else 0.0
    resid = a0 * math.exp(sigma * (t1 - 0.5 - t0))
    stick = stiction_band(b, law, plant, t1 - t0)
    band = resid + b["theta_bias_rad"] + stick + b["encoder_rad"] + 1e-3
    th_end = mean_in(r, "theta_rad", t1 - 0.5, t1)
    checks.append(within(f"{label}: theta -> theta_f", th_end, th_f, band, "rad"))
    info = {"theta_f": th_f, "sigma": sigma, "omega": omega, "band": band, "a0": a0}
    if not loads:  # the rest point only (claim 6)
        return checks, info
    # tau -> 0 apart from the gear friction (and the loadcells' bias)
    tau_band = b["coulomb_nm"] + b["tau_bias_nm"] + plan.controller.kp * resid + 1e-3
    tau_end = mean_in(r, "tau_nm", t1 - 2.0, t1)
    checks.append(within(f"{label}: tau -> 0 (gear friction)", tau_end, 0.0, tau_band, "N m"))
    if law.kf != 0:
        target = law.kp * (th_f - law.theta_d)  # (25)
        kf_end = mean_in(r, "tau_force_nm", t1 - 2.0, t1)
        checks.append(
            within(f"{label}: K_f tau_f -> K_p (theta_f - theta_d)", kf_end, target, tau_band + law.kp * band, "N m")
        )
    # the loads' difference: what the loadcells read as zero, plus the gravity
    # moment of a body held off its rest point (stiction, the slow pole's residual)
    f_band = b["e_bias_n"] + b["stiffness_nm"] * (stick + resid) / (plant.span / 2) + 0.02
    sel = window(r, t1 - 2.0, t1)
    ft, fh = r.a["f_toe_n"][sel], r.a["f_heel_n"][sel]
    if law.compensate and (plant.l_toe != plant.l_heel or plant.l_g != 0):
        # asymmetric foot: the integrand (30) -> 0, not F_T - F_H
        e = R._integrand(law, plant, ft, fh, r.theta[sel]) if sel.sum() > 10 else None
        checks.append(
            within(f"{label}: integrand (30) -> 0", None if e is None else float(np.mean(e)), 0.0, f_band, "N")
        )
    else:
        diff = float((ft - fh).mean()) if sel.sum() > 10 else None
        checks.append(within(f"{label}: F_T - F_H -> 0", diff, 0.0, f_band, "N"))
    if tail:
        sel = window(r, t0 + 1.0, t1)
        s_fit, w_fit = fit_decay(r.t[sel][::10], r.theta[sel][::10], sigma, omega) if sel.sum() > 100 else (None, None)
        if a0 < 5 * (b["theta_bias_rad"] + b["coulomb_nm"] / b["stiffness_nm"]):
            checks.append(
                Check(
                    f"{label}: tail decay rate",
                    f"{fmt(sigma, '1/s', 3)} (needs a deviation above the floor)",
                    f"deviation {fmt(a0, 'rad', 3)} too small to fit",
                    False,
                )
            )
        else:
            checks.append(
                within(f"{label}: tail decays at the slowest pole's rate", s_fit, sigma, RATE_TOL * abs(sigma), "1/s")
            )
        info["sigma_fit"] = s_fit
    return checks, info


def rms_check(r: RunOut, ref: R.Result, plan: scn.Plan, label: str, t_end: float | None = None) -> Check:
    """The rig follows the reference within the deflection that the gear's
    Coulomb friction and the loadcells' bias explain through the PD stiffness."""
    plant, law = R.from_plan(plan)
    b = bias_budget(plan, plant, law, 1e9)
    k_pd = law.kp - plant.mlg_env(1e9)
    tol = (b["coulomb_nm"] + b["tau_bias_nm"]) / k_pd if k_pd > 0 else math.inf
    t_end = min(r.t[-1], ref.t[-1]) if t_end is None else t_end
    sel = ref.t <= t_end
    th = np.interp(ref.t[sel], r.t, r.theta)
    rms = float(np.sqrt(np.mean((th - ref.theta[sel]) ** 2)))
    return Check(
        f"{label}: RMS of theta against the reference", f"<= {fmt(tol, 'rad', 3)}", fmt(rms, "rad", 3), rms <= tol
    )


def reference_of(plan: scn.Plan, **law_changes: Any) -> R.Result:
    plant, law = R.from_plan(plan)
    if law_changes:
        from dataclasses import replace

        law = replace(law, **law_changes)
    return R.simulate(
        plant, law, plan.run.duration_s, theta0=plan.run.theta0_rad, theta_limit=plan.controller.theta_limit_rad
    )
