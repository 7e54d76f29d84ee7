"""Claim 6: theta_f depends on neither theta_d nor the initial posture."""

from __future__ import annotations

from pathlib import Path

from .base import DEFECTS, Claim, ClaimResult, RunOut, RunSpec
from .checks import settle_checks
from .figures import Line, fig_runs
from .measure import plan_of


class Independence(Claim):
    id = "6"
    title = "theta_f depends on neither theta_d nor the initial posture"
    paper = "(25): the rest point is theta_f for any theta_d (and Discussion: any spring rest angle)"
    must_fail = DEFECTS

    def values(self, quick: bool) -> tuple[list[float], list[float]]:
        return ([-0.2, 0.2] if quick else [-0.2, -0.1, 0.0, 0.1, 0.2]), (
            [-0.15, 0.15] if quick else [-0.15, -0.05, 0.05, 0.15]
        )

    def runs(self, quick: bool) -> list[RunSpec]:
        tds, t0s = self.values(quick)
        base = {"scenario.name": "independence", "scenario.duration_s": 30.0, "scenario.plate": [[0.0, 0.0]]}
        out = [RunSpec(f"td_{v:+.2f}", {**base, "controller.theta_d_rad": v, "scenario.theta0_rad": v}) for v in tds]
        out += [RunSpec(f"t0_{v:+.2f}", {**base, "scenario.theta0_rad": v}) for v in t0s]
        return out

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        tds, t0s = self.values(quick)
        cr = self.result("independence: level, theta_d (started at theta_d) and theta_0 swept, 30 s each")
        lines: list[Line] = []
        for key in [f"td_{v:+.2f}" for v in tds] + [f"t0_{v:+.2f}" for v in t0s]:
            r = res[key]
            plan = plan_of(r.spec)
            checks, _ = settle_checks(r, plan, 0.0, 30.0, key, tail=False, loads=False)
            cr.checks += checks
            lines.append((r.t, r.theta, key, {"lw": 1}))
        cr.figure = fig_runs(
            out / "claim6_independence.png",
            "Claim 6: the rest point is θ_f = 0 whatever θ_d and θ(0)",
            [("θ [rad]", lines)],
        )
        return cr
