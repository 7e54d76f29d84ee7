"""The paper's model (1)-(6) with the PDF law, integrated by solve_ivp: the
plant, the law, one run of it (see the package's docstring)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from itertools import pairwise
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.integrate import solve_ivp

from upright.rig.plate import PlateProfile

if TYPE_CHECKING:
    pass


@dataclass(frozen=True)
class Plant:
    """The paper's robot, SI units."""

    M: float = 0.62  # body mass
    L: float = 0.275  # ankle to body CoG
    I: float = 0.052  # body inertia about the ankle
    m: float = 0.49  # foot mass
    l_toe: float = 0.06  # l_T
    l_heel: float = 0.06  # l_H
    l_g: float = 0.0  # l_G, + toward the toe
    g: float = 9.81
    # world-frame constant force on the body's CoG, its linear build-up, and pushes (t, dur, fx, fy)
    fx: float = 0.0
    fy: float = 0.0
    ramp_s: float = 0.0
    pushes: tuple[Any, ...] = ()
    ankle_h: float = 0.0  # the ankle above the contact line: the push along the sole then has a moment
    foot_h: float = 0.0  # the foot's centre of mass above the contact line: so has its weight along the sole
    plate: tuple[Any, ...] = ((0.0, 0.0),)  # schedule (t, phi), + raises the toe
    plate_blend_s: float = 0.0  # its corners' blends

    @property
    def span(self) -> float:
        return self.l_toe + self.l_heel

    def masses(self) -> tuple[float, float]:
        """(6): the foot's mass as carried by toe and heel."""
        return ((self.l_heel + self.l_g) / self.span * self.m, (self.l_toe - self.l_g) / self.span * self.m)

    def force(self, t: float) -> tuple[float, float]:
        k = min(1.0, t / self.ramp_s) if self.ramp_s > 0 else 1.0
        fx, fy = self.fx * k, self.fy * k
        for t0, dur, px, py in self.pushes:
            if t0 <= t < t0 + dur:
                fx += px
                fy += py
        return fx, fy

    @cached_property
    def profile(self) -> PlateProfile:
        return PlateProfile(list(self.plate), self.plate_blend_s)

    def phi(self, t: float) -> tuple[float, float, float]:
        """Plate angle, rate and acceleration at t."""
        return self.profile.at(t)

    def theta_f(self, t: float = 1e9, phi: float | None = None) -> float:
        """(9): the body along the resultant of gravity and the external force,
        measured from the foot's normal."""
        fx, fy = self.force(t)
        ph = self.phi(t)[0] if phi is None else phi
        # the body balances pointing against the resultant of gravity and the
        # force: from the ankle to the CoG along (-F_x, M g - F_y), world frame
        lean = math.atan2(-fx, self.M * self.g - fy)  # from the vertical, + toward the toe
        return lean + ph  # theta = lambda + phi

    def mlg_env(self, t: float = 1e9) -> float:
        """M L g sqrt(alpha^2 + beta^2) of (8): the stiffness of the gravity term."""
        fx, fy = self.force(t)
        return self.L * math.hypot(fx, self.M * self.g - fy)


@dataclass(frozen=True)
class Law:
    """The PDF control law, continuous (the rig samples it at 1 ms)."""

    kp: float = 2.5
    kd: float = 1.5
    kf: float = 0.01
    theta_d: float = 0.0
    compensate: bool = True  # (30)-(31) instead of (16)
    torque_limit: float = 3.0
    # the controller's own idea of the foot (it may differ from the plant's)
    l_toe: float | None = None
    l_heel: float | None = None
    l_g: float | None = None
    m: float | None = None
    g: float = 9.81
    # the library's options (off by default): the moments of the forces along the sole, m g cos(theta)
    ankle_h: float = 0.0
    foot_h: float = 0.0
    compensate_slope: bool = False


@dataclass
class Result:
    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    tau_f: np.ndarray
    tau: np.ndarray
    tau_theta: np.ndarray
    tau_force: np.ndarray
    f_toe: np.ndarray
    f_heel: np.ndarray
    phi: np.ndarray
    fell_at_s: float | None = None
    lift_at_s: float | None = None  # first time F_T or F_H < 0 (the model's foot would lift)
    extra: dict[str, Any] = field(default_factory=dict)


