"""Soak: the SIL firmware for a long time under random faults.

  upright soak --seconds 3600 --seed 1 --out DIR     (make soak SOAK_S=3600)

One run of `seconds` of simulated time, lockstep on the simulator's clock
over the pty, with a fault schedule drawn from the seed: every 2-6 s one of
the [[faults]] kinds, each with the response it must give (short bursts:
no FAULT and no torque step; stream stops, stuck cells and saturated cells:
the FAULT, latched, cleared, recovered). While it runs, the firmware
process's resident memory is sampled every second of wall time. Checks at
the end:

  - every fault's expectation held (upright/hil/faults/__init__.py);
  - no unexplained reset: the node's uptime (UPR_HEALTH) never went back;
  - no integrator drift: on the level plate, the mean of K_f tau_f over the
    last 0.5 s of each quiet stretch, fitted with a line over the soak, moves
    by at most DRIFT_NM from start to end (the scatter after each clear,
    which resets the integrator, is reported beside it, not judged);
  - no memory growth: the resident set's high-water mark at the end is
    within RSS_GROWTH_KB of the one after the first minute of wall time.

DIR gets the run's record (summary.json, trace.csv, bus.tlog, fig5.png) and
soak.json with the figures and the verdict. run.mcap only with --mcap: for
an hour's soak its frames alone (13 million) take longer to write at the
end than the soak takes to run; `upright export DIR` makes it from the
record afterwards.
"""

from __future__ import annotations

import json
import math
import random
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .faults import Fault

DRIFT_NM = 0.02  # K_f tau_f at rest may wander this much between quiet stretches
RSS_GROWTH_KB = 2048  # the node's resident set may grow this much after its first minute


def schedule(seconds: float, seed: int) -> list[dict[str, Any]]:
    """The fault list: random kinds at random times, each with its expectation."""
    rng = random.Random(seed)
    out: list[dict[str, Any]] = []
    t = 2.0
    while t < seconds - 3.0:
        kind = rng.choice(
            [
                "drop_short",
                "drop_long",
                "corrupt",
                "duplicate",
                "reorder",
                "delay",
                "glitch",
                "range_short",
                "stuck",
                "saturate",
            ]
        )
        none = {"fault": "none", "max_dtau_nm": 0.05}
        f: dict[str, Any]
        if kind == "drop_short":
            f = {"kind": "drop", "duration_s": rng.randint(1, 19) / 1000, "expect": none}
        elif kind == "drop_long":
            f = {
                "kind": "drop",
                "duration_s": rng.uniform(0.03, 0.2),
                "expect": {"fault": "watchdog", "within_ms": 20, "clear_at_s": 0.25, "recover": True},
            }
        elif kind == "corrupt":
            f = {
                "kind": "corrupt",
                "mode": rng.choice(["bitflip", "crc", "truncate"]),
                "rate": 0.05,
                "duration_s": rng.uniform(0.1, 0.5),
                "expect": none,
            }
        elif kind == "duplicate":
            f = {"kind": "duplicate", "duration_s": rng.uniform(0.01, 0.2), "expect": none}
        elif kind == "reorder":
            f = {"kind": "reorder", "duration_s": rng.uniform(0.01, 0.1), "expect": none}
        elif kind == "delay":
            f = {"kind": "delay", "delay_s": 0.001, "jitter_s": 0.002, "duration_s": 0.01, "expect": none}
        elif kind == "glitch":
            f = {"kind": "glitch", "target": "encoder", "value": rng.choice([-0.3, 0.3]), "expect": none}
        elif kind == "range_short":
            f = {"kind": "out_of_range", "target": "encoder", "duration_s": rng.randint(1, 10) / 1000, "expect": none}
        elif kind == "stuck":
            f = {
                "kind": "stuck",
                "target": rng.choice(["lc1", "lc2", "lc3", "lc4"]),
                "duration_s": 0.15,
                "expect": {"fault": "stale", "within_ms": 100, "clear_at_s": 0.2, "recover": True},
            }
        else:
            f = {
                "kind": "saturate",
                "target": rng.choice(["lc1", "lc2", "lc3", "lc4"]),
                "duration_s": 0.04,
                "expect": {"fault": "watchdog", "within_ms": 20, "clear_at_s": 0.1, "recover": True},
            }
        f["at_s"] = round(t, 3)
        e = dict(f["expect"])  # its own copy: `none` is shared by the kinds that expect nothing
        f["expect"] = e
        if "clear_at_s" in e:
            e["clear_at_s"] = round(t + e["clear_at_s"] + (f.get("duration_s", 0.0)), 3)
        out.append(f)
        t += rng.uniform(2.0, 6.0)
    return out


def scenario_dict(seconds: float, seed: int) -> dict[str, Any]:
    return {
        "scenario": {
            "name": "soak",
            "description": f"soak: {seconds:g} s under random faults (seed {seed})",
            "duration_s": float(seconds),
            "plate": [[0.0, 0.0]],
            "seed": seed,
            "expect": "stand",
        },
        "dut": {"kind": "sil"},
        "transport": {"kind": "serial"},
        "faults": schedule(seconds, seed),
    }


