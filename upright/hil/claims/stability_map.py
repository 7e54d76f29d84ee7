"""Claim 4: the region of Theorem 1, (18)-(20), as a map over the gains."""

from __future__ import annotations

import math
from itertools import pairwise
from pathlib import Path
from typing import Any

import numpy as np

from .. import reference as R
from .base import DEFECTS, GROWTH_MIN, Check, Claim, ClaimResult, RunOut, RunSpec
from .figures import _plt, map_marks
from .measure import bias_budget, fmt, growth_rate, plan_of


class Map(Claim):
    id = "4"
    title = "The region of Theorem 1, as a map"
    paper = "(18)-(20) <=> (29): theta = theta_f is locally asymptotically stable"
    must_fail = DEFECTS
    AGREE = 0.98

    def grids(
        self, quick: bool
    ) -> tuple[list[tuple[str, int, int, dict[str, float]]], tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        n = 7 if quick else 20
        kp = np.linspace(0.6, 8.0, n)
        kd = np.linspace(0.1, 3.0, n)
        # K_f = 0 exactly is PD control, outside Theorem 1 (an integrator pole at 0): the grids miss it
        kf = np.linspace(-0.25, 2.0, n)
        kf_b = np.linspace(-0.25, 1.5, n)
        assert np.abs(kf).min() > 1e-3 and np.abs(kf_b).min() > 1e-3
        a = [
            ("kp_kf", i, j, {"controller.kp": float(x), "controller.kd": 1.5, "controller.kf": float(y)})
            for i, x in enumerate(kp)
            for j, y in enumerate(kf)
        ]
        b = [
            ("kd_kf", i, j, {"controller.kp": 2.5, "controller.kd": float(x), "controller.kf": float(y)})
            for i, x in enumerate(kd)
            for j, y in enumerate(kf_b)
        ]
        return a + b, (kp, kf, kd, kf_b)

    def duration(self, quick: bool) -> float:
        return 10.0 if quick else 15.0

    BEYOND_20 = {"controller.kp": 5.53, "controller.kd": 1.5, "controller.kf": 1.25}  # (20) fails: pole +0.26 1/s

    def runs(self, quick: bool) -> list[RunSpec]:
        pts, _ = self.grids(quick)
        side = {
            **self.BEYOND_20,
            "scenario.name": "map_side",
            "scenario.duration_s": 15.0,
            "scenario.plate": [[0.0, 0.0]],
            "scenario.theta0_rad": 0.05,
            "controller.gain_check": False,
        }
        out = [
            RunSpec("side_default", side, under_test=False),
            RunSpec(
                "side_ideal",
                {
                    **side,
                    "controller.rate_cutoff_hz": 400.0,
                    "robot.motor.coulomb_nm": 0.0,
                    "robot.motor.viscous_nms": 0.0,
                },
                under_test=False,
            ),
        ]
        for g, i, j, ov in pts:
            out.append(
                RunSpec(
                    f"{g}_{i}_{j}",
                    {
                        **ov,
                        "scenario.name": f"map_{g}",
                        "scenario.duration_s": self.duration(quick),
                        "scenario.plate": [[0.0, 0.0]],
                        "scenario.theta0_rad": 0.05,
                        "controller.gain_check": False,
                        # Theorem 1's plant has no gear friction; the rig's Coulomb
                        # friction damps oscillations just beyond (20) (see the notes)
                        "robot.motor.coulomb_nm": 0.0,
                        "robot.motor.viscous_nms": 0.0,
                        # nor a filter on the rate: 400 Hz approaches (12)'s ideal derivative
                        # (the default 30 Hz moves the boundary (20); see the notes)
                        "controller.rate_cutoff_hz": 400.0,
                    },
                )
            )
        return out

    @staticmethod
    def outcome(r: RunOut, floor: float, rest: float) -> tuple[bool, float | None, str]:
        """(stable, measured rate, why): envelope of |theta - rest| in 0.5 s
        windows (rest: theta_f shifted by the loadcells' bias); its log-slope
        over the second half of the run is the measured rate."""
        if r.fell_at is not None:
            g = growth_rate(r.t, r.theta, 0.06, 0.6)
            return False, g, "fell" if r.summary["fell"] else "fault"
        t = r.t
        th = np.abs(r.theta - rest)
        edges = np.arange(0.0, t[-1] + 1e-9, 0.5)
        idx = np.searchsorted(t, edges)  # [edges[i], edges[i+1]) is th[idx[i]:idx[i+1]]
        env = np.array([th[a:b].max() for a, b in pairwise(idx) if b > a])
        tc = edges[: len(env)] + 0.25
        half = tc >= tc[-1] / 2
        rate = float(np.polyfit(tc[half], np.log(np.maximum(env[half], 1e-6)), 1)[0])
        # growing: the envelope rises over the second half and stands above the
        # floor that sensor noise and quantisation leave (a mode can grow from
        # a small amplitude, so its size alone does not decide)
        growing = rate > GROWTH_MIN and env[-1] > floor
        return (not growing), rate, "envelope"

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        pts, (kp, kf, kd, kf_b) = self.grids(quick)
        cr = self.result(
            f"map_*: level, theta_0 = 0.05 rad, {self.duration(quick):g} s per point, {len(pts) // 2} points per grid"
        )
        plan0 = plan_of(RunSpec("x", {}))
        plant, _ = R.from_plan(plan0)
        rows: list[dict[str, Any]] = []
        for g, i, j, _ov in pts:
            r = res[f"{g}_{i}_{j}"]
            plan = plan_of(r.spec)
            p, law = R.from_plan(plan)
            ev = R.poles(p, law, 0.0)
            pred = float(ev[0].real)
            # the rest point the loadcells' bias leaves (computed with the stabilising sign of K_f)
            from dataclasses import replace as _replace

            shift = bias_budget(plan, p, _replace(law, kf=abs(law.kf)), 0.0)["theta_shift_rad"]
            st, rate, why = self.outcome(r, 0.002, p.theta_f(0.0) + shift)
            k = p.mlg_env(0.0)
            ell, I = p.span / 2, p.I
            c18 = law.kp > k
            c19 = ell / I * law.kd > law.kf > 0
            c20 = (law.kd * ell - law.kf * I) * law.kp > law.kd * ell * k
            theory = c18 and c19 and c20
            rows.append(
                {
                    "grid": g,
                    "kp": law.kp,
                    "kd": law.kd,
                    "kf": law.kf,
                    "c18": c18,
                    "c19": c19,
                    "c20": c20,
                    "theory_stable": theory,
                    "pole_re": pred,
                    "stable": st,
                    "rate": rate,
                    "how": why,
                    "max_tau": float(np.max(np.abs(r.a["tau_nm"]))),
                    "min_force": float(min(r.a["f_toe_n"].min(), r.a["f_heel_n"].min())),
                    "hurwitz_agrees": theory == (pred < 0),
                    "T": self.duration(quick),
                }
            )
        agree = [x for x in rows if x["stable"] == x["theory_stable"]]
        frac = len(agree) / len(rows)
        cr.checks.append(
            Check(
                "(18)-(20) and (29) name the same region (numerical poles)",
                "all points",
                f"{sum(x['hurwitz_agrees'] for x in rows)}/{len(rows)}",
                all(x["hurwitz_agrees"] for x in rows),
            )
        )
        cr.checks.append(
            Check(
                "simulated outcome agrees with Theorem 1",
                f">= {self.AGREE:.0%} of points",
                f"{frac:.1%} ({len(agree)}/{len(rows)})",
                frac >= self.AGREE,
            )
        )
        n_st = sum(x["theory_stable"] for x in rows)
        cr.checks.append(
            Check(
                "the grids span both sides of (18), (19) and (20)",
                "each condition true and false somewhere",
                f"stable by theory at {n_st}/{len(rows)} points",
                all(any(x[c] for x in rows) and not all(x[c] for x in rows) for c in ("c18", "c19", "c20")),
            )
        )
        for x in rows:
            if x["stable"] != x["theory_stable"]:
                cr.notes.append(_explain(x, plant))
        sd, si = res["side_default"], res["side_ideal"]
        cr.notes.append(
            "The map runs Theorem 1's plant and law: no gear friction and a 400 Hz filter on the rate. Beyond (20) "
            f"at K_p = 5.53, K_d = 1.5, K_f = 1.25 (pole +0.26 1/s) that rig {'falls at %.1f s' % si.fell_at if si.fell_at else 'stands'}; "
            f"the default rig (30 Hz rate filter, gear friction) {'falls at %.1f s' % sd.fell_at if sd.fell_at else 'stands'}, "
            f"its |theta| at the end {abs(sd.theta[-1]):.3f} rad: the filter and the friction move the boundary of (20) outward."
        )
        self.map_rows = rows
        cr.figure = self._figure(out / "claim4_map.png", rows, plant)
        import csv

        with open(out / "claim4_map.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        return cr

    def _figure(self, path: Path, rows: list[dict[str, Any]], plant: R.Plant) -> str:
        plt = _plt()
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.6), dpi=100)
        k = plant.mlg_env(0.0)
        ell, I = plant.span / 2, plant.I
        for a, g, xk, xl in (
            (ax[0], "kp_kf", "kp", "K_p [N m/rad] (K_d = 1.5)"),
            (ax[1], "kd_kf", "kd", "K_d [N m s/rad] (K_p = 2.5)"),
        ):
            rplan = [x for x in rows if x["grid"] == g]
            xs = np.array([x[xk] for x in rplan])
            ys = np.array([x["kf"] for x in rplan])
            xx = np.linspace(xs.min(), xs.max(), 300)
            if g == "kp_kf":
                a.axvline(k, color="tab:blue", lw=1, label="(18) K_p = MLg")
                a.plot(xx, ell * 1.5 / I * (1 - k / xx), color="tab:red", lw=1, label="(20)")
                a.axhline(ell * 1.5 / I, color="tab:green", lw=1, ls="--", label="(19) K_f = l K_d / I")
            else:
                a.plot(xx, xx * ell * (2.5 - k) / (I * 2.5), color="tab:red", lw=1, label="(20)")
                a.plot(xx, ell * xx / I, color="tab:green", lw=1, ls="--", label="(19) K_f = l K_d / I")
            a.axhline(0.0, color="k", lw=0.8, label="(19) K_f = 0")
            st = np.array([x["stable"] for x in rplan])
            th = np.array([x["theory_stable"] for x in rplan])
            map_marks(a, xs, ys, st, th, ("stands (rig)", "falls / grows (rig)"))
            a.set_xlabel(xl)
            a.set_ylabel("K_f [m/s]")
            a.set_ylim(ys.min() - 0.05, ys.max() + 0.05)
            a.grid(alpha=0.3)
            a.legend(fontsize=6, loc="upper right")
        fig.suptitle("Claim 4: Theorem 1's region (lines) and the rig's outcomes (marks)", fontsize=10)
        fig.tight_layout()
        fig.savefig(path)
        plt.close(fig)
        return path.name


def _explain(x: dict[str, Any], plant: R.Plant) -> str:
    lift = x["min_force"] < 0.25
    sat = x["max_tau"] >= 2.99
    why = []
    if sat:
        why.append("the torque limit was reached")
    if lift:
        why.append(f"a foot load fell to {x['min_force']:.2f} N (the foot lifts)")
    if abs(x["pole_re"]) < 0.05:
        why.append(
            f"near the boundary: over the run's {x['T']:g} s the slowest pole ({x['pole_re']:+.3f} 1/s) changes "
            f"the envelope by a factor {math.exp(abs(x['pole_re']) * x['T']):.2f} only, below the "
            f"{GROWTH_MIN:g} 1/s the classification resolves above sensor noise"
        )
    if not why:
        why.append("unexplained")
    return (
        f"{x['grid']} K_p={x['kp']:.3g} K_d={x['kd']:.3g} K_f={x['kf']:.3g}: theory "
        f"{'stable' if x['theory_stable'] else 'unstable'}, rig {'stands' if x['stable'] else 'falls/grows'} "
        f"(measured rate {fmt(x['rate'], '1/s', 3)}, pole {x['pole_re']:+.3f} 1/s): " + "; ".join(why)
    )
