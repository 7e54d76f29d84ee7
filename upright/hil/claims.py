"""The paper's claims, each as simulations on the rig and criteria that a
dead or wrong controller fails.

A claim names the runs it needs (scenario overrides on top of the paper's
defaults) and, given their traces, returns checks: what the paper says,
what the independent reference model (upright/hil/reference.py) predicts, what the
rig measured, and whether it passed. Criteria scale with the predicted
dynamics: holds last at least five of the slowest time constants, final
values must lie within the residual that the slowest pole leaves plus the
bias that the rig's stated imperfections explain (the gear's Coulomb
friction, the loadcells' gain and offset errors), decay rates must match
the predicted pole within 25 %, trajectories must follow the reference
within a stated RMS.

Every claim also says which of the three broken controllers (dut.defect:
zero_torque, flip_kf, frozen_integrator) must fail it; `make test` runs
them (tests/hil/test_reproduce.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import curve_fit

from . import reference as R
from . import scenario as scn

DEFECTS = ("zero_torque", "flip_kf", "frozen_integrator")
SETTLE_CONSTANTS = 5.0  # a hold lasts at least this many slowest time constants
RATE_TOL = 0.25  # decay and growth rates within 25 % of the prediction
FALL_TOL = 0.25  # fall times within 25 % of the prediction
GROWTH_MIN = 0.02  # 1/s: the map calls a point unstable when its envelope grows faster than this


@dataclass
class RunSpec:
    key: str
    overrides: dict[str, Any]
    under_test: bool = True  # a negative control replaces this run's controller
    base: str = "paper_slope"


@dataclass
class Check:
    name: str
    expected: str
    measured: str
    passed: bool

    def __post_init__(self) -> None:
        self.passed = bool(self.passed)  # numpy's bool is not JSON


@dataclass
class ClaimResult:
    id: str
    title: str
    paper: str
    scenario: str
    checks: list[Any] = field(default_factory=list)
    figure: str = ""
    notes: list[Any] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return bool(self.checks) and all(c.passed for c in self.checks)


@dataclass
class RunOut:
    key: str
    spec: RunSpec
    summary: dict[str, Any]
    a: dict[str, Any]  # trace columns (numpy), every tick

    @property
    def t(self) -> np.ndarray:
        return np.asarray(self.a["t_s"])

    @property
    def theta(self) -> np.ndarray:
        return np.asarray(self.a["theta_rad"])

    @property
    def fell_at(self) -> float | None:
        s = self.summary
        return s["fell_at_s"] if s["fell"] else None


# ---------------------------------------------------------------- helpers
def scenario_of(spec: RunSpec, defect: str = "none") -> scn.Scenario:
    ov = dict(spec.overrides)
    ov["dut.kind"] = "inproc"
    # the fast path: the reproduction runs hundreds of simulations, and the codecs it would
    # exercise are the default placement's and every link tier's job (make bench: loops)
    ov.setdefault("dut.link", "direct")
    # the claims study the control law on the rig, gains outside Theorem 1 and the discrete
    # check among them; refusing gains is the firmware's policy, tested where it is applied
    ov.setdefault("controller.gain_check", False)
    if spec.under_test and defect != "none":
        ov["dut.defect"] = defect
    return scn.load(spec.base, ov)


def window(r: RunOut, t0: float, t1: float) -> np.ndarray:
    return (r.t >= t0) & (r.t < t1)


def mean_in(r: RunOut, col: str, t0: float, t1: float) -> float | None:
    sel = window(r, t0, t1)
    if sel.sum() < 10:
        return None
    return float(r.a[col][sel].mean())


def bias_budget(sc: scn.Scenario, plant: R.Plant, law: R.Law, t: float) -> dict[str, Any]:
    """What the rig's stated imperfections explain at the rest point of time t:
    the integrand's bias from the loadcells' gain and offset errors (e_bias,
    N), the torque it leaves (l e_bias), the gear's Coulomb friction, and the
    angle that the two shift (through the gravity stiffness M L g')."""
    lc = sc.robot.loadcell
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
    coulomb = sc.robot.motor.coulomb_nm
    k = plant.mlg_env(t)
    return {
        "e_bias_n": abs(e_bias),
        "tau_bias_nm": ell * abs(e_bias),
        "coulomb_nm": coulomb,
        "theta_shift_rad": ell * e_bias / k,  # signed: where the integrator leaves the body, from theta_f
        "theta_bias_rad": ell * abs(e_bias) / k,
        "stiffness_nm": k,
        "encoder_rad": 2 * math.pi / sc.robot.encoder.counts_per_rev,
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


# ---------------------------------------------------------------- the settle criteria (claims 1, 5, 6, 7)
def settle_checks(
    r: RunOut, sc: scn.Scenario, t0: float, t1: float, label: str, tail: bool = True, loads: bool = True
) -> tuple[list[Any], dict[str, Any]]:
    """theta -> theta_f, tau -> 0, K_f tau_f -> K_p (theta_f - theta_d), F_T - F_H -> 0
    and the tail's decay rate, over a hold [t0, t1] of constant plate and force."""
    plant, law = R.from_scenario(sc)
    tm = 0.5 * (t0 + t1)
    th_f = plant.theta_f(tm)
    ev = R.poles(plant, law, tm)
    sigma = float(ev[0].real)
    omega = abs(float(ev[0].imag))
    b = bias_budget(sc, plant, law, tm)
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
    tau_band = b["coulomb_nm"] + b["tau_bias_nm"] + sc.controller.kp * resid + 1e-3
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


def rms_check(r: RunOut, ref: R.Result, sc: scn.Scenario, label: str, t_end: float | None = None) -> Check:
    """The rig follows the reference within the deflection that the gear's
    Coulomb friction and the loadcells' bias explain through the PD stiffness."""
    plant, law = R.from_scenario(sc)
    b = bias_budget(sc, plant, law, 1e9)
    k_pd = law.kp - plant.mlg_env(1e9)
    tol = (b["coulomb_nm"] + b["tau_bias_nm"]) / k_pd if k_pd > 0 else math.inf
    t_end = min(r.t[-1], ref.t[-1]) if t_end is None else t_end
    sel = ref.t <= t_end
    th = np.interp(ref.t[sel], r.t, r.theta)
    rms = float(np.sqrt(np.mean((th - ref.theta[sel]) ** 2)))
    return Check(
        f"{label}: RMS of theta against the reference", f"<= {fmt(tol, 'rad', 3)}", fmt(rms, "rad", 3), rms <= tol
    )


def reference_of(sc: scn.Scenario, **law_changes: Any) -> R.Result:
    plant, law = R.from_scenario(sc)
    if law_changes:
        from dataclasses import replace

        law = replace(law, **law_changes)
    return R.simulate(
        plant, law, sc.scenario.duration_s, theta0=sc.scenario.theta0_rad, theta_limit=sc.controller.theta_limit_rad
    )


# ---------------------------------------------------------------- figures
def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def fig_runs(path: Path, title: str, panels: list[Any]) -> str:
    """panels: [(ylabel, [(t, y, label, style), ...]), ...]"""
    plt = _plt()
    fig, ax = plt.subplots(len(panels), 1, figsize=(7.5, 2.4 * len(panels) + 0.6), sharex=True, dpi=100, squeeze=False)
    for a, (ylabel, lines) in zip(ax[:, 0], panels, strict=True):
        for t, y, label, style in lines:
            a.plot(t, y, label=label, **style)
        a.set_ylabel(ylabel)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="best")
    ax[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path.name


# a line of a figure: (t, y, label, matplotlib style)
Line = tuple[np.ndarray, np.ndarray, str, dict[str, Any]]
K = {"color": "k", "lw": 1.2}
REF = {"color": "tab:orange", "lw": 1.0, "ls": "--"}
GREY = {"color": "0.6", "lw": 1.0, "ls": ":"}


# ---------------------------------------------------------------- the claims
class Claim:
    id = ""
    title = ""
    paper = ""
    must_fail: tuple[Any, ...] = ()  # the broken controllers that must fail this claim

    def runs(self, quick: bool) -> list[RunSpec]:
        raise NotImplementedError

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        raise NotImplementedError

    def result(self, scenario: str) -> ClaimResult:
        return ClaimResult(self.id, self.title, self.paper, scenario)


SLOPE_PROFILE = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.3], [32.0, 0.3], [42.0, 0.0], [62.0, 0.0]]


