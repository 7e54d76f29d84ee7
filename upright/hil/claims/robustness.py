"""Claim 10: robustness beyond the paper, the bench's imperfections against their predicted biases."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from .. import reference as R
from .base import DEFECTS, Claim, ClaimResult, RunOut, RunSpec
from .figures import fig_runs
from .measure import bias_budget, mean_in, plan_of, stands, stiction_band, window, within


class Robustness(Claim):
    id = "10"
    title = "Robustness beyond the paper: the bench's imperfections, measured against their predicted biases"
    paper = "not in the paper: (4)-(5) put the ankle on the sole, (30) uses m g; the robot's parameters are exact"
    must_fail = DEFECTS
    SLOPE = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.3], [34.0, 0.3]]
    ASYM = {"robot.toe_m": 0.08, "robot.heel_m": 0.04, "robot.foot_com_m": 0.01}

    SLOPE_ASYM = [[0.0, 0.0], [2.0, 0.0], [12.0, 0.15], [34.0, 0.15]]  # the short heel tips on 0.3 rad

    def rows(self, quick: bool) -> list[tuple[str, dict[str, Any], str, bool]]:
        """(key, overrides, what, predicted): predicted rows carry the model's rest point as a criterion;
        the others (noise, play, delay, friction) are outside the model: they must stand within the
        scenario tolerance, and their bias is measured and reported."""
        mg = 0.62
        asym = {**self.ASYM, "scenario.plate": self.SLOPE_ASYM}
        r: list[tuple[str, dict[str, Any], str, bool]] = [
            ("nominal", {}, "the default rig", True),
            ("ankle 2 cm", {"robot.ankle_height_m": 0.02}, "the ankle 2 cm above the sole", True),
            ("ankle 5 cm", {"robot.ankle_height_m": 0.05}, "the ankle 5 cm above the sole", True),
            (
                "ankle 5 cm, compensated",
                {"robot.ankle_height_m": 0.05, "controller.compensate_ankle": True},
                "the same, with the library's option for the moments along the sole",
                True,
            ),
            ("body mass +20 %", {"controller.model.body_mass_kg": 1.2 * mg}, "the controller's M 20 % high", True),
            ("body mass -20 %", {"controller.model.body_mass_kg": 0.8 * mg}, "the controller's M 20 % low", True),
            ("L +10 %", {"controller.model.body_com_m": 1.1 * 0.275}, "the controller's L 10 % long", True),
            ("L -10 %", {"controller.model.body_com_m": 0.9 * 0.275}, "the controller's L 10 % short", True),
            (
                "toe cells +10 %",
                {"robot.loadcell.gain_error": [0.1, -0.003, 0.1, -0.005]},
                "loadcells 1, 3 read 10 % high",
                True,
            ),
            (
                "heel cells -10 %",
                {"robot.loadcell.gain_error": [0.004, -0.1, 0.002, -0.1]},
                "loadcells 2, 4 read 10 % low",
                True,
            ),
            (
                "asym foot, m g",
                asym,
                "asymmetric foot on a 0.15 rad slope: (30) uses m g, the slope gives m g cos phi",
                True,
            ),
            (
                "asym, foot mass +20 %",
                {**asym, "controller.model.foot_mass_kg": 1.2 * 0.49},
                "asymmetric foot, the controller's m 20 % high",
                True,
            ),
            (
                "asym, m g cos, compensated",
                {**asym, "controller.compensate_slope": True},
                "asymmetric foot on the slope, with the library's option m g cos(theta)",
                True,
            ),
            ("encoder noise", {"robot.encoder.noise_rad": 3e-4}, "0.3 mrad of white noise on the angle", False),
            ("backlash", {"robot.encoder.backlash_rad": 0.01}, "10 mrad of play between encoder and ankle", False),
            ("delay 2 ms", {"rig.sensor_delay_s": 0.002}, "samples reach the controller 2 ms late", False),
            ("delay 5 ms", {"rig.sensor_delay_s": 0.005}, "samples reach the controller 5 ms late", False),
            (
                "gear friction x5",
                {"robot.motor.coulomb_nm": 0.05, "robot.motor.viscous_nms": 0.02},
                "Coulomb 0.05 N m, viscous 0.02 N m s",
                False,
            ),
        ]
        if quick:
            keep = (
                "nominal",
                "ankle 5 cm",
                "ankle 5 cm, compensated",
                "body mass +20 %",
                "toe cells +10 %",
                "backlash",
                "delay 5 ms",
                "gear friction x5",
                "asym foot, m g",
                "asym, foot mass +20 %",
                "asym, m g cos, compensated",
            )
            r = [x for x in r if x[0] in keep]
        return r

    def runs(self, quick: bool) -> list[RunSpec]:
        base = {"scenario.name": "robustness", "scenario.duration_s": 34.0, "scenario.plate": self.SLOPE}
        return [RunSpec(key.replace(" ", "_"), {**base, **ov}) for key, ov, _, _ in self.rows(quick)]

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        cr = self.result(
            "robustness: the 0.3 rad slope (0.15 rad for the asymmetric foot), lifted over 10 s, "
            "held 22 s, one imperfection at a time"
        )
        h = 0.25
        t0, t1 = 12.0 + h, 34.0
        table, lines = [], []
        for key, _ov, what, predicted in self.rows(quick):
            r = res[key.replace(" ", "_")]
            plan = plan_of(r.spec)
            plant, law = R.from_plan(plan)
            tm = 0.5 * (t0 + t1)
            th_f = plant.theta_f(tm)
            b = bias_budget(plan, plant, law, tm)
            pred = float(R.equilibrium(plant, law, tm)[0]) + b["theta_shift_rad"]  # the model's rest point + loadcells
            ev = R.poles(plant, law, tm)
            start = window(r, t0, t0 + 1.0)
            a0 = float(np.max(np.abs(r.theta[start] - pred))) if start.any() else 1.0
            resid = a0 * math.exp(float(ev[0].real) * (t1 - 0.5 - t0))
            band = (
                resid
                + stiction_band(b, law, plant, t1 - t0)
                + b["encoder_rad"]
                + plan.rig.robot.encoder.backlash_rad / 2
                + 1e-3
            )
            cr.checks.append(stands(r))
            th_end = mean_in(r, "theta_rad", t1 - 0.5, t1)
            if predicted:
                cr.checks.append(within(f"{key}: theta rests where the model predicts", th_end, pred, band, "rad"))
            else:
                cr.checks.append(
                    within(
                        f"{key}: theta within the scenario tolerance of theta_f",
                        th_end,
                        th_f,
                        plan.run.tolerance_rad,
                        "rad",
                    )
                )
            table.append(
                (
                    key,
                    what,
                    pred - th_f if predicted else None,
                    b["theta_shift_rad"],
                    None if th_end is None else th_end - th_f,
                )
            )
            lines.append((r.t, r.theta, key, {"lw": 0.8}))
        cr.notes.append(
            "| imperfection | what | predicted bias from theta_f | of which the loadcells' | measured bias |"
        )
        cr.notes.append("|---|---|---|---|---|")
        for key, what, pb, sh, mb in table:
            cr.notes.append(
                f"| {key} | {what} | {'outside the model' if pb is None else f'{pb * 1e3:+.1f} mrad'} | "
                f"{sh * 1e3:+.1f} mrad | {'-' if mb is None else f'{mb * 1e3:+.1f} mrad'} |"
            )
        cr.notes.append("")
        cr.notes.append(
            "The predicted rest point is the reference model's, with the imperfection in it (the ankle's "
            "height in (4)-(5), which moves the moments of the body's push and of the foot's weight along the "
            "sole, the controller's own robot in (30), the foot's weight m g cos phi on the "
            "slope), shifted by what the loadcells' gain and offset errors leave; the band adds the slow "
            "pole's residual, the gear's stiction, the encoder's count and half the backlash. The ankle's "
            "height h moves the rest point by about (h/L)(1 + m/M) sin phi (the body's push and the foot's own "
            "weight along the sole); (30)'s m g leaves a bias only on an "
            "asymmetric foot; the controller's M and L enter only its gain check. Encoder noise, backlash, "
            "transport delay and heavier gear friction are outside the model: the integrator drives "
            "the loads to balance whatever the angle reads, so they leave no bias in the linear model, "
            "and what the table shows for them is the rig's own (stick-slip, noise through K_d). "
            "The library's options, off by default, compensate the two biases the paper's equations leave: "
            "controller.compensate_ankle (ankle_height_m, foot_com_height_m: the moments along the sole, "
            "estimated at rest from the measured angle and (31)) and controller.compensate_slope "
            "(m g cos(theta) in (30)-(31)); both assume the foot's weight is gravity alone, as on a slope."
        )
        cr.figure = fig_runs(
            out / "claim10_robustness.png",
            "Claim 10: one imperfection at a time, on the 0.3 rad slope",
            [("θ [rad]", lines)],
        )
        return cr
