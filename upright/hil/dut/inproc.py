"""The bare library in-process (dut.kind = "inproc", dut.link = "direct"):
the C library through its Python binding, called with each sample, no
frames. What studies the control law alone takes: the reproduction's
hundreds of simulations, the maps, tune's checks, and the broken controllers
of the negative controls (dut.defect). The default in-process placement is
the firmware itself (fwsim.py); `make bench` reports the two side by side.

The bare library has no state machine: it is ACTIVE from its first sample, and
commands (ARM, CLEAR_FAULT, ...) are ignored. Its gains are checked as a
node checks them at a commit (Theorem 1 and the discrete check, when
controller.gain_check is on): what every firmware placement refuses, this
one refuses too.
"""

from __future__ import annotations

from pathlib import Path

from upright import lib as upright_lib
from upright.rig.rig import Rig
from upright.rig.sample import Sample

from .. import proto
from ..scenario import Plan
from ..transports import LinkError, Reply
from .base import Decoded, Dut
from .firmware import gain_refusal


class InprocController:
    """The library's controller as the scenario defines it. dut.defect turns it
    into one of the broken controllers that the criteria must reject (negative
    controls): "zero_torque" (tau = 0 always), "flip_kf" (K_f of the other
    sign), "frozen_integrator" (K_f tau_f held from dut.defect_at_s on), "windup"
    (no anti-windup: the integral of the library's own integrand, unclamped)."""

    def __init__(self, plan: Plan, dt_s: float) -> None:
        c = plan.controller
        self.period_us = int(round(dt_s * 1e6))
        self.defect = plan.dut.defect
        self.defect_at_ticks = int(round(plan.dut.defect_at_s / dt_s))
        self.limit = c.torque_limit_nm
        self.ticks = 0
        self.frozen: float | None = None
        self.kf, self.dt_s, self.tau_f_windup = c.kf, dt_s, 0.0
        self.input_filter: Decoded | None = None  # fault injection: the inputs (theta, F_T, F_H), a nan fault
        d = {**c.definition, "dt_s": dt_s}
        if self.defect == "flip_kf":
            d["kf"] = -c.kf
        self.ctl = upright_lib.Controller(c.variant, **d)

    def step(self, x: tuple[float, float, float], age_us: int) -> tuple[float, float, float, int]:
        """(tau, tau_theta, K_f tau_f, flags) for one sample (theta, F_T, F_H), age_us old."""
        theta_rad, f_toe_n, f_heel_n = x if self.input_filter is None else self.input_filter(x)
        o = self.ctl.step(theta_rad, f_toe_n, f_heel_n, age_us // self.period_us)
        self.ticks += 1
        tau, tau_force = o.tau_nm, o.tau_force_nm
        if self.defect == "zero_torque":
            tau = 0.0
        elif self.defect == "windup" and not o.flags & upright_lib.ZERO_TORQUE_FLAGS:
            self.tau_f_windup += self.ctl.force_error(f_toe_n, f_heel_n, theta_rad) * self.dt_s
            tau_force = self.kf * self.tau_f_windup
            tau = max(-self.limit, min(self.limit, o.tau_theta_nm + tau_force))
        elif self.defect == "frozen_integrator" and self.ticks > self.defect_at_ticks:
            if self.frozen is None:
                self.frozen = tau_force
            tau_force = self.frozen
            zero = o.flags & upright_lib.ZERO_TORQUE_FLAGS
            tau = 0.0 if zero else max(-self.limit, min(self.limit, o.tau_theta_nm + tau_force))
        return tau, o.tau_theta_nm, tau_force, o.flags


class InprocDut(Dut):
    """The bare library in-process, called directly (dut.link = "direct")."""

    kind = "inproc"
    needs_arming = False  # the bare library has no state machine: ACTIVE from its first sample

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path | None = None) -> None:
        why = gain_refusal(plan)
        if why is not None:
            # as a firmware node refuses the push (controller.gain_check = false runs it anyway)
            raise LinkError(f"the gains are refused as a node refuses them: {why}")
        self.rig = rig
        self.controller = InprocController(plan, rig.dt)

    def step(self, idx: int, sample: Sample, age_us: int = 0) -> Reply:
        """The direct path: one control step on this sample, no frames."""
        tau, tau_theta, tau_force, flags = self.controller.step(self.rig.decode(sample), age_us)
        return Reply(idx, tau, tau_theta, tau_force, flags, proto.STATE_ACTIVE)

    def set_input_filter(self, f: Decoded | None) -> bool:
        self.controller.input_filter = f
        return True
