"""The run's trace: its columns in memory, and trace.csv streamed as the run
goes; and the one way a record is written whole (write_atomic)."""

from __future__ import annotations

import csv
import os
from pathlib import Path
from typing import Any

import numpy as np


class Trace:
    """The run's columns, kept in numpy blocks of CHUNK rows (14 doubles a
    tick: an hour's soak at 1 kHz is 400 MB, not the 2 GB of Python tuples)."""

    cols = (
        "t_s",
        "theta_rad",
        "theta_dot_radps",
        "tau_nm",
        "tau_theta_nm",
        "tau_force_nm",
        "f_toe_n",
        "f_heel_n",
        "plate_rad",
        "flags",
        "state",
        "toe_contact",
        "heel_contact",
        "tau_ankle_nm",
    )  # the torque across the ankle: the motor's (lagged, limited) plus a passive ankle's
    CHUNK = 65536

    def __init__(self) -> None:
        self._blocks: list[np.ndarray] = []
        self.n = 0

    def __len__(self) -> int:
        return self.n

    def add(self, *vals: float) -> None:
        i = self.n % self.CHUNK
        if i == 0:
            self._blocks.append(np.empty((self.CHUNK, len(self.cols))))
        self._blocks[-1][i] = vals
        self.n += 1

    def arrays(self) -> dict[str, np.ndarray]:
        """Every column as a float array."""
        a = np.concatenate(self._blocks)[: self.n] if self._blocks else np.empty((0, len(self.cols)))
        return {c: a[:, i] for i, c in enumerate(self.cols)}


class TraceWriter(Trace):
    """The trace, streamed to trace.csv as the run goes and flushed every
    flush_ticks rows (100 ms of simulated time), so a run that dies keeps
    it up to its last flushed tick; the rows stay in memory for the summary."""

    def __init__(self, path: Path, flush_ticks: int, recorder: Any = None) -> None:
        super().__init__()
        self.recorder = recorder  # run.mcap (upright/hil/record/): each row too, flushed with the csv
        self.f = open(path, "w", newline="")
        csv.writer(self.f).writerow(self.cols)
        self.flush_ticks = max(1, flush_ticks)
        self._formats: dict[tuple[type, ...], str] = {}

    def _format(self, kinds: tuple[type, ...]) -> str:
        """The row format for values of these types: a float as %.6g, anything
        else as its int (%d), as a csv writer would write the row (no field
        needs quoting; the excel dialect ends a row with CR LF)."""
        fmt = ",".join("%.6g" if issubclass(k, float) else "%d" for k in kinds) + "\r\n"
        self._formats[kinds] = fmt
        return fmt

    def add(self, *vals: float) -> None:
        super().add(*vals)
        kinds = tuple(map(type, vals))
        self.f.write((self._formats.get(kinds) or self._format(kinds)) % vals)
        if self.recorder is not None:
            self.recorder.tick(vals)
        if self.n % self.flush_ticks == 0:
            self.f.flush()
            if self.recorder is not None:
                self.recorder.flush()

    def close(self) -> None:
        if not self.f.closed:
            self.f.flush()
            os.fsync(self.f.fileno())
            self.f.close()


def _json_value(v: object) -> object:
    """numpy scalars and arrays as JSON: a summary must always be writable."""
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    return str(v)


def write_atomic(path: Path, text: str) -> None:
    """Write a temporary file beside path, then rename: readers see the old
    file or the new one, never half of one."""
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
