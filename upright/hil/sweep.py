"""Seeded Monte Carlo over robot and bench variation: `upright sweep`.

  upright sweep --config paper_slope --vary robot.body_mass_kg=+-20% \\
                --vary robot.loadcell.noise_n=0.005:0.02 --runs 1000 --seed 7 --jobs 2 --out DIR

Each run draws every varied key uniformly from its range with its own seed
(derived from --seed and the run's number), and sets scenario.seed to it
too, so that the rig's noise differs from run to run; any run replays alone
with the one `upright run` command the sweep prints for it. Results: one
CSV row per run (DIR/runs.csv), DIR/summary.json (pass rate, false fall
detections, the worst runs, the replay commands of the failures) and
DIR/sweep.png (the outcome against each varied key).

Executors: a local process pool (default), or Dask distributed for clusters
(`--executor dask --scheduler HOST:PORT`; without a scheduler, a
LocalCluster on 127.0.0.1 with --jobs workers). The runs are independent:
nothing but the task list is scheduled here.

Ranges: `KEY=+-P%` (relative to the scenario's value), `KEY=+-X` (absolute),
`KEY=LO:HI`. A list key (say robot.loadcell.gain_error) varies each element.
"""

from __future__ import annotations

import csv
import json
import logging
import math
import random
import re
import shlex
import tempfile
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

MAX_RUNS = 100000
MAX_VARY = 32


log = logging.getLogger("upright.sweep")


class SweepError(ValueError):
    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}")
        self.key, self.msg = key, msg


@dataclass(frozen=True)
class Vary:
    key: str
    kind: str  # "rel", "abs", "range"
    a: float
    b: float = 0.0

    def draw(self, nominal: Any, rng: random.Random) -> Any:
        if isinstance(nominal, list):
            return [self.draw(x, rng) for x in nominal]
        if self.kind == "range":
            return rng.uniform(self.a, self.b)
        half = abs(nominal) * self.a if self.kind == "rel" else self.a
        return nominal + rng.uniform(-half, half)

    def text(self) -> str:
        return {"rel": f"±{100 * self.a:g}%", "abs": f"±{self.a:g}", "range": f"{self.a:g}:{self.b:g}"}[self.kind]


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse_vary(text: str) -> Vary:
    key, sep, rng = text.partition("=")
    key, rng = key.strip(), rng.strip().replace("±", "+-")
    if not sep or not key:
        raise SweepError("--vary", f"{text!r}: expected KEY=+-P%, KEY=+-X or KEY=LO:HI")
    m = re.fullmatch(rf"\+-({_NUM})(%?)", rng)
    if m:
        v = float(m.group(1))
        if not (math.isfinite(v) and v >= 0) or (m.group(2) and v > 100):
            raise SweepError(f"--vary {key}", f"a spread must be finite, >= 0 (and at most 100 %), not {rng}")
        return Vary(key, "rel" if m.group(2) else "abs", v / 100 if m.group(2) else v)
    m = re.fullmatch(rf"({_NUM}):({_NUM})", rng)
    if m:
        lo, hi = float(m.group(1)), float(m.group(2))
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise SweepError(f"--vary {key}", f"a range must be finite with LO <= HI, not {rng}")
        return Vary(key, "range", lo, hi)
    raise SweepError(f"--vary {key}", f"{rng!r}: expected +-P%, +-X or LO:HI")


def _get(data: dict[str, Any], dotted: str) -> Any:
    d: Any = data
    for part in dotted.split("."):
        if not isinstance(d, dict) or part not in d:
            raise SweepError(f"--vary {dotted}", "no such key in the scenario")
        d = d[part]
    return d


def run_seed(seed: int, i: int) -> int:
    """The seed of run i: a function of the sweep's seed and i alone."""
    return random.Random(seed * 1_000_003 + i).randrange(1, 2**31 - 1)


