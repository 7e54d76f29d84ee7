"""make bench's table: every figure of a results file, with its goal and its
baseline, as markdown (tools/bench.py prints it; tools/gen_docs.py renders
docs/performance.md with it)."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from bench_common import GOALS, PLACEMENTS  # noqa: E402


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
                    f"{'≤ ' + str(goal) if goal else '-'} |"
                )
        lines.append("")
        lines.append("| core | firmware tick (decode, E2E, guard, step, encode) | instructions | stack (B) | goal |")
        lines.append("|---|---|---|---|---|")
        for core, r in mcu.items():
            for link, p in r["paths"].get("tick", {}).items():
                goal = GOALS.get(f"mcu.{core}.tick.{link}")
                lines.append(
                    f"| {r['core']} | {link}, fixed point, lockstep | {p['instructions']} | "
                    f"{p['stack_bytes']} | {'≤ ' + str(goal) if goal else '-'} |"
                )
        checks = [(r, r["paths"]["check"]) for r in mcu.values() if "check" in r["paths"]]
        if checks:
            what = {
                "theorem1": "Theorem 1, (18)-(20) and (29)",
                "discrete_d0": "discrete check, the paper's gains, no motor lag, no delay",
                "discrete_d5": "discrete check, 2 ms motor, samples 5 ticks late",
                "commit_max_age5": "what a commit runs: every delay 0 to MAX_AGE 5",
            }
            lines.append("")
            lines.append("| core | gain check (at a parameter commit, not in the step) | instructions | stack (B) |")
            lines.append("|---|---|---|---|")
            for r, paths in checks:
                for name, p in paths.items():
                    lines.append(f"| {r['core']} | {what.get(name, name)} | {p['instructions']} | {p['stack_bytes']} |")
    rig = res.get("rig")
    loops = res.get("loops")
    if isinstance(rig, dict) or isinstance(loops, dict):
        lines.append("")
        lines.append("| loop (lockstep) | real-time factor | wall s per scenario s | goal |")
        lines.append("|---|---|---|---|")
        if isinstance(rig, dict):
            lines.append(
                f"| physics alone (Box2D rig, Python PD) | {rig['realtime_factor']:.1f}x | "
                f"{1 / rig['realtime_factor']:.4f} | ≥ {GOALS['rig.realtime_factor']:.0f}x |"
            )
        if isinstance(loops, dict):
            for name in PLACEMENTS:
                p = loops.get(name)
                if isinstance(p, dict) and "realtime_factor" in p:
                    lines.append(
                        f"| {name} | {p['realtime_factor']:.2f}x | {p['wall_s_per_scenario_s']:.3f} | "
                        f"≥ {loops['goals'][name]:.0f}x |"
                    )
    if isinstance(loops, dict) and isinstance(loops.get("pty_round_trip"), dict):
        pr = loops["pty_round_trip"]
        lines.append("")
        lines.append(
            f"the pty alone (a C echo, 40 bytes): round trip p50 {pr['p50_us']:.0f} us, "
            f"p99 {pr['p99_us']:.0f} us: it bounds a lockstep loop over a pty at "
            f"{pr['bound_realtime_factor']:.0f}x"
        )
    if isinstance(loops, dict) and isinstance(loops.get("mcap"), dict):
        mc = loops["mcap"]
        lines.append(
            f"in-process, run.mcap costs {mc['cost_ratio']:.2f}x: {mc['inproc_with_mcap']:.1f}x real time with it, "
            f"{mc['inproc_without_mcap']:.1f}x without (--no-mcap), side by side (goal: at most 2x)"
        )
    if isinstance(loops, dict) and isinstance(loops.get("firmware_cost_ratio"), float):
        lines.append(
            f"in-process, the firmware and its MAVLink link cost {loops['firmware_cost_ratio']:.2f}x "
            "over the bare library (inproc-direct over inproc, side by side)"
        )
    if isinstance(loops, dict) and isinstance(loops.get("no_mcap"), dict):
        nm = loops["no_mcap"]
        lines.append(
            "without run.mcap (--no-mcap), side by side: "
            + ", ".join(f"{k} {v:.1f}x" for k, v in nm.items())
            + " real time"
        )
    if isinstance(loops, dict) and isinstance(loops.get("tick_parts"), dict):
        tp = loops["tick_parts"]
        names = list(next(iter(tp.values()))["parts_us_per_tick"])
        lines.append("")
        lines.append(
            "| in-process tick (us, timed in place) | " + " | ".join(names) + " | the loop's rest | whole tick |"
        )
        lines.append("|---|" + "---|" * (len(names) + 2))
        for name, p in tp.items():
            parts = p["parts_us_per_tick"]
            lines.append(
                f"| {name} | "
                + " | ".join(f"{parts.get(n, 0.0):.1f}" for n in names)
                + f" | {p['rest_us_per_tick']:.1f} | {p['loop_us_per_tick']:.1f} |"
            )
        lines.append("")
        lines.append("50x real time is 20 us a tick.")
    vc = res.get("vcan")
    if isinstance(vc, dict) and isinstance(vc.get("lockstep"), dict):
        lines.append("")
        lines.append(
            f"vcan, lockstep ({vc['link']}): {vc['lockstep']['realtime_factor']:.2f}x real time "
            f"(goal ≥ {vc['goal_lockstep']:.0f}x)"
        )
    elif isinstance(vc, dict) and vc.get("measured") is False:
        lines.append("")
        lines.append(f"vcan: not measured ({vc['why']})")
    for key, where in (("realtime", "over the pty"), ("vcan", "over vcan")):
        rt = res.get(key)
        if key == "vcan":
            rt = rt.get("realtime") if isinstance(rt, dict) else None
        if not isinstance(rt, dict):
            continue
        lines.append("")
        lines.append(
            f"| 1 kHz real time {where} | policy | latency p50 / p99 / max (us) | misses per 10k ticks | run |"
        )
        lines.append("|---|---|---|---|---|")
        for label in ("default", "fifo_mlockall"):
            r = rt.get(label)
            if isinstance(r, dict) and "latency_us" in r:
                la = r["latency_us"]
                run = f"{r.get('outcome', '?')} after {r['ticks']} ticks"
                if r.get("index_wrapped"):
                    run += f"; up to {r['outstanding_max']} samples awaited a reply (the index wrapped)"
                lines.append(
                    f"| {label} | {r['policy']} | {la['p50']:.0f} / {la['p99']:.0f} / {la['max']:.0f} | "
                    f"{r['deadline_misses_per_10k']:.1f} | {run} |"
                )
            elif isinstance(r, dict):
                lines.append(f"| {label} | {r['policy']} | - | - | - |")
    sw = res.get("sweep")
    if isinstance(sw, dict) and "process_1" in sw:
        lines.append("")
        lines.append(
            f"sweep ({sw['runs']} runs of {sw['config']}): "
            f"{sw['process_1']['runs_per_minute']:.1f} runs/min on 1 worker, "
            f"{sw['process_2']['runs_per_minute']:.1f} on 2 (scaling efficiency "
            f"{sw['scaling_efficiency_2']:.2f}), {sw['dask_2']['runs_per_minute']:.1f} on a Dask LocalCluster of 2"
        )
    return "\n".join(lines)
