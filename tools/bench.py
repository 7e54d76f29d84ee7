#!/usr/bin/env python3
"""make bench: every benchmark figure in one run, each beside its baseline.

Benchmarks measure and report; nothing here asserts a time (these machines
are shared and noisy). A section fails only when it cannot produce its figure
(a tool missing, a program that did not finish, two counting methods that
disagree).

Sections:
  mcu   instructions and stack per control step on the Cortex-M4 and the
        Cortex-M0 by emulation (tools/bench_mcu.py), beside a plain PID step,
        and per firmware tick (CAN and MAVLink)
  rig   the physics alone, real-time factor (tools/bench_rig.py)

Writes bench/results.json (or --out) and prints a table. --quick runs the
short version (make test checks that it runs and writes valid JSON).
--check FILE compares this run with a committed results file within each
figure's noise band and exits 1 on a regression: for developers before a
merge, never part of make test.
"""
from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import bench_mcu  # noqa: E402

SCHEMA = 1
# Goals from the performance work; the table shows each figure against them.
GOALS = {
    "mcu.m4.q.nominal": 150,
    "mcu.m0.q.nominal": 300,
    "mcu.m4.tick.can": 1500,
    "mcu.m4.tick.mavlink": 1500,
    "rig.realtime_factor": 100.0,
}
# Noise bands for --check: instruction counts come from emulation and are
# exact for one compiler; timings on a shared machine move by tens of percent.
BAND_EXACT = 0.0
BAND_TIMING = 0.35


def tool_version(cmd: list[str]) -> str:
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "missing"
    return out.splitlines()[0].strip() if out else "unknown"


def machine_info() -> dict[str, object]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": cpu, "cores": os.cpu_count(), "system": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "qemu": tool_version(["qemu-system-arm", "--version"]),
        "arm_gcc": tool_version(["arm-none-eabi-gcc", "--version"]),
    }


def section_mcu(quick: bool) -> dict[str, object]:
    del quick  # deterministic and a few seconds: the same in both modes
    out: dict[str, object] = {}
    for key in ("m4", "m0"):
        out[key] = bench_mcu.run_core(key)
    return out


def section_rig(quick: bool) -> dict[str, object]:
    import bench_rig

    seconds = 2.0 if quick else 10.0
    runs = [bench_rig.once(1, seconds) for _ in range(1 if quick else 3)]
    return {"realtime_factor": statistics.median(runs), "runs": runs, "sim_seconds_per_run": seconds,
            "what": "Box2D rig with a Python PD torque, 1 ms step, 1 sub-step; baseline: real time"}


SECTIONS = {"mcu": section_mcu, "rig": section_rig}


def figures(res: dict[str, object]) -> dict[str, tuple[float, float]]:
    """Flat name -> (value, noise band) for the table and --check."""
    flat: dict[str, tuple[float, float]] = {}
    mcu = res.get("mcu")
    if isinstance(mcu, dict):
        for core, r in mcu.items():
            for variant, paths in r["paths"].items():
                for name, p in paths.items():
                    flat[f"mcu.{core}.{variant}.{name}"] = (float(p["instructions"]), BAND_EXACT)
                    flat[f"mcu.{core}.{variant}.{name}.stack_bytes"] = (float(p["stack_bytes"]), BAND_EXACT)
    rig = res.get("rig")
    if isinstance(rig, dict):
        flat["rig.realtime_factor"] = (float(rig["realtime_factor"]), BAND_TIMING)
    return flat


