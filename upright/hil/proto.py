"""The wire protocols on the Python side, from the same two schemas as the C side.

CAN: firmware/proto/upright.dbc through cantools, plus E2E profile 1
(CRC-8/SAE-J1850 over data ID and bytes 1..7, 4-bit counter). MAVLink:
firmware/proto/upright.xml through pymavlink's mavgen (generated at build
time into build/gen/py/upright_mav.py; generated here on first use if missing).
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any

import cantools

from .._paths import CHECKOUT, SCHEMA_DIR

# In a checkout, the schemas' sources; an installed package (outside the
# checkout) carries them and the dialect's generated module in
# upright/hil/_schema (setup.py).
if CHECKOUT is not None:
    DBC_PATH = CHECKOUT / "firmware" / "proto" / "upright.dbc"
    XML_PATH = CHECKOUT / "firmware" / "proto" / "upright.xml"
    GEN_DIR: Path | None = CHECKOUT / "build" / "gen"
else:
    DBC_PATH, XML_PATH, GEN_DIR = SCHEMA_DIR / "upright.dbc", SCHEMA_DIR / "upright.xml", None

COUNTER_MOD = 15


def _crc8_table() -> list[int]:
    t = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = ((c << 1) ^ 0x1D) & 0xFF if c & 0x80 else (c << 1) & 0xFF
        t.append(c)
    return t


_CRC8 = _crc8_table()


def crc8_j1850(data: bytes, crc: int = 0xFF) -> int:
    """CRC-8/SAE-J1850 update (poly 0x1D, table driven); start 0xFF, xor 0xFF at the end."""
    for b in data:
        crc = _CRC8[crc ^ b]
    return crc


_E2E_START: dict[int, int] = {}  # data ID -> the CRC's state after its two bytes


def e2e_crc(data_id: int, frame: bytes | bytearray) -> int:
    """Over the data ID and bytes 1..len-1 of the frame (its DBC length). The
    state after the data ID's two bytes is kept per ID (the same CRC as over
    the ID and the bytes together)."""
    crc = _E2E_START.get(data_id)
    if crc is None:
        crc = _E2E_START[data_id] = crc8_j1850(bytes([data_id & 0xFF, data_id >> 8]))
    table = _CRC8
    for b in frame[1:8]:
        crc = table[crc ^ b]
    return crc ^ 0xFF


def e2e_protect(data_id: int, counter: int, frame: bytearray) -> bytearray:
    frame[1] = (frame[1] & 0xF0) | (counter % COUNTER_MOD)
    frame[0] = e2e_crc(data_id, frame)
    return frame


RX_NONE = 0xFF  # CanCodec.rx_last: no frame of this message received yet


def e2e_check(data_id: int, length: int, frame: bytes, last: bytearray, i: int) -> str:
    """The receive side of E2E for message i, whose last counter is last[i]:
    'ok', 'crc', 'repeated' or 'skipped'; it resynchronises on the frame."""
    if len(frame) != length or frame[0] != e2e_crc(data_id, frame):
        return "crc"
    cnt = frame[1] & 0x0F
    if cnt >= COUNTER_MOD:
        return "skipped"
    prev, last[i] = last[i], cnt
    if prev == RX_NONE:
        return "ok"
    d = (cnt - prev) % COUNTER_MOD
    return "ok" if d == 1 else "repeated" if d == 0 else "skipped"


class _Counters:
    """CanCodec.tx_counter: the transmit counters by message name, read-only."""

    def __init__(self, codec: CanCodec) -> None:
        self.codec = codec

    def get(self, name: str, default: int = 0) -> int:
        i = self.codec.index.get(name)
        return default if i is None else self.codec.tx_ctr[i]

    def __getitem__(self, name: str) -> int:
        return self.codec.tx_ctr[self.codec.index[name]]


@lru_cache(maxsize=1)
def dbc() -> cantools.database.can.Database:
    db = cantools.database.load_file(str(DBC_PATH))
    if not isinstance(db, cantools.database.can.Database):
        raise TypeError(f"{DBC_PATH}: not a CAN database")
    return db


def data_id(msg_name: str) -> int:
    spec = dbc().get_message_by_name(msg_name).dbc
    a = spec.attributes if spec is not None else {}
    return int(a["E2EDataID"].value) if "E2EDataID" in a else 0


class FastLayout:
    """Bit layout of one DBC message, compiled from cantools' signal
    definitions into shifts and masks: the same schema, without cantools'
    per-call validation overhead (20x slower under the emulated guest kernel
    of the vcan tier). tests/py/test_proto.py checks it against cantools."""

    def __init__(self, msg: cantools.database.can.Message) -> None:
        self.name, self.frame_id, self.length = msg.name, msg.frame_id, msg.length
        self.sigs: list[tuple[str, int, int, bool, float, float, float | None, float | None, int]] = []
        for s in msg.signals:
            if s.byte_order != "little_endian":
                raise ValueError(f"{msg.name}.{s.name}: FastLayout handles little-endian signals only")
            self.sigs.append(
                (s.name, s.start, s.length, s.is_signed, s.scale, s.offset, s.minimum, s.maximum, (1 << s.length) - 1)
            )
        self.data_sigs = [g for g in self.sigs if g[0] not in ("CRC", "COUNTER")]

    def encode(self, fields: dict[str, Any]) -> bytearray:
        word = 0
        for name, start, _length, _signed, scale, offset, lo, hi, mask in self.sigs:
            v = fields.get(name, 0)
            if lo is not None and hi is not None and (v < lo - 1e-9 or v > hi + 1e-9):
                raise ValueError(f"{self.name}.{name}: {v} outside [{lo}, {hi}]")
            raw = int(round((v - offset) / scale)) if (scale != 1 or offset) else int(v)
            word |= (raw & mask) << start
        return bytearray(word.to_bytes(8, "little")[: self.length])

    def pack(self, values: tuple[float, ...]) -> bytearray:
        """encode() of the signals after the E2E header (CRC, COUNTER, which
        e2e_protect sets), by position in the DBC's order, without a dict."""
        word = 0
        for (name, start, _length, _signed, scale, offset, lo, hi, mask), v in zip(self.data_sigs, values, strict=True):
            if lo is not None and hi is not None and (v < lo - 1e-9 or v > hi + 1e-9):
                raise ValueError(f"{self.name}.{name}: {v} outside [{lo}, {hi}]")
            raw = int(round((v - offset) / scale)) if (scale != 1 or offset) else int(v)
            word |= (raw & mask) << start
        return bytearray(word.to_bytes(8, "little")[: self.length])

    def decode(self, data: bytes) -> dict[str, Any]:
        word = int.from_bytes(bytes(data).ljust(8, b"\0"), "little")
        out: dict[str, Any] = {}
        for name, start, length, signed, scale, offset, _lo, _hi, mask in self.sigs:
            raw = (word >> start) & mask
            if signed and raw >> (length - 1):
                raw -= 1 << length
            out[name] = raw * scale + offset if (scale != 1 or offset) else raw
        return out