class Slope(Claim):
    id = "1"
    title = "Fig. 4 and 5: the posture adapts to a slope and back"
    paper = "theta -> theta_f (25); tau -> 0 'apart from gear friction'; F_T - F_H small (Sec. 3)"
    must_fail = DEFECTS

    def runs(self, quick: bool) -> list[RunSpec]:
        return [
            RunSpec(
                "slope", {"scenario.name": "repro_slope", "scenario.duration_s": 62.0, "scenario.plate": SLOPE_PROFILE}
            )
        ]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        r = res["slope"]
        sc = scenario_of(r.spec)
        cr = self.result("repro_slope: level, 0.3 rad over 10 s, held 20 s, level over 10 s, held 20 s")
        ref = reference_of(sc)
        h = sc.rig.plate_blend_s / 2
        for t0, t1, label in ((12.0 + h, 32.0 - h, "slope 0.3 rad"), (42.0 + h, 62.0, "level again")):
            checks, info = settle_checks(r, sc, t0, t1, label)
            cr.checks += checks
        cr.checks.append(rms_check(r, ref, sc, "whole run"))
        cr.figure = fig_runs(
            out / "claim1_slope.png",
            "Claim 1: the slope (Fig. 5), rig against the reference",
            [
                (
                    "θ [rad]",
                    [
                        (r.t, r.theta, "rig θ", K),
                        (ref.t, ref.theta, "reference (1)-(5)", REF),
                        (r.t, r.a["plate_rad"], "plate", GREY),
                    ],
                ),
                (
                    "torque [N m]",
                    [
                        (r.t, r.a["tau_nm"], "τ", K),
                        (r.t, r.a["tau_theta_nm"], "τ_θ", {"color": "tab:blue", "lw": 0.8}),
                        (r.t, r.a["tau_force_nm"], "K_f τ_f", {"color": "tab:red", "lw": 0.8}),
                        (ref.t, ref.tau_force, "K_f τ_f reference", REF),
                    ],
                ),
                (
                    "force [N]",
                    [
                        (r.t, r.a["f_toe_n"], "F_T", {"color": "tab:green", "lw": 0.8}),
                        (r.t, r.a["f_heel_n"], "F_H", {"color": "tab:purple", "lw": 0.8}),
                        (ref.t, ref.f_toe - ref.f_heel, "F_T - F_H reference", REF),
                    ],
                ),
            ],
        )
        return cr


class Eq11(Claim):
    id = "2"
    title = "Eq. (11) as written: force-only control tumbles"
    paper = "(11) tau = -l K_I int(F_H - F_T): F_H - F_T -> 0 'while the body tumbles'; (18)-(20) fail"
    must_fail = ("flip_kf",)
    K_I = 5.0  # 1/s: tau decays at this rate under (10)-(11)

    def runs(self, quick: bool) -> list[RunSpec]:
        ell = 0.06
        base = {
            "scenario.name": "eq11",
            "scenario.duration_s": 3.0,
            "scenario.plate": [[0.0, 0.0]],
            "scenario.theta0_rad": 0.02,
            "scenario.expect": "fall",
            "controller.kp": 0.0,
            "controller.kd": 0.0,
            "controller.kf": -ell * self.K_I,
            "controller.gain_check": False,
        }
        return [RunSpec("eq11", base), RunSpec("none", {**base, "dut.defect": "zero_torque"}, under_test=False)]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        r, z = res["eq11"], res["none"]
        sc = scenario_of(r.spec)
        plant, law = R.from_scenario(sc)
        cr = self.result("eq11: level, theta_0 = 0.02 rad, K_p = K_d = 0, K_f = -l K_I (K_I = 5 1/s)")
        ref = reference_of(sc)
        b = bias_budget(sc, plant, law, 0.0)
        # (a) the controller meets its own objective. At release the foot still
        # carries the leaning body's moment; after one time constant 1/K_I of
        # (10)-(11), F_H - F_T stays at what the loadcells read as zero (it
        # cancels the gear friction, which tau = 0 does not).
        sel = (np.abs(r.theta) < 0.3) & (r.t >= 1.0 / self.K_I)
        worst = float(np.max(np.abs(r.a["f_heel_n"][sel] - r.a["f_toe_n"][sel]))) if sel.any() else None
        tol = b["e_bias_n"] + 0.05
        cr.checks.append(
            Check(
                "F_H - F_T driven to 0 after 1/K_I, while |theta| < 0.3 rad",
                f"<= {fmt(tol, 'N', 3)} (loadcell bias + 0.05 N)",
                fmt(worst, "N", 3),
                worst is not None and worst <= tol,
            )
        )
        lam = R.open_loop_rate(plant)
        g = growth_rate(r.t, r.theta)
        cr.checks.append(within("theta diverges at the open-loop rate sqrt(MLg/I)", g, lam, RATE_TOL * lam, "1/s"))
        tf_ref = ref.fell_at_s
        cr.checks.append(
            within(
                "fall time (|theta| = theta_limit) against the reference",
                r.fell_at,
                tf_ref if tf_ref is not None else math.inf,
                FALL_TOL * (tf_ref or 0),
                "s",
            )
        )
        ok = r.fell_at is not None and z.fell_at is not None and r.fell_at <= 1.05 * z.fell_at
        cr.checks.append(
            Check(
                "no better than no control: falls no later than tau = 0 (+5 %)",
                f"<= {fmt(None if z.fell_at is None else 1.05 * z.fell_at, 's')}",
                fmt(r.fell_at, "s"),
                ok,
            )
        )
        cr.notes.append(
            f"tau = 0 on the rig fell at {fmt(z.fell_at, 's')}, (11) at {fmt(r.fell_at, 's')}, the reference "
            f"(no friction) at {fmt(tf_ref, 's')}: the gear friction slows the uncontrolled fall a little, and (11) "
            "cancels it, since it drives the loads' difference, which the friction is part of, to zero."
        )
        cr.figure = fig_runs(
            out / "claim2_eq11.png",
            "Claim 2: eq. (11) falls as if uncontrolled",
            [
                (
                    "θ [rad]",
                    [
                        (r.t, r.theta, "(11) on the rig", K),
                        (z.t, z.theta, "τ ≡ 0 on the rig", {"color": "tab:blue", "lw": 1, "ls": "-."}),
                        (ref.t, ref.theta, "(11) reference", REF),
                    ],
                ),
                (
                    "F_H − F_T [N]",
                    [
                        (r.t, r.a["f_heel_n"] - r.a["f_toe_n"], "(11)", K),
                        (z.t, z.a["f_heel_n"] - z.a["f_toe_n"], "τ ≡ 0", {"color": "tab:blue", "lw": 1, "ls": "-."}),
                    ],
                ),
            ],
        )
        return cr


