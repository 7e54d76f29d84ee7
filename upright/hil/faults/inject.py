"""The faults applied tick by tick: to the sample, to its bytes on the link,
and to the harness (stall, reset, hold, the clear and arm commands)."""

from __future__ import annotations

import dataclasses
import math
import random
import time
from collections.abc import Callable, Sequence

from upright.rig.rig import Rig
from upright.rig.sample import Sample

from ..transports.base import Transport
from .spec import BUS_KINDS, CELLS, FRAME_KINDS, SENSOR_KINDS, Fault


class Injector:
    """Applies a scenario's faults tick by tick: to the sample (sensor faults),
    to the sample's bytes on the link (frame faults), and to the harness (stall,
    and the clear/arm commands of the expectations). Random choices (rate,
    jitter, which bit) come from the scenario's seed: a run replays exactly."""

    def __init__(
        self, faults: Sequence[Fault], dt: float, seed: int, rig: Rig, on_reset: Callable[[], None] | None = None
    ) -> None:
        self.faults, self.dt, self.rig, self.on_reset = faults, dt, rig, on_reset
        self.rng = random.Random(seed * 7919 + 17)
        self.windows = [f.window(dt) for f in faults]
        self._now: list[tuple[Fault, int]] = []  # (fault, index) active at tick self.k
        self._next = 0  # the first fault not started yet
        self.k = -1
        self.held: dict[int, int] = {}  # fault index -> the value held by a stuck fault
        self.frames_from, self.frames_until = 1 << 62, -(1 << 62)  # the frame faults' span so far, in ticks
        self.delayed: list[tuple[int, bytes]] = []  # (due tick, raw bytes)
        self.swap: bytes | None = None  # reorder: the frame waiting for the next one
        # where a corruption lands in the link's frame: the link's own layout
        # (Transport.frame_layout; the runner sets the link's), MAVLink's by default
        self.layout: tuple[int, int, int] = Transport.frame_layout
        self.events: list[tuple[float, str, str]] = []  # (t_s, kind, what)
        self.hold_ends: list[int] = []  # the end ticks of the holds in force
        self.commands: dict[
            int, list[str | int]
        ] = {}  # tick -> the commands to send before its sample: "clear", "arm", or a code
        for i, f in enumerate(faults):
            if f.expect.clear_at_s is not None:
                kc = int(round(f.expect.clear_at_s / dt))
                self.commands.setdefault(kc, []).append("clear")
                self.commands.setdefault(kc + 2, []).append("arm")
            if f.kind in BUS_KINDS:
                a, b = self.windows[i]
                self.commands.setdefault(a, []).append(0xF1 if f.kind == "bus_off" else 0xF2)
                self.commands.setdefault(b, []).append(0xF3)

    def frames_unsettled(self, k: int, after: int = 10) -> bool:
        """A frame fault is on at tick k, or ended fewer than `after` ticks ago:
        the node may reject an intact frame now (over CAN, the first after a gap
        beyond MaxDeltaCounter, or after a swap, is a wrong sequence)."""
        assert k == self.k, "frames_unsettled() answers for the current tick only"
        return self.frames_from <= k < self.frames_until + after

    def active(self, k: int) -> list[tuple[Fault, int]]:
        """The faults whose window holds tick k, the tick begin_tick started."""
        assert k == self.k, "active() answers for the current tick only"
        return self._now

    # ---------------------------------------------------------------- per tick

    def begin_tick(self, k: int) -> list[str | int]:
        """Start tick k: a stall or a reset happens now; returns the commands
        ("clear", "arm", or a test-hook code) to send before this tick's sample."""
        self.k = k
        if self.hold_ends and min(self.hold_ends) <= k:
            self.hold_ends = [e for e in self.hold_ends if e > k]
            if not self.hold_ends:
                self.events.append((k * self.dt, "hold", "released"))
                self.rig.hold(False)
        # the faults are listed by their start: keep the ones still running, add the ones
        # starting now (once per tick, not a scan of every fault: a soak has hundreds)
        self._now = [(f, i) for f, i in self._now if k < self.windows[i][1]]
        while self._next < len(self.faults) and self.windows[self._next][0] <= k:
            i = self._next
            if k < self.windows[i][1]:
                self._now.append((self.faults[i], i))
                if self.faults[i].kind in FRAME_KINDS:
                    self.frames_from = min(self.frames_from, k)
                    self.frames_until = max(self.frames_until, self.windows[i][1])
            self._next += 1
        for f, i in self._now:
            if f.kind == "stall" and k == self.windows[i][0]:
                self.events.append((k * self.dt, "stall", f"{f.stall_ms:g} ms"))
                time.sleep(f.stall_ms / 1000.0)
            if f.kind == "hold" and k == self.windows[i][0]:
                self.events.append((k * self.dt, "hold", "the body held to the plate"))
                self.rig.hold(True)
                self.hold_ends.append(self.windows[i][1])
            if f.kind == "reset" and k == self.windows[i][0] and self.on_reset is not None:
                self.events.append((k * self.dt, "reset", "killed and restarted"))
                self.on_reset()
        return self.commands.get(k, [])

    def sample(self, s: Sample) -> Sample:
        """The sample as the faulty sensors report it."""
        enc, lc = s.encoder_count, list(s.loadcell_counts)
        cal = self.rig.calibration
        for f, i in self.active(self.k):
            if f.kind not in SENSOR_KINDS or f.kind == "nan":
                continue
            if f.target == "encoder":
                if f.kind == "stuck":
                    enc = self.held.setdefault(i, enc)
                elif f.kind == "glitch":
                    enc = enc + int(round(f.value / self.rig.enc_res))
                elif f.kind == "out_of_range":
                    enc = int(math.copysign(self.rig.cfg.robot.encoder.counts_per_rev // 4 + 64, enc or 1))
            else:
                c = CELLS.index(f.target)
                if f.kind == "stuck":
                    lc[c] = self.held.setdefault(i, lc[c])
                elif f.kind == "saturate":
                    lc[c] = cal.max_count
                elif f.kind in ("offset", "gain"):
                    force = (lc[c] - cal.zero_count) * cal.n_per_count
                    force = force + f.value if f.kind == "offset" else force * f.value
                    lc[c] = min(cal.max_count, max(0, int(round(force / cal.n_per_count)) + cal.zero_count))
        if enc == s.encoder_count and lc == list(s.loadcell_counts):
            return s
        return dataclasses.replace(s, encoder_count=enc, loadcell_counts=(lc[0], lc[1], lc[2], lc[3]))

    def decoded(self, values: tuple[float, float, float]) -> tuple[float, float, float]:
        """In-process: the controller's inputs (theta, F_T, F_H), NaN where a nan fault says."""
        th, ft, fh = values
        for f, _ in self.active(self.k):
            if f.kind == "nan":
                th = math.nan if f.target == "theta" else th
                ft = math.nan if f.target == "toe" else ft
                fh = math.nan if f.target == "heel" else fh
        return th, ft, fh

    def frames(self, raw: bytes) -> list[bytes]:
        """The byte strings to write for this tick's sample frame: the link's tx_filter."""
        k = self.k
        out = [b for due, b in self.delayed if due <= k]
        self.delayed = [(due, b) for due, b in self.delayed if due > k]
        if self.swap is not None:
            held, self.swap = self.swap, None
            out += [raw, held]  # the reorder: this frame overtakes the one held back
            return out
        for f, _ in self.active(k):
            if f.kind not in FRAME_KINDS or self.rng.random() >= f.rate:
                continue
            if f.kind == "drop":
                self.events.append((k * self.dt, "drop", ""))
                return out
            if f.kind == "duplicate":
                return out + [raw, raw]
            if f.kind == "reorder":
                self.swap = raw
                return out
            if f.kind == "delay":
                d = f.delay_s + self.rng.uniform(0.0, f.jitter_s)
                self.delayed.append((k + max(1, int(round(d / self.dt))), raw))
                return out
            if f.kind == "corrupt":
                b = bytearray(raw)
                lo, hi, crc_at = self.layout
                if f.mode == "bitflip":
                    pos = self.rng.randrange(lo, len(b) + hi)  # a payload bit: the CRC must catch it
                    b[pos] ^= 1 << self.rng.randrange(8)
                elif f.mode == "crc":
                    b[crc_at] ^= 0xFF
                else:  # truncate: the frame ends early (MAVLink: the parser reads into the next; CAN: a short DLC)
                    b = b[: max(1, len(b) // 2)]
                return out + [bytes(b)]
        return out + [raw]