class CanCodec:
    """Encode with counters and E2E, decode with checks, all from the DBC."""

    def __init__(self) -> None:
        self.db = dbc()
        self.names = [m.name for m in self.db.messages]
        self.index = {n: i for i, n in enumerate(self.names)}
        # the E2E state by message index, as bytes: the in-process tick's C side
        # (upright/hil/native/fl_can.c) moves the same two arrays on in place
        self.tx_ctr = bytearray(len(self.names))  # the next counter each message is sent with
        self.rx_last = bytearray([RX_NONE] * len(self.names))  # the last counter each was received with
        self.tx_counter = _Counters(self)
        self.by_name = {m.name: FastLayout(m) for m in self.db.messages}
        self.by_id = {m.frame_id: self.by_name[m.name] for m in self.db.messages}
        self.data_ids = {m.name: data_id(m.name) for m in self.db.messages}
        self.host_to_node = {m.name for m in self.db.messages if "RIG" in (m.senders or [])}

    def tables(self) -> tuple[tuple[str, int, int, int, tuple[tuple[Any, ...], ...]], ...]:
        """Every message as the C side of the tick takes it, by index: (name,
        id, length, data ID, its signals as FastLayout compiled them). A
        signal's scale and offset keep their types: decoded with both ints,
        its value is an int, as FastLayout's arithmetic gives it."""
        return tuple(
            (
                n,
                self.by_name[n].frame_id,
                self.by_name[n].length,
                self.data_ids[n],
                tuple(g[:8] for g in self.by_name[n].sigs),
            )
            for n in self.names
        )

    def encode(self, name: str, **fields: float) -> tuple[int, bytes]:
        lay = self.by_name[name]
        return lay.frame_id, self._protected(name, lay.encode(fields))

    def pack(self, name: str, values: tuple[float, ...]) -> tuple[int, bytes]:
        """encode() by position (FastLayout.pack): the tick's frames."""
        lay = self.by_name[name]
        return lay.frame_id, self._protected(name, lay.pack(values))

    def _protected(self, name: str, data: bytearray) -> bytes:
        """The frame with its E2E counter and CRC, when its message has a data ID."""
        did = self.data_ids[name]
        if did:
            i = self.index[name]
            c = self.tx_ctr[i]
            e2e_protect(did, c, data)
            self.tx_ctr[i] = (c + 1) % COUNTER_MOD
        return bytes(data)

    def decode(self, frame_id: int, data: bytes) -> tuple[str, dict[str, Any], str]:
        """(name, fields, e2e status: 'ok', 'crc', 'repeated', 'skipped', 'none');
        KeyError for an id the DBC does not have."""
        lay = self.by_id[frame_id]
        did = self.data_ids[lay.name]
        status = "none"
        if did:
            status = e2e_check(did, lay.length, data, self.rx_last, self.index[lay.name])
        return lay.name, lay.decode(data), status


