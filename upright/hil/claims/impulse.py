"""Claim 8: the largest push the robot recovers from."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import reference as R
from .base import DEFECTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .checks import reference_of, rms_check
from .figures import _plt
from .measure import plan_of, within


class Impulse(Claim):
    id = "8"
    title = "The largest push the robot recovers from"
    paper = "Sec. 2: (18) bounds the tolerable impulsive force; beyond, the linearisation (and the foot) fail"
    must_fail = DEFECTS
    T_PUSH = 3.0

    def grid(self, quick: bool) -> tuple[np.ndarray, list[float]]:
        amps = np.arange(1.0, 8.01, 1.0) if quick else np.arange(0.5, 8.01, 0.5)
        durs = [0.1, 1.0] if quick else [0.05, 0.2, 0.5, 1.0]
        return amps, durs

    def runs(self, quick: bool) -> list[RunSpec]:
        amps, durs = self.grid(quick)
        return [
            RunSpec(
                f"push_{d:g}_{a:g}",
                {
                    "scenario.name": "impulse",
                    "scenario.duration_s": 10.0,
                    "scenario.plate": [[0.0, 0.0]],
                    "environment.pushes": [{"t_s": self.T_PUSH, "duration_s": float(d), "fx_n": float(a), "fy_n": 0.0}],
                },
            )
            for d in durs
            for a in amps
        ]

    @staticmethod
    def recovered_rig(r: RunOut, contact_min: float) -> bool:
        a = r.a
        down = (
            (a["toe_contact"] > 0).all()
            and (a["heel_contact"] > 0).all()
            and min(a["f_toe_n"][1:].min(), a["f_heel_n"][1:].min()) >= contact_min
        )
        return bool(r.fell_at is None and down)

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        amps, durs = self.grid(quick)
        cr = self.result(
            f"impulse: level, a push of F_x toward the toe at {self.T_PUSH:g} s, "
            f"{len(amps)} amplitudes x {len(durs)} durations"
        )
        plan = plan_of(RunSpec("x", {}))
        plant, law = R.from_plan(plan)
        k0 = plant.M * plant.L * plant.g
        est_18 = plant.M * plant.g * math.sqrt(max((law.kp / k0) ** 2 - 1.0, 0.0))  # (18) with alpha = F_x / (M g)
        tip = plant.span / 2 * (plant.M + plant.m) * plant.g / plant.L  # static: F_x L = l (M + m) g
        step = float(amps[1] - amps[0])
        table = []
        for d in durs:
            rig_ok, ref_ok = [], []
            for a in amps:
                r = res[f"push_{d:g}_{a:g}"]
                rplan = plan_of(r.spec)
                rig_ok.append(self.recovered_rig(r, rplan.controller.contact_min_n))
                p, lw = R.from_plan(rplan)
                ref = R.simulate(p, lw, rplan.run.duration_s, theta_limit=rplan.controller.theta_limit_rad)
                ref_ok.append(
                    ref.fell_at_s is None
                    and ref.lift_at_s is None
                    and float(min(ref.f_toe.min(), ref.f_heel.min())) >= rplan.controller.contact_min_n
                )
            big_rig = max([a for a, ok in zip(amps, rig_ok, strict=True) if ok], default=0.0)
            big_ref = max([a for a, ok in zip(amps, ref_ok, strict=True) if ok], default=0.0)
            table.append((d, big_rig, big_ref))
            if big_ref > 0:  # the recovery itself, from the largest push the reference survives
                r = res[f"push_{d:g}_{big_ref:g}"]
                rplan = plan_of(r.spec)
                cr.checks.append(rms_check(r, reference_of(rplan), rplan, f"{d:g} s, {big_ref:g} N push: the recovery"))
            cr.checks.append(
                within(
                    f"{d:g} s push: the largest recovered from (the foot stays down, no fall)",
                    float(big_rig),
                    float(big_ref),
                    step + 1e-9,
                    "N",
                    "reference ",
                )
            )
        long_rig = table[-1][1]
        binds = "the foot" if tip < est_18 else "(18)"
        cr.checks.append(
            Check(
                "a long push is bounded by the foot tipping, not by (18)",
                f"<= static tip limit {tip:.2f} N + one step (estimate from (18): {est_18:.2f} N)",
                f"{long_rig:g} N",
                long_rig <= tip + step and binds == "the foot",
            )
        )
        cr.notes.append(
            f"(18) with alpha = F_x/(M g) admits |F_x| < M g sqrt((K_p/(M L g))^2 - 1) = {est_18:.2f} N; the foot "
            f"tips when the ankle torque exceeds l (M + m) g = {plant.span / 2 * (plant.M + plant.m) * plant.g:.3f} N m, "
            f"that is F_x > {tip:.2f} N held. The foot binds first: "
            + "; ".join(f"{d:g} s: rig {br:g} N, reference {bf:g} N" for d, br, bf in table)
            + ". A short push is an impulse: the body has time to move only a little, so more force is tolerated."
        )
        plt = _plt()
        fig, ax = plt.subplots(figsize=(7, 4), dpi=100)
        ax.plot([d for d, _, _ in table], [b for _, b, _ in table], "ko-", label="rig: largest recovered")
        ax.plot([d for d, _, _ in table], [b for _, _, b in table], "s--", color="tab:orange", label="reference model")
        ax.axhline(tip, color="tab:red", lw=1, label=f"foot tips (static) {tip:.2f} N")
        ax.axhline(est_18, color="tab:blue", lw=1, label=f"(18) estimate {est_18:.2f} N")
        ax.set_xscale("log")
        ax.set_xlabel("push duration [s]")
        ax.set_ylabel("push F_x [N]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("Claim 8: the largest push recovered from", fontsize=10)
        fig.tight_layout()
        fig.savefig(out / "claim8_impulse.png")
        plt.close(fig)
        cr.figure = "claim8_impulse.png"
        return cr
