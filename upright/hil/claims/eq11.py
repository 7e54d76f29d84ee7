"""Claim 2: eq. (11) as written, force-only control, tumbles."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import reference as R
from .base import FALL_TOL, RATE_TOL, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of
from .figures import REF, K, fig_runs
from .measure import bias_budget, fmt, growth_rate, plan_of, within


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
        plan = plan_of(r.spec)
        plant, law = R.from_plan(plan)
        cr = self.result("eq11: level, theta_0 = 0.02 rad, K_p = K_d = 0, K_f = -l K_I (K_I = 5 1/s)")
        ref = reference_of(plan)
        b = bias_budget(plan, plant, law, 0.0)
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
