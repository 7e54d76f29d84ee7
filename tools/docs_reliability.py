"""The long runs' figures for docs/reliability.md and docs/fuzzing.md, from
docs/reliability/results.json (tools/record_results.py writes it; make sweep,
make soak and make fuzz call that). Used by tools/gen_docs.py."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = "docs/reliability/results.json"

SWEEPS = {
    "envelope": "The robustness envelope",
    "wide_mass": "Beyond it, body mass ±10 %",
    "false_falls": "False fall detections",
}


def _results() -> dict[str, Any]:
    p = ROOT / RESULTS
    if not p.exists():
        raise SystemExit(f"gen_docs: {RESULTS} is missing: make sweep, make soak and make fuzz write it")
    return json.loads(p.read_text())


def _vary(key: str, text: str) -> str:
    return f"`{key}` " + text.replace("+-", "±").replace(":", " to ")


def _provenance(r: dict[str, Any]) -> str:
    m = r["machine"]
    return f"`{r['command']}` on {r['date']}, commit {r['commit'][:7]}, {m['cpu']} ({m['cores']} cores)"


def _failures(r: dict[str, Any]) -> str:
    f = r["failures"]
    if not f:
        return ""
    parts = []
    for key, nominal in r.get("nominal", {}).items():
        if not isinstance(nominal, (int, float)) or nominal == 0:
            continue
        rel = [100.0 * (x["drawn"][key] / nominal - 1.0) for x in f if isinstance(x["drawn"].get(key), (int, float))]
        if rel and (min(rel) > 0 or max(rel) < 0):  # only what every failure shares, on one side of the nominal
            parts.append(f"`{key}` {min(rel):+.1f} to {max(rel):+.1f} % of nominal")
    errs = [x["worst_theta_err_rad"] for x in f if isinstance(x["worst_theta_err_rad"], (int, float))]
    fell = sum(1 for x in f if x["fell"])
    text = f" The {len(f)} failures: " + ("; ".join(parts) + "; " if parts else "")
    text += f"{fell} fell"
    if errs:
        text += f", worst error {min(errs):.3f} to {max(errs):.3f} rad"
    return text + "."


def sweeps() -> str:
    res = _results().get("sweeps", {})
    lines = []
    for name, title in SWEEPS.items():
        r = res.get(name)
        if r is None:
            lines.append(f"- **{title}:** not recorded yet (`make sweep`).")
            continue
        varied = ", ".join(_vary(k, v) for k, v in r["vary"].items())
        pct = 100.0 * r["passed"] / r["runs"] if r["runs"] else 0.0
        worst = r["worst_theta_err_rad"]
        lines.append(
            f"- **{title}** (`{r['config']}`, seed {r['seed']}; {varied}): **{r['passed']} of {r['runs']} passed** "
            f"({pct:.1f} %), worst error {worst:.3f} rad, {r['false_falls']} false fall detections, "
            f"{r['errors']} errors, {r['runs_per_minute']:.0f} runs a minute on {r['jobs']} "
            f"worker{'s' if r['jobs'] != 1 else ''}." + _failures(r) + f" ({_provenance(r)}.)"
        )
    return "\n".join(lines)


def soak() -> str:
    r = _results().get("soak")
    if r is None:
        return "Not recorded yet (`make soak`)."
    c = r["counters"]
    held = "every expected response held" if r["faults_failed"] == 0 else f"{r['faults_failed']} responses failed"
    kinds = ", ".join(f"{k} {n}" for k, n in sorted(r["by_kind"].items()))
    growth = r["hwm_growth_kb_after_1min"]
    return (
        f"{r['seconds']:.0f} s of the node's time, seed {r['seed']} ({_provenance(r)}), "
        f"{r['wall_s']:.0f} s of wall time ({r['real_time_factor']:.1f}× real time): "
        f"**{r['faults']} faults, {held}** ({kinds}); the run {r['outcome']}, "
        f"{r['unexplained_resets']} unexplained resets (the node's uptime ran to {r['uptime_ms_end']} ms); "
        f"integrator drift {1000 * r['integrator_drift_nm']:.1f} mN·m over the run "
        f"(scatter {1000 * r['integrator_scatter_nm']:.1f} mN·m over {r.get('quiet_stretches', 'its')} quiet stretches); "
        f"the firmware's resident set {r['hwm_kb_end']} kB, "
        f"{'not measured' if growth is None else f'{growth} kB'} growth after the first minute. "
        f"The node counted {c.get('rej_range', 0)} out-of-range samples, {c.get('rej_glitch', 0)} glitches, "
        f"{c.get('stale_events', 0)} stuck-cell events and {c.get('gaps', 0)} gaps, each one a fault it was given. "
        f"Verdict: **{'passed' if r['passed'] else 'failed'}**."
    )


def fault_runs() -> str:
    res = _results().get("faults", {})
    if not res:
        return "Not recorded yet (`make faults-report`)."
    first = next(iter(res.values()))
    lines = [
        f"Each shipped fault scenario on the serial link, SIL ({_provenance(first)}):",
        "",
        "| scenario | fault | check | expected | measured | |",
        "|---|---|---|---|---|---|",
    ]
    for name, r in sorted(res.items()):
        for f in r["faults"]:
            where = f"{f['kind']} {f['target'] or ''} at {f['at_s']:g} s".replace("  ", " ")
            for c in f["checks"]:
                ok = "passed" if c["passed"] else "**failed**"
                cells = [c["check"], c["expected"], c["measured"]]
                check, expected, measured = (x.replace("|", "\\|") for x in cells)  # a cell's own bars
                lines.append(f"| `{name}` | {where} | {check} | {expected} | {measured} | {ok} |")
    return "\n".join(lines)


def fuzz_runs() -> str:
    res = _results().get("fuzz", {})
    if not res:
        return "Not recorded yet (`make fuzz`)."
    lines = [
        "| target | inputs | findings | executions a second | edges | corpus | run |",
        "|---|---|---|---|---|---|---|",
    ]
    for t, r in sorted(res.items()):
        lines.append(
            f"| `{t}` | {r['inputs']:,} | {r['findings']} | {r['execs_per_s']} | {r['coverage_edges']} | "
            f"{r['corpus']} | {_provenance(r)} |"
        )
    return "\n".join(lines)
