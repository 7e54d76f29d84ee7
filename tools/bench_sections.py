"""make bench's sections that are not loops: sizes, mcu, rig, sweep, profile
(tools/bench.py runs them)."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import bench_mcu  # noqa: E402
from bench_common import LOOP_SCENARIO, PLACEMENTS, _run  # noqa: E402


def _sym_size(obj: Path, sym: str) -> int:
    out = subprocess.run(["arm-none-eabi-nm", "-S", str(obj)], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        f = line.split()
        if len(f) == 4 and f[3] == sym:
            return int(f[1], 16)
    raise RuntimeError(f"{obj}: no symbol {sym}")


def _size(files: list[Path]) -> tuple[int, int]:
    """(flash = text + data, RAM = data + bss) summed over the files."""
    out = subprocess.run(["arm-none-eabi-size", *map(str, files)], capture_output=True, text=True, check=True).stdout
    flash = ram = 0
    for line in out.splitlines()[1:]:
        text, data, bss = (int(x) for x in line.split()[:3])
        flash, ram = flash + text + data, ram + data + bss
    return flash, ram


def section_sizes(quick: bool) -> dict[str, object]:
    del quick  # a few calls of arm-none-eabi-size: the same in both modes
    b = ROOT / "build"
    lib = [
        (
            "Cortex-M0+, fixed point (`libupright_q.a`)",
            [b / "m0plus" / "libupright_q.a"],
            "m0plus",
            "upr_size_controller_q",
        ),
        (
            "Cortex-M4F, float (`upr_f32.o` + common)",
            [b / "m4" / "lib" / "upr_f32.o", b / "m4" / "lib" / "upr_common.o"],
            "m4",
            "upr_size_controller_f32",
        ),
        (
            "Cortex-M4F, fixed point (`upr_q*.o` + common)",
            [b / "m4" / "lib" / f for f in ("upr_q.o", "upr_q_init.o", "upr_q_arith.o", "upr_common.o")],
            "m4",
            "upr_size_controller_q",
        ),
    ]
    images = [
        ("build/mps2/upright_fw_mps2-an386.elf", "fixed"),
        ("build/stm32f4/upright_fw_stm32f4.elf", "fixed"),
        ("build/microbit/upright_fw_microbit.elf", "fixed, Cortex-M0"),
    ]
    out: dict[str, object] = {"lib": [], "images": []}
    for variant, files, core, sym in lib:
        flash, _ = _size(files)
        state = _sym_size(b / core / "state_sizes.o", sym)
        out["lib"].append({"variant": variant, "flash_bytes": flash, "state_bytes": state})  # type: ignore[attr-defined]
    for rel, variant in images:
        flash, ram = _size([ROOT / rel])
        out["images"].append({"image": rel, "variant": variant, "flash_bytes": flash, "ram_bytes": ram})  # type: ignore[attr-defined]
    return out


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
    return {
        "realtime_factor": statistics.median(runs),
        "runs": runs,
        "sim_seconds_per_run": seconds,
        "what": "Box2D rig with a Python PD torque, 1 ms step, 1 sub-step; baseline: real time",
    }


# Placements of the loop benchmark, as the HIL tests name them.


def section_sweep(quick: bool) -> dict[str, object]:
    """upright sweep's throughput: runs per minute with 1 and 2 local worker
    processes (the scaling efficiency is their ratio over 2) and on a Dask
    LocalCluster (127.0.0.1) with 2 workers, the same points each time."""
    import tempfile

    from upright.hil import sweep

    runs = 2 if quick else 12
    # the in-process fast path, as make sweep runs it
    fixed = {
        "scenario.duration_s": 3.0,
        "scenario.plate": [[0.0, 0.0]],
        "scenario.theta0_rad": 0.02,
        "dut.link": "direct",
    }
    varies = [sweep.parse_vary("robot.body_mass_kg=+-10%"), sweep.parse_vary("robot.loadcell.noise_n=0.005:0.02")]
    out: dict[str, object] = {
        "config": "paper_slope (3 s, level, in-process direct)",
        "runs": runs,
        "cpus": os.cpu_count(),
    }
    for label, jobs, executor in (("process_1", 1, "process"), ("process_2", 2, "process"), ("dask_2", 2, "dask")):
        with tempfile.TemporaryDirectory(prefix="upr-bench-sweep-") as d:
            s = sweep.sweep(
                "paper_slope",
                varies,
                runs,
                7,
                d,
                jobs=jobs,
                executor=executor,
                progress=False,
                figure=False,
                fixed=fixed,
            )
        out[label] = {"runs_per_minute": s["runs_per_minute"], "wall_s": s["wall_s"], "passed": s["passed"]}
    r1 = out["process_1"]["runs_per_minute"]  # type: ignore[index]
    r2 = out["process_2"]["runs_per_minute"]  # type: ignore[index]
    out["scaling_efficiency_2"] = r2 / (2.0 * r1) if r1 else None
    return out


def section_profile(quick: bool) -> dict[str, object]:
    """Where the harness's time goes (cProfile) in the in-process and the SIL
    lockstep loops: the top functions by their own time, written to
    bench/profile_<placement>.txt beside the results (the speed work starts
    from these). The quick run profiles but writes under build/."""
    import cProfile
    import io
    import pstats

    dur = 1.0 if quick else 5.0
    dest = ROOT / ("build/bench" if quick else "bench")
    dest.mkdir(parents=True, exist_ok=True)
    out: dict[str, object] = {"sim_seconds": dur}
    for name in ("inproc", "inproc-can", "inproc-direct", "sil-serial", "sil-socket"):
        _run({**PLACEMENTS[name], "scenario.duration_s": 0.1})  # imports and first calls, outside the profile
        prof = cProfile.Profile()
        prof.enable()
        s = _run({**PLACEMENTS[name], "scenario.duration_s": dur})
        prof.disable()
        buf = io.StringIO()
        st = pstats.Stats(prof, stream=buf).strip_dirs().sort_stats("tottime")
        st.print_stats(25)
        path = dest / f"profile_{name}.txt"
        path.write_text(
            f"# cProfile of {LOOP_SCENARIO}, {dur} s lockstep, {name}: top 25 by own time\n" + buf.getvalue()
        )
        top = sorted(((v[2], f"{k[0]}:{k[2]}") for k, v in st.stats.items()), reverse=True)[:5]  # type: ignore[attr-defined]
        out[name] = {
            "file": str(path.relative_to(ROOT)),
            "loop_realtime_factor_profiled": s["loop_real_time_factor"],
            "top_own_time_s": {f: round(t, 4) for t, f in top},
        }
    return out