class PdOnly(Claim):
    id = "3"
    title = "PD only (K_f = 0): stands at theta_0 of (15), or falls"
    paper = "(14)-(15): theta -> theta_0 if K_p > MLg sqrt(a^2+b^2); not theta_f"
    must_fail = ("zero_torque",)

    def runs(self, quick: bool) -> list[RunSpec]:
        stiff = {
            "scenario.name": "pd_stiff",
            "scenario.duration_s": 16.0,
            "scenario.plate": [[0.0, 0.0], [1.0, 0.0], [3.0, 0.05]],
            "controller.kf": 0.0,
        }
        soft = {
            "scenario.name": "pd_soft",
            "scenario.duration_s": 20.0,
            "scenario.plate": [[0.0, 0.0]],
            "scenario.theta0_rad": 0.02,
            "controller.kf": 0.0,
            "controller.kp": 1.0,
            "controller.gain_check": False,
        }
        return [RunSpec("stiff", stiff), RunSpec("soft", soft)]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result("pd_stiff: K_p = 2.5, 0.05 rad slope; pd_soft: K_p = 1.0 < MLg, level, theta_0 = 0.02 rad")
        r = res["stiff"]
        sc = scenario_of(r.spec)
        plant, law = R.from_scenario(sc)
        th0 = R.theta0_pd(plant, law, 10.0)
        th0_exact = R.equilibrium(plant, law, 10.0)[0]
        ev = R.poles(plant, law, 10.0)
        t_need = 3.0 + SETTLE_CONSTANTS / -float(ev[0].real)
        c = sc.robot.motor.coulomb_nm
        band = abs(th0 - th0_exact) + c / (law.kp - plant.mlg_env(10.0)) + 1e-3
        cr.checks.append(stands(r))
        cr.checks.append(
            Check(
                "stiff: run covers 5 time constants after the slope",
                f">= {t_need:.1f} s",
                f"{sc.scenario.duration_s:.1f} s",
                sc.scenario.duration_s >= t_need,
            )
        )
        th_end = mean_in(r, "theta_rad", sc.scenario.duration_s - 0.5, sc.scenario.duration_s)
        cr.checks.append(within("stiff: theta -> theta_0 of (15)", th_end, th0, band, "rad"))
        th_f = plant.theta_f(10.0)
        away = th_end is not None and abs(th_end - th_f) > band
        cr.checks.append(
            Check(
                "stiff: not at theta_f",
                f"|theta - theta_f| > {band:.3g} rad (theta_f = {th_f:.3f})",
                fmt(None if th_end is None else abs(th_end - th_f), "rad"),
                away,
            )
        )
        s = res["soft"]
        sc2 = scenario_of(s.spec)
        p2, l2 = R.from_scenario(sc2)
        ev2 = R.poles(p2, l2, 0.0)
        lam = float(ev2[0].real)
        ref2 = reference_of(sc2)
        g = growth_rate(s.t, s.theta)
        cr.checks.append(within("soft: grows at the unstable pole of (14)", g, lam, RATE_TOL * abs(lam), "1/s"))
        cr.checks.append(
            within(
                "soft: fall time against the reference",
                s.fell_at,
                ref2.fell_at_s if ref2.fell_at_s else math.inf,
                FALL_TOL * (ref2.fell_at_s or 0),
                "s",
            )
        )
        ref = reference_of(sc)
        cr.figure = fig_runs(
            out / "claim3_pd.png",
            "Claim 3: PD only",
            [
                (
                    "θ [rad], K_p = 2.5",
                    [
                        (r.t, r.theta, "rig", K),
                        (ref.t, ref.theta, "reference", REF),
                        (r.t, np.full_like(r.t, th0), "θ_0 (15)", {"color": "tab:green", "lw": 1}),
                        (r.t, r.a["plate_rad"], "plate = θ_f", GREY),
                    ],
                ),
                ("θ [rad], K_p = 1.0", [(s.t, s.theta, "rig", K), (ref2.t, ref2.theta, "reference", REF)]),
            ],
        )
        return cr


