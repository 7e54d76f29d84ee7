#!/usr/bin/env python3
"""make bench: every benchmark figure in one run, each beside its baseline.

Benchmarks measure and report; nothing here asserts a time (these machines
are shared and noisy). A section fails only when it cannot produce its figure
(a tool missing, a program that did not finish, two counting methods that
disagree).

Sections:
  sizes flash and RAM of each library variant and each firmware image, as
        make cross builds them (arm-none-eabi-size; the state structs' sizeof)
  mcu   instructions and stack per control step on the Cortex-M4 and the
        Cortex-M0 by emulation (tools/bench_mcu.py), beside a plain PID step,
        and per firmware tick (CAN and MAVLink)
  rig   the physics alone, real-time factor (tools/bench_rig.py)
  loops the whole lockstep loop's real-time factor in-process, SIL over a
        pty, PIL on the mps2 (M4) and the micro:bit (M0)
  realtime  the 1 kHz wall-clock loop over the pty: latency percentiles,
        deadline misses, histogram; default scheduler and SCHED_FIFO+mlockall
  sweep upright sweep's runs per minute on 1 and 2 workers and on Dask
  profile  cProfile of the in-process and SIL loops -> bench/profile_*.txt
  vcan  over SocketCAN vcan0: the lockstep loop's real-time factor, and the
        1 kHz wall-clock loop as over the pty (both policies). This kernel
        has no CAN, so it boots the vcan tier's emulated guest
        (tools/vcan_tier.sh with VCAN_RUN) and measures from inside that
        run; on a host with vcan, the SIL firmware on the host's vcan0.
        Not in --quick (the guest takes a minute to boot).

Writes bench/results.json (or --out) and prints a table; --merge keeps the
sections of an existing results file that this run did not measure (and
says which were merged when). tools/gen_docs.py renders the documents'
figures from the file. --quick runs the
short version (make test checks that it runs and writes valid JSON).
--check FILE compares this run with a committed results file within each
figure's noise band and exits 1 on a regression: for developers before a
merge, never part of make test.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from bench_common import BAND_EXACT, BAND_TIMING, GOALS, PLACEMENTS, SCHEMA, machine_info  # noqa: E402
from bench_loops import section_loops, section_realtime, section_vcan  # noqa: E402
from bench_sections import section_mcu, section_profile, section_rig, section_sizes, section_sweep  # noqa: E402
from bench_table import table  # noqa: E402

SECTIONS = {
    "sizes": section_sizes,
    "mcu": section_mcu,
    "rig": section_rig,
    "loops": section_loops,
    "realtime": section_realtime,
    "sweep": section_sweep,
    "profile": section_profile,
    "vcan": section_vcan,
}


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
    loops = res.get("loops")
    if isinstance(loops, dict):
        for name in PLACEMENTS:
            if isinstance(loops.get(name), dict):
                flat[f"loops.{name}.realtime_factor"] = (float(loops[name]["realtime_factor"]), BAND_TIMING)
    vc = res.get("vcan")
    if isinstance(vc, dict) and isinstance(vc.get("lockstep"), dict):
        flat["vcan.lockstep.realtime_factor"] = (float(vc["lockstep"]["realtime_factor"]), BAND_TIMING)
    sw = res.get("sweep")
    if isinstance(sw, dict):
        for label in ("process_1", "process_2", "dask_2"):
            if isinstance(sw.get(label), dict):
                flat[f"sweep.{label}.runs_per_minute"] = (float(sw[label]["runs_per_minute"]), BAND_TIMING)
    return flat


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
        # larger is better for real-time factors and throughput; everything else is a cost
        higher_better = name.endswith(("realtime_factor", "runs_per_minute"))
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
    ap.add_argument("--merge", action="store_true", help="keep the sections of --out that this run does not measure")
    args = ap.parse_args()
    wanted = [s for s in args.only.split(",") if s]
    unknown = [s for s in wanted if s not in SECTIONS]
    if unknown:
        print(f"bench: unknown section(s) {', '.join(unknown)}; known: {', '.join(SECTIONS)}", file=sys.stderr)
        return 2
    res: dict[str, object] = {
        "schema": SCHEMA,
        "date": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d"),
        "quick": args.quick,
        "machine": machine_info(),
        "goals": GOALS,
    }
    failed = []
    for name in wanted:
        t0 = time.monotonic()
        try:
            res[name] = SECTIONS[name](args.quick)
        except Exception as e:  # a section that cannot measure is recorded as such, and the run fails
            print(f"bench: section {name} failed: {type(e).__name__}: {e}", file=sys.stderr)
            res[name] = {"error": f"{type(e).__name__}: {e}"}
            failed.append(name)
        print(f"bench: {name} in {time.monotonic() - t0:.1f} s", file=sys.stderr)
    if args.merge and args.out.exists():
        old = json.loads(args.out.read_text())
        merged = {**old.get("merged", {}), **{name: res["date"] for name in wanted}}
        res = {**old, **{name: res[name] for name in wanted}, "merged": merged}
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
