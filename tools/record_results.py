#!/usr/bin/env python3
"""Keep what the long runs measured in docs/reliability/results.json.

The long runs (make sweep, make soak, make fuzz) are not part of make test;
what they last measured is committed here, and tools/gen_docs.py renders
docs/reliability.md's and docs/fuzzing.md's figures from this file, never
from a hand-typed number.

  tools/record_results.py sweep NAME DIR     DIR/summary.json and DIR/runs.csv
                                             of upright sweep, as sweeps.NAME
  tools/record_results.py soak DIR           DIR/soak.json of upright soak
  tools/record_results.py fuzz DIR T [T...]  libFuzzer's final stats in
                                             DIR/T.log of each target T
  tools/record_results.py faults DIR [DIR...]
                                             each fault scenario's run: its
                                             summary's fault rows, as faults.NAME

Each section also records the machine, the date and the commit it ran on.
"""

from __future__ import annotations

import argparse
import csv
import datetime as dt
import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "reliability" / "results.json"
sys.path.insert(0, str(ROOT / "tools"))


def _provenance(command: str) -> dict[str, Any]:
    import bench_common

    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True, timeout=10
        ).stdout.strip()
    except (OSError, subprocess.TimeoutExpired):
        commit = ""
    return {
        "command": command,
        "date": dt.date.today().isoformat(),
        "commit": commit or "unknown",
        "machine": bench_common.machine_info(),
    }


def _num(v: str) -> Any:
    try:
        return json.loads(v)
    except ValueError:
        return v


def sweep_record(d: Path, command: str) -> dict[str, Any]:
    s = json.loads((d / "summary.json").read_text())
    with open(d / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    keys = list(s["vary"])
    failed = [r for r in rows if r["passed"] != "True"]
    errs = [float(r["worst_theta_err_rad"]) for r in rows if r["worst_theta_err_rad"] not in ("", "None")]
    return {
        **_provenance(command),
        "config": s["config"],
        "seed": s["seed"],
        "vary": s["vary"],
        "nominal": s.get("nominal", {}),
        "runs": s["runs"],
        "passed": s["passed"],
        "false_falls": s["false_falls"],
        "errors": s["errors"],
        "jobs": s["jobs"],
        "runs_per_minute": s["runs_per_minute"],
        "worst_theta_err_rad": max(errs) if errs else None,
        "failures": [
            {
                "run": int(r["run"]),
                "outcome": r["outcome"],
                "fell": r["fell"] == "True",
                "worst_theta_err_rad": _num(r["worst_theta_err_rad"]),
                "drawn": {k: _num(r[k]) for k in keys},
            }
            for r in failed
        ],
    }


SOAK_KEYS = (
    "seconds",
    "seed",
    "passed",
    "faults",
    "faults_failed",
    "by_kind",
    "outcome",
    "unexplained_resets",
    "uptime_ms_end",
    "integrator_drift_nm",
    "integrator_scatter_nm",
    "quiet_stretches",
    "hwm_kb_end",
    "hwm_growth_kb_after_1min",
    "wall_s",
    "real_time_factor",
    "counters",
)


def soak_record(d: Path, command: str) -> dict[str, Any]:
    s = json.loads((d / "soak.json").read_text())
    missing = [k for k in SOAK_KEYS if k not in s]
    if missing:
        raise SystemExit(f"record_results: {d / 'soak.json'} lacks {', '.join(missing)}")
    return {**_provenance(command), **{k: s[k] for k in SOAK_KEYS}}


STAT = re.compile(r"^stat::(\w+):\s*(\d+)", re.M)
DONE = re.compile(r"^#(\d+)\s+DONE\s+cov: (\d+) ft: (\d+) corp: (\d+)/", re.M)


def fuzz_record(d: Path, target: str, command: str) -> dict[str, Any]:
    log = (d / f"{target}.log").read_text(errors="replace")
    stats = {k: int(v) for k, v in STAT.findall(log)}
    done = DONE.findall(log)
    if "number_of_executed_units" not in stats or not done:
        raise SystemExit(f"record_results: {d / (target + '.log')} has no final stats (did the run finish?)")
    findings = len(re.findall(r"^(==\d+==ERROR|SUMMARY: |.*deadly signal)", log, re.M))
    _, cov, ft, corp = (int(x) for x in done[-1])
    return {
        **_provenance(command),
        "inputs": stats["number_of_executed_units"],
        "execs_per_s": stats.get("average_exec_per_sec"),
        "peak_rss_mb": stats.get("peak_rss_mb"),
        "coverage_edges": cov,
        "features": ft,
        "corpus": corp,
        "findings": findings,
    }


def faults_record(d: Path, command: str) -> dict[str, Any]:
    s = json.loads((d / "summary.json").read_text())
    rows = [
        {
            "kind": r["kind"],
            "target": r.get("target"),
            "at_s": r["at_s"],
            "passed": r["passed"],
            "checks": [{k: c[k] for k in ("check", "expected", "measured", "passed")} for c in r["checks"]],
        }
        for r in s["faults"]
    ]
    return {
        **_provenance(command),
        "scenario": s["scenario"],
        "dut": s["dut"],
        "transport": s["transport"],
        "passed": s["passed"],
        "outcome": s["outcome"],
        "faults": rows,
    }


def merge(path: Path, where: list[str], value: dict[str, Any]) -> None:
    data: dict[str, Any] = json.loads(path.read_text()) if path.exists() else {"schema": 1}
    node = data
    for k in where[:-1]:
        node = node.setdefault(k, {})
    node[where[-1]] = value
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    tmp.replace(path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", type=Path, default=RESULTS)
    ap.add_argument("--command", default="", help="the command that ran, as the docs should quote it")
    sub = ap.add_subparsers(dest="what", required=True)
    p = sub.add_parser("sweep")
    p.add_argument("name")
    p.add_argument("dir", type=Path)
    p = sub.add_parser("soak")
    p.add_argument("dir", type=Path)
    p = sub.add_parser("fuzz")
    p.add_argument("dir", type=Path)
    p.add_argument("targets", nargs="+")
    p = sub.add_parser("faults")
    p.add_argument("dirs", type=Path, nargs="+")
    a = ap.parse_args(argv)
    if a.what == "sweep":
        merge(a.results, ["sweeps", a.name], sweep_record(a.dir, a.command or "make sweep"))
    elif a.what == "soak":
        merge(a.results, ["soak"], soak_record(a.dir, a.command or "make soak"))
    elif a.what == "fuzz":
        for t in a.targets:
            merge(a.results, ["fuzz", t], fuzz_record(a.dir, t, a.command or "make fuzz"))
    else:
        for d in a.dirs:
            merge(a.results, ["faults", d.name], faults_record(d, a.command or "make faults-report"))
    print(f"record_results: {a.what} -> {a.results.relative_to(ROOT) if a.results.is_relative_to(ROOT) else a.results}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