class RssSampler(threading.Thread):
    """The firmware process's VmRSS and VmHWM (kB), once a second of wall time."""

    def __init__(self, period_s: float = 1.0) -> None:
        super().__init__(daemon=True)
        self.period_s, self.stop_evt = period_s, threading.Event()
        self.samples: list[tuple[float, int, int]] = []

    def _pid(self) -> int | None:
        import psutil

        for c in psutil.Process().children(recursive=True):
            try:
                if c.name().startswith("upright_fw_hos"):
                    return c.pid
            except psutil.Error:
                continue
        return None

    def run(self) -> None:
        t0 = time.monotonic()
        while not self.stop_evt.wait(self.period_s):
            pid = self._pid()
            if pid is None:
                continue
            try:
                st = Path(f"/proc/{pid}/status").read_text()
            except OSError:
                continue
            kv = {
                ln.split(":")[0]: ln.split(":")[1].split()[0]
                for ln in st.splitlines()
                if ln.startswith(("VmRSS", "VmHWM"))
            }
            self.samples.append((time.monotonic() - t0, int(kv.get("VmRSS", 0)), int(kv.get("VmHWM", 0))))


def soak(seconds: float, seed: int, out: str | Path, mcap: bool = False) -> dict[str, Any]:
    import numpy as np

    from . import runner
    from . import scenario as scn

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    sc = scn.resolve(scn.from_dict(scenario_dict(seconds, seed), source=f"soak(seed={seed})"))
    rss = RssSampler()
    rss.start()
    cols: dict[str, Any] = {}
    try:
        s = runner.run(sc, out, progress=seconds > 60, figure=True, arrays=cols, mcap=mcap)
    finally:
        rss.stop_evt.set()
        rss.join(5)
    # integrator drift: K_f tau_f at the end of each quiet stretch (>= 1.5 s after a fault's reach)
    t, tf, state = cols["t_s"], cols["tau_force_nm"], cols["state"]
    ends = [f.at_s for f in sc.faults[1:]] + [sc.run.duration_s]
    quiet, when = [], []
    for f, nxt in zip(sc.faults, ends, strict=True):
        clear = f.expect.clear_at_s
        a = max(f.at_s + f.duration_s, clear if clear is not None else -math.inf) + 1.5
        sel = (t >= nxt - 0.5) & (t < nxt) & (state == 2)
        if nxt - a > 0.5 and sel.any():
            quiet.append(float(np.mean(tf[sel])))
            when.append(nxt)
    scatter = (max(quiet) - min(quiet)) if len(quiet) > 1 else 0.0
    drift = abs(float(np.polyfit(when, quiet, 1)[0]) * (when[-1] - when[0])) if len(quiet) > 2 else 0.0
    uptimes = s.get("dut_health", {})
    resets = s.get("dut_resets", 0)
    hwm_after_1min = next((h for (w, _r, h) in rss.samples if w >= 60), rss.samples[0][2] if rss.samples else None)
    hwm_end = rss.samples[-1][2] if rss.samples else None
    growth = (hwm_end - hwm_after_1min) if hwm_end is not None and hwm_after_1min is not None else None
    failed = [r for r in s["faults"] if not r["passed"]]
    verdict = {
        "seconds": seconds,
        "seed": seed,
        "faults": len(sc.faults),
        "faults_failed": len(failed),
        "failed": [
            {
                "fault": r["fault"],
                "kind": r["kind"],
                "at_s": r["at_s"],
                "checks": [c for c in r["checks"] if not c["passed"]],
            }
            for r in failed[:20]
        ],
        "by_kind": _by_kind(sc.faults),
        "outcome": s["outcome"],
        "fell": s["fell"],
        "unexplained_resets": resets,
        "uptime_ms_end": uptimes.get("uptime_ms"),
        "integrator_drift_nm": drift,
        "integrator_scatter_nm": scatter,
        "quiet_stretches": len(quiet),
        "rss_kb_max": max((r for _w, r, _h in rss.samples), default=None),
        "hwm_kb_end": hwm_end,
        "hwm_growth_kb_after_1min": growth,
        "wall_s": s["wall_s"],
        "real_time_factor": s["real_time_factor"],
        "counters": {k: v for k, v in s.get("dut_health", {}).items() if isinstance(v, int)},
    }
    verdict["passed"] = bool(
        not failed
        and s["outcome"] == "completed"
        and resets == 0
        and drift <= DRIFT_NM
        and (growth is None or growth <= RSS_GROWTH_KB)
    )
    (out / "soak.json").write_text(json.dumps(verdict, indent=2) + "\n")
    return verdict


def _by_kind(faults: Sequence[Fault]) -> dict[str, int]:
    out: dict[str, int] = {}
    for f in faults:
        out[f.kind] = out.get(f.kind, 0) + 1
    return out