class Map(Claim):
    id = "4"
    title = "The region of Theorem 1, as a map"
    paper = "(18)-(20) <=> (29): theta = theta_f is locally asymptotically stable"
    must_fail = DEFECTS
    AGREE = 0.98

    def grids(
        self, quick: bool
    ) -> tuple[list[tuple[str, int, int, dict[str, float]]], tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        n = 7 if quick else 20
        kp = np.linspace(0.6, 8.0, n)
        kd = np.linspace(0.1, 3.0, n)
        # K_f = 0 exactly is PD control, outside Theorem 1 (an integrator pole at 0): the grids miss it
        kf = np.linspace(-0.25, 2.0, n)
        kf_b = np.linspace(-0.25, 1.5, n)
        assert np.abs(kf).min() > 1e-3 and np.abs(kf_b).min() > 1e-3
        a = [
            ("kp_kf", i, j, {"controller.kp": float(x), "controller.kd": 1.5, "controller.kf": float(y)})
            for i, x in enumerate(kp)
            for j, y in enumerate(kf)
        ]
        b = [
            ("kd_kf", i, j, {"controller.kp": 2.5, "controller.kd": float(x), "controller.kf": float(y)})
            for i, x in enumerate(kd)
            for j, y in enumerate(kf_b)
        ]
        return a + b, (kp, kf, kd, kf_b)

    def duration(self, quick: bool) -> float:
        return 10.0 if quick else 15.0

    BEYOND_20 = {"controller.kp": 5.53, "controller.kd": 1.5, "controller.kf": 1.25}  # (20) fails: pole +0.26 1/s

    def runs(self, quick: bool) -> list[RunSpec]:
        pts, _ = self.grids(quick)
        side = {
            **self.BEYOND_20,
            "scenario.name": "map_side",
            "scenario.duration_s": 15.0,
            "scenario.plate": [[0.0, 0.0]],
            "scenario.theta0_rad": 0.05,
            "controller.gain_check": False,
        }
        out = [
            RunSpec("side_default", side, under_test=False),
            RunSpec(
                "side_ideal",
                {
                    **side,
                    "controller.rate_cutoff_hz": 400.0,
                    "robot.motor.coulomb_nm": 0.0,
                    "robot.motor.viscous_nms": 0.0,
                },
                under_test=False,
            ),
        ]
        for g, i, j, ov in pts:
            out.append(
                RunSpec(
                    f"{g}_{i}_{j}",
                    {
                        **ov,
                        "scenario.name": f"map_{g}",
                        "scenario.duration_s": self.duration(quick),
                        "scenario.plate": [[0.0, 0.0]],
                        "scenario.theta0_rad": 0.05,
                        "controller.gain_check": False,
                        # Theorem 1's plant has no gear friction; the rig's Coulomb
                        # friction damps oscillations just beyond (20) (see the notes)
                        "robot.motor.coulomb_nm": 0.0,
                        "robot.motor.viscous_nms": 0.0,
                        # nor a filter on the rate: 400 Hz approaches (12)'s ideal derivative
                        # (the default 30 Hz moves the boundary (20); see the notes)
                        "controller.rate_cutoff_hz": 400.0,
                    },
                )
            )
        return out

    @staticmethod
    def outcome(r: RunOut, floor: float, rest: float) -> tuple[bool, float | None, str]:
        """(stable, measured rate, why): envelope of |theta - rest| in 0.5 s
        windows (rest: theta_f shifted by the loadcells' bias); its log-slope
        over the second half of the run is the measured rate."""
        if r.fell_at is not None:
            g = growth_rate(r.t, r.theta, 0.06, 0.6)
            return False, g, "fell" if r.summary["fell"] else "fault"
        t = r.t
        th = np.abs(r.theta - rest)
        edges = np.arange(0.0, t[-1] + 1e-9, 0.5)
        idx = np.searchsorted(t, edges)  # [edges[i], edges[i+1]) is th[idx[i]:idx[i+1]]
        env = np.array([th[a:b].max() for a, b in pairwise(idx) if b > a])
        tc = edges[: len(env)] + 0.25
        half = tc >= tc[-1] / 2
        rate = float(np.polyfit(tc[half], np.log(np.maximum(env[half], 1e-6)), 1)[0])
        # growing: the envelope rises over the second half and stands above the
        # floor that sensor noise and quantisation leave (a mode can grow from
        # a small amplitude, so its size alone does not decide)
        growing = rate > GROWTH_MIN and env[-1] > floor
        return (not growing), rate, "envelope"

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        pts, (kp, kf, kd, kf_b) = self.grids(quick)
        cr = self.result(
            f"map_*: level, theta_0 = 0.05 rad, {self.duration(quick):g} s per point, {len(pts) // 2} points per grid"
        )
        sc0 = scenario_of(RunSpec("x", {}))
        plant, _ = R.from_scenario(sc0)
        rows: list[dict[str, Any]] = []
        for g, i, j, _ov in pts:
            r = res[f"{g}_{i}_{j}"]
            sc = scenario_of(r.spec)
            p, law = R.from_scenario(sc)
            ev = R.poles(p, law, 0.0)
            pred = float(ev[0].real)
            # the rest point the loadcells' bias leaves (computed with the stabilising sign of K_f)
            from dataclasses import replace as _replace

            shift = bias_budget(sc, p, _replace(law, kf=abs(law.kf)), 0.0)["theta_shift_rad"]
            st, rate, why = self.outcome(r, 0.002, p.theta_f(0.0) + shift)
            k = p.mlg_env(0.0)
            ell, I = p.span / 2, p.I
            c18 = law.kp > k
            c19 = ell / I * law.kd > law.kf > 0
            c20 = (law.kd * ell - law.kf * I) * law.kp > law.kd * ell * k
            theory = c18 and c19 and c20
            rows.append(
                {
                    "grid": g,
                    "kp": law.kp,
                    "kd": law.kd,
                    "kf": law.kf,
                    "c18": c18,
                    "c19": c19,
                    "c20": c20,
                    "theory_stable": theory,
                    "pole_re": pred,
                    "stable": st,
                    "rate": rate,
                    "how": why,
                    "max_tau": float(np.max(np.abs(r.a["tau_nm"]))),
                    "min_force": float(min(r.a["f_toe_n"].min(), r.a["f_heel_n"].min())),
                    "hurwitz_agrees": theory == (pred < 0),
                    "T": self.duration(quick),
                }
            )
        agree = [x for x in rows if x["stable"] == x["theory_stable"]]
        frac = len(agree) / len(rows)
        cr.checks.append(
            Check(
                "(18)-(20) and (29) name the same region (numerical poles)",
                "all points",
                f"{sum(x['hurwitz_agrees'] for x in rows)}/{len(rows)}",
                all(x["hurwitz_agrees"] for x in rows),
            )
        )
        cr.checks.append(
            Check(
                "simulated outcome agrees with Theorem 1",
                f">= {self.AGREE:.0%} of points",
                f"{frac:.1%} ({len(agree)}/{len(rows)})",
                frac >= self.AGREE,
            )
        )
        n_st = sum(x["theory_stable"] for x in rows)
        cr.checks.append(
            Check(
                "the grids span both sides of (18), (19) and (20)",
                "each condition true and false somewhere",
                f"stable by theory at {n_st}/{len(rows)} points",
                all(any(x[c] for x in rows) and not all(x[c] for x in rows) for c in ("c18", "c19", "c20")),
            )
        )
        for x in rows:
            if x["stable"] != x["theory_stable"]:
                cr.notes.append(_explain(x, plant))
        sd, si = res["side_default"], res["side_ideal"]
        cr.notes.append(
            "The map runs Theorem 1's plant and law: no gear friction and a 400 Hz filter on the rate. Beyond (20) "
            f"at K_p = 5.53, K_d = 1.5, K_f = 1.25 (pole +0.26 1/s) that rig {'falls at %.1f s' % si.fell_at if si.fell_at else 'stands'}; "
            f"the default rig (30 Hz rate filter, gear friction) {'falls at %.1f s' % sd.fell_at if sd.fell_at else 'stands'}, "
            f"its |theta| at the end {abs(sd.theta[-1]):.3f} rad: the filter and the friction move the boundary of (20) outward."
        )
        self.map_rows = rows
        cr.figure = self._figure(out / "claim4_map.png", rows, plant)
        import csv

        with open(out / "claim4_map.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        return cr

    def _figure(self, path: Path, rows: list[dict[str, Any]], plant: R.Plant) -> str:
        plt = _plt()
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.6), dpi=100)
        k = plant.mlg_env(0.0)
        ell, I = plant.span / 2, plant.I
        for a, g, xk, xl in (
            (ax[0], "kp_kf", "kp", "K_p [N m/rad] (K_d = 1.5)"),
            (ax[1], "kd_kf", "kd", "K_d [N m s/rad] (K_p = 2.5)"),
        ):
            rs = [x for x in rows if x["grid"] == g]
            xs = np.array([x[xk] for x in rs])
            ys = np.array([x["kf"] for x in rs])
            xx = np.linspace(xs.min(), xs.max(), 300)
            if g == "kp_kf":
                a.axvline(k, color="tab:blue", lw=1, label="(18) K_p = MLg")
                a.plot(xx, ell * 1.5 / I * (1 - k / xx), color="tab:red", lw=1, label="(20)")
                a.axhline(ell * 1.5 / I, color="tab:green", lw=1, ls="--", label="(19) K_f = l K_d / I")
            else:
                a.plot(xx, xx * ell * (2.5 - k) / (I * 2.5), color="tab:red", lw=1, label="(20)")
                a.plot(xx, ell * xx / I, color="tab:green", lw=1, ls="--", label="(19) K_f = l K_d / I")
            a.axhline(0.0, color="k", lw=0.8, label="(19) K_f = 0")
            st = np.array([x["stable"] for x in rs])
            th = np.array([x["theory_stable"] for x in rs])
            a.scatter(xs[st], ys[st], marker="o", s=14, facecolors="none", edgecolors="tab:green", label="stands (rig)")
            a.scatter(xs[~st], ys[~st], marker="x", s=14, color="tab:red", label="falls / grows (rig)")
            bad = st != th
            if bad.any():
                a.scatter(xs[bad], ys[bad], marker="s", s=50, facecolors="none", edgecolors="k", label="disagrees")
            a.set_xlabel(xl)
            a.set_ylabel("K_f [m/s]")
            a.set_ylim(ys.min() - 0.05, ys.max() + 0.05)
            a.grid(alpha=0.3)
            a.legend(fontsize=6, loc="upper right")
        fig.suptitle("Claim 4: Theorem 1's region (lines) and the rig's outcomes (marks)", fontsize=10)
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
        return path.name


