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
        "cpu": cpu,
        "cores": os.cpu_count(),
        "system": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "qemu": tool_version(["qemu-system-arm", "--version"]),
        "arm_gcc": tool_version(["arm-none-eabi-gcc", "--version"]),
    }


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
PLACEMENTS = {
    "inproc": {"dut.kind": "inproc"},  # the default: frames through the MAVLink codec, in memory
    "inproc-direct": {"dut.kind": "inproc", "dut.link": "direct"},  # the fast path: the library called
    "sil-serial": {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "pty"},
    # the same firmware on a UNIX socket pair, node and harness reading without sleep for up
    # to 200 us once bytes came (transport.spin_us): lockstep without the kernel's wake-ups
    "sil-socket": {
        "dut.kind": "sil",
        "transport.kind": "serial",
        "transport.device": "socket",
        "transport.spin_us": 200,
    },
    "pil-mps2": {"dut.kind": "pil", "transport.kind": "serial", "dut.timeout_s": 20.0},
    "pil-microbit": {"dut.kind": "pil", "dut.board": "microbit", "transport.kind": "serial", "dut.timeout_s": 20.0},
}
LOOP_SCENARIO = "push_recovery"


def _run(overrides: dict, mcap: bool = True) -> dict:
    import tempfile

    from upright.hil import runner
    from upright.hil import scenario as scn

    sc = scn.load(LOOP_SCENARIO, overrides)
    with tempfile.TemporaryDirectory(prefix="upr-bench-") as d:
        return runner.run(sc, d, progress=False, figure=False, mcap=mcap)


def pty_round_trip(n: int) -> dict[str, float]:
    """The pty's own cost: a 40-byte message to a C process that writes every
    byte back (bench/host/pty_echo.c), n times; what a lockstep loop over a
    pty could reach if nothing else took time is 1 ms over this."""
    import select
    import tty

    echo = ROOT / "build" / "bench" / "pty_echo"
    master, slave = os.openpty()
    tty.setraw(master)
    proc = subprocess.Popen([str(echo), os.ttyname(slave)])
    try:
        time.sleep(0.2)  # the echo opens the slave
        msg = bytes(range(40))
        rtts = []
        for _ in range(n):
            t0 = time.perf_counter()
            os.write(master, msg)
            got = b""
            while len(got) < len(msg):
                if not select.select([master], [], [], 2.0)[0]:
                    raise RuntimeError("pty echo: no answer in 2 s")
                got += os.read(master, 256)
            rtts.append(time.perf_counter() - t0)
    finally:
        proc.terminate()
        proc.wait(5)
        os.close(master)
        os.close(slave)
    rtts.sort()
    return {
        "p50_us": 1e6 * rtts[len(rtts) // 2],
        "p99_us": 1e6 * rtts[int(0.99 * len(rtts))],
        "mean_us": 1e6 * statistics.mean(rtts),
        "bound_realtime_factor": 1e-3 / statistics.mean(rtts),
    }


def section_loops(quick: bool) -> dict[str, object]:
    """Lockstep real-time factor of the whole loop in each placement (rig,
    codec, link, firmware and back), timed over the tick loop alone, and what
    one more scenario second costs in wall time; the whole run's factor (with
    the DUT's start and the parameter push) beside it. The baseline is real
    time (factor 1)."""
    dur = 1.0 if quick else 10.0
    out: dict[str, object] = {
        "scenario": LOOP_SCENARIO,
        "sim_seconds": dur,
        "goals": {
            "inproc": 50.0,
            "inproc-direct": 50.0,
            "sil-serial": 20.0,
            "sil-socket": 20.0,
            "pil-mps2": 2.0,
            "pil-microbit": 2.0,
        },
    }
    out["pty_round_trip"] = pty_round_trip(500 if quick else 5000)
    for name, o in PLACEMENTS.items():
        s = _run({**o, "scenario.duration_s": dur})
        rtf = float(s["loop_real_time_factor"])
        out[name] = {
            "realtime_factor": rtf,
            "wall_s_per_scenario_s": 1.0 / rtf,
            "ticks": s["ticks"],
            "whole_run_realtime_factor": float(s["real_time_factor"]),
            "outcome": s["outcome"],
        }
    # what the codec costs in-process, measured side by side: the reason the fast path exists
    inproc, direct = out["inproc"], out["inproc-direct"]
    assert isinstance(inproc, dict) and isinstance(direct, dict)
    out["codec_cost_ratio"] = direct["realtime_factor"] / inproc["realtime_factor"]
    # what run.mcap costs in-process (every placement above writes it, as `upright run` does):
    # with and without it, alternated, the median of each
    runs: dict[bool, list[float]] = {True: [], False: []}
    for _ in range(1 if quick else 3):
        for mc in (True, False):
            runs[mc].append(
                float(_run({**PLACEMENTS["inproc"], "scenario.duration_s": dur}, mcap=mc)["loop_real_time_factor"])
            )
    with_mcap, without = statistics.median(runs[True]), statistics.median(runs[False])
    out["mcap"] = {
        "inproc_with_mcap": with_mcap,
        "inproc_without_mcap": without,
        "cost_ratio": without / with_mcap,
        "what": "in-process real-time factor without run.mcap over with it (upright run --no-mcap), side by side",
    }
    return out


def _rt_policy(fifo: bool) -> str:
    """SCHED_FIFO and mlockall for this process and the DUT it starts (the
    policy is inherited), or back to SCHED_OTHER. Returns what was applied."""
    import ctypes

    libc = ctypes.CDLL(None, use_errno=True)
    mcl_current, mcl_future = 1, 2
    if fifo:
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(50))
        except (PermissionError, OSError) as e:
            return f"not permitted: {e}"
        if libc.mlockall(mcl_current | mcl_future) != 0:
            return f"SCHED_FIFO 50; mlockall refused (errno {ctypes.get_errno()})"
        return "SCHED_FIFO 50 + mlockall"
    os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
    libc.munlockall()
    return "SCHED_OTHER"


