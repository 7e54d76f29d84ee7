"""The run's trace: its columns in memory, and trace.csv streamed as the run
goes; and the one way a record is written whole (write_atomic)."""

from __future__ import annotations

import csv
import os
from itertools import chain
from pathlib import Path
from typing import Any

import numpy as np

from ..record.schemas import TRACE_INTS


class Trace:
    """The run's columns, kept in numpy blocks of CHUNK rows (14 doubles a
    tick: an hour's soak at 1 kHz is 400 MB, not the 2 GB of Python tuples).
    A row is taken as a tuple and the rows go into the block BATCH at a time
    (a numpy row assignment a tick cost more than the tuple)."""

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
    BATCH = 100

    def __init__(self, batch: int | None = None) -> None:
        self._blocks: list[np.ndarray] = []
        self._rows: list[tuple[Any, ...]] = []  # taken, not yet in a block
        self.batch = max(1, min(batch or self.BATCH, self.CHUNK))
        self.n = 0  # rows in the blocks

    def __len__(self) -> int:
        return self.n + len(self._rows)

    def add(self, *vals: float) -> None:
        rows = self._rows
        rows.append(vals)
        if len(rows) >= self.batch:
            self.commit()

    def commit(self) -> None:
        """The rows taken since the last commit, into the blocks."""
        rows, self._rows = self._rows, []
        if not rows:
            return
        a = np.array(rows, dtype=float)
        at = 0
        while at < len(rows):
            i = self.n % self.CHUNK
            if i == 0:
                self._blocks.append(np.empty((self.CHUNK, len(self.cols))))
            k = min(len(rows) - at, self.CHUNK - i)
            self._blocks[-1][i : i + k] = a[at : at + k]
            self.n += k
            at += k
        self._taken(rows, a)

    def _taken(self, rows: list[tuple[Any, ...]], a: np.ndarray) -> None:
        """What a subclass does with the rows of a commit (TraceWriter: the
        file); a: the same rows as a float array."""

    def arrays(self) -> dict[str, np.ndarray]:
        """Every column as a float array."""
        if self._rows:
            self.commit()
        a = np.concatenate(self._blocks)[: self.n] if self._blocks else np.empty((0, len(self.cols)))
        return {c: a[:, i] for i, c in enumerate(self.cols)}


class TraceWriter(Trace):
    """The trace, streamed to trace.csv as the run goes and flushed every
    flush_ticks rows (100 ms of simulated time), so a run that dies keeps
    it up to its last flushed tick; the rows stay in memory for the summary."""

    def __init__(self, path: Path, flush_ticks: int, recorder: Any = None) -> None:
        super().__init__(batch=flush_ticks)
        self.recorder = recorder  # run.mcap (upright/hil/record/): each row too, flushed with the csv
        self.f = open(path, "w", newline="")
        csv.writer(self.f).writerow(self.cols)
        self._formats: dict[tuple[type, ...], str] = {}
        self._int_cols = [i for i, c in enumerate(self.cols) if c in self.INTS]
        self._row_format = ",".join("%d" if c in self.INTS else "%.6g" for c in self.cols) + "\r\n"

    # the columns written as integers (%d): the trace's integer columns; every other one as a float (%.6g)
    INTS = frozenset(TRACE_INTS)

    def _format(self, kinds: tuple[type, ...]) -> str:
        """The row format for values of these types: a float as %.6g, anything
        else as its int (%d), as a csv writer would write the row (no field
        needs quoting; the excel dialect ends a row with CR LF)."""
        fmt = ",".join("%.6g" if issubclass(k, float) else "%d" for k in kinds) + "\r\n"
        self._formats[kinds] = fmt
        return fmt

    def _taken(self, rows: list[tuple[Any, ...]], a: np.ndarray) -> None:
        """The rows to trace.csv and run.mcap, and both flushed. A row is
        written by the columns' format (the integer columns %d, the others
        %.6g), which writes an int of a float column as %d would (%.6g of an
        int below 10^6 is its digits). A batch it might not fit (a value of
        10^6 or more, a fraction or nan in an integer column) is written row
        by row in each row's own values' format."""
        text = None
        ints = a[:, self._int_cols]
        # every value below 10^6 in size (or nan) and the integer columns whole: then the
        # columns' format writes each row as its values' format would
        if not np.any(np.abs(a) >= 1e6) and np.all(ints == np.trunc(ints)):
            text = (self._row_format * len(rows)) % tuple(chain.from_iterable(rows))
        if text is None:
            formats = self._formats
            text = "".join(
                (formats.get(kinds) or self._format(kinds)) % vals
                for vals, kinds in zip(rows, map(_kinds, rows), strict=True)
            )
        self.f.write(text)
        self.f.flush()
        if self.recorder is not None:
            self.recorder.ticks(rows, a)
            self.recorder.flush()

    def close(self) -> None:
        if self._rows:
            self.commit()
        if not self.f.closed:
            self.f.flush()
            os.fsync(self.f.fileno())
            self.f.close()


def _kinds(vals: tuple[Any, ...]) -> tuple[type, ...]:
    return tuple(map(type, vals))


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
