"""run.mcap: one file a run, for Foxglove, PlotJuggler and any MCAP reader.

Every message is JSON with a JSON Schema, on the simulator's clock (log and
publish time are the tick's simulated time in nanoseconds):

  /upright/trace        one message a tick: every column of trace.csv by name
                        (t_s, theta_rad, theta_dot_radps, tau_nm, ...), typed
  /upright/events       state changes, the run's outcome, each fault injected
                        with the response it expected and what was seen
  /upright/log          foxglove.Log: the DUT's log lines and the harness's
                        messages, with a level
  /upright/frames/mavlink, /upright/frames/can
                        every frame on the link, from the run's bus log,
                        decoded by the dialect or the DBC (name and fields);
                        a frame that does not decode is kept, marked rejected
  /tf                   foxglove.FrameTransforms: world -> plate -> foot -> body,
                        at SCENE_HZ
  /upright/scene        foxglove.SceneUpdate: the plate, the foot, the body,
                        the ankle, and the toe and heel forces as arrows

The trace and the scene are written as the run goes, in chunks, and the file
is flushed with trace.csv (every 100 ms of simulated time): a run that is
killed leaves a file that a reader opens up to its last flushed chunk
(`read_back(..., allow_truncated=True)`). The frames, the events and the
log are added when the run ends, from the records the run leaves anyway
(bus.tlog or bus.asc, summary.json, dut.log), which is also how
`upright export DIR` writes run.mcap for a run recorded without it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

SCENE_HZ = 50.0  # transforms and scene updates a simulated second
FORCE_M_PER_N = 0.01  # arrow length per newton of foot load
TRACE_TOPIC, EVENTS_TOPIC, LOG_TOPIC = "/upright/trace", "/upright/events", "/upright/log"
TF_TOPIC, SCENE_TOPIC = "/tf", "/upright/scene"
MAV_TOPIC, CAN_TOPIC = "/upright/frames/mavlink", "/upright/frames/can"

# ---- JSON schemas: the harness's own, and Foxglove's well-known ones by their names and fields
_TIME = {
    "type": "object",
    "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0}},
}
_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_POSE = {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}}
_COLOR = {"type": "object", "properties": {k: {"type": "number"} for k in "rgba"}}
_CUBE = {"type": "object", "properties": {"pose": _POSE, "size": _VEC3, "color": _COLOR}}
_ARROW = {
    "type": "object",
    "properties": {
        "pose": _POSE,
        "shaft_length": {"type": "number"},
        "shaft_diameter": {"type": "number"},
        "head_length": {"type": "number"},
        "head_diameter": {"type": "number"},
        "color": _COLOR,
    },
}
_SPHERE = _CUBE  # foxglove's SpherePrimitive has a cube's fields: pose, size, color
SCHEMAS: dict[str, dict[str, Any]] = {
    "foxglove.FrameTransforms": {
        "title": "foxglove.FrameTransforms",
        "type": "object",
        "properties": {
            "transforms": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": {
                        "timestamp": _TIME,
                        "parent_frame_id": {"type": "string"},
                        "child_frame_id": {"type": "string"},
                        "translation": _VEC3,
                        "rotation": _QUAT,
                    },
                },
            }
        },
    },
    "foxglove.SceneUpdate": {
        "title": "foxglove.SceneUpdate",
        "type": "object",
        "properties": {
            "deletions": {"type": "array", "items": {"type": "object"}},
            "entities": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": {
                        "timestamp": _TIME,
                        "frame_id": {"type": "string"},
                        "id": {"type": "string"},
                        "lifetime": _TIME,
                        "frame_locked": {"type": "boolean"},
                        "cubes": {"type": "array", "items": _CUBE},
                        "arrows": {"type": "array", "items": _ARROW},
                        "spheres": {"type": "array", "items": _SPHERE},
                    },
                },
            },
        },
    },
    "foxglove.Log": {
        "title": "foxglove.Log",
        "type": "object",
        "properties": {
            "timestamp": _TIME,
            "level": {"type": "integer", "description": "1 debug, 2 info, 3 warning, 4 error, 5 fatal"},
            "message": {"type": "string"},
            "name": {"type": "string"},
            "file": {"type": "string"},
            "line": {"type": "integer"},
        },
    },
    "upright.Event": {
        "title": "upright.Event",
        "type": "object",
        "properties": {
            "t_s": {"type": "number"},
            "kind": {"type": "string", "description": "state, outcome, fault, param"},
            "text": {"type": "string"},
            "detail": {"type": "object"},
        },
    },
    "upright.Frame": {
        "title": "upright.Frame",
        "type": "object",
        "properties": {
            "t_s": {"type": "number"},
            "direction": {"type": "string"},
            "name": {"type": "string"},
            "id": {"type": "integer"},
            "dlc": {"type": "integer"},
            "data": {"type": "string", "description": "the frame's bytes, hex"},
            "rejected": {"type": "boolean", "description": "the frame did not decode"},
            "fields": {"type": "object"},
        },
    },
}
PARAM_FRAMES = ("PARAM_SET", "PARAM_VALUE")  # MAVLink's and the DBC's, by name
LEVELS = {"debug": 1, "info": 2, "warning": 3, "error": 4, "fatal": 5}
# MAVLink STATUSTEXT severities (MAV_SEVERITY 0 emergency .. 7 debug) as foxglove.Log levels
MAV_LEVEL = {0: 5, 1: 5, 2: 5, 3: 4, 4: 3, 5: 2, 6: 2, 7: 1}


def trace_schema(cols: Sequence[str]) -> dict[str, Any]:
    ints = {"flags", "state", "toe_contact", "heel_contact"}
    return {
        "title": "upright.Trace",
        "type": "object",
        "properties": {c: {"type": "integer" if c in ints else "number"} for c in cols},
    }


def _trace_format(cols: Sequence[str], vals: Sequence[Any]) -> str:
    """A trace row as a JSON object, by %-format: a float with 9 significant
    digits (trace.csv keeps 6), anything else (flags, state, contacts) as an integer."""
    return (
        "{"
        + ",".join(f'"{c}":' + ("%.9g" if isinstance(v, float) else "%d") for c, v in zip(cols, vals, strict=True))
        + "}"
    )


def _finite(x: Any) -> Any:
    """x with every nan or infinity as None: JSON has neither."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite(v) for v in x]
    return x