def _realtime(placement: dict, link: str, dur: float) -> dict[str, object]:
    """The 1 kHz wall-clock loop on one placement: latency from a sample sent
    to its torque received, p50/p99/max, deadline misses per 10,000 ticks,
    and the latency histogram; with the default scheduler and with
    SCHED_FIFO + mlockall (the harness's; a SIL DUT inherits it), side by
    side in one run."""
    out: dict[str, object] = {"link": link, "sim_seconds": dur}
    for label, fifo in (("default", False), ("fifo_mlockall", True)):
        applied = _rt_policy(fifo)
        try:
            if fifo and applied.startswith("not permitted"):
                out[label] = {"policy": applied}
                continue
            s = _run({**placement, "scenario.loop": "realtime", "scenario.duration_s": dur})
        finally:
            _rt_policy(False)
        rt = s["realtime"]
        out[label] = {
            "policy": applied,
            "latency_us": rt["latency_us"],
            "jitter_us": rt["jitter_us"],
            "deadline_misses_per_10k": rt["deadline_misses_per_10k"],
            "latency_hist_us": rt["latency_hist_us"],
            "ticks": s["ticks"],
            "outcome": s["outcome"],
            # beyond 16 samples awaiting a reply CAN's 4-bit index wraps (upright/hil/runner/exchange.py match_reply)
            "outstanding_max": rt.get("outstanding_max"),
            "index_wrapped": rt.get("index_wrapped"),
        }
    return out


def section_realtime(quick: bool) -> dict[str, object]:
    """The 1 kHz wall-clock loop over the pty (SIL firmware, MAVLink)."""
    out = _realtime(PLACEMENTS["sil-serial"], "sil-serial (pty, MAVLink)", 2.0 if quick else 10.0)
    out["figure"] = _latency_figure(
        out, ROOT / ("build/bench" if quick else "bench") / "realtime_latency.png", "over the pty"
    )
    return out