@lru_cache(maxsize=1)
def mavlink_module() -> ModuleType:
    """The dialect's pymavlink module, generated by tools/gen_proto.py."""
    if CHECKOUT is None or GEN_DIR is None:
        path = SCHEMA_DIR / "upright_mav.py"  # installed: generated when the package was built
    else:
        path = GEN_DIR / "py" / "upright_mav.py"
        if not path.exists():
            subprocess.run([sys.executable, str(CHECKOUT / "tools" / "gen_proto.py"), str(GEN_DIR)], check=True)
    spec = importlib.util.spec_from_file_location("upright_mav", path)
    if spec is None or spec.loader is None:
        raise ImportError(f"{path}: cannot load the dialect's module")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


SUM_LOW, SUM_HIGH = 32768, 98303  # SENSOR's FT_SUM and FH_SUM: their rails, the DBC's range


def sensor_sum(a: int, b: int) -> int:
    """Two cells' counts as SENSOR carries their sum: a cell at a rail (0 or
    65535) makes the sum that rail, and a sum beyond the range saturates to it
    (the node takes either rail as out of range, as it does a cell's)."""
    if a <= 0 or b <= 0:
        return SUM_LOW
    if a >= 65535 or b >= 65535:
        return SUM_HIGH
    return min(SUM_HIGH, max(SUM_LOW, a + b))


