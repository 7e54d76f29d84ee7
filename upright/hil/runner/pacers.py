"""How each tick's sample reaches the DUT and its reply comes back: one pacer
per mode of the loop.

  Direct     the library called in-process (dut.link = "direct"): no frames
  Lockstep   the sample sent, the reply to that sample awaited
  SimClock   the sample and the simulator's tick sent, the tick's reply awaited
             (the node runs on the simulated clock)
  Realtime   a 1 kHz wall clock: the torque that has arrived by the next tick
             is applied; latency, jitter and deadline misses are recorded

Each returns the tick's reply, or None when none applies (the motor holds
its command); a DUT that stops answering raises DutSilent, never hangs.
"""

from __future__ import annotations

import collections
import time
from typing import TYPE_CHECKING, Any

from .. import faults as fl
from ..dut import Dut
from ..transports import DutExited, Reply, Transport
from ..transports.base import same_index
from .exchange import DutSilent, command_code, match_reply, recv, recv_tick
from .state import RunState

if TYPE_CHECKING:
    from upright.rig.sample import Sample


class Pacer:
    def __init__(self, st: RunState, dut: Dut, inj: fl.Injector | None) -> None:
        self.st, self.dut, self.inj = st, dut, inj
        self.timeout = st.plan.dut.timeout_s
        self.last: Reply | None = None  # the last reply: what a held tick reports

    def exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        r = self._exchange(k, idx, s, age_us, cmds)
        self.last = r or self.last
        return r

    def _exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        raise NotImplementedError


class Direct(Pacer):
    def _exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        return self.dut.step(idx, s, age_us)


class _Linked(Pacer):
    """A DUT behind a link: the injector's commands, then the sample."""

    def __init__(self, st: RunState, dut: Dut, inj: fl.Injector | None) -> None:
        super().__init__(st, dut, inj)
        assert dut.link is not None
        self.link: Transport = dut.link

    def send(self, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> None:
        for cmd in cmds:
            self.link.command(command_code(cmd))
        self.link.send_sample(idx, s.encoder_count, s.loadcell_counts, age_us)
        if self.link.sim_clock:
            self.link.send_tick()  # one reply per tick: the motor command in force


class Lockstep(_Linked):
    def _exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        link = self.link
        if not cmds and link.one_pass():  # the in-process firmware: the tick in one pass
            r = link.tick(idx, s.encoder_count, s.loadcell_counts, age_us)
            if r is not None:
                return r
            return self._await(k, idx)
        self.send(idx, s, age_us, cmds)
        if not link.reply_expected:
            # a frame fault kept the sample from the node: no reply will come, and
            # the motor holds its last command, the trace its last reported state
            # (a late reply is skipped by its index)
            link.reply_expected = True
            return self.last
        return self._await(k, idx)

    def _await(self, k: int, idx: int) -> Reply | None:
        dut, timeout = self.dut, self.timeout
        if self.inj is not None and self.inj.frames_unsettled(k):
            # the node may reject an intact frame just after a fault (over CAN the
            # first one after a gap beyond MaxDeltaCounter): wait briefly, then hold
            r = recv(dut, 0.1)
            while r is not None and not same_index(r.sample_idx, idx):
                r = recv(dut, 0.1)
            return r or self.last
        r = recv(dut, timeout)
        while r is not None and not same_index(r.sample_idx, idx):
            r = recv(dut, timeout)  # a stale reply to an earlier sample
        if r is None:
            raise DutSilent(f"the DUT stopped answering at tick {k} (no reply within {timeout} s)")
        return r


class SimClock(_Linked):
    def _exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        if not cmds and self.link.one_pass():  # the in-process firmware: the tick in one pass
            r = self.link.tick(idx, s.encoder_count, s.loadcell_counts, age_us)
            if r is not None:
                return r
            return recv_tick(self.dut, self.timeout)
        self.send(idx, s, age_us, cmds)
        return recv_tick(self.dut, self.timeout)  # one reply per tick, whatever reached the node


class Realtime(_Linked):
    def __init__(self, st: RunState, dut: Dut, inj: fl.Injector | None) -> None:
        super().__init__(st, dut, inj)
        self.t_next = time.perf_counter()
        self.silent_since: float | None = None
        self.pending: collections.deque[Any] = collections.deque()  # (sample index, send time) awaiting a reply

    def _exchange(self, k: int, idx: int, s: Sample, age_us: int, cmds: list[Any]) -> Reply | None:
        link, st = self.link, self.st
        for cmd in cmds:
            link.command(command_code(cmd))
        now = time.perf_counter()
        while now < self.t_next:
            if self.t_next - now > 0.0015:
                time.sleep(self.t_next - now - 0.001)
            now = time.perf_counter()
        st.jit.append(now - self.t_next)
        t_send = time.monotonic()
        link.send_sample(idx, s.encoder_count, s.loadcell_counts, age_us)
        if link.sim_clock:
            link.send_tick()
        # The torque that has arrived by the next tick is applied (a motor
        # driver holds the latest command). A reply is matched to its own
        # sample for the latency; one that comes after its tick is a miss.
        self.pending.append((idx, t_send))
        self.t_next += st.dt
        r = None
        while True:
            got = link.recv_reply(max(0.0, self.t_next - time.perf_counter() - 0.0001))
            if got is None:
                break
            match_reply(self.pending, got, st)
            r = got
            if same_index(got.sample_idx, idx):
                break
        if r is None or not same_index(r.sample_idx, idx):
            st.misses += 1
        if r is None:
            why = self.dut.exited()
            if why:
                raise DutExited(why)
            self.silent_since = self.silent_since or time.monotonic()
            if time.monotonic() - self.silent_since > self.timeout:
                raise DutSilent(f"no reply for {self.timeout} s in real time (tick {k})")
        else:
            self.silent_since = None
        return r


def pacer_for(st: RunState, dut: Dut, inj: fl.Injector | None) -> Pacer:
    if dut.link is None:
        return Direct(st, dut, inj)
    if st.plan.run.loop == "realtime":
        return Realtime(st, dut, inj)
    if dut.link.sim_clock:
        return SimClock(st, dut, inj)
    return Lockstep(st, dut, inj)
