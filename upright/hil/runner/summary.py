"""summary.json: a run's outcome, judged against its expectations (the
phases' final theta, a fall and when, each fault's expected response),
with its counters and, for a real-time run, latency, jitter and misses."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from .. import faults as fl
from .. import proto
from ..dut import param_in_force
from ..transports.base import REPLY_INDEX_SPAN
from .expect import FALL_TOL, eq30_integrand, loop_verdict, phases, predicted_fall_s, theta_expected
from .loop import STATE_ACTIVE, STATE_FAULT
from .state import RunState

LATENCY_EDGES_US = [0.0, 25.0, 50.0, 100.0, 200.0, 400.0, 700.0, 1000.0, 2000.0, 5000.0, 10000.0, 1e9]


def report(st: RunState, cols: dict[str, Any], realtime_stats: bool) -> dict[str, Any]:
    plan, dt, trace = st.plan, st.dt, st.trace
    wall = time.monotonic() - st.t_wall0
    t, theta = cols["t_s"], cols["theta_rad"]
    ft, fh = cols["f_toe_n"], cols["f_heel_n"]
    e30 = eq30_integrand(plan, ft, fh, theta)
    fell, interrupted, aborted = st.fell, st.interrupted, st.abort_reason is not None
    ph_out: list[dict[str, Any]] = []
    ok = not fell and not aborted and st.dut_fault is None
    for ph in phases(list(plan.run.plate), plan.run.duration_s):
        sel = (t >= ph["t_end_s"] - 1.0) & (t < ph["t_end_s"])
        exp = theta_expected(plan, ph["plate_rad"])
        if sel.sum() < 0.9 / dt:  # the run ended (fell) before this phase's last second
            ph_out.append({**ph, "theta_final_rad": None, "theta_expected_rad": exp, "force_error_final_n": None})
            ok = False
            continue
        th_f = float(theta[sel].mean())
        ph_out.append(
            {**ph, "theta_final_rad": th_f, "theta_expected_rad": exp, "force_error_final_n": float(e30[sel].mean())}
        )
        ok = ok and abs(th_f - exp) <= plan.run.tolerance_rad
    fall_pred = None
    if plan.run.expect == "fall":
        try:
            fall_pred = predicted_fall_s(plan)
        except Exception:  # the record must land even if the prediction cannot be made
            fall_pred = None
    try:
        stability = loop_verdict(plan)
    except Exception as e:  # the record must land even if the model cannot judge the loop
        stability = {"discrete_stable": None, "why": f"{type(e).__name__}: {e}"}
    fall_ok = (
        fell
        and not aborted
        and fall_pred is not None
        and st.fell_t is not None
        and abs(st.fell_t - fall_pred) <= FALL_TOL * fall_pred
    )
    # a fault scenario's FAULTs are what it provokes: its run completes unless it fell or died
    outcome = (
        "aborted" if aborted else "fell" if fell else "dut_fault" if st.dut_fault and not plan.faults else "completed"
    )
    fault_rows = []
    if plan.faults:
        counters = dict(st.dut_health)
        counters.update({f"rej_{k}": v for k, v in st.dut_status.get("rejects", {}).items()})
        fault_rows = (
            fl.evaluate(
                plan.faults,
                cols,
                dt,
                counters,
                st.fault_causes,
                STATE_FAULT,
                STATE_ACTIVE,
                proto.STATE_IDLE,
                param_in_force(plan, "TAU_LIMIT", plan.controller.torque_limit_nm),
            )
            if len(t)
            else []
        )
        faults_ok = bool(fault_rows) and all(r["passed"] for r in fault_rows) and not aborted
        # a fault scenario that expects to stand must also recover its posture: the phases,
        # and no fall; one that expects 'fault' is judged by the node's responses alone
        ok = faults_ok and (
            plan.run.expect == "fault"
            or (
                not fell
                and all(
                    p["theta_final_rad"] is not None
                    and abs(p["theta_final_rad"] - p["theta_expected_rad"]) <= plan.run.tolerance_rad
                    for p in ph_out
                )
            )
        )
    summary = {
        "scenario": plan.run.name,
        "source": plan.run.source,
        "outcome": outcome,
        "abort_reason": st.abort_reason,
        "abort_detail": st.abort_detail,
        "passed": bool(ok),
        "fell": fell,
        "fell_at_s": st.fell_t if fell else None,
        "fall_truth": st.fall_truth,
        "false_fall": bool(
            fell
            and st.fall_truth is not None
            and st.fall_truth["by"] == "controller"
            and st.fall_truth["toe_contact"]
            and st.fall_truth["heel_contact"]
        ),
        "dut_fault": st.dut_fault,
        "dut_fault_at_s": st.fell_t if st.dut_fault else None,
        "expect": plan.run.expect,
        "fall_expected_at_s": fall_pred,
        "stability": stability,  # the model of the controller that runs: Theorem 1 and the discrete check
        "as_expected": {
            "stand": bool(ok),
            "fall": bool(fall_ok),
            "fault": bool(ok),
            "offset": not fell and not aborted and st.dut_fault is None and not ok,
        }[plan.run.expect],
        "faults": fault_rows,
        "fault_causes": st.fault_causes,
        "fault_events": [list(e) for e in st.fault_events[:200]],
        "interrupted": interrupted,
        "ticks": len(trace),
        "last_tick_s": float(t[-1]) if t.size else None,
        "dut": plan.dut.kind,
        "placement": plan.dut.placement,
        # in-process: "mavlink-inproc" or "can-inproc" (the firmware, frames in memory), or None
        # (dut.link = "direct", the bare library called)
        "transport": (None if plan.dut.link == "direct" else f"{plan.dut.link}-inproc")
        if plan.dut.kind == "inproc"
        else plan.link.kind,
        "loop": plan.run.loop,
        "variant": plan.controller.variant,
        "phases": ph_out,
        "frames": st.counters,
        "dut_status": st.dut_status,
        "dut_health": st.dut_health,
        "dut_resets": st.dut_resets,
        "dut_messages": st.texts[-10:],
        "wall_s": wall,
        "real_time_factor": (len(trace) * dt / wall) if wall > 0 else None,
        # the tick loop alone: what one more scenario second costs, without the DUT's start
        "loop_real_time_factor": (len(trace) * dt / st.loop_wall_s) if st.loop_wall_s else None,
        "loop_wall_s": st.loop_wall_s,  # the tick loop alone: without setup, arming, teardown and the record
    }
    if plan.run.loop == "realtime" and realtime_stats:
        la = np.array(st.lat) * 1e6
        ji = np.array(st.jit) * 1e6
        summary["realtime"] = {
            # more than 16 samples awaited a reply at once: beyond that the 4-bit
            # index wraps, and the latency and the misses are not to be trusted
            "outstanding_max": st.outstanding_max,
            "index_wrapped": st.outstanding_max > REPLY_INDEX_SPAN,
            "deadline_misses": st.misses,
            "deadline_misses_per_10k": 1e4 * st.misses / len(trace) if len(trace) else None,
            "latency_us": {
                "mean": float(la.mean()) if la.size else None,
                "p50": float(np.percentile(la, 50)) if la.size else None,
                "p99": float(np.percentile(la, 99)) if la.size else None,
                "max": float(la.max()) if la.size else None,
            },
            # sample sent to its reply received, on log-spaced bins (the last bin is open)
            "latency_hist_us": {
                "edges": LATENCY_EDGES_US,
                "counts": np.histogram(np.clip(la, 0, LATENCY_EDGES_US[-1]), bins=LATENCY_EDGES_US)[0].tolist()
                if la.size
                else [],
            },
            "jitter_us": {
                "mean": float(ji.mean()) if ji.size else None,
                "p99": float(np.percentile(ji, 99)) if ji.size else None,
                "max": float(ji.max()) if ji.size else None,
            },
        }
    return summary
