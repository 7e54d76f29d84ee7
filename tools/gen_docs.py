#!/usr/bin/env python3
"""The figures in README.md and docs/, generated from their results files.

Every figure the documents quote lives between two markers,

    <!-- generated: NAME -->
    ...
    <!-- end: NAME -->

and is rendered here from one source:

  at-a-glance    (README) the claims passed (docs/reproduction/results.json),
                 each performance goal against its figure (bench/results.json),
                 the reliability checks' statuses (docs/reliability.md's table)
  example        (README) lib/examples/minimal_q.c, as it is in the file
  lib-sizes      (README, docs/library.md) flash and state of each library
                 variant (bench/results.json, section sizes)
  image-sizes    (docs/firmware.md) flash and RAM of each firmware image (the same)
  bench-tables   (docs/performance.md) every table of make bench (tools/bench.py)
  scenario-keys  (docs/scenarios.md) every scenario key with its type and
                 default, from the dataclasses the loader validates against
  run-outputs    (docs/scenarios.md) what a run leaves: the docstring of upright/hil/runner/__init__.py
  faults-reference  (docs/reliability.md) every fault kind and expectation key:
                 the docstring of upright/hil/faults/__init__.py
  tier-times     (docs/testing.md) what each tier of make test took
                 (docs/test_times.json, from build/test_times.json)
  sweeps, soak   (docs/reliability.md) what make sweep and make soak last
                 measured (docs/reliability/results.json, tools/docs_reliability.py)
  fuzz-runs      (docs/fuzzing.md) what make fuzz last ran (the same file)
  fault-runs     (docs/reliability.md) what each fault scenario last measured
                 (make faults-report, the same file)

  tools/gen_docs.py            rewrite the blocks in place
  tools/gen_docs.py --check    exit 1 if a committed block differs from its
                               source (tests/py/test_docs.py runs it)
  tools/gen_docs.py --tier-times build/test_times.json
                               take a make test run's times first
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
import shutil
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

BLOCK = re.compile(r"(<!-- generated: ([\w-]+) -->\n)(.*?)(<!-- end: \2 -->)", re.S)


def _load(rel: str) -> Any:
    return json.loads((ROOT / rel).read_text())


def _status_counts() -> tuple[int, int]:
    """(green, all) rows of docs/reliability.md's checks table."""
    rows = [
        line for line in (ROOT / "docs" / "reliability.md").read_text().splitlines() if re.match(r"^\| \d+ \|", line)
    ]
    green = sum(1 for r in rows if r.rstrip(" |").split("|")[-1].strip().startswith("green"))
    return green, len(rows)


def goal_rows(bench: dict[str, Any]) -> list[tuple[str, str, str, bool]]:
    """(what, measured, goal, met) for every goal make bench states."""
    import bench as B

    out = []
    mcu = bench.get("mcu", {})
    names = {"m4": "Cortex-M4F", "m0": "Cortex-M0"}
    for key, goal in B.GOALS.items():
        parts = key.split(".")
        if parts[0] == "mcu" and parts[2] == "q":
            v = mcu[parts[1]]["paths"]["q"]["nominal"]["instructions"]
            out.append((f"{names[parts[1]]} fixed-point step, instructions", f"{v}", f"≤ {goal}", v <= goal))
        elif parts[0] == "mcu" and parts[2] == "tick":
            v = mcu[parts[1]]["paths"]["tick"][parts[3]]["instructions"]
            out.append((f"{names[parts[1]]} firmware tick ({parts[3]}), instructions", f"{v}", f"≤ {goal}", v <= goal))
        elif key == "rig.realtime_factor":
            v = bench["rig"]["realtime_factor"]
            out.append(("physics alone, real-time factor", f"{v:.0f}×", f"≥ {goal:.0f}×", v >= goal))
    loops = bench.get("loops", {})
    for name, goal in loops.get("goals", {}).items():
        if isinstance(loops.get(name), dict):
            v = loops[name]["realtime_factor"]
            out.append((f"lockstep loop, {name}", f"{v:.2f}×", f"≥ {goal:.0f}×", v >= goal))
    vc = bench.get("vcan", {})
    if isinstance(vc.get("lockstep"), dict):
        v, goal = vc["lockstep"]["realtime_factor"], vc["goal_lockstep"]
        out.append(("lockstep loop, SIL over vcan (emulated guest)", f"{v:.2f}×", f"≥ {goal:.0f}×", v >= goal))
    return out


def at_a_glance() -> str:
    repro = _load("docs/reproduction/results.json")
    claims = repro["claims"]
    passed = sum(1 for c in claims if c["passed"])
    bench = _load("bench/results.json")
    goals = goal_rows(bench)
    met = sum(1 for g in goals if g[3])
    green, checks = _status_counts()
    lines = [
        f"- **The paper, claim by claim:** {passed} of {len(claims)} claims pass on the simulated bench "
        f"({repro['runs']} simulations; [report](docs/reproduction/report.md)).",
        f"- **Reliability:** {green} of {checks} checks green ([docs/reliability.md](docs/reliability.md)).",
        f"- **Performance:** {met} of {len(goals)} goals met ([docs/performance.md](docs/performance.md)):",
        "",
        "| figure | measured | goal | met |",
        "|---|---|---|---|",
    ]
    lines += [f"| {w} | {v} | {g} | {'yes' if m else 'no'} |" for w, v, g, m in goals]
    return "\n".join(lines)