def table(res: dict[str, object]) -> str:
    lines = []
    mcu = res.get("mcu")
    if isinstance(mcu, dict):
        lines.append("| core | variant | nominal | worst path | stack (B) | PID baseline | ratio to PID | goal |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for core, r in mcu.items():
            base_f = r["paths"]["pid_f32"]["nominal"]["instructions"]
            base_q = r["paths"]["pid_q31"]["nominal"]["instructions"]
            for variant in ("q", "f32"):
                paths = r["paths"][variant]
                nom = paths["nominal"]["instructions"]
                worst_name, worst = max(paths.items(), key=lambda kv: kv[1]["instructions"])
                stack = max(p["stack_bytes"] for p in paths.values())
                base = base_q if variant == "q" else base_f
                goal = GOALS.get(f"mcu.{core}.{variant}.nominal")
                lines.append(
                    f"| {r['core']} | {'fixed' if variant == 'q' else 'float'} | {nom} | "
                    f"{worst['instructions']} ({worst_name}) | {stack} | {base} "
                    f"({'pid_q31' if variant == 'q' else 'pid_f32'}) | {nom / base:.1f} | "
                    f"{'≤ ' + str(goal) if goal else '-'} |")
        lines.append("")
        lines.append("| core | firmware tick (decode, E2E, guard, step, encode) | instructions | stack (B) | goal |")
        lines.append("|---|---|---|---|---|")
        for core, r in mcu.items():
            for link, p in r["paths"].get("tick", {}).items():
                goal = GOALS.get(f"mcu.{core}.tick.{link}")
                lines.append(f"| {r['core']} | {link}, fixed point, lockstep | {p['instructions']} | "
                             f"{p['stack_bytes']} | {'≤ ' + str(goal) if goal else '-'} |")
    rig = res.get("rig")
    if isinstance(rig, dict):
        lines.append("")
        lines.append(f"physics alone: {rig['realtime_factor']:.1f}x real time (goal ≥ {GOALS['rig.realtime_factor']:.0f}x)")
    return "\n".join(lines)


def check(new: dict[str, object], old_path: Path) -> int:
    old = json.loads(old_path.read_text())
    a, b = figures(old), figures(new)
    bad = 0
    for name, (was, band) in sorted(a.items()):
        if name not in b:
            print(f"bench-check: {name}: missing from this run")
            bad += 1
            continue
        now = b[name][0]
        # larger is better only for real-time factors; everything else is a cost
        higher_better = name.endswith("realtime_factor")
        worse = (now < was * (1 - band)) if higher_better else (now > was * (1 + band))
        if worse:
            print(f"bench-check: {name}: {now:g} against {was:g} (band {band:.0%}): REGRESSION")
            bad += 1
        elif now != was:
            print(f"bench-check: {name}: {now:g} against {was:g} (band {band:.0%}): ok")
    print(f"bench-check: {len(a)} figures compared, {bad} regressions")
    return 1 if bad else 0


def main() -> int:
    ap = argparse.ArgumentParser(description="Upright benchmarks (they report, they assert nothing)")
    ap.add_argument("--quick", action="store_true", help="the short version, for make test")
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results.json")
    ap.add_argument("--only", default=",".join(SECTIONS), help=f"comma-separated sections: {', '.join(SECTIONS)}")
    ap.add_argument("--check", type=Path, help="compare with this results file within the noise bands")
    args = ap.parse_args()
    wanted = [s for s in args.only.split(",") if s]
    unknown = [s for s in wanted if s not in SECTIONS]
    if unknown:
        print(f"bench: unknown section(s) {', '.join(unknown)}; known: {', '.join(SECTIONS)}", file=sys.stderr)
        return 2
    res: dict[str, object] = {
        "schema": SCHEMA, "date": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d"),
        "quick": args.quick, "machine": machine_info(), "goals": GOALS,
    }
    failed = []
    for name in wanted:
        t0 = time.monotonic()
        try:
            res[name] = SECTIONS[name](args.quick)
        except (bench_mcu.BenchError, OSError, subprocess.CalledProcessError) as e:
            print(f"bench: section {name} failed: {e}", file=sys.stderr)
            res[name] = {"error": str(e)}
            failed.append(name)
        print(f"bench: {name} in {time.monotonic() - t0:.1f} s", file=sys.stderr)
    print(table(res))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
    tmp.replace(args.out)
    print(f"bench: wrote {args.out}")
    if failed:
        return 1
    if args.check:
        return check(res, args.check)
    return 0


if __name__ == "__main__":
    sys.exit(main())
