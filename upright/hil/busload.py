"""CAN bus load measured from a bus log: every frame's exact length on the
wire, bit stuffing included, summed per control tick.

The DBC gives a bound (every frame at worst-case stuffing, upright/hil/proto.py's
bus_load). This module counts what a real log holds instead: it reads the
log with python-can's LogReader, rebuilds each classic data frame's bits
(SOF, identifier, control field, data, CRC-15 as ISO 11898-1 computes it),
inserts the stuff bits a transmitter would, and adds the fixed tail (CRC
delimiter, ACK, EOF) and the 3-bit interframe space. A lockstep run's
timestamps are the harness's pace, not real time, so the load is per tick:
the bits of the loop's frames divided by the ticks (the sensor frames the
rig sent), times the loop's rate.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

CRC15_POLY = 0x4599
TAIL_BITS = 1 + 2 + 7  # CRC delimiter, ACK slot and delimiter, end of frame
IFS_BITS = 3


def _bits(value: int, n: int) -> list[int]:
    return [(value >> (n - 1 - i)) & 1 for i in range(n)]


def crc15(bits: list[int]) -> int:
    """CAN's CRC-15 (x^15 + x^14 + x^10 + x^8 + x^7 + x^4 + x^3 + 1) over the
    bits from SOF to the end of the data field, MSB first."""
    crc = 0
    for b in bits:
        nxt = b ^ ((crc >> 14) & 1)
        crc = (crc << 1) & 0x7FFF
        if nxt:
            crc ^= CRC15_POLY
    return crc


def stuff_count(bits: list[int]) -> int:
    """Stuff bits a transmitter inserts: after five equal bits, one of the
    other value, which itself starts the next run."""
    count, run, last = 0, 0, None
    for b in bits:
        if b == last:
            run += 1
        else:
            last, run = b, 1
        if run == 5:
            count += 1
            last, run = 1 - b, 1  # the stuff bit
    return count


def frame_bits(arbitration_id: int, dlc: int, data: bytes, extended: bool = False, remote: bool = False) -> int:
    """Bits of one classic CAN frame on the wire, stuffing and interframe space included."""
    if not 0 <= dlc <= 8:
        raise ValueError(f"classic CAN has DLC 0..8, not {dlc}")
    payload = b"" if remote else bytes(data[:dlc])
    if extended:
        head = [0, *_bits(arbitration_id >> 18, 11), 1, 1, *_bits(arbitration_id & 0x3FFFF, 18), int(remote), 0, 0]
    else:
        head = [0, *_bits(arbitration_id, 11), int(remote), 0, 0]
    body = head + _bits(dlc, 4) + [b for byte in payload for b in _bits(byte, 8)]
    stuffed = body + _bits(crc15(body), 15)
    return len(stuffed) + stuff_count(stuffed) + TAIL_BITS + IFS_BITS


def worst_frame_bits(dlc: int) -> int:
    """The bound for an 11-bit frame: one stuff bit per four after the first
    of the 34 + 8 dlc stuffable bits (as upright/hil/proto.py's bus_load uses)."""
    return 47 + 8 * dlc + (34 + 8 * dlc - 1) // 4


@dataclass
class BusLoad:
    frames: int = 0
    bits: int = 0
    ticks: int = 0
    by_id: Counter[int] = field(default_factory=Counter)  # frame id -> frames
    bits_by_id: Counter[int] = field(default_factory=Counter)
    worst_bits: int = 0
    worst_by_id: Counter[int] = field(default_factory=Counter)
    span_s: float = 0.0  # first to last frame, by the log's (wall) clock

    def per_tick(self) -> float:
        return self.bits / self.ticks if self.ticks else 0.0

    def load(self, bitrate: int, rate_hz: float = 1000.0) -> float:
        """Share of the bus at this bit rate, the loop running at rate_hz."""
        return self.per_tick() * rate_hz / bitrate

    def worst_load(self, bitrate: int, rate_hz: float = 1000.0) -> float:
        return (self.worst_bits / self.ticks if self.ticks else 0.0) * rate_hz / bitrate

    def loop_load(
        self, bitrate: int, clock_ids: tuple[int, ...], rate_hz: float = 1000.0, worst: bool = False
    ) -> float:
        """The load of the loop run in real time at rate_hz, from a lockstep
        log: frames sent per tick (the sample, the torque, every n-th tick's
        frames) counted per tick, and frames the node sends by its own clock
        (clock_ids: its status and heartbeat) per second of the log's own
        time, which is the node's. In lockstep slower than real time a tick
        lasts longer than 1/rate_hz, so per tick the clock's frames would
        count more often than a real-time loop sends them."""
        by = self.worst_by_id if worst else self.bits_by_id
        tick_bits = sum(b for i, b in by.items() if i not in clock_ids)
        clock_bits = sum(b for i, b in by.items() if i in clock_ids)
        per_s = (tick_bits / self.ticks if self.ticks else 0.0) * rate_hz
        per_s += clock_bits / self.span_s if self.span_s > 0 else 0.0
        return per_s / bitrate


def measure(log: str | Path, tick_id: int, skip_ids: tuple[int, ...] = ()) -> BusLoad:
    """The load of a bus log: every data frame counted, error frames left
    out; one tick per frame of tick_id (the rig's sample frame)."""
    import can

    out = BusLoad()
    t_first: float | None = None
    for msg in can.LogReader(str(log)):
        if msg.is_error_frame or msg.arbitration_id in skip_ids:
            continue
        t_first = msg.timestamp if t_first is None else t_first
        out.span_s = msg.timestamp - t_first
        if getattr(msg, "is_fd", False):
            raise ValueError("CAN FD frames: this counts classic CAN only")
        bits = frame_bits(msg.arbitration_id, msg.dlc, bytes(msg.data), msg.is_extended_id, msg.is_remote_frame)
        out.frames += 1
        out.bits += bits
        worst = worst_frame_bits(msg.dlc) if not msg.is_extended_id else bits
        out.worst_bits += worst
        out.worst_by_id[msg.arbitration_id] += worst
        out.by_id[msg.arbitration_id] += 1
        out.bits_by_id[msg.arbitration_id] += bits
        if msg.arbitration_id == tick_id:
            out.ticks += 1
    return out
