"""`upright reproduce`: every claim of the paper on the simulated bench, with
criteria that could fail, and a report (report.md, a figure per claim,
results.json).

  upright reproduce [--out DIR] [--quick] [--jobs N] [--defect KIND | --firmware] [--only ID ...]

The runs are in-process (the C library through its binding, on the Box2D
rig, lockstep), spread over a local process pool; --firmware runs each on
the firmware in-process instead (the node every board runs, over its
MAVLink link in memory). --defect replaces the
controller under test by a broken one (zero_torque, flip_kf,
frozen_integrator): a negative control, which must fail the claims that
list it (upright/hil/claims/, one module a claim). The exit status is 0 when every claim passes
(without --defect) or when every claim that must fail does (with it).
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import os
import platform
import shutil
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from . import claims as C
from . import runner

log = logging.getLogger("upright.reproduce")


def _execute(spec: C.RunSpec, run_dir: str, defect: str, firmware: bool = False) -> C.RunOut:
    sc = C.scenario_of(spec, defect, firmware)
    arrays: dict[str, Any] = {}
    d = Path(run_dir) / spec.key
    summary = runner.run(sc, d, progress=False, figure=False, arrays=arrays, mcap=False)  # a study, in temporary dirs
    return C.RunOut(spec.key, spec, summary, arrays)


def run_claims(
    out: Path,
    quick: bool = False,
    jobs: int | None = None,
    defect: str = "none",
    only: list[Any] | None = None,
    progress: bool = True,
    firmware: bool = False,
) -> dict[str, Any]:
    if firmware and defect != "none":
        raise ValueError("a broken controller is built on the bare library: --defect excludes --firmware")
    out.mkdir(parents=True, exist_ok=True)
    run_dir = out / "runs"
    if run_dir.exists():
        shutil.rmtree(run_dir)
    selected = [c for c in C.CLAIMS if not only or c.id in only]
    jobs = jobs or os.cpu_count() or 1
    specs = []
    for c in selected:
        for s in c.runs(quick):
            specs.append((c.id, s))
    t0 = time.monotonic()
    results: dict[str, Any] = {c.id: {} for c in selected}
    bar = _progress(len(specs), progress)
    with ProcessPoolExecutor(max_workers=jobs) as ex:
        futs = {
            ex.submit(_execute, s, str(run_dir / f"claim{cid}"), defect, firmware): (cid, s.key) for cid, s in specs
        }
        for f in as_completed(futs):
            cid, key = futs[f]
            results[cid][key] = f.result()
            bar.update(1)
    sim_wall = time.monotonic() - t0
    out_claims = []
    for c in selected:
        cr = c.evaluate(results[c.id], out, quick)
        out_claims.append(cr)
    tuned = _tune_section(out) if not only else None
    wall = time.monotonic() - t0
    summary = {
        "quick": quick,
        "defect": defect,
        "placement": "firmware-inproc" if firmware else "library",
        "jobs": jobs,
        "runs": len(specs),
        "wall_s": wall,
        "sim_wall_s": sim_wall,
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        "claims": [
            {
                "id": cr.id,
                "title": cr.title,
                "paper": cr.paper,
                "scenario": cr.scenario,
                "passed": cr.passed,
                "figure": cr.figure,
                "notes": cr.notes,
                "must_fail": list(next(c for c in selected if c.id == cr.id).must_fail),
                "checks": [vars(k) for k in cr.checks],
            }
            for cr in out_claims
        ],
        "tune": tuned,
    }
    (out / "results.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_report(out, summary)
    return summary


def _tune_section(out: Path) -> dict[str, Any]:
    """`upright tune` on the default robot and the paper's experiment, beside the paper's gains."""
    from . import scenario as scn
    from . import tune

    sc = scn.load("paper_slope")
    best, own = tune.tune(sc)
    vb = tune.verify(sc, best, out / "runs" / "tune_tuned")
    vo = tune.verify(sc, own, out / "runs" / "tune_paper")
    return {
        "lines": tune.describe("tuned", best) + tune.describe("paper", own),
        "speedup": best.sigma / own.sigma,
        "rig_tuned": vb,
        "rig_paper": vo,
    }


def verdict(summary: dict[str, Any]) -> tuple[bool, list[Any]]:
    """(ok, problems): without a defect every claim passes; with one, every
    claim that lists it fails."""
    bad = []
    d = summary["defect"]
    for c in summary["claims"]:
        if d == "none" and not c["passed"]:
            bad.append(f"claim {c['id']} failed")
        if d != "none" and d in c["must_fail"] and c["passed"]:
            bad.append(f"claim {c['id']} passed with the broken controller {d}: its criteria cannot tell")
    return not bad, bad


def write_report(out: Path, s: dict[str, Any]) -> Path:
    L = []
    title = "Reproduction of the paper's claims"
    L.append(f"# {title}\n")
    L.append(
        'What each claim of "Upright Posture Stabilization by Ground Reaction Force Control" '
        "becomes on the simulated bench: the scenario, the criterion, what the paper's model "
        "predicts (`upright/hil/reference/`, scipy's solve_ivp of (1)-(6) and the poles of (26)-(28)) "
        "and what the Box2D rig measured with the C library in the loop.\n"
    )
    mode = "quick (coarse grids)" if s["quick"] else "full"
    L.append(
        f"- Run: `upright reproduce{' --quick' if s['quick'] else ''}"
        f"{' --defect ' + s['defect'] if s['defect'] != 'none' else ''}`, {mode}, {s['runs']} simulations on "
        f"{s['jobs']} workers in {s['wall_s']:.0f} s ({s['date']}; {s['machine']})."
    )
    if s["defect"] != "none":
        L.append(
            f"- **Negative control: the controller under test is broken ({s['defect']}).** "
            "Claims that list it must fail."
        )
    n_ok = sum(c["passed"] for c in s["claims"])
    L.append(f"- Claims passed: **{n_ok} of {len(s['claims'])}**.\n")
    L.append("| claim | the paper | scenario | criterion | expected | measured | pass |")
    L.append("|---|---|---|---|---|---|---|")
    for c in s["claims"]:
        for i, k in enumerate(c["checks"]):
            head = (f"{c['id']}. {c['title']}", c["paper"], c["scenario"]) if i == 0 else ("", "", "")
            L.append(
                f"| {head[0]} | {head[1]} | {head[2]} | {k['name']} | {k['expected']} | {k['measured']} | "
                f"{'yes' if k['passed'] else '**no**'} |"
            )
    L.append("")
    for c in s["claims"]:
        L.append(f"## Claim {c['id']}: {c['title']} — {'passed' if c['passed'] else 'FAILED'}\n")
        L.append(f"The paper: {c['paper']}.\n")
        L.append(
            f"Scenario: {c['scenario']}. Broken controllers that must fail it: {', '.join(c['must_fail']) or 'none'}.\n"
        )
        if c["figure"]:
            L.append(f"![claim {c['id']}]({c['figure']})\n")
        for n in c["notes"]:
            L.append(n if n.startswith("|") or not n else f"- {n}")  # a note may be a table's row
        if c["notes"]:
            L.append("")
    t = s.get("tune")
    if t:
        L.append("## Gains from `upright tune --config paper_slope`\n")
        L.append(
            "The tuner maximises the slowest pole's decay rate with a margin of 25 % on each of (18)-(20), "
            "every pole within a quarter of the rate filter's bandwidth, and the paper's experiment and a "
            "0.05 rad step kept within 80 % of what the foot supports (upright/hil/tune.py).\n"
        )
        L.append("```")
        L += t["lines"]
        L.append("```\n")
        L.append(
            f"The slowest pole decays **{t['speedup']:.1f}x faster** than with the paper's gains. On the rig, the "
            "paper's experiment (a 10 s lift, held 10 s):\n"
        )
        L.append("| gains | phase | final abs(theta - theta_f) | within 10 mrad of theta_f after |")
        L.append("|---|---|---|---|")
        for name, v in (("tuned", t["rig_tuned"]), ("paper", t["rig_paper"])):
            for p_ in v["phases"]:
                after = p_["within_10mrad_after_s"]
                L.append(
                    f"| {name} | plate {p_['plate_rad']:+.2f} rad | {p_['final_error_rad']:.4f} rad | "
                    f"{'never, in the phase' if after == float('inf') else f'{after:.1f} s'} |"
                )
        L.append("")
    p = out / "report.md"
    p.write_text("\n".join(L) + "\n")
    return p


class _progress:
    def __init__(self, total: int, enabled: bool):
        self.total, self.done, self.enabled = total, 0, enabled
        self.t0 = time.monotonic()
        self.last = 0.0

    def update(self, n: int) -> None:
        self.done += n
        now = time.monotonic()
        if self.enabled and (now - self.last > 5.0 or self.done == self.total):
            self.last = now
            log.info("reproduce: %d/%d runs (%.0f s)", self.done, self.total, now - self.t0)
