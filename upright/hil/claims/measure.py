"""Measurements on a run's trace, and the small checks built from them."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.optimize import curve_fit

from .. import reference as R
from .. import scenario as scn
from .base import Check, RunOut, RunSpec


# ---------------------------------------------------------------- helpers
def scenario_of(spec: RunSpec, defect: str = "none", firmware: bool = False) -> scn.Scenario:
    """The scenario of one run of a claim: the bare library by default (the
    reproduction studies the control law, in hundreds of simulations), or
    with firmware=True the firmware in-process over its MAVLink link, the
    node that every board runs (`upright reproduce --firmware`). A broken
    controller (defect) is built on the bare library only."""
    if firmware and defect != "none":
        raise ValueError("a broken controller is built on the bare library: --defect excludes --firmware")
    ov = dict(spec.overrides)
    ov["dut.kind"] = "inproc"
    # a run that is itself a broken controller (a claim's own control) stays on the library
    on_library = not firmware or ov.get("dut.defect", "none") != "none"
    ov.setdefault("dut.link", "direct" if on_library else "mavlink")
    # a study's record is its summary and trace (in temporary directories): no bus log
    ov.setdefault("transport.log", "none")
    # the claims study the control law on the rig, gains outside Theorem 1 and the discrete
    # check among them; refusing gains is the firmware's policy, tested where it is applied
    ov.setdefault("controller.gain_check", False)
    if spec.under_test and defect != "none":
        ov["dut.defect"] = defect
    return scn.load(spec.base, ov)


def plan_of(spec: RunSpec, defect: str = "none", firmware: bool = False) -> scn.Plan:
    """The resolved plan of one run of a claim (scenario_of, then resolve): what a
    claim reads to judge the run."""
    return scn.resolve(scenario_of(spec, defect, firmware))


def window(r: RunOut, t0: float, t1: float) -> np.ndarray:
    return (r.t >= t0) & (r.t < t1)


def mean_in(r: RunOut, col: str, t0: float, t1: float) -> float | None:
    sel = window(r, t0, t1)
    if sel.sum() < 10:
        return None
    return float(r.a[col][sel].mean())


def bias_budget(plan: scn.Plan, plant: R.Plant, law: R.Law, t: float) -> dict[str, Any]:
    """What the rig's stated imperfections explain at the rest point of time t:
    the integrand's bias from the loadcells' gain and offset errors (e_bias,
    N), the torque it leaves (l e_bias), the gear's Coulomb friction, and the
    angle that the two shift (through the gravity stiffness M L g')."""
    lc = plan.rig.robot.loadcell
    x = R.equilibrium(plant, law, t) if law.kf != 0 else None
    phi = plant.phi(t)[0]
    th = x[0] if x is not None else plant.theta_f(t)
    tau, _, _ = R.torque(law, th, 0.0, x[2] if x is not None else 0.0)
    _, ft, fh = R.accel_and_loads(R._frozen(plant, t), t, th, 0.0, tau, phi, 0.0)
    s = lc.lateral_split
    g, o = lc.gain_error, lc.offset_n
    ft_m = ft * ((1 + g[0]) * s + (1 + g[2]) * (1 - s)) + o[0] + o[2]
    fh_m = fh * ((1 + g[1]) * s + (1 + g[3]) * (1 - s)) + o[1] + o[3]
    e_bias = R._integrand(law, plant, ft_m, fh_m, th) - R._integrand(law, plant, ft, fh, th)
    ell = plant.span / 2
    coulomb = plan.rig.robot.motor.coulomb_nm
    k = plant.mlg_env(t)
    return {
        "e_bias_n": abs(e_bias),
        "tau_bias_nm": ell * abs(e_bias),
        "coulomb_nm": coulomb,
        "theta_shift_rad": ell * e_bias / k,  # signed: where the integrator leaves the body, from theta_f
        "theta_bias_rad": ell * abs(e_bias) / k,
        "stiffness_nm": k,
        "encoder_rad": 2 * math.pi / plan.rig.robot.encoder.counts_per_rev,
    }


def stiction_band(b: dict[str, Any], law: R.Law, plant: R.Plant, hold_s: float) -> float:
    """How far from its rest point the gear's static friction can hold the body
    for a whole hold. Stuck at delta from it, the loads report the body's
    gravity moment k delta, and the integrator ramps the motor torque at
    K_f k delta / l; breaking away takes at most 2 c of change. A stall that
    outlasts the hold therefore has delta <= 2 c l / (K_f k T); and the PD
    stiffness alone caps it at c / (K_p - k)."""
    c, k, ell = b["coulomb_nm"], b["stiffness_nm"], plant.span / 2
    cap = c / (law.kp - k) if law.kp > k else math.inf
    ramp = 2 * c * ell / (abs(law.kf) * k * hold_s) if law.kf != 0 else math.inf
    return min(cap, ramp)


def fit_decay(t: np.ndarray, y: np.ndarray, sigma0: float, omega0: float) -> tuple[float | None, float | None]:
    """Fit y = c + exp(s t) (a cos w t + b sin w t) (w = 0: c + a exp(s t));
    returns (s, w), or (None, None) when the fit fails."""
    t = t - t[0]
    y = np.asarray(y, dtype=float)
    amp = float(np.max(np.abs(y - y[-1]))) or 1e-6
    try:
        if omega0 > 1e-6:

            def f(tt: np.ndarray, c: float, a: float, b: float, s_: float, w_: float) -> np.ndarray:
                return c + np.exp(s_ * tt) * (a * np.cos(w_ * tt) + b * np.sin(w_ * tt))

            p, _ = curve_fit(f, t, y, p0=[y[-1], y[0] - y[-1], 0.0, sigma0, omega0], maxfev=20000)
            return float(p[3]), abs(float(p[4]))

        def g(tt: np.ndarray, c: float, a: float, s_: float) -> np.ndarray:
            return c + a * np.exp(s_ * tt)

        p, _ = curve_fit(g, t, y, p0=[y[-1], amp * np.sign(y[0] - y[-1] or 1.0), sigma0], maxfev=20000)
        return float(p[2]), 0.0
    except (RuntimeError, ValueError):
        return None, None


def growth_rate(t: np.ndarray, theta: np.ndarray, lo: float = 0.05, hi: float = 0.3) -> float | None:
    """The slope of log|theta| while lo <= |theta| <= hi (a fall's exponential phase)."""
    a = np.abs(theta)
    sel = (a >= lo) & (a <= hi)
    if sel.sum() < 5:
        return None
    return float(np.polyfit(t[sel], np.log(a[sel]), 1)[0])


def fmt(x: float | bool | None, unit: str = "", nd: int = 4) -> str:
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    return f"{x:.{nd}g}{(' ' + unit) if unit else ''}"


def within(name: str, measured: float | None, target: float, tol: float, unit: str, what: str = "") -> Check:
    ok = measured is not None and math.isfinite(measured) and abs(measured - target) <= tol
    return Check(name, f"{what}{fmt(target, unit)} ± {fmt(tol, unit, 3)}", fmt(measured, unit), bool(ok))


def stands(r: RunOut) -> Check:
    s = r.summary
    ok = not s["fell"] and s.get("dut_fault") is None and not s["interrupted"]
    return Check(
        f"{r.key}: stands",
        "no fall, no fault",
        "fell at %.2f s" % s["fell_at_s"]
        if s["fell"]
        else (f"fault {s['dut_fault']}" if s.get("dut_fault") else "stands"),
        ok,
    )
