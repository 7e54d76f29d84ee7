"""run.mcap's topics and message schemas (JSON Schema), and the JSON helpers
every part of the recorder writes with."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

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


# the trace's integer columns, by their ROS 1 type and numpy's; every other column is a float64
TRACE_INTS = {
    "flags": ("uint32", "<u4"),
    "state": ("int32", "<i4"),
    "toe_contact": ("bool", "u1"),
    "heel_contact": ("bool", "u1"),
}
TRACE_ROS1_NAME = "upright/Trace"


def trace_schema(cols: Sequence[str]) -> dict[str, Any]:
    """The trace's JSON Schema: what the live view's trace messages follow."""
    return {
        "title": "upright.Trace",
        "type": "object",
        "properties": {c: {"type": "integer" if c in TRACE_INTS else "number"} for c in cols},
    }


def trace_ros1(cols: Sequence[str]) -> tuple[str, list[tuple[str, str]]]:
    """The trace's message in run.mcap: a ROS 1 message definition (schema
    encoding ros1msg, message encoding ros1: the fields little-endian, in
    order, unpadded), which Foxglove and PlotJuggler decode without ROS,
    and the same layout as numpy fields. Binary, so that a batch of rows is
    packed by numpy at once rather than formatted as JSON one by one."""
    text = "".join(f"{TRACE_INTS.get(c, ('float64',))[0]} {c}\n" for c in cols)
    return text, [(c, TRACE_INTS.get(c, ("", "<f8"))[1]) for c in cols]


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
