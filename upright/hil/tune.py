"""`upright tune`: gains for the loop that runs, with the margins of Theorem 1.

  upright tune --config ROBOT.toml [--margin 0.25] [--write OUT.toml] [--no-verify]

It maximises the decay rate of the slowest mode of the discrete loop as the
controller runs it (upr_discrete_check: the scenario's period, rate
filter, motor lag, and samples up to the node's MAX_AGE late, the worst the
node accepts), subject to:
  - the discrete check holding at every delay up to MAX_AGE (what a node
    checks at the commit, so the gains are never refused);
  - a relative margin on each of (18), (19) and (20), for the largest
    environment the scenario declares (its constant force, or ENV_MAX);
  - every pole inside the bandwidth the sampled controller can deliver: a
    quarter of the rate filter's cutoff (2 pi f_c / 4), so that the filter
    and the 1 ms sampling stay negligible;
  - the scenario's own experiment, and a step of --step rad (0.05) off
    upright, integrated with the reference model (upright/hil/reference/): the
    torque stays within the motor's limit and within 80 % of what the foot
    supports, l (M + m) g; each of its parts, K_p (theta_d - theta) and
    K_f tau_f, stays within 90 % of the limit the controller clamps it to
    (a stiff K_p on a slope needs a K_f tau_f beyond its clamp to hold
    theta_f, and then stands short of it); and both foot loads stay above
    twice the controller's contact threshold.
The search is a log-spaced grid over (K_p, K_d, K_f), ranked by the discrete
loop's decay rate, refined around the best point; the report gives both the
continuous poles of (27) and the discrete loop's slowest mode; the experiment is simulated only for
candidates that could beat the best so far. The choice is then verified on
the Box2D rig in-process, beside the scenario's own gains.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from . import reference as R
from . import scenario as scn
from .scenario.check import validate

MAX_SIMULATED = 200  # candidates simulated per search, fastest first: the bound on a tune's time


@dataclass
class Choice:
    kp: float
    kd: float
    kf: float
    sigma: float  # the discrete loop's slowest mode, 1/s (ln of its spectral radius / period)
    poles: np.ndarray  # the continuous poles of (26)-(28)
    margins: dict[str, Any]  # relative margins of (18), (19), (20)
    max_tau_nm: float
    min_load_n: float
    max_part_nm: float = math.nan  # the larger of max |tau_theta| and max |K_f tau_f|
    sigma_continuous: float = math.nan  # the slowest continuous pole's real part, 1/s
    discrete_ok: bool = False  # the discrete check holds at every delay up to MAX_AGE
    discrete_at: int = 0  # the delay (ticks) the slowest mode is given for: MAX_AGE, or the first that fails


def margins(kp: float, kd: float, kf: float, k: float, ell: float, I: float) -> dict[str, Any]:
    """Relative margins: (18) K_p / k - 1; (19) 1 - K_f I / (l K_d) (and K_f > 0);
    (20) (K_d l - K_f I) K_p / (K_d l k) - 1."""
    return {
        "(18)": kp / k - 1.0,
        "(19)": (1.0 - kf * I / (ell * kd)) if kf > 0 and kd > 0 else -1.0,
        "(20)": ((kd * ell - kf * I) * kp / (kd * ell * k) - 1.0) if kd > 0 else -1.0,
    }


def tune(sc: scn.Scenario, margin: float = 0.25, step_rad: float = 0.05, n: int = 14) -> tuple[Choice, Choice]:
    """(tuned, the scenario's own gains), both evaluated the same way."""
    plan = scn.resolve(sc)
    plant, law0 = R.from_plan(plan)
    c = plan.controller
    k = max(plant.mlg_env(t) for t in (0.0, 1e9))
    ell, I = plant.span / 2, plant.I
    support = ell * (plant.M + plant.m) * plant.g
    tau_cap = min(c.torque_limit_nm, 0.8 * support)
    load_min = 2.0 * c.contact_min_n
    w_max = 2 * math.pi * c.rate_cutoff_hz / 4.0
    from .dut.firmware import node_discrete_check

    def evaluate(kp: float, kd: float, kf: float, simulate: bool = True) -> Choice:
        m = margins(kp, kd, kf, k, ell, I)
        law = replace(law0, kp=kp, kd=kd, kf=kf)
        ev = R.poles_eq26(plant, law)
        dm, at = node_discrete_check(plan, kp, kd, kf)
        sigma, extra = (
            dm.slow_mode_per_s,
            {"sigma_continuous": float(ev[0].real), "discrete_ok": dm.ok, "discrete_at": at},
        )
        if not simulate:
            return Choice(kp, kd, kf, sigma, ev, m, math.nan, math.nan, **extra)
        tau, load, part = 0.0, math.inf, 0.0
        # the scenario's experiment, and a step of step_rad off upright on level ground
        for p, t_end, th0 in (
            (plant, plan.run.duration_s, plan.run.theta0_rad),
            (replace(plant, fx=0.0, fy=0.0, ramp_s=0.0, pushes=(), plate=((0.0, 0.0),)), 3.0, step_rad),
        ):
            r = R.simulate(p, law, t_end, theta0=th0, dt_out=0.002, theta_limit=c.theta_limit_rad)
            if r.fell_at_s is not None:
                return Choice(kp, kd, kf, sigma, ev, m, math.inf, -math.inf, math.inf, **extra)
            tau = max(tau, float(np.max(np.abs(r.tau))))
            part = max(part, float(np.max(np.abs(r.tau_theta))), float(np.max(np.abs(r.tau_force))))
            load = min(load, float(min(r.f_toe.min(), r.f_heel.min())))
        return Choice(kp, kd, kf, sigma, ev, m, tau, load, part, **extra)

    def feasible_cheap(ch: Choice) -> bool:
        return ch.discrete_ok and min(ch.margins.values()) >= margin and float(np.max(np.abs(ch.poles))) <= w_max

    def feasible(ch: Choice) -> bool:
        return (
            feasible_cheap(ch)
            and ch.max_tau_nm <= tau_cap
            and ch.max_part_nm <= 0.9 * c.torque_limit_nm
            and ch.min_load_n >= load_min
        )

    def search(kps: np.ndarray, kds: np.ndarray, kfs: np.ndarray, best: Choice | None) -> Choice | None:
        cands = []
        for kp, kd, kf in itertools.product(kps, kds, kfs):
            ch = evaluate(kp, kd, kf, simulate=False)
            if feasible_cheap(ch):
                cands.append(ch)
        cands.sort(key=lambda x: x.sigma)  # most negative first
        for ch in cands[:MAX_SIMULATED]:
            if best is not None and ch.sigma >= best.sigma:
                break  # nothing further can beat the best
            full = evaluate(ch.kp, ch.kd, ch.kf)
            if feasible(full):
                return full
        return best

    best = search(np.geomspace(1.05 * k, 40 * k, n), np.geomspace(0.05, 10.0, n), np.geomspace(1e-3, 5.0, n), None)
    if best is not None:
        for _ in range(2):  # refine: a finer grid around the best
            f = 1.6
            b = best
            best = (
                search(
                    np.geomspace(b.kp / f, b.kp * f, 9),
                    np.geomspace(b.kd / f, b.kd * f, 9),
                    np.geomspace(b.kf / f, b.kf * f, 9),
                    b,
                )
                or b  # search returns the best it was given when nothing beats it
            )
    own = evaluate(c.kp, c.kd, c.kf)
    if best is None:
        raise ValueError(
            f"no gains satisfy the margins, the bandwidth and the experiment's torque and load limits "
            f"(among the {MAX_SIMULATED} fastest candidates that pass the margins)"
        )
    return best, own


def settling_s(sigma: float) -> float:
    """Five time constants of the slowest pole (about 0.7 % left)."""
    return 5.0 / -sigma if sigma < 0 else math.inf


def describe(name: str, ch: Choice) -> list[Any]:
    poles = ", ".join(f"{p.real:+.3f}{p.imag:+.3f}j" if abs(p.imag) > 1e-9 else f"{p.real:+.3f}" for p in ch.poles)
    sc_ = ch.sigma_continuous
    if sc_ < 0:
        cont = f"slowest time constant {-1 / sc_:.2f} s"
    else:
        cont = f"unstable by Theorem 1: the slowest pole grows at {sc_:+.3f} 1/s"
    late = f"samples up to {ch.discrete_at} ticks late" if ch.discrete_ok else f"samples {ch.discrete_at} ticks late"
    if ch.sigma < 0 and ch.discrete_ok:
        slow = (
            f"slowest mode {ch.sigma:+.3f} 1/s with {late}: time constant {-1 / ch.sigma:.2f} s, "
            f"settles (5 of them) in {settling_s(ch.sigma):.1f} s"
        )
    else:
        slow = f"unstable as it runs: the slowest mode grows at {ch.sigma:+.3f} 1/s with {late}"
    if math.isinf(ch.max_tau_nm):
        sim = "the reference model falls in the experiment or the step"
    else:
        sim = f"peak |tau| {ch.max_tau_nm:.3f} N m, least foot load {ch.min_load_n:.2f} N"
        if not math.isnan(ch.max_part_nm):
            sim += f", peak part {ch.max_part_nm:.3f} N m"
    return [
        f"{name:8s} K_p {ch.kp:.4g} N m/rad, K_d {ch.kd:.4g} N m s/rad, K_f {ch.kf:.4g} m/s",
        f"         margins (18) {ch.margins['(18)']:+.2f}, (19) {ch.margins['(19)']:+.2f}, (20) {ch.margins['(20)']:+.2f}",
        f"         continuous poles (27) {poles} 1/s; {cont}",
        f"         discrete loop (period, filter, motor): {slow}",
        f"         the experiment and the step: {sim}",
    ]


def speedup(best: Choice, own: Choice) -> str:
    """How much faster the tuned gains' slowest pole decays than the given ones'."""
    if own.sigma >= 0 or not own.discrete_ok:
        return "the given gains are unstable as the loop runs; the tuned ones are not"
    return f"the slowest mode decays {best.sigma / own.sigma:.1f}x faster than with the given gains"


def phase_line(p: dict[str, Any]) -> str:
    """One phase of verify(): "-" for a phase the run never reached (it fell
    before), "never" for an angle that never stayed within 10 mrad."""
    err = "-" if p["final_error_rad"] is None else f"{p['final_error_rad']:.4f}"
    after = p["within_10mrad_after_s"]
    settled = "never" if after is None or math.isinf(after) else f"after {after:.1f} s"
    return f"plate {p['plate_rad']:+.2f}: error {err} rad, within 10 mrad {settled}"


def _toml_value(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def _toml(d: dict[str, Any], prefix: str = "") -> str:
    flat = [(k, v) for k, v in d.items() if not isinstance(v, dict)]
    out = "".join(f"{k} = {_toml_value(v)}\n" for k, v in flat)
    for k, v in d.items():
        if isinstance(v, dict):
            out += f"\n[{prefix}{k}]\n" + _toml(v, f"{prefix}{k}.")
    return out


def write_scenario(path: str | Path, sc: scn.Scenario, src: str, ch: Choice) -> None:
    """The source scenario file with the tuned gains in its [controller]."""
    import tomllib

    data = tomllib.loads(Path(sc.source).read_text()) if sc.source not in ("<defaults>", "<dict>") else {}
    data.setdefault("controller", {}).update({k: round(float(getattr(ch, k)), 6) for k in ("kp", "kd", "kf")})
    data.setdefault("scenario", {})["name"] = f"{data.get('scenario', {}).get('name', Path(src).stem)}_tuned"
    head = f"# {Path(src).name} with gains from `upright tune` (margins of Theorem 1).\n"
    Path(path).write_text(head + _toml(data))
    scn.load(path)  # what we wrote must load


def verify(sc: scn.Scenario, ch: Choice, out_dir: str | Path) -> dict[str, Any]:
    """Run the scenario on the Box2D rig in-process (the library called
    directly) with these gains; per
    phase of constant plate, the final |theta - theta_f| and how long after
    the phase began theta stayed within 0.01 rad of theta_f for good."""

    from . import runner

    # this scenario as it was given (its file and every override on top of it), with these
    # gains, and the control law on the rig: the library called, no frames (the codec is
    # the link tiers' subject); gain_check off: the rig's word on any gains, the given ones too
    sc2 = validate(
        replace(
            sc,
            controller=replace(sc.controller, kp=ch.kp, kd=ch.kd, kf=ch.kf, gain_check=False),
            dut=replace(sc.dut, kind="inproc", link="direct"),
        )
    )
    arrays: dict[str, Any] = {}
    s = runner.run(sc2, Path(out_dir), progress=False, figure=False, arrays=arrays, mcap=False)
    t, th = arrays["t_s"], arrays["theta_rad"]
    out = []
    for ph in s["phases"]:
        sel = (t >= ph["t_start_s"]) & (t < ph["t_end_s"])
        err = np.abs(th[sel] - ph["theta_expected_rad"])
        outside = np.nonzero(err > 0.01)[0]
        settle = (t[sel][outside[-1]] - ph["t_start_s"]) if outside.size else 0.0
        if outside.size and outside[-1] == err.size - 1:
            settle = math.inf
        out.append(
            {
                "plate_rad": ph["plate_rad"],
                "final_error_rad": float(err[-500:].mean()) if err.size else None,
                "within_10mrad_after_s": float(settle) if err.size else None,
            }
        )
    return {"passed": s["passed"], "fell": s["fell"], "phases": out}