def _integrand(law: Law, plant: Plant, f_toe: Any, f_heel: Any, theta: Any = 0.0) -> Any:
    """(16), or (30)-(31), for scalars or arrays alike; with the options, the foot's weight m g cos(theta)
    and the moments along the sole (written here from docs/theory.md, apart
    from the library's implementation)."""
    lt = plant.l_toe if law.l_toe is None else law.l_toe
    lh = plant.l_heel if law.l_heel is None else law.l_heel
    lg = plant.l_g if law.l_g is None else law.l_g
    m = plant.m if law.m is None else law.m
    span = lt + lh
    along = law.ankle_h > 0 or law.foot_h > 0
    th = np.clip(theta, -1.0, 1.0) if (along or law.compensate_slope) else 0.0
    w = m * law.g * (np.cos(th) if law.compensate_slope else 1.0)
    if law.compensate:
        m_t, m_h = (lh + lg) / span * w, (lt - lg) / span * w
        e = f_heel - f_toe - (m_h - m_t) - (lt - lh) / span * (f_heel + f_toe - (m_t + m_h))  # (30), (31)
    else:
        e = f_heel - f_toe  # (16)
    if along:
        fbar_y = f_heel + f_toe - w
        e = e + 2.0 / span * (-law.ankle_h * fbar_y * np.tan(th) - law.foot_h * m * law.g * np.sin(th))
    return e


def torque(law: Law, theta: float, theta_dot: float, tau_f: float) -> tuple[float, float, float]:
    tau_theta = -law.kd * theta_dot + law.kp * (law.theta_d - theta)  # (12)
    tau_force = law.kf * tau_f  # (17)
    tau = max(-law.torque_limit, min(law.torque_limit, tau_theta + tau_force))
    return tau, tau_theta, tau_force


def accel_and_loads(
    plant: Plant, t: float, theta: float, theta_dot: float, tau: float, phi: float, phi_dot: float, phi_dd: float = 0.0
) -> tuple[float, float, float]:
    """theta'' from (1) and the loads (4)-(5) at toe and heel."""
    P = plant
    lam = theta - phi
    lam_dot = theta_dot - phi_dot
    fx, fy = P.force(t)
    s, c = math.sin(lam), math.cos(lam)
    lam_dd = (P.M * P.L * P.g * s + fx * P.L * c - fy * P.L * s + tau) / P.I  # (1)
    # the body's CoG acceleration (ankle fixed), and the ankle's push on the body
    ax = P.L * lam_dd * c - P.L * lam_dot**2 * s
    ay = -P.L * lam_dd * s - P.L * lam_dot**2 * c
    rx, ry = P.M * ax - fx, P.M * ay + P.M * P.g - fy
    n = (-math.sin(phi), math.cos(phi))
    f_y = rx * n[0] + ry * n[1]  # (3): the body's push on the foot, along the foot's normal
    f_t = -(rx * n[1] - ry * n[0])  # (2): its push along the sole, + toward the toe
    m_t, m_h = P.masses()
    wcos = P.g * math.cos(phi)
    # moments of the forces along the sole about the contact line: the body's push at the ankle,
    # and the foot's own weight along the sole (-m g sin phi) at its centre of mass
    m_along = P.ankle_h * f_t - P.foot_h * P.m * P.g * math.sin(phi)
    f_toe = -tau / P.span + m_t * wcos + P.l_heel / P.span * f_y + m_along / P.span  # (4)
    f_heel = tau / P.span + m_h * wcos + P.l_toe / P.span * f_y - m_along / P.span  # (5)
    return lam_dd + phi_dd, f_toe, f_heel