def _explain(x: dict[str, Any], plant: R.Plant) -> str:
    lift = x["min_force"] < 0.25
    sat = x["max_tau"] >= 2.99
    why = []
    if sat:
        why.append("the torque limit was reached")
    if lift:
        why.append(f"a foot load fell to {x['min_force']:.2f} N (the foot lifts)")
    if abs(x["pole_re"]) < 0.05:
        why.append(
            f"near the boundary: over the run's {x['T']:g} s the slowest pole ({x['pole_re']:+.3f} 1/s) changes "
            f"the envelope by a factor {math.exp(abs(x['pole_re']) * x['T']):.2f} only, below the "
            f"{GROWTH_MIN:g} 1/s the classification resolves above sensor noise"
        )
    if not why:
        why.append("unexplained")
    return (
        f"{x['grid']} K_p={x['kp']:.3g} K_d={x['kd']:.3g} K_f={x['kf']:.3g}: theory "
        f"{'stable' if x['theory_stable'] else 'unstable'}, rig {'stands' if x['stable'] else 'falls/grows'} "
        f"(measured rate {fmt(x['rate'], '1/s', 3)}, pole {x['pole_re']:+.3f} 1/s): " + "; ".join(why)
    )


class Theorem2(Claim):
    id = "5"
    title = "Theorem 2: an asymmetric foot on a slope under F_y"
    paper = "(30)-(31): theta -> theta_f; without them F_H = F_T is not tau = 0, a bias by (4)-(6)"
    must_fail = DEFECTS

    def runs(self, quick: bool) -> list[RunSpec]:
        base = {
            "scenario.name": "theorem2",
            "scenario.duration_s": 34.0,
            "scenario.plate": [[0.0, 0.0], [2.0, 0.0], [12.0, 0.15], [34.0, 0.15]],
            "robot.toe_m": 0.08,
            "robot.heel_m": 0.04,
            "robot.foot_com_m": 0.01,
            "environment.fy_n": 1.0,
            "environment.ramp_s": 8.0,
        }
        return [
            RunSpec("comp", {**base, "controller.compensate_asymmetry": True}),
            RunSpec("nocomp", {**base, "controller.compensate_asymmetry": False}),
        ]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result("theorem2: toe 0.08 m, heel 0.04 m, l_G 0.01 m, 0.15 rad slope, F_y = +1.0 N (up)")
        r = res["comp"]
        sc = scenario_of(r.spec)
        h = sc.rig.plate_blend_s / 2
        ref = reference_of(sc)
        checks, _ = settle_checks(r, sc, 12.0 + h, 34.0, "with (30)-(31)")
        cr.checks += checks
        n = res["nocomp"]
        scn_ = scenario_of(n.spec)
        plant, law = R.from_scenario(scn_)
        eq = R.equilibrium(plant, law, 30.0)[0]  # where (16) rests on this foot: the bias of (4)-(6)
        th_f = plant.theta_f(30.0)
        b = bias_budget(scn_, plant, law, 30.0)
        ev = R.poles(plant, law, 30.0)
        ref_n = reference_of(scn_)
        a0 = float(np.max(np.abs(n.theta[window(n, 13.0, 14.0)] - eq))) if n.fell_at is None else 1.0
        band = a0 * math.exp(float(ev[0].real) * 20.0) + b["theta_bias_rad"] + 1e-3
        th_end = mean_in(n, "theta_rad", 33.5, 34.0)
        cr.checks.append(stands(n))
        cr.checks.append(
            within(
                "without (30)-(31): theta settles at the bias of (4)-(6)",
                th_end,
                eq,
                band,
                "rad",
                f"theta_f {th_f:+.4f} + bias {eq - th_f:+.4f} = ",
            )
        )
        cr.checks.append(
            Check(
                "without (30)-(31): the bias is real",
                f"|bias| > {band:.3g} rad",
                fmt(abs(eq - th_f), "rad"),
                abs(eq - th_f) > band,
            )
        )
        cr.figure = fig_runs(
            out / "claim5_theorem2.png",
            "Claim 5: Theorem 2",
            [
                (
                    "θ [rad]",
                    [
                        (r.t, r.theta, "rig, (30)-(31)", K),
                        (ref.t, ref.theta, "reference, (30)-(31)", REF),
                        (n.t, n.theta, "rig, (16)", {"color": "tab:blue", "lw": 1}),
                        (ref_n.t, ref_n.theta, "reference, (16)", {"color": "tab:cyan", "lw": 1, "ls": "--"}),
                        (r.t, r.a["plate_rad"], "plate", GREY),
                    ],
                ),
            ],
        )
        return cr


class Independence(Claim):
    id = "6"
    title = "theta_f depends on neither theta_d nor the initial posture"
    paper = "(25): the rest point is theta_f for any theta_d (and Discussion: any spring rest angle)"
    must_fail = DEFECTS

    def values(self, quick: bool) -> tuple[list[float], list[float]]:
        return ([-0.2, 0.2] if quick else [-0.2, -0.1, 0.0, 0.1, 0.2]), (
            [-0.15, 0.15] if quick else [-0.15, -0.05, 0.05, 0.15]
        )

    def runs(self, quick: bool) -> list[RunSpec]:
        tds, t0s = self.values(quick)
        base = {"scenario.name": "independence", "scenario.duration_s": 30.0, "scenario.plate": [[0.0, 0.0]]}
        out = [RunSpec(f"td_{v:+.2f}", {**base, "controller.theta_d_rad": v, "scenario.theta0_rad": v}) for v in tds]
        out += [RunSpec(f"t0_{v:+.2f}", {**base, "scenario.theta0_rad": v}) for v in t0s]
        return out

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        tds, t0s = self.values(quick)
        cr = self.result("independence: level, theta_d (started at theta_d) and theta_0 swept, 30 s each")
        lines: list[Line] = []
        for key in [f"td_{v:+.2f}" for v in tds] + [f"t0_{v:+.2f}" for v in t0s]:
            r = res[key]
            sc = scenario_of(r.spec)
            checks, _ = settle_checks(r, sc, 0.0, 30.0, key, tail=False, loads=False)
            cr.checks += checks
            lines.append((r.t, r.theta, key, {"lw": 1}))
        cr.figure = fig_runs(
            out / "claim6_independence.png",
            "Claim 6: the rest point is θ_f = 0 whatever θ_d and θ(0)",
            [("θ [rad]", lines)],
        )
        return cr


