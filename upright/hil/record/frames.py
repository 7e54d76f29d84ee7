"""The frames of a run's bus log, decoded by the dialect or the DBC."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

from .schemas import CAN_TOPIC, MAV_TOPIC


def _frame_len(raw: bytes, s: int, end: int) -> int:
    """The length a MAVLink frame at s says it has (the rest, for no frame)."""
    head = raw[s]
    length = raw[s + 1] if s + 1 < end else 0
    flags = raw[s + 2] if s + 2 < end else 0
    return (12 + length + (13 if flags & 1 else 0)) if head == 0xFD else (8 + length) if head == 0xFE else end - s


def _record_at(raw: bytes, r: int, end: int, stamp: bytes) -> bool:
    """A tlog record plausibly starts at r: a frame's start byte after a timestamp
    within 60 s of the last one (big-endian microseconds)."""
    if r + 9 > end or raw[r + 8] not in (0xFD, 0xFE):
        return False
    return abs(int.from_bytes(raw[r : r + 8], "big") - int.from_bytes(stamp, "big")) < 60_000_000


def _resync(raw: bytes, s: int, end: int, stamp: bytes) -> int:
    """Where the record after the broken one at s starts (end, if none does)."""
    r = s + 1
    while r + 9 <= end:
        q = min((i for i in (raw.find(b"\xfd", r + 8), raw.find(b"\xfe", r + 8)) if i >= 0), default=-1)
        if q < 0:
            return end
        if _record_at(raw, q - 8, end, stamp):
            return q - 8
        r = q - 7
    return end


def bus_frames(path: Path, dt_s: float = 0.001) -> Iterator[tuple[str, float, dict[str, Any]]]:
    """The frames of a run's bus log, decoded: MAVLink (bus.tlog: each frame
    after its 8-byte timestamp) by the dialect, CAN (bus.asc or .blf) by the
    DBC. The logs' times are the wall's; a frame is put on the simulator's
    clock by the tick it travelled in: the number of samples sent before it
    (UPR_SENSOR_SAMPLE, SENSOR), one a tick, times the period."""
    from .. import proto

    if path.suffix == ".tlog":
        decode = _MavDecoder(proto.mavlink_module())
        raw = path.read_bytes()
        end = len(raw)
        at, ticks = 0, 0
        while at + 9 <= end:
            # read in place (a slice of the rest of the log per frame copied it whole); a
            # record whose frame is not what its length byte says (a truncated frame, as the
            # corrupt fault sends) ends where the next record plausibly starts, not at the end
            # of the log: an hour's soak once decoded its last 400 MB as one frame
            s = at + 8
            n = _frame_len(raw, s, end)
            if s + n < end and not _record_at(raw, s + n, end, raw[at : at + 8]):
                n = _resync(raw, s, end, raw[at : at + 8]) - s
            frame = raw[s : s + n]
            at = s + n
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