def _rhs(plant: Plant, law: Law) -> Callable[[float, Any], list[float]]:
    def f(t: float, y: Any) -> list[float]:
        theta, theta_dot, tau_f = y
        phi, phi_dot, phi_dd = plant.phi(t)
        tau, _, _ = torque(law, theta, theta_dot, tau_f)
        th_dd, f_toe, f_heel = accel_and_loads(plant, t, theta, theta_dot, tau, phi, phi_dot, phi_dd)
        e = 0.0 if law.kf == 0 else _integrand(law, plant, f_toe, f_heel, theta)
        return [theta_dot, th_dd, e]

    return f


def simulate(
    plant: Plant,
    law: Law,
    t_end: float,
    theta0: float = 0.0,
    dt_out: float = 0.01,
    theta_limit: float = 1.0,
    rtol: float = 1e-8,
    atol: float = 1e-10,
) -> Result:
    """Integrate from rest at theta0 (tau_f = 0) to t_end, or to |theta| =
    theta_limit. Segment boundaries (plate corners, push edges, the end of a
    force ramp) are integrated across exactly."""
    cut_set = {0.0, t_end}
    cut_set.update(t for t in plant.profile.breakpoints() if 0 < t < t_end)
    for t0, dur, _, _ in plant.pushes:
        cut_set.update(x for x in (t0, t0 + dur) if 0 < x < t_end)
    if 0 < plant.ramp_s < t_end:
        cut_set.add(plant.ramp_s)
    cuts = sorted(cut_set)
    f = _rhs(plant, law)

    def fall(t: float, y: np.ndarray) -> float:
        return float(abs(y[0])) - theta_limit

    fall.terminal = True  # type: ignore[attr-defined]
    t_out = np.arange(0.0, t_end + 1e-12, dt_out)
    y = np.array([theta0, 0.0, 0.0])
    ts: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    fell = None
    for a, b in pairwise(cuts):
        # the body's absolute rate is continuous where the plate's rate steps
        w_before = plant.phi(a - 1e-9)[1] if a > 0 else 0.0
        y[1] += plant.phi(a + 1e-9)[1] - w_before
        sol = solve_ivp(
            f, (a, b), y, method="LSODA", rtol=rtol, atol=atol, events=fall, dense_output=True, max_step=0.05
        )
        events, dense = sol.t_events, sol.sol
        assert events is not None and dense is not None  # asked for: events=, dense_output=True
        t_stop = float(events[0][0]) if sol.status == 1 else b
        sel = t_out[(t_out >= a) & (t_out < t_stop)]
        ts.append(sel)
        ys.append(dense(sel) if sel.size else np.zeros((3, 0)))
        if sol.status == 1:
            fell = t_stop
            break
        y = sol.y[:, -1].copy()
    t = np.concatenate(ts)
    Y = np.concatenate(ys, axis=1)
    return _fill(plant, law, t, Y, fell)


def _fill(plant: Plant, law: Law, t: np.ndarray, Y: np.ndarray, fell: float | None) -> Result:
    n = t.size
    out = {k: np.zeros(n) for k in ("tau", "tau_theta", "tau_force", "f_toe", "f_heel", "phi")}
    for i in range(n):
        phi, phi_dot, phi_dd = plant.phi(float(t[i]))
        tau, tth, tfo = torque(law, Y[0, i], Y[1, i], Y[2, i])
        _, ft, fh = accel_and_loads(plant, float(t[i]), Y[0, i], Y[1, i], tau, phi, phi_dot, phi_dd)
        out["tau"][i], out["tau_theta"][i], out["tau_force"][i] = tau, tth, tfo
        out["f_toe"][i], out["f_heel"][i], out["phi"][i] = ft, fh, phi
    lift = np.nonzero((out["f_toe"] < 0) | (out["f_heel"] < 0))[0]
    return Result(
        t=t,
        theta=Y[0],
        theta_dot=Y[1],
        tau_f=Y[2],
        fell_at_s=fell,
        lift_at_s=float(t[lift[0]]) if lift.size else None,
        tau=out["tau"],
        tau_theta=out["tau_theta"],
        tau_force=out["tau_force"],
        f_toe=out["f_toe"],
        f_heel=out["f_heel"],
        phi=out["phi"],
    )


# ---------------------------------------------------------------- linearisation