class Flow(Claim):
    id = "7"
    title = "The flow field: constant F_x, F_y, both; slow and fast ramps"
    paper = "(9): the body leans along the resultant force; a slow change is tracked (Sec. 2, stationary posture)"
    must_fail = DEFECTS

    def runs(self, quick: bool) -> list[RunSpec]:
        mg = 0.62 * 9.81
        base = {"scenario.duration_s": 40.0, "scenario.plate": [[0.0, 0.0]], "environment.ramp_s": 10.0}
        return [
            RunSpec("fx", {**base, "scenario.name": "flow_fx", "environment.fx_n": 0.3 * mg}),
            RunSpec(
                "fy", {**base, "scenario.name": "flow_fy", "environment.fy_n": 0.3 * mg, "environment.fx_n": 0.1 * mg}
            ),
            RunSpec(
                "both",
                {**base, "scenario.name": "flow_both", "environment.fx_n": -0.25 * mg, "environment.fy_n": 0.2 * mg},
            ),
            RunSpec(
                "slow",
                {
                    **base,
                    "scenario.name": "flow_slow",
                    "environment.ramp_s": 30.0,
                    "environment.fx_n": 0.3 * mg,
                    "scenario.duration_s": 30.0,
                },
            ),
            RunSpec(
                "fast",
                {
                    **base,
                    "scenario.name": "flow_fast",
                    "environment.ramp_s": 0.5,
                    "environment.fx_n": 0.3 * mg,
                    "scenario.duration_s": 10.0,
                },
            ),
        ]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result(
            "flow_*: level; F_x = 0.3 Mg; F_x = 0.1 Mg with F_y = 0.3 Mg; F_x = -0.25 Mg with "
            "F_y = 0.2 Mg (built up over 10 s, held 30 s); 0.3 Mg over 30 s; over 0.5 s"
        )
        lines: list[Line] = []
        for key in ("fx", "fy", "both"):
            r = res[key]
            sc = scenario_of(r.spec)
            checks, _ = settle_checks(r, sc, 10.0, 40.0, key)
            cr.checks += checks
            lines.append((r.t, r.theta, f"{key} (θ_f {R.from_scenario(sc)[0].theta_f():+.3f})", {"lw": 1}))
        s = res["slow"]
        sc = scenario_of(s.spec)
        ref = reference_of(sc)
        cr.checks.append(stands(s))
        cr.checks.append(rms_check(s, ref, sc, "slow ramp (30 s), tracked like the reference"))
        plant, _ = R.from_scenario(sc)
        thf = np.array([plant.theta_f(t) for t in s.t])
        lag = float(np.max(np.abs(s.theta - thf)))
        f = res["fast"]
        scf = scenario_of(f.spec)
        pf, _ = R.from_scenario(scf)
        ref_f = reference_of(scf)
        thf_f = np.array([pf.theta_f(t) for t in f.t])
        lag_f = float(np.max(np.abs(f.theta - thf_f)))
        foot = float(min(f.a["f_toe_n"].min(), f.a["f_heel_n"].min()))
        cr.notes.append(
            f"slow ramp: largest |theta - theta_f(t)| {lag:.4f} rad; fast ramp (0.5 s): {lag_f:.4f} rad, "
            f"{'fell at %.2f s' % f.fell_at if f.fell_at is not None else 'stood'}, "
            f"least foot load {foot:.2f} N (the reference's foot {'lifts at %.2f s' % ref_f.lift_at_s if ref_f.lift_at_s else 'stays loaded'})"
        )
        ref_lag = float(np.max(np.abs(ref.theta - np.array([plant.theta_f(t) for t in ref.t]))))
        band = rms_check(s, ref, sc, "").expected
        cr.checks.append(
            within(
                "slow ramp: the largest lag behind theta_f(t) as the reference's",
                lag,
                ref_lag,
                float(band.split()[1]),
                "rad",
            )
        )
        lifted = f.fell_at is not None or foot < sc.controller.contact_min_n
        ref_lifted = ref_f.lift_at_s is not None or ref_f.fell_at_s is not None
        cr.checks.append(
            Check(
                "fast ramp (0.5 s): not tracked, as the reference predicts",
                "the foot lifts or the body falls" if ref_lifted else "tracked",
                f"{'lifted/fell' if lifted else 'tracked'}; lag {lag_f:.3f} rad",
                lifted == ref_lifted and lifted,
            )
        )
        lines.append((s.t, s.theta, "slow ramp", {"lw": 1, "color": "0.3"}))
        lines.append((s.t, thf, "θ_f(t), slow ramp", GREY))
        lines.append((f.t, f.theta, "fast ramp", {"lw": 1, "color": "tab:red"}))
        cr.figure = fig_runs(out / "claim7_flow.png", "Claim 7: the flow field", [("θ [rad]", lines)])
        return cr