def _ns(t_s: float) -> int:
    return max(0, int(round(t_s * 1e9)))


def _stamp(t_s: float) -> dict[str, int]:
    ns = _ns(t_s)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


@dataclass
class Geometry:
    """What the scene draws, in metres: from the scenario's robot and rig."""

    toe_m: float = 0.06
    heel_m: float = 0.06
    body_com_m: float = 0.275
    body_height_m: float = 0.55
    ankle_height_m: float = 0.0
    plate_length_m: float = 0.4
    pivot_x_m: float = 0.0

    @classmethod
    def of(cls, sc: Any) -> Geometry:
        r, g = sc.robot, sc.rig
        return cls(
            r.toe_m, r.heel_m, r.body_com_m, r.body_height_m, r.ankle_height_m, g.plate_length_m, g.plate_pivot_x_m
        )


_PLACEHOLDERS = {
    "sec": "%(sec)d",
    "nsec": "%(nsec)d",
    "plate_y": "%(plate_y).9g",
    "plate_w": "%(plate_w).9g",
    "body_y": "%(body_y).9g",
    "body_w": "%(body_w).9g",
    "toe_len": "%(toe_len).6g",
    "heel_len": "%(heel_len).6g",
}


def _scene_dicts(g: Geometry, v: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """/tf's and /upright/scene's messages for the values v (numbers, or
    placeholders when the templates are made)."""
    st = {"sec": v["sec"], "nsec": v["nsec"]}
    ident = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    tfs = [
        (
            "world",
            "plate",
            {"x": g.pivot_x_m, "y": 0.0, "z": 0.0},
            {"x": 0.0, "y": v["plate_y"], "z": 0.0, "w": v["plate_w"]},
        ),
        ("plate", "foot", {"x": 0.0, "y": 0.0, "z": 0.01}, ident),
        (
            "foot",
            "body",
            {"x": 0.0, "y": 0.0, "z": g.ankle_height_m},
            {"x": 0.0, "y": v["body_y"], "z": 0.0, "w": v["body_w"]},
        ),
    ]
    tf = {
        "transforms": [
            {"timestamp": st, "parent_frame_id": p, "child_frame_id": c, "translation": tr, "rotation": rot}
            for p, c, tr, rot in tfs
        ]
    }

    def entity(frame: str, ident_: str, **prims: Any) -> dict[str, Any]:
        return {
            "timestamp": st,
            "frame_id": frame,
            "id": ident_,
            "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": True,
            "cubes": prims.get("cubes", []),
            "arrows": prims.get("arrows", []),
            "spheres": prims.get("spheres", []),
        }

    def box(cx: float, cz: float, sx: float, sz: float, rgb: tuple[float, float, float]) -> dict[str, Any]:
        return {
            "pose": {"position": {"x": cx, "y": 0.0, "z": cz}, "orientation": ident},
            "size": {"x": sx, "y": 0.05, "z": sz},
            "color": {"r": rgb[0], "g": rgb[1], "b": rgb[2], "a": 1.0},
        }

    up = {"x": 0.0, "y": -math.sqrt(0.5), "z": 0.0, "w": math.sqrt(0.5)}  # an arrow's +x turned to +z

    def arrow(x: float, length: Any) -> dict[str, Any]:
        return {
            "pose": {"position": {"x": x, "y": 0.0, "z": -0.01}, "orientation": up},
            "shaft_length": length,
            "shaft_diameter": 0.004,
            "head_length": 0.01,
            "head_diameter": 0.01,
            "color": {"r": 0.1, "g": 0.7, "b": 0.2, "a": 1.0},
        }

    ankle = {
        "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": ident},
        "size": {"x": 0.02, "y": 0.02, "z": 0.02},
        "color": {"r": 0.1, "g": 0.1, "b": 0.1, "a": 1.0},
    }
    scene = {
        "deletions": [],
        "entities": [
            entity("plate", "plate", cubes=[box(0.0, -0.005, g.plate_length_m, 0.01, (0.5, 0.5, 0.5))]),
            entity(
                "foot", "foot", cubes=[box((g.toe_m - g.heel_m) / 2, 0.01, g.toe_m + g.heel_m, 0.02, (0.2, 0.3, 0.8))]
            ),
            entity("body", "body", cubes=[box(0.0, g.body_height_m / 2, 0.03, g.body_height_m, (0.9, 0.5, 0.1))]),
            entity("body", "ankle", spheres=[ankle]),
            entity("foot", "f_toe", arrows=[arrow(g.toe_m, v["toe_len"])]),
            entity("foot", "f_heel", arrows=[arrow(-g.heel_m, v["heel_len"])]),
        ],
    }
    return tf, scene


