"""Claim 7: the flow field under constant F_x, F_y, both, and slow and fast ramps."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import reference as R
from .base import DEFECTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of, rms_check, settle_checks
from .figures import GREY, Line, fig_runs
from .measure import plan_of, stands, within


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
            plan = plan_of(r.spec)
            checks, _ = settle_checks(r, plan, 10.0, 40.0, key)
            cr.checks += checks
            lines.append((r.t, r.theta, f"{key} (θ_f {R.from_plan(plan)[0].theta_f():+.3f})", {"lw": 1}))
        s = res["slow"]
        plan = plan_of(s.spec)
        ref = reference_of(plan)
        cr.checks.append(stands(s))
        cr.checks.append(rms_check(s, ref, plan, "slow ramp (30 s), tracked like the reference"))
        plant, _ = R.from_plan(plan)
        thf = np.array([plant.theta_f(t) for t in s.t])
        lag = float(np.max(np.abs(s.theta - thf)))
        f = res["fast"]
        planf = plan_of(f.spec)
        pf, _ = R.from_plan(planf)
        ref_f = reference_of(planf)
        thf_f = np.array([pf.theta_f(t) for t in f.t])
        lag_f = float(np.max(np.abs(f.theta - thf_f)))
        foot = float(min(f.a["f_toe_n"].min(), f.a["f_heel_n"].min()))
        cr.notes.append(
            f"slow ramp: largest |theta - theta_f(t)| {lag:.4f} rad; fast ramp (0.5 s): {lag_f:.4f} rad, "
            f"{'fell at %.2f s' % f.fell_at if f.fell_at is not None else 'stood'}, "
            f"least foot load {foot:.2f} N (the reference's foot {'lifts at %.2f s' % ref_f.lift_at_s if ref_f.lift_at_s else 'stays loaded'})"
        )
        ref_lag = float(np.max(np.abs(ref.theta - np.array([plant.theta_f(t) for t in ref.t]))))
        band = rms_check(s, ref, plan, "").expected
        cr.checks.append(
            within(
                "slow ramp: the largest lag behind theta_f(t) as the reference's",
                lag,
                ref_lag,
                float(band.split()[1]),
                "rad",
            )
        )
        lifted = f.fell_at is not None or foot < plan.controller.contact_min_n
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
