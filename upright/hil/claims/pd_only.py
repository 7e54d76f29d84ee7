"""Claim 3: PD control alone (K_f = 0) stands at theta_0 of (15), or falls."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import reference as R
from .base import FALL_TOL, RATE_TOL, SETTLE_CONSTANTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of
from .figures import GREY, REF, K, fig_runs
from .measure import fmt, growth_rate, mean_in, plan_of, stands, within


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
        plan = plan_of(r.spec)
        plant, law = R.from_plan(plan)
        th0 = R.theta0_pd(plant, law, 10.0)
        th0_exact = R.equilibrium(plant, law, 10.0)[0]
        ev = R.poles(plant, law, 10.0)
        t_need = 3.0 + SETTLE_CONSTANTS / -float(ev[0].real)
        c = plan.rig.robot.motor.coulomb_nm
        band = abs(th0 - th0_exact) + c / (law.kp - plant.mlg_env(10.0)) + 1e-3
        cr.checks.append(stands(r))
        cr.checks.append(
            Check(
                "stiff: run covers 5 time constants after the slope",
                f">= {t_need:.1f} s",
                f"{plan.run.duration_s:.1f} s",
                plan.run.duration_s >= t_need,
            )
        )
        th_end = mean_in(r, "theta_rad", plan.run.duration_s - 0.5, plan.run.duration_s)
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
        plan2 = plan_of(s.spec)
        p2, l2 = R.from_plan(plan2)
        ev2 = R.poles(p2, l2, 0.0)
        lam = float(ev2[0].real)
        ref2 = reference_of(plan2)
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
        ref = reference_of(plan)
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
