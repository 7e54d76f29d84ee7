"""Claim 5: Theorem 2, an asymmetric foot on a slope under F_y, with (30)-(31)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import reference as R
from .base import DEFECTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of, settle_checks
from .figures import GREY, REF, K, fig_runs
from .measure import bias_budget, fmt, mean_in, plan_of, stands, window, within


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
        plan = plan_of(r.spec)
        h = plan.rig.config.plate.blend_s / 2
        ref = reference_of(plan)
        checks, _ = settle_checks(r, plan, 12.0 + h, 34.0, "with (30)-(31)")
        cr.checks += checks
        n = res["nocomp"]
        plan_n = plan_of(n.spec)
        plant, law = R.from_plan(plan_n)
        eq = R.equilibrium(plant, law, 30.0)[0]  # where (16) rests on this foot: the bias of (4)-(6)
        th_f = plant.theta_f(30.0)
        b = bias_budget(plan_n, plant, law, 30.0)
        ev = R.poles(plant, law, 30.0)
        ref_n = reference_of(plan_n)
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