class Impulse(Claim):
    id = "8"
    title = "The largest push the robot recovers from"
    paper = "Sec. 2: (18) bounds the tolerable impulsive force; beyond, the linearisation (and the foot) fail"
    must_fail = DEFECTS
    T_PUSH = 3.0

    def grid(self, quick: bool) -> tuple[np.ndarray, list[float]]:
        amps = np.arange(1.0, 8.01, 1.0) if quick else np.arange(0.5, 8.01, 0.5)
        durs = [0.1, 1.0] if quick else [0.05, 0.2, 0.5, 1.0]
        return amps, durs

    def runs(self, quick: bool) -> list[RunSpec]:
        amps, durs = self.grid(quick)
        return [
            RunSpec(
                f"push_{d:g}_{a:g}",
                {
                    "scenario.name": "impulse",
                    "scenario.duration_s": 10.0,
                    "scenario.plate": [[0.0, 0.0]],
                    "environment.pushes": [{"t_s": self.T_PUSH, "duration_s": float(d), "fx_n": float(a), "fy_n": 0.0}],
                },
            )
            for d in durs
            for a in amps
        ]

    @staticmethod
    def recovered_rig(r: RunOut, contact_min: float) -> bool:
        a = r.a
        down = (
            (a["toe_contact"] > 0).all()
            and (a["heel_contact"] > 0).all()
            and min(a["f_toe_n"][1:].min(), a["f_heel_n"][1:].min()) >= contact_min
        )
        return bool(r.fell_at is None and down)

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        amps, durs = self.grid(quick)
        cr = self.result(
            f"impulse: level, a push of F_x toward the toe at {self.T_PUSH:g} s, "
            f"{len(amps)} amplitudes x {len(durs)} durations"
        )
        sc = scenario_of(RunSpec("x", {}))
        plant, law = R.from_scenario(sc)
        k0 = plant.M * plant.L * plant.g
        est_18 = plant.M * plant.g * math.sqrt(max((law.kp / k0) ** 2 - 1.0, 0.0))  # (18) with alpha = F_x / (M g)
        tip = plant.span / 2 * (plant.M + plant.m) * plant.g / plant.L  # static: F_x L = l (M + m) g
        step = float(amps[1] - amps[0])
        table = []
        for d in durs:
            rig_ok, ref_ok = [], []
            for a in amps:
                r = res[f"push_{d:g}_{a:g}"]
                rs = scenario_of(r.spec)
                rig_ok.append(self.recovered_rig(r, rs.controller.contact_min_n))
                p, lw = R.from_scenario(rs)
                ref = R.simulate(p, lw, rs.scenario.duration_s, theta_limit=rs.controller.theta_limit_rad)
                ref_ok.append(
                    ref.fell_at_s is None
                    and ref.lift_at_s is None
                    and float(min(ref.f_toe.min(), ref.f_heel.min())) >= rs.controller.contact_min_n
                )
            big_rig = max([a for a, ok in zip(amps, rig_ok, strict=True) if ok], default=0.0)
            big_ref = max([a for a, ok in zip(amps, ref_ok, strict=True) if ok], default=0.0)
            table.append((d, big_rig, big_ref))
            if big_ref > 0:  # the recovery itself, from the largest push the reference survives
                r = res[f"push_{d:g}_{big_ref:g}"]
                rs = scenario_of(r.spec)
                cr.checks.append(rms_check(r, reference_of(rs), rs, f"{d:g} s, {big_ref:g} N push: the recovery"))
            cr.checks.append(
                within(
                    f"{d:g} s push: the largest recovered from (the foot stays down, no fall)",
                    float(big_rig),
                    float(big_ref),
                    step + 1e-9,
                    "N",
                    "reference ",
                )
            )
        long_rig = table[-1][1]
        binds = "the foot" if tip < est_18 else "(18)"
        cr.checks.append(
            Check(
                "a long push is bounded by the foot tipping, not by (18)",
                f"<= static tip limit {tip:.2f} N + one step (estimate from (18): {est_18:.2f} N)",
                f"{long_rig:g} N",
                long_rig <= tip + step and binds == "the foot",
            )
        )
        cr.notes.append(
            f"(18) with alpha = F_x/(M g) admits |F_x| < M g sqrt((K_p/(M L g))^2 - 1) = {est_18:.2f} N; the foot "
            f"tips when the ankle torque exceeds l (M + m) g = {plant.span / 2 * (plant.M + plant.m) * plant.g:.3f} N m, "
            f"that is F_x > {tip:.2f} N held. The foot binds first: "
            + "; ".join(f"{d:g} s: rig {br:g} N, reference {bf:g} N" for d, br, bf in table)
            + ". A short push is an impulse: the body has time to move only a little, so more force is tolerated."
        )
        plt = _plt()
        fig, ax = plt.subplots(figsize=(7, 4), dpi=100)
        ax.plot([d for d, _, _ in table], [b for _, b, _ in table], "ko-", label="rig: largest recovered")
        ax.plot([d for d, _, _ in table], [b for _, _, b in table], "s--", color="tab:orange", label="reference model")
        ax.axhline(tip, color="tab:red", lw=1, label=f"foot tips (static) {tip:.2f} N")
        ax.axhline(est_18, color="tab:blue", lw=1, label=f"(18) estimate {est_18:.2f} N")
        ax.set_xscale("log")
        ax.set_xlabel("push duration [s]")
        ax.set_ylabel("push F_x [N]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("Claim 8: the largest push recovered from", fontsize=10)
        fig.tight_layout()
        fig.savefig(out / "claim8_impulse.png")
        plt.close(fig)
        cr.figure = "claim8_impulse.png"
        return cr


class ForceOnly(Claim):
    id = "9"
    title = "Force feedback only, on a passive ankle (32)-(36)"
    paper = "Discussion: a spring and damper replace the PD term; theta_f does not depend on the spring's rest angle"
    must_fail = DEFECTS
    KF = 0.03

    def rests(self, quick: bool) -> list[float]:
        return [-0.15, 0.15] if quick else [-0.15, 0.0, 0.15]

    def runs(self, quick: bool) -> list[RunSpec]:
        base = {
            "scenario.name": "force_only_passive",
            "scenario.duration_s": 32.0,
            "scenario.plate": [[0.0, 0.0], [2.0, 0.0], [10.0, 0.2], [32.0, 0.2]],
            "controller.mode": "force_only",
            "controller.kp": 0.0,
            "controller.kd": 0.0,
            "controller.kf": self.KF,
            "robot.encoder.fitted": False,
        }
        # released upright: the spring's pull K |rest| stays within what the foot supports
        out = [
            RunSpec(f"spring_{r:+.2f}", {**base, "robot.passive.kind": "spring", "robot.passive.rest_rad": r})
            for r in self.rests(quick)
        ]
        out.append(
            RunSpec(
                "muscles_+0.10",
                {
                    **base,
                    "robot.passive.kind": "muscles",
                    "robot.passive.rest_rad": 0.1,
                    "robot.motor.coulomb_nm": 0.0,
                    "robot.motor.viscous_nms": 0.0,
                },
            )
        )
        return out

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result(
            f"force_only_passive: no encoder, K_f = {self.KF:g}, 0.2 rad slope; a spring of 2.5 N m/rad "
            "and 1.5 N m s/rad at rest angles "
            + ", ".join(f"{r:+.1f}" for r in self.rests(quick))
            + " rad; the bilinear muscle pair (35) of the same stiffness at +0.1 rad (no gear, so no gear friction)"
        )
        lines: list[Line] = []
        h = 0.25
        for key in [f"spring_{r:+.2f}" for r in self.rests(quick)] + ["muscles_+0.10"]:
            r = res[key]
            sc = scenario_of(r.spec)
            # the torque across the ankle is what must vanish: the command plus the passive part
            a = dict(r.a)
            a["tau_nm"] = a["tau_ankle_nm"]
            r2 = RunOut(r.key, r.spec, r.summary, a)
            checks, _ = settle_checks(r2, sc, 10.0 + h, 32.0, key, tail=False)
            cr.checks += checks
            lines.append((r.t, r.theta, key, {"lw": 1}))
            # the command is the force feedback alone: no PD part, whatever the angle (no encoder is fitted)
            pd = float(np.max(np.abs(a["tau_theta_nm"])))
            cr.checks.append(
                Check(
                    f"{key}: the command has no PD part (tau_theta = 0)",
                    "0 N m throughout",
                    f"{pd:.3g} N m",
                    pd == 0.0 and sc.robot.encoder.fitted is False,
                )
            )
        lines.append((r.t, r.a["plate_rad"], "plate = θ_f", GREY))
        cr.figure = fig_runs(
            out / "claim9_force_only.png",
            "Claim 9: force feedback only; the passive ankle's rest angle does not matter",
            [("θ [rad]", lines)],
        )
        return cr


class Robustness(Claim):
    id = "10"
    title = "Robustness beyond the paper: the bench's imperfections, measured against their predicted biases"
    paper = "not in the paper: (4)-(5) put the ankle on the sole, (30) uses m g; the robot's parameters are exact"
    must_fail = DEFECTS
    SLOPE = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.3], [34.0, 0.3]]
    ASYM = {"robot.toe_m": 0.08, "robot.heel_m": 0.04, "robot.foot_com_m": 0.01}

    SLOPE_ASYM = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.15], [34.0, 0.15]]  # the short heel tips on 0.3 rad

    def rows(self, quick: bool) -> list[tuple[str, dict[str, Any], str, bool]]:
        """(key, overrides, what, predicted): predicted rows carry the model's rest point as a criterion;
        the others (noise, play, delay, friction) are outside the model: they must stand within the
        scenario tolerance, and their bias is measured and reported."""
        mg = 0.62
        asym = {**self.ASYM, "scenario.plate": self.SLOPE_ASYM}
        r: list[tuple[str, dict[str, Any], str, bool]] = [
            ("nominal", {}, "the default rig", True),
            ("ankle 2 cm", {"robot.ankle_height_m": 0.02}, "the ankle 2 cm above the sole", True),
            ("ankle 5 cm", {"robot.ankle_height_m": 0.05}, "the ankle 5 cm above the sole", True),
            (
                "ankle 5 cm, compensated",
                {"robot.ankle_height_m": 0.05, "controller.compensate_ankle": True},
                "the same, with the library's option for the moments along the sole",
                True,
            ),
            ("body mass +20 %", {"controller.model.body_mass_kg": 1.2 * mg}, "the controller's M 20 % high", True),
            ("body mass -20 %", {"controller.model.body_mass_kg": 0.8 * mg}, "the controller's M 20 % low", True),
            ("L +10 %", {"controller.model.body_com_m": 1.1 * 0.275}, "the controller's L 10 % long", True),
            ("L -10 %", {"controller.model.body_com_m": 0.9 * 0.275}, "the controller's L 10 % short", True),
            (
                "toe cells +10 %",
                {"robot.loadcell.gain_error": [0.1, -0.003, 0.1, -0.005]},
                "loadcells 1, 3 read 10 % high",
                True,
            ),
            (
                "heel cells -10 %",
                {"robot.loadcell.gain_error": [0.004, -0.1, 0.002, -0.1]},
                "loadcells 2, 4 read 10 % low",
                True,
            ),
            (
                "asym foot, m g",
                asym,
                "asymmetric foot on a 0.15 rad slope: (30) uses m g, the slope gives m g cos phi",
                True,
            ),
            (
                "asym, foot mass +20 %",
                {**asym, "controller.model.foot_mass_kg": 1.2 * 0.49},
                "asymmetric foot, the controller's m 20 % high",
                True,
            ),
            (
                "asym, m g cos, compensated",
                {**asym, "controller.compensate_slope": True},
                "asymmetric foot on the slope, with the library's option m g cos(theta)",
                True,
            ),
            ("encoder noise", {"robot.encoder.noise_rad": 3e-4}, "0.3 mrad of white noise on the angle", False),
            ("backlash", {"robot.encoder.backlash_rad": 0.01}, "10 mrad of play between encoder and ankle", False),
            ("delay 2 ms", {"rig.sensor_delay_s": 0.002}, "samples reach the controller 2 ms late", False),
            ("delay 5 ms", {"rig.sensor_delay_s": 0.005}, "samples reach the controller 5 ms late", False),
            (
                "gear friction x5",
                {"robot.motor.coulomb_nm": 0.05, "robot.motor.viscous_nms": 0.02},
                "Coulomb 0.05 N m, viscous 0.02 N m s",
                False,
            ),
        ]
        if quick:
            keep = (
                "nominal",
                "ankle 5 cm",
                "ankle 5 cm, compensated",
                "body mass +20 %",
                "toe cells +10 %",
                "backlash",
                "delay 5 ms",
                "gear friction x5",
                "asym foot, m g",
                "asym, foot mass +20 %",
                "asym, m g cos, compensated",
            )
            r = [x for x in r if x[0] in keep]
        return r

    def runs(self, quick: bool) -> list[RunSpec]:
        base = {"scenario.name": "robustness", "scenario.duration_s": 34.0, "scenario.plate": self.SLOPE}
        return [RunSpec(key.replace(" ", "_"), {**base, **ov}) for key, ov, _, _ in self.rows(quick)]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result(
            "robustness: the 0.3 rad slope (0.15 rad for the asymmetric foot), lifted over 10 s, "
            "held 22 s, one imperfection at a time"
        )
        h = 0.25
        t0, t1 = 12.0 + h, 34.0
        table, lines = [], []
        for key, _ov, what, predicted in self.rows(quick):
            r = res[key.replace(" ", "_")]
            sc = scenario_of(r.spec)
            plant, law = R.from_scenario(sc)
            tm = 0.5 * (t0 + t1)
            th_f = plant.theta_f(tm)
            b = bias_budget(sc, plant, law, tm)
            pred = float(R.equilibrium(plant, law, tm)[0]) + b["theta_shift_rad"]  # the model's rest point + loadcells
            ev = R.poles(plant, law, tm)
            start = window(r, t0, t0 + 1.0)
            a0 = float(np.max(np.abs(r.theta[start] - pred))) if start.any() else 1.0
            resid = a0 * math.exp(float(ev[0].real) * (t1 - 0.5 - t0))
            band = (
                resid
                + stiction_band(b, law, plant, t1 - t0)
                + b["encoder_rad"]
                + sc.robot.encoder.backlash_rad / 2
                + 1e-3
            )
            cr.checks.append(stands(r))
            th_end = mean_in(r, "theta_rad", t1 - 0.5, t1)
            if predicted:
                cr.checks.append(within(f"{key}: theta rests where the model predicts", th_end, pred, band, "rad"))
            else:
                cr.checks.append(
                    within(
                        f"{key}: theta within the scenario tolerance of theta_f",
                        th_end,
                        th_f,
                        sc.scenario.tolerance_rad,
                        "rad",
                    )
                )
            table.append(
                (
                    key,
                    what,
                    pred - th_f if predicted else None,
                    b["theta_shift_rad"],
                    None if th_end is None else th_end - th_f,
                )
            )
            lines.append((r.t, r.theta, key, {"lw": 0.8}))
        cr.notes.append(
            "| imperfection | what | predicted bias from theta_f | of which the loadcells' | measured bias |"
        )
        cr.notes.append("|---|---|---|---|---|")
        for key, what, pb, sh, mb in table:
            cr.notes.append(
                f"| {key} | {what} | {'outside the model' if pb is None else f'{pb * 1e3:+.1f} mrad'} | "
                f"{sh * 1e3:+.1f} mrad | {'-' if mb is None else f'{mb * 1e3:+.1f} mrad'} |"
            )
        cr.notes.append("")
        cr.notes.append(
            "The predicted rest point is the reference model's, with the imperfection in it (the ankle's "
            "height in (4)-(5), which moves the moments of the body's push and of the foot's weight along the "
            "sole, the controller's own robot in (30), the foot's weight m g cos phi on the "
            "slope), shifted by what the loadcells' gain and offset errors leave; the band adds the slow "
            "pole's residual, the gear's stiction, the encoder's count and half the backlash. The ankle's "
            "height h moves the rest point by about (h/L)(1 + m/M) sin phi (the body's push and the foot's own "
            "weight along the sole); (30)'s m g leaves a bias only on an "
            "asymmetric foot; the controller's M and L enter only its gain check. Encoder noise, backlash, "
            "transport delay and heavier gear friction are outside the model: the integrator drives "
            "the loads to balance whatever the angle reads, so they leave no bias in the linear model, "
            "and what the table shows for them is the rig's own (stick-slip, noise through K_d). "
            "The library's options, off by default, compensate the two biases the paper's equations leave: "
            "controller.compensate_ankle (ankle_height_m, foot_com_height_m: the moments along the sole, "
            "estimated at rest from the measured angle and (31)) and controller.compensate_slope "
            "(m g cos(theta) in (30)-(31)); both assume the foot's weight is gravity alone, as on a slope."
        )
        cr.figure = fig_runs(
            out / "claim10_robustness.png",
            "Claim 10: one imperfection at a time, on the 0.3 rad slope",
            [("θ [rad]", lines)],
        )
        return cr


CLAIMS = [Slope(), Eq11(), PdOnly(), Map(), Theorem2(), Independence(), Flow(), Impulse(), ForceOnly(), Robustness()]
