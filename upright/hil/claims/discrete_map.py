"""Claim 11: the region of the controller as it runs, a map against the discrete check.

Claim 4 maps Theorem 1's region on the plant Theorem 1 describes. This one
maps the loop that runs: the 1 ms period, the 30 Hz rate filter, the 2 ms
motor lag and samples 0, 2 and 5 ms late, which the library's discrete check
(upr_discrete_check) models exactly. Each map point is a run on the rig and a
verdict of the check at the same gains; the two must agree.

The maps keep what the check models and take out what it does not:
- gear friction (it damps oscillations: side runs show how far it moves the
  boundary);
- the sensors' noise, quantisation and errors (they drive the lightly damped
  mode near the boundary to a level a finite run cannot tell from a limit
  cycle; side runs again);
- Box2D's integration lead: its semi-implicit Euler step gives a torque's
  impulse at the start of each step, half a step before the centre of the
  motor's held torque. At one step a period that is 0.5 ms of lead, and the
  rig holds gains that the sampled loop cannot (side runs). The maps run the
  rig with each step's torque centred (rig.centred_torque) at SUBSTEPS steps
  a period.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import numpy as np

from upright import lib as upright_lib

from .. import reference as R
from .base import Check, Claim, ClaimResult, RunOut, RunSpec
from .figures import _plt, map_marks
from .measure import fmt, plan_of
from .modes import outcome

DELAYS_MS = (0, 2, 5)
SUBSTEPS = 4  # Box2D steps per 1 ms period on the maps, each with its torque centred (rig.centred_torque)
KP = 8.0
LIFT_N = 0.25  # a pad's load under this: the foot lifts there
TORQUE_LIMIT_NM = 3.0  # the controller's and the motor's default clamp (the maps keep it)
FAST_BAND = 2.0  # 1/s: a disagreement on a fast mode growing slower than this is explained as the rig's own damping

# what the check does not model, taken off the maps (and put back in the side runs)
IDEAL = {
    "robot.motor.coulomb_nm": 0.0,
    "robot.motor.viscous_nms": 0.0,
    "robot.loadcell.noise_n": 0.0,
    "robot.loadcell.gain_error": [0.0, 0.0, 0.0, 0.0],
    "robot.loadcell.offset_n": [0.0, 0.0, 0.0, 0.0],
    "robot.encoder.counts_per_rev": 2**24,
    "rig.substeps": SUBSTEPS,
    "rig.centred_torque": True,
}
# the side runs: along K_d at K_f = SIDE_KF, 2 ms late, with each of the above put back
SIDE_KF = 0.3
SIDE_DELAY_MS = 2
SIDE_KD = (12.0, 13.0, 13.5, 14.0, 15.0, 16.0, 17.0, 18.0, 20.0, 22.0, 25.0)
SIDE_CASES: dict[str, dict[str, Any]] = {
    "map_rig": {},
    "friction": {"robot.motor.coulomb_nm": 0.01, "robot.motor.viscous_nms": 0.005},
    "sensors": {
        "robot.loadcell.noise_n": 0.01,
        "robot.loadcell.gain_error": [0.004, -0.003, 0.002, -0.005],
        "robot.loadcell.offset_n": [0.02, -0.015, 0.01, -0.02],
        "robot.encoder.counts_per_rev": 102400,
    },
    "box2d_step": {"rig.substeps": 1, "rig.centred_torque": False},
}


class DiscreteMap(Claim):
    id = "11"
    title = "The region of the controller as it runs, as maps at 0, 2 and 5 ms late"
    paper = "not in the paper: (18)-(20) judge the continuous loop; the sampled one, with its filter, motor and delay, needs more"
    must_fail = ("zero_torque", "flip_kf")
    AGREE = 0.99

    def grids(self, quick: bool) -> tuple[np.ndarray, np.ndarray]:
        if quick:
            kd = np.geomspace(0.4, 40.0, 6)
            kf = np.array([-0.2, 0.15, 0.6, 1.5, 2.8])
        else:
            kd = np.geomspace(0.3, 45.0, 16)
            kf = np.concatenate([[-0.3, -0.1], np.geomspace(0.03, 3.0, 12)])
        assert np.abs(kf).min() > 1e-3  # K_f = 0 is PD control, outside Theorem 1 and the check's region
        return kd, kf

    def duration(self, quick: bool) -> float:
        return 8.0 if quick else 12.0

    def _base(self, quick: bool, delay_ms: float) -> dict[str, Any]:
        return {
            **IDEAL,
            "scenario.name": f"dmap_{delay_ms:g}ms",
            "scenario.duration_s": self.duration(quick),
            "scenario.plate": [[0.0, 0.0]],
            "scenario.theta0_rad": 0.05,
            "rig.sensor_delay_s": delay_ms / 1000.0,
            "controller.kp": KP,
        }

    def runs(self, quick: bool) -> list[RunSpec]:
        kd, kf = self.grids(quick)
        out = []
        for d in DELAYS_MS:
            for i, x in enumerate(kd):
                for j, y in enumerate(kf):
                    ov = {**self._base(quick, d), "controller.kd": float(x), "controller.kf": float(y)}
                    out.append(RunSpec(f"d{d}_{i}_{j}", ov))
        if not quick:
            for case, extra in SIDE_CASES.items():
                for i, x in enumerate(SIDE_KD):
                    ov = {
                        **self._base(quick, SIDE_DELAY_MS),
                        **extra,
                        "scenario.name": f"dmap_side_{case}",
                        "scenario.duration_s": 8.0,
                        "controller.kd": x,
                        "controller.kf": SIDE_KF,
                    }
                    out.append(RunSpec(f"side_{case}_{i}", ov, under_test=False))
        return out

    @staticmethod
    def check_of(plan: Any) -> tuple[Any, R.Plant, R.Law, np.ndarray]:
        """The discrete check's verdict on a run's loop (Plan.loop: its period,
        rate filter, motor lag and delay, the controller's robot), and the
        reference's plant, law and poles of (27)."""
        m = upright_lib.discrete_check(*plan.loop(), robot=plan.controller.robot())
        p, law = R.from_plan(plan)
        return m, p, law, R.poles(p, law, 0.0)

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        kd, kf = self.grids(quick)
        cr = self.result(
            f"dmap_*: level, theta_0 = 0.05 rad, K_p = {KP:g}, {self.duration(quick):g} s a point, "
            f"{len(kd) * len(kf)} points a map, the rig at {SUBSTEPS} steps a period"
        )
        rows: list[dict[str, Any]] = []
        for d in DELAYS_MS:
            for i in range(len(kd)):
                for j in range(len(kf)):
                    r = res[f"d{d}_{i}_{j}"]
                    plan = plan_of(r.spec)
                    m, p, law, ev = self.check_of(plan)
                    st, slow, fast, why = outcome(r, p.theta_f(0.0), complex(ev[0]))
                    pole = float(ev[0].real)
                    # the slowest mode's rate with the delay, the motor or the filter taken out of the model
                    causes = upright_lib.discrete_causes(*plan.loop(), robot=plan.controller.robot())
                    rows.append(
                        {
                            "delay_ms": d,
                            "kp": law.kp,
                            "kd": law.kd,
                            "kf": law.kf,
                            "theorem1_stable": pole < 0,
                            "theorem1_pole": pole,
                            "check_stable": m.ok,
                            "check_rate": m.slow_mode_per_s,
                            "no_delay_stable": causes.no_delay_per_s < 0,
                            "no_motor_stable": causes.no_motor_per_s < 0,
                            "no_filter_stable": causes.no_filter_per_s < 0,
                            "stable": st,
                            "slow_rate": slow,
                            "fast_rate": fast,
                            "how": why,
                            "fell_at_s": r.fell_at,
                            "max_tau": float(np.max(np.abs(r.a["tau_nm"]))),
                            "min_load_n": float(min(r.a["f_toe_n"].min(), r.a["f_heel_n"].min())),
                        }
                    )
        for d in DELAYS_MS:
            rplan = [x for x in rows if x["delay_ms"] == d]
            agree = sum(x["stable"] == x["check_stable"] for x in rplan)
            frac = agree / len(rplan)
            cr.checks.append(
                Check(
                    f"{d} ms late: the simulated outcome agrees with the discrete check",
                    f">= {self.AGREE:.0%} of points",
                    f"{frac:.1%} ({agree}/{len(rplan)})",
                    frac >= self.AGREE,
                )
            )
        # the maps must show the discrete check deciding what Theorem 1 does not
        beyond = [x for x in rows if x["theorem1_stable"] and not x["check_stable"]]
        shown = {d: sum(not x["stable"] for x in beyond if x["delay_ms"] == d) for d in DELAYS_MS}
        cr.checks.append(
            Check(
                "the rig does not hold some gains that (18)-(20) accept and the discrete check refuses",
                "at each delay of 2 ms or more",
                ", ".join(f"{d} ms: {shown[d]} of {sum(x['delay_ms'] == d for x in beyond)}" for d in DELAYS_MS),
                all(shown[d] > 0 for d in DELAYS_MS if d >= 2),
            )
        )
        cr.checks.append(
            Check(
                "both verdicts span both sides at every delay",
                "the check stable and unstable somewhere on each map",
                ", ".join(
                    f"{d} ms: {sum(x['check_stable'] for x in rows if x['delay_ms'] == d)} stable" for d in DELAYS_MS
                ),
                all(
                    any(x["check_stable"] for x in rows if x["delay_ms"] == d)
                    and not all(x["check_stable"] for x in rows if x["delay_ms"] == d)
                    for d in DELAYS_MS
                ),
            )
        )
        # each cause the check models is needed: the model without it agrees less with the rig
        models = {
            "Theorem 1, (18)-(20)": "theorem1_stable",
            "the check without the delay": "no_delay_stable",
            "the check without the motor": "no_motor_stable",
            "the check without the rate filter": "no_filter_stable",
        }
        worst = {}
        for name, col in models.items():
            per = {d: sum(x["stable"] == x[col] for x in rows if x["delay_ms"] == d) for d in DELAYS_MS}
            worst[name] = min(per[d] / sum(x["delay_ms"] == d for x in rows) for d in DELAYS_MS)
            cr.notes.append(
                f"{name} agrees with the rig on " + ", ".join(f"{per[d]} ({d} ms)" for d in DELAYS_MS) + " points"
            )
        cr.checks.append(
            Check(
                "each part of the model is needed: without it some map agrees with the rig on fewer than 99 %",
                "Theorem 1 and the check without its delay, its motor or its filter",
                ", ".join(f"{n}: {v:.1%}" for n, v in worst.items()),
                all(v < self.AGREE for v in worst.values()),
            )
        )
        refused = [x for x in rows if not x["check_stable"] and not x["stable"]]
        faulted = [x for x in refused if x["fell_at_s"] is None and str(x["how"]).startswith("fault")]
        bounded = [x for x in refused if x["fell_at_s"] is None and x not in faulted]
        at_limit = sum(x["max_tau"] >= 0.99 * TORQUE_LIMIT_NM for x in bounded)
        lifts = sum(x["min_load_n"] < LIFT_N for x in bounded)
        if faulted:  # the firmware's node (upright reproduce --firmware): its own latch ended these runs
            cr.notes.append(
                f"The node faulted at {len(faulted)} of the refused points before the body fell (its receive "
                "guard rejected the samples of the loop gone wild until its watchdog tripped): counted as not holding."
            )
        cr.notes.append(
            f"Saturation: of the {len(refused)} points that the check refuses and the rig does not hold, the body "
            f"falls at {len(refused) - len(bounded) - len(faulted)}; at the other {len(bounded)} the growing mode settles into a "
            f"bounded oscillation, {at_limit} of them at the {TORQUE_LIMIT_NM:g} N m torque limit and {lifts} with "
            f"a foot load under {LIFT_N:g} N (the foot lifts). Those bound the motion but do not move the boundary: "
            "the maps count a bounded oscillation as not holding, as the linear check does."
        )
        for x in rows:
            if x["stable"] != x["check_stable"]:
                cr.notes.append(_explain(x))
        if not quick:
            cr.notes.extend(self._side_notes(res))
        self.map_rows = rows
        with open(out / "claim11_map.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        cr.figure = self._figure(out / "claim11_map.png", rows, res, quick)
        return cr

    def _side_notes(self, res: dict[str, RunOut]) -> list[str]:
        """How far what the maps leave out moves the boundary: along the side
        line, the first K_d at which the rig does not hold, and the first at
        which it falls, each case."""
        notes = []
        first_check = None
        for case in SIDE_CASES:
            unstable = fell = None
            for i, x in enumerate(SIDE_KD):
                r = res[f"side_{case}_{i}"]
                m, p, _law, ev = self.check_of(plan_of(r.spec))
                if first_check is None and not m.ok:
                    first_check = x
                st, _s, _f, why = outcome(r, p.theta_f(0.0), complex(ev[0]))
                if not st and unstable is None:
                    unstable = (x, why)
                if r.fell_at is not None and fell is None:
                    fell = x
            notes.append(
                f"side line {case} (K_f {SIDE_KF:g}, {SIDE_DELAY_MS} ms late, K_d {SIDE_KD[0]:g} to {SIDE_KD[-1]:g}): "
                + (f"first does not hold at K_d = {unstable[0]:g} ({unstable[1]})" if unstable else "holds throughout")
                + (f", first falls at K_d = {fell:g}" if fell is not None else ", never falls")
            )
        notes.append(f"the discrete check refuses that line from K_d = {first_check:g} on")
        return notes

    def _figure(self, path: Path, rows: list[dict[str, Any]], res: dict[str, RunOut], quick: bool) -> str:
        plt = _plt()
        fig, ax = plt.subplots(1, len(DELAYS_MS), figsize=(15, 4.8), dpi=100, sharey=True)
        plan = plan_of(res[f"d{DELAYS_MS[0]}_0_0"].spec)
        p, _law = R.from_plan(plan)
        k = p.mlg_env(0.0)
        ell, inertia = p.span / 2, p.I
        kd_line = np.geomspace(min(x["kd"] for x in rows), max(x["kd"] for x in rows), 200)
        robot, lag = plan.controller.robot(), plan.rig.robot.motor.lag_s
        for a, d in zip(ax, DELAYS_MS, strict=True):
            rplan = [x for x in rows if x["delay_ms"] == d]
            xs = np.array([x["kd"] for x in rplan])
            ys = np.array([x["kf"] for x in rplan])
            a.plot(kd_line, kd_line * ell * (KP - k) / (inertia * KP), color="tab:red", lw=1, label="(20)")
            a.axhline(0.0, color="k", lw=0.8, label="(19) K_f = 0")
            # the discrete boundary: where the check's slowest mode crosses 0, on a fine grid
            gx = np.geomspace(xs.min(), xs.max(), 160)
            gy = np.linspace(ys.min(), ys.max(), 90)
            rate = np.array(
                [
                    [
                        upright_lib.discrete_check(
                            KP, float(x), float(y), plan.rig.dt_s, plan.controller.rate_cutoff_hz, lag, d, robot=robot
                        ).slow_mode_per_s
                        for x in gx
                    ]
                    for y in gy
                ]
            )
            a.contour(gx, gy, rate, levels=[0.0], colors="tab:purple", linewidths=1.5)
            a.plot([], [], color="tab:purple", lw=1.5, label="discrete check")
            st = np.array([x["stable"] for x in rplan])
            ck = np.array([x["check_stable"] for x in rplan])
            map_marks(a, xs, ys, st, ck, ("holds (rig)", "does not hold (rig)"))
            a.set_xscale("log")
            a.set_xlim(xs.min() / 1.2, xs.max() * 1.2)
            a.set_xlabel(f"K_d [N m s/rad] (K_p = {KP:g})")
            a.set_title(f"samples {d} ms late", fontsize=9)
            a.set_yscale("symlog", linthresh=0.1)
            a.set_ylim(ys.min() * 1.2, ys.max() * 1.2)
            a.grid(alpha=0.3)
        ax[0].set_ylabel("K_f [m/s]")
        ax[-1].legend(fontsize=6, loc="upper left")
        fig.suptitle(
            "Claim 11: Theorem 1 (red), the discrete check (purple) and the rig's outcomes (marks)", fontsize=10
        )
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
        return path.name


def _explain(x: dict[str, Any]) -> str:
    why = []
    if not x["check_stable"] and x["stable"] and x["check_rate"] < FAST_BAND:
        why.append(
            f"the check's mode grows slowly (below {FAST_BAND:g} 1/s), and the rig's fast mode is damped a little more "
            "than the check's model (see the side line map_rig)"
        )
    elif abs(x["check_rate"]) < 0.05:
        why.append(f"near the boundary: the check's slowest mode is {x['check_rate']:+.3f} 1/s")
    if x["max_tau"] >= 0.99 * TORQUE_LIMIT_NM:
        why.append("the torque limit was reached")
    if not why:
        why.append("unexplained")
    return (
        f"{x['delay_ms']} ms late, K_d={x['kd']:.3g} K_f={x['kf']:.3g}: check "
        f"{'stable' if x['check_stable'] else 'unstable'} ({x['check_rate']:+.3f} 1/s), rig "
        f"{'holds' if x['stable'] else 'does not hold'} ({x['how']}; slow {fmt(x['slow_rate'], '1/s', 3)}, "
        f"fast {fmt(x['fast_rate'], '1/s', 3)}): " + "; ".join(why)
    )
