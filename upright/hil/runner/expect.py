"""What a run is judged against: where the controller rests (theta_expected),
the stretches of constant plate angle (phases), the integrand of (30), and
when the paper's model says a scenario falls."""

from __future__ import annotations

import math
from itertools import pairwise
from typing import Any

import numpy as np

from upright import lib as upright_lib

from ..scenario import Plan


def theta_expected(plan: Plan, plate_rad: float) -> float:
    """Where the controller that runs rests for a plate angle and the
    scenario's constant force. With force feedback (K_f != 0), theta_f of
    eq. (9), from the library: the body's total force (gravity plus flow,
    world frame) expressed in the foot's frame gives alpha and beta of
    (7)-(8). With the PD law alone (K_f = 0) the body rests elsewhere, at
    theta_0 of (15): the rest point of the paper's model with that law
    (upright/hil/reference/, the nonlinear form of (15))."""
    robot, env = plan.rig.robot, plan.rig.environment
    if plan.controller.kf == 0 and robot.passive.kind == "none":
        from dataclasses import replace

        from .. import reference

        plant, law = reference.from_plan(plan)
        frozen = replace(plant, plate=((0.0, plate_rad),), plate_blend_s=0.0, ramp_s=0.0, pushes=())
        return float(reference.equilibrium(frozen, law)[0])
    m, g = robot.body_mass_kg, env.gravity_mps2
    gx, gy = env.fx_n, env.fy_n - m * g
    c, s = math.cos(plate_rad), math.sin(plate_rad)
    x_f = gx * c + gy * s
    y_f = -gx * s + gy * c
    return upright_lib.theta_f(x_f / (m * g), -y_f / (m * g))


def phases(profile: list[Any], duration_s: float, min_s: float = 3.0) -> list[dict[str, float]]:
    """Stretches of constant plate angle lasting at least min_s."""
    pts = [(float(t), float(a)) for t, a in profile]
    if pts[0][0] > 0:
        pts.insert(0, (0.0, pts[0][1]))
    if pts[-1][0] < duration_s:
        pts.append((duration_s, pts[-1][1]))
    out: list[dict[str, float]] = []
    for (t0, a0), (t1, a1) in pairwise(pts):
        t1 = min(t1, duration_s)
        if a0 == a1 and t1 - t0 >= min_s:
            if out and out[-1]["t_end_s"] == t0 and out[-1]["plate_rad"] == a0:
                out[-1]["t_end_s"] = t1
            else:
                out.append({"t_start_s": t0, "t_end_s": t1, "plate_rad": a0})
    return out


def eq30_integrand(plan: Plan, f_toe: np.ndarray, f_heel: np.ndarray, theta: np.ndarray | None = None) -> np.ndarray:
    """The integrand of (30) (or (16)) for these loads, computed by the library
    itself (upr_controller_error_f32) with the controller's idea of the robot."""
    d = plan.controller.definition
    geometry = ("toe_m", "heel_m", "foot_com_m", "foot_mass_kg", "gravity_mps2", "compensate_asymmetry")
    ctl = upright_lib.Controller(
        "float", **{k: d[k] for k in geometry + ("ankle_height_m", "foot_com_height_m", "compensate_slope")}
    )
    th = np.zeros_like(f_toe) if theta is None else theta
    return np.array(
        [ctl.force_error(a, b, c) for a, b, c in zip(f_toe.tolist(), f_heel.tolist(), th.tolist(), strict=True)],
        dtype=float,
    )


FALL_TOL = 0.25  # a predicted fall happens within 25 % of the reference model's time


def predicted_fall_s(plan: Plan) -> float | None:
    """When the paper's model (upright/hil/reference/) says this scenario falls: a
    fall criterion checks the time, so that a dead controller, which falls
    at once, does not pass for one whose oscillation grows (violates_18)."""
    from .. import reference

    plant, law = reference.from_plan(plan)
    r = reference.simulate(
        plant, law, plan.run.duration_s, theta0=plan.run.theta0_rad, theta_limit=plan.controller.theta_limit_rad
    )
    return r.fell_at_s


def loop_verdict(plan: Plan) -> dict[str, Any] | None:
    """What the model of the controller that runs says of this scenario's
    loop: Theorem 1's conditions (18)-(20), and the library's discrete check
    (upr_discrete_check) at the rig's period, the controller's rate filter,
    the rig's motor lag and the samples' delay (rig.sensor_delay_s), with the
    controller's robot. None for a loop the check does not describe (a
    passive ankle, force-only control); a delay beyond its bound names it."""
    c = plan.controller
    if c.mode != "pdf" or plan.rig.robot.passive.kind != "none":
        return None
    d = plan.rig.delay_ticks
    out: dict[str, Any] = {"theorem1_stable": bool(plan.gain_check(c.kp, c.kd).ok), "delay_ticks": d}
    try:
        m = upright_lib.discrete_check(*plan.loop(), env=c.env_magnitude, robot=c.robot())
    except ValueError as e:
        return {**out, "discrete_stable": None, "slow_mode_per_s": None, "why": str(e)}
    return {**out, "discrete_stable": m.ok, "slow_mode_per_s": m.slow_mode_per_s, "why": None}