def _vcan_placement() -> tuple[dict[str, object], str]:
    """Where the vcan section's DUT is: the guest's node through its bridge
    (tools/vcan_tier.sh exports UPRIGHT_SOCKETCAND), or on a host with vcan
    (UPRIGHT_BENCH_VCAN=host) the SIL firmware here."""
    if os.environ.get("UPRIGHT_BENCH_VCAN") == "host":
        return (
            {"dut.kind": "sil", "transport.kind": "socketcan", "transport.channel": "vcan0"},
            "sil-socketcan (the SIL firmware on this host's vcan0)",
        )
    host = os.environ.get("UPRIGHT_SOCKETCAND")
    if not host:
        raise RuntimeError("no vcan here: run through tools/vcan_tier.sh (VCAN_RUN), as make bench does")
    return (
        {
            "dut.kind": "external",
            "transport.kind": "socketcand",
            "transport.channel": "vcan0",
            "transport.host": host,
            "dut.timeout_s": 20.0,
        },
        "ext-socketcand (the SIL firmware on vcan0 in the emulated guest, through its socketcand bridge)",
    )


VCAN_TIMEOUT_S = 900


def section_vcan(quick: bool) -> dict[str, object]:
    """The lockstep loop and the 1 kHz wall-clock loop over SocketCAN vcan0."""
    if quick:
        return {"measured": False, "why": "not in --quick: the guest takes a minute to boot (make bench measures it)"}
    if os.environ.get("UPRIGHT_SOCKETCAND") or os.environ.get("UPRIGHT_BENCH_VCAN") == "host":
        placement, link = _vcan_placement()
        s = _run({**placement, "scenario.duration_s": 10.0})
        out: dict[str, object] = {
            "link": link,
            "scenario": LOOP_SCENARIO,
            "lockstep": {
                "realtime_factor": float(s["loop_real_time_factor"]),
                "wall_s_per_scenario_s": 1.0 / float(s["loop_real_time_factor"]),
                "ticks": s["ticks"],
                "outcome": s["outcome"],
            },
            "goal_lockstep": 2.0,
        }
        out["realtime"] = _realtime(placement, link, 10.0)
        return out
    # here: boot the vcan tier's guest, and measure from inside that run
    inner = ROOT / "build" / "bench" / "vcan.json"
    inner.unlink(missing_ok=True)
    cmd = f"{sys.executable} tools/bench.py --only vcan --out {inner}"
    try:
        r = subprocess.run(
            ["bash", "tools/vcan_tier.sh"],
            cwd=ROOT,
            env={**os.environ, "VCAN_RUN": cmd},
            capture_output=True,
            text=True,
            timeout=VCAN_TIMEOUT_S,
        )
    except subprocess.TimeoutExpired as e:
        raise RuntimeError(f"the vcan guest's run did not finish within {VCAN_TIMEOUT_S} s") from e
    if r.returncode != 0 or not inner.exists():
        raise RuntimeError(f"the vcan guest's run failed (rc {r.returncode}):\n{(r.stdout + r.stderr)[-3000:]}")
    got = json.loads(inner.read_text()).get("vcan")
    if not isinstance(got, dict) or "error" in got:
        raise RuntimeError(f"the vcan guest's run measured nothing: {got}")
    rt = got.get("realtime")
    if isinstance(rt, dict):
        rt["figure"] = _latency_figure(rt, ROOT / "bench" / "realtime_latency_vcan.png", "over vcan (emulated guest)")
    return got


def _latency_figure(rt: dict, path: Path, where: str) -> str:
    """Both latency histograms on one figure, bins as the runner counts them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for k, (label, r) in enumerate((lb, r) for lb, r in rt.items() if isinstance(r, dict) and "latency_hist_us" in r):
        h = r["latency_hist_us"]
        names = [f"<{e:g}" if e < 1e8 else "more" for e in h["edges"][1:]]
        xs = [i + (k - 0.5) * 0.4 for i in range(len(names))]
        ax.bar(xs, h["counts"], width=0.4, label=f"{label}: {r['policy']}")
        ax.set_xticks(range(len(names)), names, rotation=45, fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel("sample sent -> torque received, us")
    ax.set_ylabel("ticks")
    ax.set_title(f"1 kHz loop {where}, {rt['sim_seconds']:g} s per policy")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return str(path.relative_to(ROOT))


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
    for name in ("inproc", "sil-serial", "sil-socket"):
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
    if isinstance(loops, dict) and isinstance(loops.get("codec_cost_ratio"), float):
        lines.append(
            f"in-process, the MAVLink codec on the in-memory link costs {loops['codec_cost_ratio']:.2f}x "
            "(inproc-direct over inproc, side by side)"
        )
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