def example() -> str:
    return "```c\n" + (ROOT / "lib" / "examples" / "minimal_q.c").read_text() + "```"


def _sizes() -> dict[str, Any]:
    s = _load("bench/results.json").get("sizes")
    if not isinstance(s, dict):
        raise SystemExit("gen_docs: bench/results.json has no sizes section: tools/bench.py --only sizes --merge")
    return s


def lib_sizes() -> str:
    lines = ["| variant | flash (B) | RAM: state struct (B) |", "|---|---|---|"]
    lines += [f"| {r['variant']} | {r['flash_bytes']} | {r['state_bytes']} |" for r in _sizes()["lib"]]
    return "\n".join(lines)


def image_sizes() -> str:
    lines = ["| image | flash (B) | RAM (B, incl. stack) |", "|---|---|---|"]
    lines += [
        f"| `{r['image']}` ({r['variant']}) | {r['flash_bytes']} | {r['ram_bytes']} |" for r in _sizes()["images"]
    ]
    return "\n".join(lines)


def bench_tables() -> str:
    import bench as B

    res = _load("bench/results.json")
    head = f"From `bench/results.json`: {res['machine']['cpu']}, {res['machine']['cores']} cores."
    return head + "\n\n" + B.table(res)


def _type_name(f: dataclasses.Field[Any]) -> str:
    t = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", str(f.type))
    return t.replace("|", "or")


def _default(f: dataclasses.Field[Any]) -> str:
    if f.default is not dataclasses.MISSING:
        v = f.default
    elif f.default_factory is not dataclasses.MISSING:
        v = f.default_factory()
    else:
        return "(required)"
    if dataclasses.is_dataclass(v):
        return "(section)"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    if v is None:
        return "unset"
    return json.dumps(v) if isinstance(v, (list, dict, tuple)) else repr(v)


def scenario_keys() -> str:
    from upright.hil import scenario as scn

    rows = ["| key | type | default |", "|---|---|---|"]

    def walk(obj: Any, prefix: str) -> None:
        for f in dataclasses.fields(obj):
            if f.name in ("source",) and not prefix:
                continue
            v = getattr(obj, f.name)
            if dataclasses.is_dataclass(v) and not isinstance(v, type):
                walk(v, f"{prefix}{f.name}.")
            else:
                rows.append(f"| `{prefix}{f.name}` | {_type_name(f)} | `{_default(f)}` |")

    walk(scn.Scenario(), "")
    return "\n".join(rows)


def faults_reference() -> str:
    from upright.hil import faults

    doc = (faults.__doc__ or "").strip()
    return "```text\n" + doc + "\n```"


def run_outputs() -> str:
    from upright.hil import runner

    doc = runner.__doc__ or ""
    part = doc[doc.index("What a run leaves") :].strip()
    return "```text\n" + part + "\n```"


def tier_times() -> str:
    t = _load("docs/test_times.json")
    lines = ["| tier | wall time (s) |", "|---|---|"]
    failed = set(str(t.get("failed", "")).split())
    lines += [f"| `{k}` | {v}{' (failed)' if k in failed else ''} |" for k, v in t["tiers"].items()]
    lines.append(f"| **make test**, setup included | **{t['total_s']}** |")
    return f"A run from a fresh clone on {t['machine']}:\n\n" + "\n".join(lines)


import docs_reliability as DR  # noqa: E402

RENDER: dict[str, Callable[[], str]] = {
    "sweeps": DR.sweeps,
    "soak": DR.soak,
    "fuzz-runs": DR.fuzz_runs,
    "fault-runs": DR.fault_runs,
    "at-a-glance": at_a_glance,
    "example": example,
    "lib-sizes": lib_sizes,
    "image-sizes": image_sizes,
    "bench-tables": bench_tables,
    "scenario-keys": scenario_keys,
    "tier-times": tier_times,
    "faults-reference": faults_reference,
    "run-outputs": run_outputs,
}
DOCUMENTS = [
    "README.md",
    "docs/library.md",
    "docs/firmware.md",
    "docs/performance.md",
    "docs/scenarios.md",
    "docs/testing.md",
    "docs/reliability.md",
    "docs/fuzzing.md",
]


def render(text: str, cache: dict[str, str]) -> str:
    """The text with every generated block rendered anew."""

    def one(m: re.Match[str]) -> str:
        name = m.group(2)
        if name not in RENDER:
            raise SystemExit(f"gen_docs: unknown block {name!r}; known: {', '.join(RENDER)}")
        if name not in cache:
            cache[name] = RENDER[name]()
        return f"{m.group(1)}{cache[name]}\n{m.group(4)}"

    return BLOCK.sub(one, text)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if a committed block differs from its source")
    ap.add_argument("--tier-times", type=Path, help="a make test run's build/test_times.json, taken first")
    a = ap.parse_args()
    if a.tier_times:
        shutil.copy(a.tier_times, ROOT / "docs" / "test_times.json")
    cache: dict[str, str] = {}
    stale = []
    for rel in DOCUMENTS:
        p = ROOT / rel
        text = p.read_text()
        new = render(text, cache)
        if new != text:
            stale.append(rel)
            if not a.check:
                p.write_text(new)
    if a.check and stale:
        print(f"gen_docs: generated figures differ from their sources in {', '.join(stale)}: run tools/gen_docs.py")
        return 1
    print(
        f"gen_docs: {'checked' if a.check else 'rendered'} {len(DOCUMENTS)} documents"
        + (f", rewrote {stale}" if stale and not a.check else "")
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