def cycle_ratio(name: str, per: str) -> int:
    """How many `per` frames go by for one `name` frame, by the DBC's cycle times."""
    db = dbc()
    a, b = db.get_message_by_name(name).cycle_time, db.get_message_by_name(per).cycle_time
    if not a or not b:
        raise ValueError(f"the DBC gives {name} or {per} no GenMsgCycleTime")
    return int(a // b)


def can_frame_bits_worst(dlc: int) -> int:
    """Bits of a classic base-format (11-bit id) frame with worst-case
    stuffing: 47 fixed bits (incl. 3 interframe), 8*dlc data bits, and one
    stuff bit per 4 of the 34 + 8*dlc stuffable bits."""
    return 47 + 8 * dlc + (34 + 8 * dlc - 1) // 4


def test_only(m: Any) -> bool:
    """A frame the DBC marks UprTestOnly (SIM_TICK): never on a robot's bus."""
    a = m.dbc.attributes.get("UprTestOnly") if m.dbc is not None else None
    return bool(a is not None and a.value)


def bus_load(bitrate: int) -> dict[str, Any]:
    """Load of the 1 kHz loop: every frame with a cycle time in the DBC, but
    the test-only ones."""
    bits_per_s = 0.0
    for m in dbc().messages:
        if m.cycle_time and not test_only(m):
            bits_per_s += can_frame_bits_worst(m.length) * 1000.0 / m.cycle_time
    return {"bits_per_s": bits_per_s, "load": bits_per_s / bitrate}


MAV2_OVERHEAD = 12  # STX, len, incompat, compat, seq, sysid, compid, msgid (3), CRC (2)


def mav_frame_bytes(name: str) -> int:
    """Bytes of one unsigned MAVLink 2 frame of the dialect's message `name`,
    payload at full length (trailing-zero truncation only makes it shorter)."""
    cls = getattr(mavlink_module(), f"MAVLink_{name.lower()}_message")
    return MAV2_OVERHEAD + int(cls.unpacker.size)


def serial_load(baud: int) -> dict[str, Any]:
    """Load of the 1 kHz loop on the serial link, each direction, 8N1 (10
    bits a byte): host->node one UPR_SENSOR_SAMPLE per ms; node->host one
    UPR_TORQUE per ms, UPR_TELEMETRY and UPR_HEALTH at 10 Hz and HEARTBEAT
    at 1 Hz. Frames at full length: UPR_TORQUE's tick extension is zero off
    the simulator's clock, and MAVLink 2 then drops its 4 bytes, so the real
    link runs a little below this."""
    up = mav_frame_bytes("UPR_SENSOR_SAMPLE") * 1000 * 10
    down = (
        mav_frame_bytes("UPR_TORQUE") * 1000
        + (mav_frame_bytes("UPR_TELEMETRY") + mav_frame_bytes("UPR_HEALTH")) * 10
        + mav_frame_bytes("HEARTBEAT")
    ) * 10
    return {"to_node_bps": up, "to_host_bps": down, "to_node": up / baud, "to_host": down / baud}


def _dialect_enum(prefix: str) -> dict[int, str]:
    """{value: name} of one of the dialect's enums (UPR_STATE_, UPR_CMD_, UPR_APP_FLAG_, UPR_FAULT_)."""
    m = mavlink_module()
    return {
        getattr(m, k): k[len(prefix) :]
        for k in dir(m)
        if k.startswith(prefix) and not k.endswith("_ENUM_END") and isinstance(getattr(m, k), int)
    }


# Protocol constants, defined once: the dialect's enums (firmware/proto/upright.xml),
# which the C code uses through mavgen's headers too. tests/py/test_proto.py checks the
# DBC's value tables against them.
STATES = _dialect_enum("UPR_STATE_")
_m = mavlink_module()
STATE_BOOT, STATE_IDLE, STATE_ACTIVE, STATE_FAULT = (
    _m.UPR_STATE_BOOT,
    _m.UPR_STATE_IDLE,
    _m.UPR_STATE_ACTIVE,
    _m.UPR_STATE_FAULT,
)
CMD_NOP, CMD_ARM, CMD_DISARM, CMD_CLEAR_FAULT = (
    _m.UPR_CMD_NOP,
    _m.UPR_CMD_ARM,
    _m.UPR_CMD_DISARM,
    _m.UPR_CMD_CLEAR_FAULT,
)
CMD_PARAM_BEGIN, CMD_PARAM_COMMIT, CMD_PARAM_ABORT = (
    _m.UPR_CMD_PARAM_BEGIN,
    _m.UPR_CMD_PARAM_COMMIT,
    _m.UPR_CMD_PARAM_ABORT,
)
APP_FLAG_WATCHDOG, APP_FLAG_REJECTS, APP_FLAG_STALE, APP_FLAG_F32, APP_FLAG_CAN_PASSIVE = (
    _m.UPR_APP_FLAG_WATCHDOG,
    _m.UPR_APP_FLAG_REJECTS,
    _m.UPR_APP_FLAG_STALE,
    _m.UPR_APP_FLAG_F32,
    _m.UPR_APP_FLAG_CAN_PASSIVE,
)
TEST_CMD_BUS_OFF, TEST_CMD_ERROR_PASSIVE, TEST_CMD_ERROR_ACTIVE = 0xF1, 0xF2, 0xF3  # host port --test-hooks only
FAULTS = {v: k.lower() for v, k in _dialect_enum("UPR_FAULT_").items()}  # 1: "watchdog", 4: "stale", ...
