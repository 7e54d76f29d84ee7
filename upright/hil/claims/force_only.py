"""Claim 9: force feedback only, on a passive ankle, (32)-(36)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .base import DEFECTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import settle_checks
from .figures import GREY, Line, fig_runs
from .measure import plan_of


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
            plan = plan_of(r.spec)
            # the torque across the ankle is what must vanish: the command plus the passive part
            a = dict(r.a)
            a["tau_nm"] = a["tau_ankle_nm"]
            r2 = RunOut(r.key, r.spec, r.summary, a)
            checks, _ = settle_checks(r2, plan, 10.0 + h, 32.0, key, tail=False)
            cr.checks += checks
            lines.append((r.t, r.theta, key, {"lw": 1}))
            # the command is the force feedback alone: no PD part, whatever the angle (no encoder is fitted)
            pd = float(np.max(np.abs(a["tau_theta_nm"])))
            cr.checks.append(
                Check(
                    f"{key}: the command has no PD part (tau_theta = 0)",
                    "0 N m throughout",
                    f"{pd:.3g} N m",
                    pd == 0.0 and plan.rig.robot.encoder.fitted is False,
                )
            )
        lines.append((r.t, r.a["plate_rad"], "plate = θ_f", GREY))
        cr.figure = fig_runs(
            out / "claim9_force_only.png",
            "Claim 9: force feedback only; the passive ankle's rest angle does not matter",
            [("θ [rad]", lines)],
        )
        return cr
