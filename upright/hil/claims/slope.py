"""Claim 1 (Fig. 4 and 5): the posture adapts to a slope and back."""

from __future__ import annotations

from pathlib import Path

from .base import DEFECTS, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of, rms_check, settle_checks
from .figures import GREY, REF, K, fig_runs
from .measure import plan_of

SLOPE_PROFILE = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.3], [32.0, 0.3], [42.0, 0.0], [62.0, 0.0]]


class Slope(Claim):
    id = "1"
    title = "Fig. 4 and 5: the posture adapts to a slope and back"
    paper = "theta -> theta_f (25); tau -> 0 'apart from gear friction'; F_T - F_H small (Sec. 3)"
    must_fail = DEFECTS

    def runs(self, quick: bool) -> list[RunSpec]:
        return [
            RunSpec(
                "slope", {"scenario.name": "repro_slope", "scenario.duration_s": 62.0, "scenario.plate": SLOPE_PROFILE}
            )
        ]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        r = res["slope"]
        plan = plan_of(r.spec)
        cr = self.result("repro_slope: level, 0.3 rad over 10 s, held 20 s, level over 10 s, held 20 s")
        ref = reference_of(plan)
        h = plan.rig.config.plate.blend_s / 2
        for t0, t1, label in ((12.0 + h, 32.0 - h, "slope 0.3 rad"), (42.0 + h, 62.0, "level again")):
            checks, info = settle_checks(r, plan, t0, t1, label)
            cr.checks += checks
        cr.checks.append(rms_check(r, ref, plan, "whole run"))
        cr.figure = fig_runs(
            out / "claim1_slope.png",
            "Claim 1: the slope (Fig. 5), rig against the reference",
            [
                (
                    "θ [rad]",
                    [
                        (r.t, r.theta, "rig θ", K),
                        (ref.t, ref.theta, "reference (1)-(5)", REF),
                        (r.t, r.a["plate_rad"], "plate", GREY),
                    ],
                ),
                (
                    "torque [N m]",
                    [
                        (r.t, r.a["tau_nm"], "τ", K),
                        (r.t, r.a["tau_theta_nm"], "τ_θ", {"color": "tab:blue", "lw": 0.8}),
                        (r.t, r.a["tau_force_nm"], "K_f τ_f", {"color": "tab:red", "lw": 0.8}),
                        (ref.t, ref.tau_force, "K_f τ_f reference", REF),
                    ],
                ),
                (
                    "force [N]",
                    [
                        (r.t, r.a["f_toe_n"], "F_T", {"color": "tab:green", "lw": 0.8}),
                        (r.t, r.a["f_heel_n"], "F_H", {"color": "tab:purple", "lw": 0.8}),
                        (ref.t, ref.f_toe - ref.f_heel, "F_T - F_H reference", REF),
                    ],
                ),
            ],
        )
        return cr
