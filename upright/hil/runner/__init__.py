"""The HIL loop: the rig makes a sample, the transport carries it, the DUT
answers with a torque, the rig applies it.

  lockstep   the rig waits for the reply to each sample: deterministic, faster than real time
  realtime   a 1 kHz wall clock: the torque that has arrived by the next tick is applied;
             latency, jitter and deadline misses are recorded

A DUT that stops answering raises DutSilent (with the DUT's log tail), never hangs.

What a run leaves in its directory, on every exit path, a run that dies included:
  summary.json  written atomically: outcome (completed, fell, dut_fault, aborted), and
                for an aborted run abort_reason (dut_exited, link_error, silence,
                interrupted, harness_error, config) and its detail; passed, fell and
                when (and when the reference model said it would), ticks and the last
                tick's time, phases with the final and expected theta and the final
                integrand of (30), stability (what the model of the controller that
                runs says of the loop: Theorem 1 and the discrete check at the rig's
                delay), frames sent, received, rejected and lost, a DUT fault
                that is not a fall (the watchdog), the DUT's last status and messages,
                and for real-time runs latency, jitter and deadline misses
  trace.csv     streamed as the run goes: t, theta, theta_dot, tau, tau_theta, K_f tau_f,
                F_T, F_H, the plate angle, flags, state, contacts, the torque across the ankle
  bus.tlog      the link's frames (MAVLink), or bus.asc / bus.blf (CAN, python-can's
                formats), closed on every exit
  scenario.json the scenario as run, every key resolved
  fig5.png      the three panels of the paper's Fig. 5
  dut.log       the DUT's own output (SIL, PIL)
  run.mcap      all of it in one file for Foxglove and PlotJuggler (upright/hil/record/;
                `upright run --no-mcap` leaves it out)
A DUT process that exits is noticed at once, not after the silence timeout.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

from upright.rig.rig import Rig

from ..dut import make_dut
from ..scenario import Plan, Scenario, resolve, to_dict
from ..transports import DutExited, LinkError
from .exchange import DutSilent, arm, match_reply, recv_tick
from .expect import eq30_integrand, phases, predicted_fall_s, theta_expected
from .loop import loop, teardown
from .state import RunState
from .summary import report
from .trace import Trace, TraceWriter, _json_value, write_atomic

__all__ = [
    "DutSilent",
    "RunState",
    "Trace",
    "TraceWriter",
    "arm",
    "eq30_integrand",
    "match_reply",
    "phases",
    "predicted_fall_s",
    "recv_tick",
    "run",
    "theta_expected",
    "write_atomic",
]


def run(
    sc: Scenario | Plan,
    out_dir: str | Path,
    progress: bool | None = None,
    realtime_stats: bool = True,
    figure: bool = True,
    arrays: dict[str, Any] | None = None,
    mcap: bool = True,
    live: tuple[str, int] | None = None,
) -> dict[str, Any]:
    """Run one scenario (or its plan, scenario.resolve): setup, arm, loop,
    teardown, report. Writes
    scenario.json at once, streams trace.csv, and writes summary.json
    atomically on every exit, with its outcome and, for a run that ended
    early, abort_reason: dut_exited, link_error, silence, interrupted or
    harness_error. Ctrl-C returns the summary (interrupted); any other abort
    writes the record and re-raises. When arrays is a dict it receives the
    trace's columns as numpy arrays. mcap: write run.mcap as well
    (upright/hil/record/); live (HOST, PORT): serve its channels over
    Foxglove's WebSocket protocol while the run goes (upright/hil/live.py)."""
    plan = sc if isinstance(sc, Plan) else resolve(sc)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "scenario.json", json.dumps(to_dict(plan.scenario), indent=2, default=str) + "\n")
    cfg = plan.rig.config
    dt = cfg.physics.dt_s
    recorder = None
    if mcap:
        from ..record import Geometry, Recorder

        recorder = Recorder(out / "run.mcap", Trace.cols, Geometry.of(plan), dt)
    elif live is not None:
        raise ValueError("live: the live view serves run.mcap's channels: it needs mcap")
    if recorder is not None and live is not None:
        try:
            port = recorder.serve(*live)
        except BaseException:
            recorder.finish(out, None)
            raise
        print(f"live       ws://{live[0]}:{port}  (Foxglove: Open connection, Foxglove WebSocket)", file=sys.stderr)
    st = RunState(plan, out, dt, TraceWriter(out / "trace.csv", int(round(0.1 / dt)), recorder))
    error: BaseException | None = None
    try:
        rig = Rig(cfg, theta0_rad=plan.run.theta0_rad)
        with make_dut(plan, rig, out) as dut:
            try:
                idx = arm(dut, rig, plan.dut.timeout_s) if dut.needs_arming else 0
                t_loop = time.monotonic()
                try:
                    loop(st, dut, rig, idx, progress)
                finally:
                    st.loop_wall_s = time.monotonic() - t_loop
            finally:
                teardown(st, dut)
    except KeyboardInterrupt:
        st.interrupted, st.abort_reason = True, "interrupted"
    except DutExited as e:
        st.abort_reason, st.abort_detail, error = "dut_exited", str(e), e
    except DutSilent as e:
        st.abort_reason, st.abort_detail, error = "silence", str(e), e
    except LinkError as e:
        st.abort_reason, st.abort_detail, error = "link_error", str(e), e
    except Exception as e:  # the harness itself: keep the record, then let it surface
        st.abort_reason, st.abort_detail, error = "harness_error", f"{type(e).__name__}: {e}", e
    finally:
        st.trace.close()
        cols = st.trace.arrays()
        summary = report(st, cols, realtime_stats)
        text = json.dumps(summary, indent=2, default=_json_value)
        write_atomic(out / "summary.json", text + "\n")
        if recorder is not None:
            from ..record import state_changes

            recorder.finish(out, json.loads(text), state_changes(cols["t_s"], cols["state"]))  # as written
    if arrays is not None:
        arrays.update(cols)
    if error is not None:
        raise error
    if figure and len(st.trace):
        from ..report import fig5

        fig5(out)
    return summary
