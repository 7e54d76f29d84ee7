"""Writing run.mcap: the Recorder as the run goes, the records the run leaves
added at its end, and export of a run recorded without it."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import numpy as np

from .frames import bus_frames
from .mcapfile import McapFile, message_dtype
from .scene import Geometry, _templates
from .schemas import (
    CAN_TOPIC,
    EVENTS_TOPIC,
    FORCE_M_PER_N,
    LEVELS,
    LOG_TOPIC,
    MAV_LEVEL,
    MAV_TOPIC,
    PARAM_FRAMES,
    SCENE_HZ,
    SCENE_TOPIC,
    SCHEMAS,
    TF_TOPIC,
    TRACE_INTS,
    TRACE_ROS1_NAME,
    TRACE_TOPIC,
    _finite,
    _ns,
    _stamp,
    _trace_format,
    trace_ros1,
    trace_schema,
)


@dataclass
class Recorder:
    """Writes run.mcap as the run goes. ticks() takes trace rows (the
    columns of cols), a flush's worth at a time; finish() adds what the run's
    other records hold and closes the file, on every exit path."""

    path: Path
    cols: Sequence[str]
    geometry: Geometry = field(default_factory=Geometry)
    dt_s: float = 0.001  # the control period: a frame's tick times it is its time
    chunk_size: int = 256 * 1024
    _f: IO[bytes] | None = None
    _w: McapFile | None = None
    _ch: dict[str, int] = field(default_factory=dict)
    _seq: int = 0
    _ticks: int = 0
    _scene_every: int = 1
    _ix: dict[str, int] = field(default_factory=dict)
    _tpl: tuple[str, str] | tuple[()] = ()
    _dtype: Any = None  # a trace message's whole record, as numpy fields (mcapfile.message_dtype)
    live: Any = None  # a LiveView (upright/hil/live.py): each message served as it is written
    _topic_schema: dict[str, tuple[str, bytes]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._f = open(self.path, "wb")
        # every CRC the format has: each chunk's, and the data section's (DataEnd), so a
        # byte damaged between the chunks, in their message indexes, fails the read-back
        # as one inside a chunk fails its chunk's CRC
        self._w = McapFile(self._f, profile="", library="upright", chunk_size=self.chunk_size)
        data = {name: json.dumps(s).encode() for name, s in SCHEMAS.items()}
        ids = {name: self._w.schema(name, "jsonschema", d) for name, d in data.items()}
        # the trace in the file: a ROS 1 message, packed by numpy (ticks()); live, JSON
        ros1, fields = trace_ros1(self.cols)
        self._dtype = message_dtype(fields)
        self._ch[TRACE_TOPIC] = self._w.channel(
            TRACE_TOPIC, "ros1", self._w.schema(TRACE_ROS1_NAME, "ros1msg", ros1.encode())
        )
        self._topic_schema[TRACE_TOPIC] = ("upright.Trace", json.dumps(trace_schema(self.cols)).encode())
        for topic, schema in (
            (EVENTS_TOPIC, "upright.Event"),
            (LOG_TOPIC, "foxglove.Log"),
            (MAV_TOPIC, "upright.Frame"),
            (CAN_TOPIC, "upright.Frame"),
            (TF_TOPIC, "foxglove.FrameTransforms"),
            (SCENE_TOPIC, "foxglove.SceneUpdate"),
        ):
            self._ch[topic] = self._w.channel(topic, "json", ids[schema])
            self._topic_schema[topic] = (schema, data[schema])
        self._ix = {c: i for i, c in enumerate(self.cols)}
        self._scene_every = max(1, int(round(1.0 / (SCENE_HZ * self.dt_s))))  # ticks between scene updates

    def _put(self, topic: str, t_s: float, msg: dict[str, Any]) -> None:
        self._put_many(topic, [(_ns(t_s), json.dumps(_finite(msg), separators=(",", ":")).encode())])

    def _put_many(self, topic: str, msgs: list[tuple[int, bytes]]) -> None:
        """Messages (log time ns, JSON bytes) on one topic, in time order."""
        assert self._w is not None
        s0 = self._seq
        self._seq += len(msgs)
        self._w.add_many(self._ch[topic], [(ns, data, s0 + i + 1) for i, (ns, data) in enumerate(msgs)])
        if self.live is not None:
            for ns, data in msgs:
                self.live.publish(topic, ns, data)

    def serve(self, host: str, port: int) -> int:
        """Serve the channels live (Foxglove's WebSocket protocol) until
        finish(); returns the port it listens on."""
        from ..live import LiveView

        self.live = LiveView(host, port, self._topic_schema)
        return int(self.live.port)

    def tick(self, vals: Sequence[float]) -> None:
        """One trace row (ticks() for many)."""
        self.ticks([tuple(vals)])

    def ticks(self, rows: Sequence[tuple[Any, ...]], block: np.ndarray | None = None) -> None:
        """Trace rows, each a message of /upright/trace, and the scene at
        SCENE_HZ among them: a flush's worth in one call. The trace's
        messages are packed by numpy a column at a time (block: the rows as
        a float array already), whole Message records and all, so a row
        costs a fraction of a microsecond, not a JSON format and a call."""
        if not rows:
            return
        assert self._w is not None
        a = np.asarray(rows, dtype=float) if block is None else block
        k = len(a)
        rec = np.empty(k, dtype=self._dtype)
        for i, c in enumerate(self.cols):
            rec[c] = a[:, i] if c not in TRACE_INTS else np.nan_to_num(a[:, i])
        ns = np.maximum(np.rint(a[:, 0] * 1e9), 0.0).astype("<u8")  # as _ns: the tick's time in ns, never before 0
        self._w.add_packed(self._ch[TRACE_TOPIC], rec, ns, self._seq + 1)
        self._seq += k
        if self.live is not None and self.live.due(TRACE_TOPIC):  # JSON only for what is sent
            self.live.publish(TRACE_TOPIC, int(ns[-1]), self._trace_json(rows[-1]))
        ix, every = self._ix, self._scene_every
        p, th, ft, fh = ix["plate_rad"], ix["theta_rad"], ix["f_toe_n"], ix["f_heel_n"]
        first = (-self._ticks) % every  # the rows of this batch that fall on a scene update
        self._ticks += k
        for vals in rows[first::every]:
            self.scene(float(vals[0]), float(vals[p]), float(vals[th]), vals[ft], vals[fh])

    def _trace_json(self, vals: Sequence[Any]) -> bytes:
        """A trace row as the live view's JSON message (trace_schema)."""
        data = _trace_format(self.cols, vals) % tuple(vals)
        if ":nan" in data or "inf" in data:  # a value JSON has not (no column's name holds "inf"): as null
            data = json.dumps(_finite(dict(zip(self.cols, vals, strict=True))), separators=(",", ":"))
        return data.encode()

    def scene(self, t_s: float, plate_rad: float, theta_rad: float, f_toe_n: float, f_heel_n: float) -> None:
        """The rig's frames at t_s, and what is drawn in them. The foot lies
        flat on the plate; the body turns at the ankle by theta. Both
        messages are templates made once (_scene_dicts with placeholders),
        filled here: a scene update is a few microseconds."""
        if not self._tpl:
            self._tpl = _templates(self.geometry)
        ns = _ns(t_s)
        half_p, half_t = -plate_rad / 2, theta_rad / 2  # + raises the toe; + tilts the body toward it
        v = {
            "sec": ns // 1_000_000_000,
            "nsec": ns % 1_000_000_000,
            "plate_y": math.sin(half_p),
            "plate_w": math.cos(half_p),
            "body_y": math.sin(half_t),
            "body_w": math.cos(half_t),
            "toe_len": max(0.0, float(f_toe_n)) * FORCE_M_PER_N if math.isfinite(f_toe_n) else 0.0,
            "heel_len": max(0.0, float(f_heel_n)) * FORCE_M_PER_N if math.isfinite(f_heel_n) else 0.0,
        }
        self._put_many(TF_TOPIC, [(ns, (self._tpl[0] % v).encode())])
        self._put_many(SCENE_TOPIC, [(ns, (self._tpl[1] % v).encode())])

    def flush(self) -> None:
        if self._f is not None and not self._f.closed and self._w is not None:
            self._w.flush()

    def event(self, t_s: float, kind: str, text: str, detail: dict[str, Any] | None = None) -> None:
        self._put(EVENTS_TOPIC, t_s, {"t_s": t_s, "kind": kind, "text": text, "detail": detail or {}})

    def log(self, t_s: float, level: str | int, message: str, name: str) -> None:
        lv = level if isinstance(level, int) else LEVELS.get(level, 2)
        self._put(
            LOG_TOPIC,
            t_s,
            {"timestamp": _stamp(t_s), "level": lv, "message": message, "name": name, "file": "", "line": 0},
        )

    def frame(self, topic: str, t_s: float, msg: dict[str, Any]) -> None:
        self._put(topic, t_s, {"t_s": t_s, **msg})

    def finish(self, out_dir: Path, summary: dict[str, Any] | None, states: Sequence[tuple[float, int]] = ()) -> None:
        """The records the run leaves, added, and the file closed (idempotent)."""
        if self._f is None or self._f.closed or self._w is None:
            return
        try:
            add_records(self, out_dir, summary, states)
        finally:
            try:
                self._w.finish()
                self._f.close()
            finally:
                if self.live is not None:
                    self.live.stop()
                    self.live = None


def state_changes(t: Any, state: Any) -> list[tuple[float, int]]:
    """(time, new state) wherever the trace's state column changes."""
    out: list[tuple[float, int]] = []
    last = None
    for ti, si in zip(t, state, strict=True):
        s = int(si)
        if s != last:
            out.append((float(ti), s))
            last = s
    return out


def add_records(
    rec: Recorder, out_dir: Path, summary: dict[str, Any] | None, states: Sequence[tuple[float, int]]
) -> None:
    from .. import proto

    for t_s, s in states:
        rec.event(t_s, "state", f"state {proto.STATES.get(s, s)}", {"state": s})
    t_end = float(summary.get("t_end_s") or 0.0) if summary else 0.0
    if summary:
        for f in summary.get("faults", []) or []:
            at = float(f.get("at_s", 0.0) or 0.0)
            rec.event(
                at, "fault", f"fault {f.get('kind', '?')}: {'as expected' if f.get('passed') else 'NOT as expected'}", f
            )
        for m in summary.get("dut_messages", []) or []:
            rec.log(t_end, "info", str(m), "dut")
        rec.event(
            t_end,
            "outcome",
            f"{summary.get('outcome', '?')}; {'as expected' if summary.get('as_expected') else 'not as expected'}",
            {
                k: summary.get(k)
                for k in ("outcome", "abort_reason", "abort_detail", "passed", "as_expected", "fell", "fell_at_s")
            },
        )
    log = out_dir / "dut.log"
    if log.exists():
        for line in log.read_text(errors="replace").splitlines():
            if line.strip():
                low = line.lower()
                level = "error" if "error" in low or "fault" in low else "warning" if "warn" in low else "info"
                rec.log(t_end, level, line, "dut.log")
    for name in ("bus.tlog", "bus.asc", "bus.blf"):
        p = out_dir / name
        if p.exists():
            for topic, t_s, msg in bus_frames(p, rec.dt_s):
                rec.frame(topic, t_s, msg)
                if msg["name"] in PARAM_FRAMES:  # a push and its answers, as events too
                    f = msg["fields"]
                    what = f.get("param_id") or f.get("index", "")
                    rec.event(t_s, "param", f"{msg['name']} {what} = {f.get('param_value', f.get('value', ''))}", f)
                elif msg["name"] == "STATUSTEXT":  # the node's own words (a refusal's reason among them)
                    f = msg["fields"]
                    rec.log(t_s, MAV_LEVEL.get(int(f.get("severity", 6)), 2), str(f.get("text", "")), "node")


def export(run_dir: Path) -> Path:
    """run.mcap for a run directory recorded without it: the trace from
    trace.csv, the geometry and period from scenario.json, the events from
    summary.json, the frames from the bus log. Raises with the file that is
    missing or unreadable."""
    import csv

    trace = run_dir / "trace.csv"
    if not trace.exists():
        raise ValueError(f"{trace}: not found (not a run directory)")
    sj = run_dir / "scenario.json"
    d = json.loads(sj.read_text()) if sj.exists() else {}
    r, g = d.get("robot", {}), d.get("rig", {})
    geo = Geometry(
        **{
            k: float(v)
            for k, v in {
                "toe_m": r.get("toe_m"),
                "heel_m": r.get("heel_m"),
                "body_com_m": r.get("body_com_m"),
                "body_height_m": r.get("body_height_m"),
                "ankle_height_m": r.get("ankle_height_m"),
                "plate_length_m": g.get("plate_length_m"),
                "pivot_x_m": g.get("plate_pivot_x_m"),
            }.items()
            if v is not None
        }
    )
    summary_p = run_dir / "summary.json"
    summary = json.loads(summary_p.read_text()) if summary_p.exists() else None
    ints = TRACE_INTS
    with open(trace, newline="") as f:
        rows = csv.reader(f)
        cols = next(rows)
        rec = Recorder(run_dir / "run.mcap", cols, geo, float(g.get("dt_s", 0.001)))
        t_col, s_col = [], []
        batch: list[tuple[Any, ...]] = []
        try:
            for row in rows:
                vals = tuple(int(float(v)) if c in ints else float(v) for c, v in zip(cols, row, strict=True))
                batch.append(vals)
                if len(batch) == 1000:
                    rec.ticks(batch)
                    batch = []
                t_col.append(vals[0])
                s_col.append(vals[cols.index("state")])
        finally:
            try:
                rec.ticks(batch)  # the rows read before an unreadable one are kept
            finally:
                rec.finish(run_dir, summary, state_changes(t_col, s_col))
    return run_dir / "run.mcap"
