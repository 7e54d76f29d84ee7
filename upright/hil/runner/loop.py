"""The tick loop: the rig makes a sample, the pacer of the loop's mode
carries it to the DUT and brings the reply, the rig applies its torque; the
trace, falls and the DUT's own faults are recorded as it goes."""

from __future__ import annotations

import collections
import sys
from typing import Any

from upright import lib as upright_lib
from upright.rig.rig import Rig

from .. import faults as fl
from .. import proto
from ..dut import Dut
from ..dut.base import restart_hook
from .pacers import pacer_for
from .state import RunState

FALL_FLAG = upright_lib.FLAGS["FALL"]
WATCHDOG_FLAG = proto.APP_FLAG_WATCHDOG  # from the dialect, as the firmware's
STATE_ACTIVE, STATE_FAULT = proto.STATE_ACTIVE, proto.STATE_FAULT


class Progress:
    """The run's progress on stderr (tqdm): redrawn 4 times a second on a
    terminal, a line every 5 s in a log, nothing when disabled."""

    def __init__(self, total: int, enabled: bool, label: str):
        from tqdm import tqdm

        tty = sys.stderr.isatty()
        self.bar = tqdm(
            total=total,
            desc=label,
            unit="tick",
            disable=not enabled,
            file=sys.stderr,
            mininterval=0.25 if tty else 5.0,
            dynamic_ncols=tty,
            leave=True,
        )
        self.k = 0

    def update(self, k: int, force: bool = False) -> None:
        if k > self.k:
            self.bar.update(k - self.k)
            self.k = k
        if force:
            self.bar.close()


def loop(st: RunState, dut: Dut, rig: Rig, idx: int, progress: bool | None) -> None:
    plan, dt = st.plan, st.dt
    n = int(round(plan.run.duration_s / dt))
    link = dut.link  # None: an in-process DUT with dut.link = "direct" (the library called, no frames)
    prog = Progress(
        n,
        (plan.run.duration_s > 3.0) if progress is None else progress,
        f"upright {plan.run.name} ({plan.dut.kind}, {plan.dut.link if plan.dut.kind == 'inproc' else plan.link.kind})",
    )
    tau = 0.0
    delay = plan.rig.delay_ticks
    queue: collections.deque[Any] = collections.deque(maxlen=delay + 1)
    inj = fl.Injector(plan.faults, dt, plan.run.seed, rig, on_reset=restart_hook(dut)) if plan.faults else None
    # a DUT that decodes its samples itself takes the faults on its inputs; any other on its frames
    on_frames = inj is not None and not dut.set_input_filter(inj.decoded) and link is not None
    if inj is not None and on_frames and link is not None:
        link.tx_filter = inj.frames
        inj.layout = link.frame_layout
    pacer = pacer_for(st, dut, inj)
    exchange, add, sample, step = pacer.exchange, st.trace.add, rig.sample, rig.step
    no_faults = inj is None
    held = (float("nan"), float("nan"), 0, -1)  # a tick without a reply: its parts as the trace has them
    # a sample's age, as the sensor stamps it (its latency before the frame goes out): the
    # node rejects a sample stale by its age (MAX_AGE), the library zeroes its torque
    ages = [int(round(j * dt * 1e6)) for j in range(delay + 1)]
    try:
        for k in range(n):
            cmds = inj.begin_tick(k) if inj is not None else []
            s = sample()
            queue.append(s)
            s_tx = queue[0]  # what reaches the controller: the sample of `delay` periods ago
            age_us = ages[len(queue) - 1]
            if inj is not None:
                s_tx = inj.sample(s_tx)
            r = exchange(k, idx, s_tx, age_us, cmds)
            idx += 1
            if r is not None:
                tau = r.tau_nm
                parts = (r.tau_theta_nm, r.tau_force_nm, r.flags, r.state)
            else:
                parts = held
            add(
                s.t_s,
                s.theta_rad,
                s.theta_dot_radps,
                tau,
                parts[0],
                parts[1],
                s.f_toe_n,
                s.f_heel_n,
                s.plate_rad,
                parts[2],
                parts[3],
                s.toe_contact,
                s.heel_contact,
                s.tau_applied_nm,
            )
            step(tau)
            if _ends_here(st, s, r, no_faults):
                break
            if not k & 63:
                prog.update(k)
    finally:
        prog.update(len(st.trace), force=True)
        if inj is not None:
            st.fault_events = inj.events
            if on_frames and dut.link is not None:
                dut.link.tx_filter = None


def _ends_here(st: RunState, s: Any, r: Any, no_faults: bool) -> bool:
    """A fall (the body beyond the limit, or the library's fall latch), or a
    FAULT that is not a fall: recorded, and true when the run stops here. In a
    fault scenario the latch may answer an injected sensor fault: there only
    the body's angle counts, and the run goes on past a FAULT, whose
    expectations judge what follows."""
    limit = st.plan.controller.theta_limit_rad
    if abs(s.theta_rad) > limit or (no_faults and r is not None and r.flags & FALL_FLAG):
        st.fell, st.fell_t = True, s.t_s
        # what the truth was when the fall was called: a latch that trips while the
        # body is within the limit and both contacts hold is a false detection
        st.fall_truth = {
            "by": "truth" if abs(s.theta_rad) > limit else "controller",
            "theta_rad": float(s.theta_rad),
            "toe_contact": bool(s.toe_contact),
            "heel_contact": bool(s.heel_contact),
        }
        return True
    if r is not None and r.state == STATE_FAULT and st.dut_fault is None:
        # a FAULT that is not a fall (the watchdog): zero torque from here on
        st.dut_fault = "watchdog" if r.flags & WATCHDOG_FLAG else "fault"
        st.fell_t = s.t_s
        return no_faults
    return False


def teardown(st: RunState, dut: Dut) -> None:
    """Disarm (to IDLE, not a watchdog FAULT) and collect the link's counters;
    a link that is gone already is no error here."""
    link = dut.link
    if link is None:
        return
    if not dut.exited():
        try:
            link.command(proto.CMD_DISARM)
            if link.sim_clock:
                # 0.1 s more of simulated time, without samples (IDLE now): the node's
                # periodic UPR_TELEMETRY and UPR_HEALTH bring its final counters
                for _ in range(int(round(0.1 / st.dt)) + 1):
                    link.send_tick()
            link.drain(0.15)
        except Exception:
            pass
    c = link.counters
    st.counters = {"sent": c.sent, "received": c.received, "rejected": c.rejected, "lost": c.lost}
    st.dut_status = dict(link.status)
    st.dut_health = {k: v for k, v in link.health.items() if k != "mavpackettype"}
    st.fault_causes = [proto.FAULTS.get(c, str(c)) for c in link.fault_causes]
    st.dut_resets = link.resets
    st.texts = list(link.texts)
