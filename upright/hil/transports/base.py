"""What every transport shares: the Transport interface (python-can's BusABC
pattern: send_sample, recv_reply, command, set_param, close), the reply,
the frame counters and the link errors."""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .. import proto

# what every link's reply carries of its sample's index (CAN's TORQUE: 4 bits)
REPLY_INDEX_SPAN = 16


def same_index(a: int, b: int) -> bool:
    """Two sample indices alike in the bits a reply carries of them."""
    return a % REPLY_INDEX_SPAN == b % REPLY_INDEX_SPAN


class LinkError(RuntimeError):
    """A link that cannot be opened or used; the message says why."""


@dataclass(slots=True)
class Reply:
    sample_idx: int
    tau_nm: float
    tau_theta_nm: float
    tau_force_nm: float
    flags: int
    state: int
    t_rx: float = 0.0
    tick: int = 0  # a sim-clock node: the UPR_SIM_TICK this answers


@dataclass
class Counters:
    sent: int = 0
    received: int = 0
    rejected: int = 0
    lost: int = 0


class DutExited(LinkError):
    """The DUT's process ended (or its emulator did): noticed from the process, not from the silence."""


class Transport(ABC):
    name = "transport"

    sim_clock = False  # True: the node keeps the harness's time (send_tick after each tick's frames)
    synchronous = False  # True: the node answers within the send (in-process): nothing to wait for
    # fault injection: callable(raw bytes of a sample) -> the byte strings to write now
    tx_filter: Callable[[bytes], list[bytes]] | None = None
    # where the filter's corruptions land in a sample's frame: (first byte a bit flip may
    # hit, the end of that span counted from the frame's end, the CRC's byte)
    frame_layout: tuple[int, int, int] = (10, -2, -1)  # MAVLink 2: header, payload, CRC last
    # False when the filter kept this tick's sample from reaching the node intact: a
    # lockstep loop without a simulated clock then holds the last command, not waits
    reply_expected = True

    def __init__(self) -> None:
        self.counters = Counters()
        self.replies: list[Reply] = []  # torque replies not yet taken
        self.status: dict[str, Any] = {}  # latest DUT status: state, flags, rejects
        self.texts: list[str] = []  # STATUSTEXTs received
        self.health: dict[str, Any] = {}  # latest UPR_HEALTH: the node's counters and fault cause
        self.fault_causes: list[int] = []  # every FAULT cause UPR_HEALTH reported, in order (changes only)
        self.resets = 0  # times the node's uptime went back

    @abstractmethod
    def send_sample(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int = 0) -> None: ...

    @abstractmethod
    def _pump(self, timeout_s: float) -> None:
        """Read what arrives within timeout_s (at least one read) and handle it."""

    def recv_reply(self, timeout_s: float) -> Reply | None:
        """The next torque reply, or None after timeout_s."""
        if self.synchronous:
            if not self.replies:
                self._pump(0.0)
            return self.replies.pop(0) if self.replies else None
        deadline = time.monotonic() + timeout_s
        while not self.replies:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            self._pump(left)
        return self.replies.pop(0)

    def drain(self, t_s: float = 0.05) -> None:
        """Handle whatever arrives for t_s (status, late replies)."""
        if self.synchronous:
            self._pump(0.0)
            return
        end = time.monotonic() + t_s
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return
            self._pump(left)

    @abstractmethod
    def command(self, cmd: int) -> None: ...

    sim_ticks = 0  # a sim-clock link: the ticks sent
    sim_us = 0  # its clock, advanced by sim_period_us a tick
    sim_period_us = 0

    def _advance_clock(self) -> None:
        """A sim-clock link's clock, one period on (a tick about to be sent)."""
        self.sim_us += self.sim_period_us
        self.sim_ticks += 1

    def one_pass(self) -> bool:
        """True when tick() may carry this tick: a synchronous link whose
        samples no fault filter touches (the in-process firmware's)."""
        return False

    def tick(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> Reply | None:
        """One lockstep tick in one pass, on a link where one_pass(): the
        sample (and on the simulated clock the tick) sent as send_sample and
        send_tick send them, the node's answer taken at once, and the reply
        to this tick or this sample returned, older ones dropped, as the
        waiting path drops them. None: no reply yet, and the caller waits
        for one as on any link (runner/exchange.py)."""
        raise LinkError(f"{self.name}: no one-pass tick on this link")

    def _this_ticks(self, idx: int) -> Reply | None:
        """The reply to this tick (on the simulated clock) or to sample idx,
        from the replies taken; those before it are dropped."""
        replies = self.replies
        want = self.sim_ticks
        while replies:
            r = replies.pop(0)
            if (r.tick == want) if self.sim_clock else same_index(r.sample_idx, idx):
                return r
        return None

    def send_tick(self, again: bool = False) -> None:
        """Advance a sim-clock node by one period; it answers with one reply
        (again: the last tick once more, its frame or reply lost)."""
        raise LinkError(f"{self.name}: this link has no simulated clock")

    def set_param(self, name: str, value: float, timeout_s: float = 2.0) -> tuple[bool, float, str]:
        """(accepted, value in force, reason). Links without parameters raise."""
        raise LinkError(f"{self.name}: this link carries no parameters; pass them to the DUT at launch")

    def _commit(self, timeout_s: float) -> dict[str, float]:
        """Send PARAM_COMMIT and collect {name: value in force} of every parameter."""
        raise LinkError(f"{self.name}: this link carries no parameters")

    def push_params(self, params: dict[str, Any], timeout_s: float = 2.0) -> None:
        """Set a whole parameter set as one push: PARAM_BEGIN, a PARAM_SET each,
        PARAM_COMMIT. The node checks the set whole, so an intermediate
        combination never needs to pass, and a push that dies half way leaves
        the old, checked set in force (and the gain check as it was). Raises
        LinkError, naming the parameters, when the set in force is not this one."""
        self.command(proto.CMD_PARAM_BEGIN)
        for k, v in params.items():
            ok, got, why = self.set_param(k, v, timeout_s=timeout_s)
            if not ok:
                self.command(proto.CMD_PARAM_ABORT)
                raise LinkError(f"the DUT refused {k}={v:.6g} (kept {got:.6g}): {why}")
        n_txt = len(self.texts)
        in_force = self._commit(timeout_s)
        bad = {
            k: (v, in_force.get(k))
            for k, v in params.items()
            if k not in in_force or abs(in_force[k] - v) > 1e-6 * max(1.0, abs(v))
        }
        if bad:
            why = " ".join(self.texts[n_txt:]) or "no reason given"
            raise LinkError(
                f"the DUT refused the parameter set ({why}); wanted, in force: "
                + ", ".join(f"{k} {w:.6g}, {g}" for k, (w, g) in sorted(bad.items()))
            )

    def close(self) -> None:  # noqa: B027 - a default: a transport without resources has nothing to close
        pass

    def __enter__(self) -> Transport:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# ------------------------------------------------------------------ byte streams
