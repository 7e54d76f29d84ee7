"""Reading run.mcap back with Foxglove's reader, CRCs checked, and what the
tests judge in it."""

from __future__ import annotations

import json
import math
import struct
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .schemas import SCENE_HZ, TF_TOPIC, TRACE_TOPIC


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
    schema_of: dict[int, Schema] = {}
    chans: dict[int, Channel] = {}
    decoders: dict[int, Callable[[bytes], dict[str, Any]]] = {}
    msgs: dict[str, list[tuple[int, dict[str, Any]]]] = {}
    complete = False

    def take(r: Any) -> None:
        nonlocal complete
        if isinstance(r, Schema):
            schemas[r.id] = r.name
            schema_of[r.id] = r
        elif isinstance(r, Channel):
            chans[r.id] = r
            decoders[r.id] = decoder(r.message_encoding, schema_of.get(r.schema_id))
        elif isinstance(r, Message):
            ch = chans[r.channel_id]
            msgs.setdefault(ch.topic, []).append((r.log_time, decoders[r.channel_id](r.data)))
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


# ROS 1's primitive types as struct's (little-endian, unpadded)
_ROS1 = {
    "bool": "?",
    "int8": "b",
    "uint8": "B",
    "int16": "h",
    "uint16": "H",
    "int32": "i",
    "uint32": "I",
    "int64": "q",
    "uint64": "Q",
    "float32": "f",
    "float64": "d",
}


def decoder(message_encoding: str, schema: Any) -> Callable[[bytes], dict[str, Any]]:
    """A channel's messages as dicts: JSON parsed, or a ROS 1 message of
    primitive fields unpacked by the definition its schema carries (read
    from the file, not from the writer's layout, as a viewer reads it)."""
    if message_encoding == "json":
        return json.loads
    if message_encoding == "ros1" and schema is not None and schema.encoding == "ros1msg":
        names, fmt = [], "<"
        for line in schema.data.decode().splitlines():
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            kind, name = line.split()
            if kind not in _ROS1:
                raise ValueError(f"schema {schema.name}: field {name}: {kind} is not a primitive type")
            names.append(name)
            fmt += _ROS1[kind]
        unpack = struct.Struct(fmt).unpack

        def ros1(data: bytes) -> dict[str, Any]:
            return dict(zip(names, unpack(data), strict=True))

        return ros1
    raise ValueError(f"message encoding {message_encoding!r}: no decoder here")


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