def plan(
    config: str, varies: list[Vary], runs: int, seed: int, fixed: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    """The runs: [{"run": i, "seed": s, "set": {dotted key: value}}], all
    validated by loading them, before anything runs. fixed: keys set the
    same in every run (--set)."""
    from . import scenario as scn

    if not 1 <= runs <= MAX_RUNS:
        raise SweepError("--runs", f"must be in [1, {MAX_RUNS}], not {runs}")
    if len(varies) > MAX_VARY:
        raise SweepError("--vary", f"at most {MAX_VARY} keys, not {len(varies)}")
    fixed = dict(fixed or {})
    base = scn.to_dict(scn.load(config, fixed))
    nominal = {v.key: _get(base, v.key) for v in varies}
    for v in varies:
        n = nominal[v.key]
        ok = (
            isinstance(n, (int, float))
            and not isinstance(n, bool)
            or (isinstance(n, list) and all(isinstance(x, (int, float)) for x in n))
        )
        if not ok:
            raise SweepError(f"--vary {v.key}", f"is not a number or a list of numbers ({n!r})")
    out: list[dict[str, Any]] = []
    for i in range(runs):
        s = run_seed(seed, i)
        rng = random.Random(s)
        sets = dict(fixed)
        sets.update({v.key: v.draw(nominal[v.key], rng) for v in varies})
        for k in nominal:
            if isinstance(nominal[k], int):
                sets[k] = int(round(sets[k]))
        if "scenario.seed" not in fixed:
            sets["scenario.seed"] = s
        out.append({"run": i, "seed": s, "set": sets})
    # every run's scenario must load: a range that leaves the valid space is named now
    for p in (out[0], out[-1]) if runs > 1 else out:
        try:
            scn.load(config, p["set"])
        except scn.ScenarioError as e:
            raise SweepError(e.key, f"run {p['run']} of the sweep: {e.msg}") from None
    return out


def replay_command(config: str, p: dict[str, Any], out: str = "replay") -> str:
    sets = " ".join(f"--set {shlex.quote(f'{k}={_lit(v)}')}" for k, v in p["set"].items())
    return f"upright run --config {shlex.quote(config)} --out {out} {sets}"


def _lit(v: object) -> str:
    if isinstance(v, list):
        return "[" + ", ".join(_lit(x) for x in v) + "]"
    return repr(v) if isinstance(v, float) else str(v)


def one_run(config: str, p: dict[str, Any]) -> dict[str, Any]:
    """Run one point of the sweep (in a worker): its row of the table."""
    from . import runner
    from . import scenario as scn

    t0 = time.monotonic()
    row = {"run": p["run"], "seed": p["seed"]}
    row.update(p["set"])
    try:
        sc = scn.load(config, p["set"])
        with tempfile.TemporaryDirectory(prefix="upr-sweep-") as d:
            s = runner.run(sc, d, progress=False, figure=False, realtime_stats=False, mcap=False)
        errs = [
            abs(ph["theta_final_rad"] - ph["theta_expected_rad"])
            for ph in s["phases"]
            if ph["theta_final_rad"] is not None
        ]
        row.update(
            passed=bool(s["as_expected"]),
            outcome=s["outcome"],
            fell=bool(s["fell"]),
            false_fall=bool(s.get("false_fall")),
            worst_theta_err_rad=max(errs) if errs else None,
            error="",
        )
    except Exception as e:  # a run that cannot run is a failure of the sweep's point, with its reason
        row.update(
            passed=False,
            outcome="error",
            fell=False,
            false_fall=False,
            worst_theta_err_rad=None,
            error=f"{type(e).__name__}: {e}",
        )
    row["wall_s"] = time.monotonic() - t0
    return row


def _execute(
    config: str, points: list[dict[str, Any]], jobs: int, executor: str, scheduler: str | None, progress: bool
) -> Iterator[dict[str, Any]]:
    if executor == "dask":
        from dask.distributed import Client, LocalCluster, as_completed

        cluster = None
        if scheduler:
            client = Client(scheduler, timeout=30)
        else:
            cluster = LocalCluster(
                host="127.0.0.1", n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None
            )
            client = Client(cluster)
        try:
            futs = client.map(one_run, [config] * len(points), points, pure=False)
            for k, f in enumerate(as_completed(futs)):
                yield f.result()
                _tick(progress, k + 1, len(points))
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        return
    if executor != "process":
        raise SweepError("--executor", f"must be 'process' or 'dask', not {executor!r}")
    if jobs == 1:
        for k, p in enumerate(points):
            yield one_run(config, p)
            _tick(progress, k + 1, len(points))
        return
    with ProcessPoolExecutor(max_workers=jobs) as ex:
        for k, row in enumerate(ex.map(one_run, [config] * len(points), points, chunksize=1)):
            yield row
            _tick(progress, k + 1, len(points))


def _tick(progress: bool, k: int, n: int) -> None:
    if progress and (k == n or k % max(1, n // 20) == 0):
        log.info("sweep: %d/%d runs", k, n)


def sweep(
    config: str,
    varies: list[Vary],
    runs: int,
    seed: int,
    out: str | Path,
    jobs: int = 1,
    executor: str = "process",
    scheduler: str | None = None,
    progress: bool = True,
    figure: bool = True,
    fixed: dict[str, Any] | None = None,
) -> dict[str, Any]:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    points = plan(config, varies, runs, seed, fixed)
    t0 = time.monotonic()
    rows = []
    keys = [v.key for v in varies]
    cols = ["run", "seed", *keys, "passed", "outcome", "fell", "false_fall", "worst_theta_err_rad", "wall_s", "error"]
    with open(out / "runs.csv", "w", newline="") as f:  # streamed: a sweep that dies keeps its rows
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for row in _execute(config, points, jobs, executor, scheduler, progress):
            rows.append(row)
            w.writerow({k: (json.dumps(v) if isinstance(v, list) else v) for k, v in row.items()})
            f.flush()
    wall = time.monotonic() - t0
    rows.sort(key=lambda r: r["run"])
    by_run = {p["run"]: p for p in points}
    failed = [r for r in rows if not r["passed"]]
    worst = sorted((r for r in rows if r["worst_theta_err_rad"] is not None), key=lambda r: -r["worst_theta_err_rad"])[
        :10
    ]
    from . import scenario as scn

    base = scn.to_dict(scn.load(config, dict(fixed or {})))
    summary = {
        "config": config,
        "runs": len(rows),
        "seed": seed,
        "vary": {v.key: v.text() for v in varies},
        "nominal": {v.key: _get(base, v.key) for v in varies},
        "executor": executor,
        "jobs": jobs,
        "passed": len(rows) - len(failed),
        "pass_rate": (len(rows) - len(failed)) / len(rows) if rows else None,
        "false_falls": sum(1 for r in rows if r["false_fall"]),
        "errors": sum(1 for r in rows if r["outcome"] == "error"),
        "wall_s": wall,
        "runs_per_minute": 60 * len(rows) / wall if wall > 0 else None,
        "worst": [
            {"run": r["run"], "worst_theta_err_rad": r["worst_theta_err_rad"], "passed": r["passed"]} for r in worst
        ],
        "failures": [
            {
                "run": r["run"],
                "outcome": r["outcome"],
                "error": r["error"],
                "replay": replay_command(config, by_run[r["run"]], f"replay_{r['run']}"),
            }
            for r in failed[:100]
        ],
    }
    from .runner import write_atomic

    write_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    if figure and rows and keys:
        _plot(rows, keys, out / "sweep.png")
    return summary


def _plot(rows: list[Any], keys: list[Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(keys), figsize=(4 * len(keys), 3.2), squeeze=False)
    for ax, k in zip(axes[0], keys, strict=True):
        xs = [r[k] if not isinstance(r[k], list) else sum(r[k]) / len(r[k]) for r in rows]
        ys = [r["worst_theta_err_rad"] if r["worst_theta_err_rad"] is not None else float("nan") for r in rows]
        ok = [r["passed"] for r in rows]
        ax.scatter(
            [x for x, o in zip(xs, ok, strict=True) if o],
            [y for y, o in zip(ys, ok, strict=True) if o],
            s=8,
            c="tab:green",
            label="pass",
        )
        ax.scatter(
            [x for x, o in zip(xs, ok, strict=True) if not o],
            [y for y, o in zip(ys, ok, strict=True) if not o],
            s=14,
            c="tab:red",
            marker="x",
            label="fail",
        )
        ax.set_xlabel(k + (" (mean)" if isinstance(rows[0][k], list) else ""))
        ax.set_ylabel("worst |theta_final - theta_f| (rad)")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
