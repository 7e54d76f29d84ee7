"""bus.asc, the CAN link's log in Vector's ASCII format, written a line a
frame by one %-format.

python-can's ASCWriter takes a Message object a frame and formats it
through several str.format calls: about 4 us a frame, two frames a tick,
which was a fifth of the in-process CAN loop's budget at 50x real time. This
writer writes the same file (the header, the trigger block, a line a frame
as python-can lays it out) from the frame's id and bytes, and marks each
frame's direction (Tx for what the harness sent, Rx for what it received).
python-can's reader reads it (tests/hil/test_record.py checks it line for
line against python-can's writer).
"""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime
from pathlib import Path
from typing import Any


def _asc_date(dt: datetime) -> str:
    # as python-can writes it: the milliseconds as a bare number (CANoe's 3 digits at most)
    return dt.strftime(f"%a %b %d %H:%M:%S.{dt.microsecond // 1000 % 1000} %Y")


class AscLog:
    """An .asc log: frames() for raw frames, on_message_received() for a
    python-can Message (a listener, as python-can's writers are); stop()
    ends the trigger block and closes the file."""

    CHANNEL = 1  # python-can's default for a message without a channel

    def __init__(self, path: Path | str) -> None:
        self.f = open(path, "w")
        self.f.write(f"date {_asc_date(datetime.now())}\nbase hex  timestamps absolute\ninternal events logged\n")
        self.started: float | None = None

    def begin(self, t: float) -> None:
        """The trigger block, started at t (time.time()): the first frame's time."""
        self.started = t
        self.f.write(f"Begin Triggerblock {_asc_date(datetime.fromtimestamp(t))}\n{0.0: 9.6f} Start of measurement\n")

    def write(self, lines: str) -> None:
        """Frame lines formatted elsewhere (the in-process tick's C side), after begin()."""
        self.f.write(lines)

    def frames(self, t: float, frames: Iterable[tuple[int, bytes]], rx: bool) -> None:
        """Frames (id, data) of one moment t (time.time()), received or sent."""
        self.f.write(self._lines(t, frames, "Rx" if rx else "Tx"))

    def exchange(
        self, t_tx: float, sent: Iterable[tuple[int, bytes]], t_rx: float, received: Iterable[tuple[int, bytes]]
    ) -> None:
        """A tick's frames sent at t_tx and those received at t_rx, in one write."""
        self.f.write(self._lines(t_tx, sent, "Tx") + self._lines(t_rx, received, "Rx"))

    def _lines(self, t: float, frames: Iterable[tuple[int, bytes]], d: str) -> str:
        if self.started is None:
            self.begin(t)
        assert self.started is not None
        ts = max(0.0, t - self.started)
        ch = self.CHANNEL
        return "".join(
            "% 9.6f %d  %-15X %-4s d %x %s\n" % (ts, ch, fid, d, len(data), data.hex(" ").upper())
            for fid, data in frames
        )

    def on_message_received(self, msg: Any) -> None:
        t = msg.timestamp or 0.0
        if self.started is None:
            self.begin(t)
        if msg.is_error_frame:
            assert self.started is not None
            self.f.write("% 9.6f %d  ErrorFrame\n" % (max(0.0, t - self.started), self.CHANNEL))
            return
        if msg.is_extended_id or msg.is_remote_frame:  # another node's frame on a shared bus: as python-can
            assert self.started is not None
            fid = f"{msg.arbitration_id:X}" + ("x" if msg.is_extended_id else "")
            kind = f"r {msg.dlc:x}" if msg.is_remote_frame else f"d {msg.dlc:x}"
            data = "" if msg.is_remote_frame else bytes(msg.data).hex(" ").upper()
            d = "Rx" if msg.is_rx else "Tx"
            self.f.write(f"{max(0.0, t - self.started): 9.6f} {self.CHANNEL}  {fid:<15} {d:<4} {kind} {data}\n")
            return
        self.frames(t, ((msg.arbitration_id, bytes(msg.data)),), bool(msg.is_rx))

    def flush(self) -> None:
        if not self.f.closed:
            self.f.flush()

    def stop(self) -> None:
        if not self.f.closed:
            self.f.write("End TriggerBlock\n")
            self.f.close()
