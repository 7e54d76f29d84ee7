"""An independent reference for the reproduction: the paper's model (1)-(6)
integrated with the PDF law (12), (16)/(30), (17) by scipy's solve_ivp, and
the eigenvalues of its linearisation (26)-(28).

It is written apart from the Box2D rig (upright.rig) and from the library's
analysis helpers (upr_analysis.c), so that the three check one another: the
rig is a rigid-body simulation with contacts, a motor, sensors and a sampled
controller; this is the paper's continuous model, nothing else.

The model, generalised to a tilted plate (docs/theory.md):
  lambda = theta - phi is the body's lean from the vertical, + toward the toe
  I theta'' = I phi'' + M L g sin(lambda) + F_x L cos(lambda) - F_y L sin(lambda) + tau   (1)
with F_x, F_y in the world frame. The plate follows the scenario's schedule
with blended corners (upright/rig/plate.py: the input both simulations share);
with sharp corners (blend 0) phi'' is a train of impulses, and at each
corner the body's absolute rate is continuous while theta' jumps by the
change of phi'. The loads at toe and
heel follow (4)-(5), with f_y the body's push on the foot along the foot's
normal (the generalisation of (3)) and the foot's own weight m g cos(phi)
split by (6). The ankle is on the contact line and fixed in space (the
plate's pivot motion is neglected).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..scenario import Plan

from .linear import _frozen, equilibrium, jacobian, open_loop_rate, poles, poles_eq26, theta0_pd
from .model import Law, Plant, Result, _fill, _integrand, _rhs, accel_and_loads, simulate, torque


def from_plan(plan: Plan) -> tuple[Plant, Law]:
    """The Plant and Law of a run's plan (the plant is the rig's robot; the
    law's geometry is the controller's)."""
    r, e, c = plan.rig.robot, plan.rig.environment, plan.controller
    plant = Plant(
        M=r.body_mass_kg,
        L=r.body_com_m,
        I=r.body_inertia_kgm2,
        m=r.foot_mass_kg,
        l_toe=r.toe_m,
        l_heel=r.heel_m,
        l_g=r.foot_com_m,
        g=e.gravity_mps2,
        fx=e.fx_n,
        fy=e.fy_n,
        ramp_s=e.ramp_s,
        ankle_h=r.ankle_height_m,
        foot_h=r.ankle_height_m + r.foot_com_height_m,
        pushes=tuple((p.t_s, p.duration_s, p.fx_n, p.fy_n) for p in e.pushes),
        plate=plan.run.plate,
        plate_blend_s=plan.rig.config.plate.blend_s,
    )
    kp, kd, th_d = c.effective_pd  # a passive ankle (spring, muscles) adds to the PD part
    md, d = c.model, c.definition
    law = Law(
        kp=kp,
        kd=kd,
        kf=c.kf,
        theta_d=th_d,
        compensate=d["compensate_asymmetry"],
        torque_limit=c.torque_limit_nm if r.passive.kind == "none" else math.inf,
        g=e.gravity_mps2,
        l_toe=md["toe_m"],
        l_heel=md["heel_m"],
        l_g=md["foot_com_m"],
        m=md["foot_mass_kg"],
        ankle_h=d["ankle_height_m"],
        foot_h=d["foot_com_height_m"],
        compensate_slope=d["compensate_slope"],
    )
    return plant, law


__all__ = [
    "Law",
    "Plant",
    "Result",
    "_fill",
    "_frozen",
    "_integrand",
    "_rhs",
    "accel_and_loads",
    "equilibrium",
    "from_plan",
    "jacobian",
    "open_loop_rate",
    "poles",
    "poles_eq26",
    "simulate",
    "theta0_pd",
    "torque",
]
