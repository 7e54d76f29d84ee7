"""One sample's exchange with a node: the reply within a timeout (a DUT
process that exits is noticed at once), the reply to a simulator's tick,
which reply answers which sample, and arming a node before the loop."""

from __future__ import annotations

import collections
import time
from typing import Any

from upright.rig.rig import Rig

from .. import proto
from ..dut import Dut
from ..transports import DutExited, LinkError, MavlinkTransport, Reply, Transport
from ..transports.base import same_index
from .state import RunState

STATE_ACTIVE, STATE_FAULT = proto.STATE_ACTIVE, proto.STATE_FAULT


class DutSilent(LinkError):
    pass


def link_state(link: Transport, r: Reply) -> int:
    # MAVLink replies carry the state; over CAN it comes with STATUS frames
    return r.state if isinstance(link, MavlinkTransport) else int(link.status.get("state", r.state))


def arm(dut: Dut, rig: Rig, timeout_s: float) -> int:
    """Send samples until the DUT answers, clear a FAULT left by an earlier
    session, ARM it, and wait for ACTIVE. The rig is held meanwhile (it does
    not step). Returns the next sample index."""
    link = dut.link
    assert link is not None  # a node's DUT has its link from the start
    s = rig.sample()
    idx = 0

    def exchange(t: float = timeout_s) -> Reply | None:
        nonlocal idx
        link.send_sample(idx, s.encoder_count, s.loadcell_counts)
        if link.sim_clock:
            link.send_tick()
        idx += 1
        return link.recv_reply(t)

    r = None
    for k in range(3):  # a node still synchronised to an earlier sender rejects the first frames once
        r = exchange(min(1.0, timeout_s) if k < 2 else timeout_s)
        if r is not None:
            break
    if r is None:
        raise DutSilent(f"the DUT did not answer the first samples within {timeout_s} s each")
    for k in range(40):
        state = link_state(link, r)
        if state == STATE_ACTIVE:
            return idx
        if k % 5 == 0:
            link.command(proto.CMD_CLEAR_FAULT if state == STATE_FAULT else proto.CMD_ARM)
        r = exchange()
        if r is None:
            raise DutSilent(f"the DUT stopped answering while arming (timeout {timeout_s} s)")
    texts = "; ".join(link.texts[-3:]) or "no reason given"
    raise LinkError(f"the DUT did not become ACTIVE after ARM: {texts}")


def recv_tick(dut: Dut, timeout_s: float) -> Reply | None:
    """The reply to the tick just sent to a sim-clock node. A tick whose frame
    was lost (a truncated frame before it swallows it) is sent again after
    50 ms; the node answers a repeated tick idempotently, and a reply to an
    older tick is skipped by its tick number."""
    link = dut.link
    assert link is not None and link.sim_clock  # UPR_SIM_TICK over MAVLink, SIM_TICK over CAN
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        r = recv(dut, min(0.05, left))
        if r is None:
            link.send_tick(again=True)
        elif r.tick == link.sim_ticks:
            return r


def recv(dut: Dut, timeout_s: float) -> Reply | None:
    """A reply within timeout_s; a DUT process that has exited is noticed at
    once (the link is polled in slices and the process checked between)."""
    link = dut.link
    assert link is not None
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        r = link.recv_reply(min(left, 0.05) if left > 0 else 0.0)
        if r is not None:
            return r
        why = dut.exited()
        if why:
            raise DutExited(why)
        if left <= 0:
            return None


def command_code(cmd: str | int) -> int:
    """An injector's command: "clear", "arm", or a test-hook code."""
    if cmd == "clear":
        return int(proto.CMD_CLEAR_FAULT)
    if cmd == "arm":
        return int(proto.CMD_ARM)
    if isinstance(cmd, int):
        return cmd
    raise ValueError(f"not a command: {cmd!r}")


def match_reply(pending: collections.deque[Any], got: Reply, st: RunState) -> None:
    """The real-time loop's reply to its sample, for the latency. Replies
    come in order, so the oldest outstanding sample with the reply's index
    is the one it answers (the older ones were never answered). The index
    has 4 bits: once more than 16 samples are outstanding, two share it,
    and a reply 16 or more ticks late cannot be told from a prompt one (its
    latency and its miss are then wrong); the summary's index_wrapped says
    that this happened, outstanding_max how far."""
    st.outstanding_max = max(st.outstanding_max, len(pending))
    while pending and not same_index(pending[0][0], got.sample_idx):
        pending.popleft()  # never answered
    if pending:
        st.lat.append(got.t_rx - pending.popleft()[1])
