"""The frames of every lockstep tick, without pymavlink's objects.

A SIL tick over MAVLink is three frames: UPR_SENSOR_SAMPLE and (on the
simulator's clock) UPR_SIM_TICK out, UPR_TORQUE back. pymavlink builds a
message object for each, packs it field by field and parses a reply byte
run by byte run; that is most of what the harness spends on a tick. This
module packs those two frames and takes that one reply with one struct
call each, from the layout pymavlink's generated dialect module gives (its
struct format, CRC_EXTRA and message id, made from the same XML), so the
bytes on the wire are pymavlink's, which tests/py/test_mav_hot.py checks
frame for frame.

The harness still decodes with its own code, not the firmware's: this is
MAVLink 2 framing written here in Python, checked against pymavlink, and
the firmware's C codec is checked against both.

Only unsigned frames take this path. Anything else, or anything not a
whole, valid UPR_TORQUE at the front of what was read, goes to pymavlink,
with every byte after it, so the rejects, BAD_DATA and the stream state
stay pymavlink's own (MavlinkTransport._pump).
"""

from __future__ import annotations

import struct
from types import ModuleType
from typing import Any

STX_V2 = 0xFD
HEADER_LEN = 10  # STX, LEN, INCOMPAT, COMPAT, SEQ, SYSID, COMPID, MSGID (3 bytes)
_HEADER = struct.Struct("<BBBBBBBHB")
_CRC = struct.Struct("<H")


def _truncated(payload: bytes) -> bytes:
    """MAVLink 2 drops a payload's trailing zero bytes, keeping at least one."""
    return payload.rstrip(b"\x00") or payload[:1]


class HotFrames:
    """Packs UPR_SENSOR_SAMPLE and UPR_SIM_TICK, and takes UPR_TORQUE, for one
    link (its MAVLink instance keeps the sequence number and the addresses)."""

    def __init__(self, mod: ModuleType, mav: Any) -> None:
        self.mav = mav
        # CRC-16/MCRF4XX (X.25) as the dialect module computes it: fastcrc's when pymavlink
        # found it, else the module's own Python one
        fast = getattr(mod, "mcrf4xx", None)
        self._crc = fast if fast is not None else (lambda data, crc: mod.x25crc(data).crc)
        sample = mod.MAVLink_upr_sensor_sample_message
        tick = mod.MAVLink_upr_sim_tick_message
        torque = mod.MAVLink_upr_torque_message
        self._sample = (sample.unpacker, sample.id, bytes([sample.crc_extra]))
        self._tick = (tick.unpacker, tick.id, bytes([tick.crc_extra]))
        self.torque_id = torque.id
        self._torque = torque.unpacker
        self._torque_extra = bytes([torque.crc_extra])
        self._torque_max = torque.unpacker.size

    def layouts(self) -> tuple[tuple[str, int, int], ...]:
        """(struct format, message id, CRC_EXTRA) of UPR_SENSOR_SAMPLE,
        UPR_SIM_TICK and UPR_TORQUE: what the C side of the tick packs and
        takes by (upright/hil/native/fastlink.c)."""
        return tuple(
            (layout[0].format, layout[1], layout[2][0])
            for layout in (self._sample, self._tick, (self._torque, self.torque_id, self._torque_extra))
        )

    def _frame(self, layout: tuple[struct.Struct, int, bytes], *fields: int) -> bytes:
        packer, msgid, extra = layout
        payload = _truncated(packer.pack(*fields))
        mav = self.mav
        head = _HEADER.pack(
            STX_V2, len(payload), 0, 0, mav.seq, mav.srcSystem, mav.srcComponent, msgid & 0xFFFF, msgid >> 16
        )
        body = head[1:] + payload
        return head[:1] + body + _CRC.pack(self._crc(body + extra, 0xFFFF))

    def sample(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> bytes:
        """UPR_SENSOR_SAMPLE, as pymavlink packs it (the caller moves seq on)."""
        return self._frame(self._sample, idx, enc, lc[0], lc[1], lc[2], lc[3], age_us)

    def sim_tick(self, sim_us: int, tick: int) -> bytes:
        """UPR_SIM_TICK, as pymavlink packs it (the caller moves seq on)."""
        return self._frame(self._tick, sim_us, tick)

    def torque(self, data: bytes, at: int) -> tuple[tuple[Any, ...], int, int] | None:
        """The UPR_TORQUE frame that starts at data[at], whole, unsigned and
        with a good CRC: (its fields in wire order, its seq, its length), or
        None for anything else (another message, a signed or damaged frame, a
        frame not yet whole), which pymavlink is then to take."""
        if len(data) - at < HEADER_LEN + 2 or data[at] != STX_V2 or data[at + 2] != 0:
            return None
        plen = data[at + 1]
        end = at + HEADER_LEN + plen + 2
        if (
            len(data) < end
            or plen == 0
            or plen > self._torque_max
            or (data[at + 7] | data[at + 8] << 8 | data[at + 9] << 16) != self.torque_id
        ):
            return None
        body = data[at + 1 : end - 2]
        if self._crc(body + self._torque_extra, 0xFFFF) != (data[end - 2] | data[end - 1] << 8):
            return None
        payload = body[HEADER_LEN - 1 :]
        if plen < self._torque_max:
            payload += bytes(self._torque_max - plen)  # the truncated zeros
        return self._torque.unpack(payload), data[at + 4], end - at