def _templates(g: Geometry) -> tuple[str, str]:
    """The two messages as %-templates over _PLACEHOLDERS."""
    marks = {k: f"@@{k}@@" for k in _PLACEHOLDERS}
    out = []
    for d in _scene_dicts(g, marks):
        s = json.dumps(d, separators=(",", ":")).replace("%", "%%")
        for k, fmt in _PLACEHOLDERS.items():
            s = s.replace(f'"@@{k}@@"', fmt)
        out.append(s)
    return out[0], out[1]


@dataclass
class Recorder:
    """Writes run.mcap as the run goes. tick() takes a trace row (the
    columns of cols); finish() adds what the run's other records hold and
    closes the file, on every exit path."""

    path: Path
    cols: Sequence[str]
    geometry: Geometry = field(default_factory=Geometry)
    dt_s: float = 0.001  # the control period: a frame's tick times it is its time
    chunk_size: int = 256 * 1024
    _f: IO[bytes] | None = None
    _w: Any = None
    _ch: dict[str, int] = field(default_factory=dict)
    _seq: int = 0
    _ticks: int = 0
    _scene_every: int = 1
    _ix: dict[str, int] = field(default_factory=dict)
    _tpl: tuple[str, str] | tuple[()] = ()
    _trace_fmt: str = ""
    live: Any = None  # a LiveView (upright/hil/live.py): each message served as it is written
    _topic_schema: dict[str, tuple[str, bytes]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        from mcap.writer import CompressionType, Writer

        self._f = open(self.path, "wb")
        self._w = Writer(self._f, chunk_size=self.chunk_size, compression=CompressionType.ZSTD)
        self._w.start(profile="", library="upright")
        data = {name: json.dumps(s).encode() for name, s in SCHEMAS.items()}
        data["upright.Trace"] = json.dumps(trace_schema(self.cols)).encode()
        ids = {name: self._w.register_schema(name, "jsonschema", d) for name, d in data.items()}
        for topic, schema in (
            (TRACE_TOPIC, "upright.Trace"),
            (EVENTS_TOPIC, "upright.Event"),
            (LOG_TOPIC, "foxglove.Log"),
            (MAV_TOPIC, "upright.Frame"),
            (CAN_TOPIC, "upright.Frame"),
            (TF_TOPIC, "foxglove.FrameTransforms"),
            (SCENE_TOPIC, "foxglove.SceneUpdate"),
        ):
            self._ch[topic] = self._w.register_channel(topic, "json", ids[schema])
            self._topic_schema[topic] = (schema, data[schema])
        self._ix = {c: i for i, c in enumerate(self.cols)}
        self._scene_every = max(1, int(round(1.0 / (SCENE_HZ * self.dt_s))))  # ticks between scene updates

    def _put(self, topic: str, t_s: float, msg: dict[str, Any]) -> None:
        self._put_raw(topic, _ns(t_s), json.dumps(_finite(msg), separators=(",", ":")).encode())

    def _put_raw(self, topic: str, ns: int, data: bytes) -> None:
        self._seq += 1
        self._w.add_message(self._ch[topic], log_time=ns, data=data, publish_time=ns, sequence=self._seq)
        if self.live is not None:
            self.live.publish(topic, ns, data)

    def serve(self, host: str, port: int) -> int:
        """Serve the channels live (Foxglove's WebSocket protocol) until
        finish(); returns the port it listens on."""
        from .live import LiveView

        self.live = LiveView(host, port, self._topic_schema)
        return int(self.live.port)

    def tick(self, vals: Sequence[float]) -> None:
        ix = self._ix
        t_s = float(vals[0])
        try:
            data = self._trace_fmt % tuple(vals)
        except TypeError:  # the format is made from the first row's types
            self._trace_fmt = _trace_format(self.cols, vals)
            data = self._trace_fmt % tuple(vals)
        if ":nan" in data or "inf" in data:  # a value JSON has not (no column's name holds "inf"): as null
            self._put(TRACE_TOPIC, t_s, dict(zip(self.cols, vals, strict=True)))
        else:
            self._put_raw(TRACE_TOPIC, _ns(t_s), data.encode())
        self._ticks += 1
        if (self._ticks - 1) % self._scene_every == 0:
            self.scene(
                t_s,
                float(vals[ix["plate_rad"]]),
                float(vals[ix["theta_rad"]]),
                vals[ix["f_toe_n"]],
                vals[ix["f_heel_n"]],
            )

    def scene(self, t_s: float, plate_rad: float, theta_rad: float, f_toe_n: float, f_heel_n: float) -> None:
        """The rig's frames at t_s, and what is drawn in them. The foot lies
        flat on the plate; the body turns at the ankle by theta. Both
        messages are templates made once (_scene_dicts with placeholders),
        filled here: a tick's share of the scene is a few microseconds."""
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
        self._put_raw(TF_TOPIC, ns, (self._tpl[0] % v).encode())
        self._put_raw(SCENE_TOPIC, ns, (self._tpl[1] % v).encode())

    def flush(self) -> None:
        if self._f is not None and not self._f.closed:
            self._f.flush()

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
        if self._f is None or self._f.closed:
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
    from . import proto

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


def bus_frames(path: Path, dt_s: float = 0.001) -> Iterator[tuple[str, float, dict[str, Any]]]:
    """The frames of a run's bus log, decoded: MAVLink (bus.tlog: each frame
    after its 8-byte timestamp) by the dialect, CAN (bus.asc or .blf) by the
    DBC. The logs' times are the wall's; a frame is put on the simulator's
    clock by the tick it travelled in: the number of samples sent before it
    (UPR_SENSOR_SAMPLE, SENSOR), one a tick, times the period."""
    from . import proto

    if path.suffix == ".tlog":
        decode = _MavDecoder(proto.mavlink_module())
        raw = path.read_bytes()
        at, ticks = 0, 0
        while at + 9 <= len(raw):
            b = raw[at + 8 :]
            n = (12 + b[1] + (13 if b[2] & 1 else 0)) if b[0] == 0xFD else (8 + b[1]) if b[0] == 0xFE else len(b)
            frame = bytes(b[:n])
            at += 8 + n
            name, msgid, fields = decode(frame)
            bad = name == "BAD_DATA"
            if name == "UPR_SENSOR_SAMPLE":
                ticks += 1
            yield (
                MAV_TOPIC,
                max(0, ticks - 1) * dt_s,
                {
                    "direction": "",
                    "name": name,
                    "id": msgid,
                    "dlc": len(frame),
                    "data": frame.hex(),
                    "rejected": bad,
                    "fields": _jsonable(fields),
                },
            )
        return
    import can

    db = proto.dbc()
    sensor = db.get_message_by_name("SENSOR").frame_id
    ticks = 0
    for msg in can.LogReader(str(path)):
        name, fields, rejected = "", dict[str, Any](), False
        if msg.arbitration_id == sensor:  # only the rig sends it, one a tick
            ticks += 1
        try:
            m = db.get_message_by_frame_id(msg.arbitration_id)
            name = m.name
            decoded: Any = m.decode(bytes(msg.data), decode_choices=False)
            fields = dict(decoded)
        except Exception:  # an unknown id, a short frame (cantools' own errors): kept, marked
            rejected = True
        yield (
            CAN_TOPIC,
            max(0, ticks - 1) * dt_s,
            {
                "direction": "rx" if msg.is_rx else "tx",
                "name": name,
                "id": int(msg.arbitration_id),
                "dlc": int(msg.dlc),
                "data": bytes(msg.data).hex(),
                "rejected": rejected,
                "fields": _jsonable(fields),
            },
        )


class _MavDecoder:
    """A frame's message name, id and fields, by the dialect: a frame of
    scalar fields (the tick's own frames, nearly all of a log) unpacked with
    its message's struct after its CRC is checked, as pymavlink does it but
    without its objects (the end of a 40 s run decodes some 130,000 frames);
    arrays, strings and signed frames through pymavlink itself. A frame that
    does not decode is ("BAD_DATA", -1, {})."""

    def __init__(self, mod: Any) -> None:
        self.mod = mod
        self.parser = mod.MAVLink(None)
        self.parser.robust_parsing = True
        fast = getattr(mod, "mcrf4xx", None)
        self.crc = fast if fast is not None else (lambda data, crc: mod.x25crc(data).crc)
        # msgid -> (name, struct, [(field, values it takes: 0 one, n an array of n, -1 a string)], CRC extra)
        self.fast: dict[int, tuple[str, Any, tuple[tuple[str, int], ...], bytes]] = {}
        for msgid, cls in mod.mavlink_map.items():
            types = dict(zip(cls.fieldnames, cls.fieldtypes, strict=True))
            shape = tuple(
                (f, -1 if (n and types[f] == "char") else n)
                for f, n in zip(cls.ordered_fieldnames, cls.array_lengths, strict=True)
            )
            self.fast[msgid] = (cls.msgname, cls.unpacker, shape, bytes([cls.crc_extra]))

    def __call__(self, frame: bytes) -> tuple[str, int, dict[str, Any]]:
        if len(frame) >= 12 and frame[0] == 0xFD and not frame[2] & 1:
            n = frame[1]
            msgid = frame[7] | frame[8] << 8 | frame[9] << 16
            f = self.fast.get(msgid)
            if f is not None and len(frame) == 12 + n:
                name, unpacker, shape, extra = f
                if self.crc(frame[1 : 10 + n] + extra, 0xFFFF) != (frame[10 + n] | frame[11 + n] << 8):
                    return "BAD_DATA", -1, {}
                values = unpacker.unpack(frame[10 : 10 + n].ljust(unpacker.size, b"\0"))
                out: dict[str, Any] = {}
                i = 0
                for field_name, count in shape:
                    if count > 0:
                        out[field_name] = list(values[i : i + count])
                        i += count
                    else:
                        v = values[i]
                        out[field_name] = v.rstrip(b"\0").decode("ascii", "replace") if count < 0 else v
                        i += 1
                return name, msgid, out
        try:
            got = self.parser.parse_buffer(frame) or []
        except Exception:  # the dialect's parser raises on what it cannot take: kept, marked
            got = []
        m: Any = got[0] if got else None
        if m is None or m.get_type() == "BAD_DATA":
            return "BAD_DATA", -1, {}
        return str(m.get_type()), int(m.get_msgId()), {k: v for k, v in m.to_dict().items() if k != "mavpackettype"}


def _jsonable(d: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, (bytes, bytearray)):
            out[k] = bytes(v).hex()
        elif isinstance(v, (list, tuple)):
            out[k] = [x if isinstance(x, (int, float, str)) else str(x) for x in v]
        elif isinstance(v, (int, float, str, bool)) or v is None:
            out[k] = v
        else:
            out[k] = float(v) if hasattr(v, "__float__") else str(v)
    return out


@dataclass
class ReadBack:
    """What a reader found in a run.mcap."""

    schemas: dict[int, str]
    channels: dict[str, str]  # topic -> schema name
    messages: dict[str, list[tuple[int, dict[str, Any]]]]  # topic -> [(log time ns, message)]
    complete: bool  # the file ends with its footer (not cut off)


def read_back(path: Path, allow_truncated: bool = False) -> ReadBack:
    """Read run.mcap with Foxglove's reader, every chunk's CRC checked: a
    damaged chunk always raises. A cut file (no footer) raises unless
    allow_truncated: then it is read up to its last whole chunk."""
    from mcap.records import Channel, Chunk, Footer, Message, Schema
    from mcap.stream_reader import CRCValidationError, StreamReader, breakup_chunk

    schemas: dict[int, str] = {}
    chans: dict[int, Channel] = {}
    msgs: dict[str, list[tuple[int, dict[str, Any]]]] = {}
    complete = False

    def take(r: Any) -> None:
        nonlocal complete
        if isinstance(r, Schema):
            schemas[r.id] = r.name
        elif isinstance(r, Channel):
            chans[r.id] = r
        elif isinstance(r, Message):
            ch = chans[r.channel_id]
            msgs.setdefault(ch.topic, []).append((r.log_time, json.loads(r.data)))
        elif isinstance(r, Footer):
            complete = True

    MAGIC = bytes((137, 77, 67, 65, 80, 48, 13, 10))  # "\x89MCAP0\r\n", the file's first and last bytes

    with open(path, "rb") as f:
        f.seek(0, 2)
        size = f.tell()
        f.seek(max(0, size - len(MAGIC)))
        finished = f.read() == MAGIC  # a file the writer closed ends with the magic: any error in it is damage
        f.seek(0)
        reader = StreamReader(f, emit_chunks=True, validate_crcs=True)
        try:
            for r in reader.records:
                if isinstance(r, Chunk):
                    for inner in breakup_chunk(r, validate_crc=True):
                        take(inner)
                else:
                    take(r)
        except CRCValidationError as e:  # damaged, not cut: never read past
            raise ValueError(f"{path}: a record fails its CRC: {e}") from e
        except Exception as e:  # a cut file ends anywhere inside a record
            if finished or not allow_truncated:
                raise ValueError(f"{path}: not a whole MCAP file: {type(e).__name__}: {e}") from e
    if not complete and not allow_truncated:
        raise ValueError(f"{path}: no footer: the file was cut off")
    return ReadBack(schemas, {c.topic: schemas.get(c.schema_id, "") for c in chans.values()}, msgs, complete)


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
    ints = {"flags", "state", "toe_contact", "heel_contact"}
    with open(trace, newline="") as f:
        rows = csv.reader(f)
        cols = next(rows)
        rec = Recorder(run_dir / "run.mcap", cols, geo, float(g.get("dt_s", 0.001)))
        t_col, s_col = [], []
        try:
            for row in rows:
                vals = [int(float(v)) if c in ints else float(v) for c, v in zip(cols, row, strict=True)]
                rec.tick(vals)
                t_col.append(vals[0])
                s_col.append(vals[cols.index("state")])
        finally:
            rec.finish(run_dir, summary, state_changes(t_col, s_col))
    return run_dir / "run.mcap"


def robot_moves(rb: ReadBack, min_rad: float = 0.01) -> bool:
    """The scene shows the robot moving: the body's transform is updated
    through the run (at least one a tick's worth of SCENE_HZ over the trace's
    span) and its angle spans at least min_rad."""
    tfs = rb.messages.get(TF_TOPIC, [])
    trace = rb.messages.get(TRACE_TOPIC, [])
    if len(tfs) < 2 or len(trace) < 2:
        return False
    span_s = (trace[-1][0] - trace[0][0]) * 1e-9
    body = [
        2.0 * math.atan2(tr["rotation"]["y"], tr["rotation"]["w"])
        for _, m in tfs
        for tr in m["transforms"]
        if tr["child_frame_id"] == "body"
    ]
    return len(body) >= int(span_s * SCENE_HZ) and max(body) - min(body) >= min_rad
