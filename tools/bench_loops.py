"""make bench's loop sections: the lockstep loop on every placement, the
1 kHz wall-clock loop, and the loops over vcan (tools/bench.py runs them)."""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from bench_common import LOOP_SCENARIO, PLACEMENTS, _run  # noqa: E402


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


ROUNDS = 3  # runs of each in-process placement, alternated; its figure is their median
INPROC = ("inproc", "inproc-can", "inproc-direct")


def section_loops(quick: bool) -> dict[str, object]:
    """Lockstep real-time factor of the whole loop in each placement (rig,
    codec, link, firmware and back), timed over the tick loop alone, and what
    one more scenario second costs in wall time; the whole run's factor (with
    the DUT's start and the parameter push) beside it. The baseline is real
    time (factor 1). The in-process placements' figures are the median of
    ROUNDS runs each, alternated with one another."""
    dur = 1.0 if quick else 10.0
    out: dict[str, object] = {
        "scenario": LOOP_SCENARIO,
        "sim_seconds": dur,
        "goals": {
            "inproc": 50.0,
            "inproc-can": 50.0,
            "inproc-direct": 50.0,
            "sil-serial": 20.0,
            "sil-socket": 20.0,
            "pil-mps2": 2.0,
            "pil-microbit": 2.0,
        },
    }
    out["pty_round_trip"] = pty_round_trip(500 if quick else 5000)
    # an in-process run of the loop scenario is a fraction of a second of wall time, where a
    # stall of the shared host weighs heavily: those placements run ROUNDS times, alternated,
    # each figure the median of its runs (every run's factor kept beside it)
    loop_runs: dict[str, list[dict[str, Any]]] = {name: [] for name in PLACEMENTS}
    for k in range(ROUNDS):
        for name, o in PLACEMENTS.items():
            if k == 0 or name in INPROC:
                loop_runs[name].append(_run({**o, "scenario.duration_s": dur}))
    for name, done in loop_runs.items():
        rtfs = [float(s["loop_real_time_factor"]) for s in done]
        rtf = statistics.median(rtfs)
        s = done[0]
        entry: dict[str, object] = {
            "realtime_factor": rtf,
            "wall_s_per_scenario_s": 1.0 / rtf,
            "ticks": s["ticks"],
            "whole_run_realtime_factor": float(s["real_time_factor"]),
            "outcome": s["outcome"],
        }
        if len(rtfs) > 1:
            entry["runs"] = rtfs
        out[name] = entry
    # what the firmware and its link cost in-process over the bare library, side by side
    inproc, direct = out["inproc"], out["inproc-direct"]
    assert isinstance(inproc, dict) and isinstance(direct, dict)
    out["firmware_cost_ratio"] = direct["realtime_factor"] / inproc["realtime_factor"]
    # the in-process placements without run.mcap, side by side: what the harness's own loop
    # (rig, trace, link codecs) reaches when the recording is left out (upright run --no-mcap)
    no_mcap: dict[str, list[float]] = {name: [] for name in INPROC}
    for _ in range(ROUNDS):
        for name in INPROC:
            no_mcap[name].append(
                float(_run({**PLACEMENTS[name], "scenario.duration_s": dur}, mcap=False)["loop_real_time_factor"])
            )
    out["no_mcap"] = {name: statistics.median(v) for name, v in no_mcap.items()}
    # what run.mcap costs in-process (every placement above writes it, as `upright run` does):
    # with and without it, alternated, the median of each
    runs: dict[bool, list[float]] = {True: [], False: []}
    for _ in range(1 if quick else 3):
        for mc in (True, False):
            runs[mc].append(
                float(_run({**PLACEMENTS["inproc"], "scenario.duration_s": dur}, mcap=mc)["loop_real_time_factor"])
            )
    out["tick_parts"] = {name: tick_parts(PLACEMENTS[name], dur) for name in ("inproc", "inproc-can", "inproc-direct")}
    with_mcap, without = statistics.median(runs[True]), statistics.median(runs[False])
    out["mcap"] = {
        "inproc_with_mcap": with_mcap,
        "inproc_without_mcap": without,
        "cost_ratio": without / with_mcap,
        "what": "in-process real-time factor without run.mcap over with it (upright run --no-mcap), side by side",
    }
    return out


TICK_PARTS = (  # (what, the object, its method): each timed around every call of a tick
    ("rig.sample", "upright.rig.rig", "Rig", "sample"),
    ("link exchange", "upright.hil.runner.pacers", "Pacer", "exchange"),
    ("trace (csv, run.mcap)", "upright.hil.runner.trace", "Trace", "add"),
    ("rig.step", "upright.rig.rig", "Rig", "step"),
)


def tick_parts(placement: dict, dur: float) -> dict[str, object]:
    """Where an in-process tick goes: the loop run once with a timer around
    each part (TICK_PARTS), each part's microseconds a tick, and the rest
    (the loop's own work). The timers add a call and two clock reads to each
    part; the loop's figure with them in place is beside."""
    import importlib

    saved = []
    acc: dict[str, int] = {}
    pc = time.perf_counter_ns
    for what, mod, cls, meth in TICK_PARTS:
        klass = getattr(importlib.import_module(mod), cls)
        f = klass.__dict__[meth]
        saved.append((klass, meth, f))

        def timed(*a: object, _f: object = f, _k: str = what, **kw: object) -> object:
            t = pc()
            try:
                return _f(*a, **kw)  # type: ignore[operator]
            finally:
                acc[_k] = acc.get(_k, 0) + pc() - t

        setattr(klass, meth, timed)
    try:
        s = _run({**placement, "scenario.duration_s": dur})
    finally:
        for klass, meth, f in saved:
            setattr(klass, meth, f)
    ticks = int(s["ticks"])
    loop_us = 1e6 / float(s["loop_real_time_factor"]) / 1000.0
    parts = {k: v / ticks / 1000.0 for k, v in acc.items()}
    return {"loop_us_per_tick": loop_us, "parts_us_per_tick": parts, "rest_us_per_tick": loop_us - sum(parts.values())}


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
