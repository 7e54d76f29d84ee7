#!/usr/bin/env python3
"""Seed inputs for the fuzz targets: inputs that arm the controller and then
stream samples, so the fuzzer starts from the ACTIVE paths (where the torque
invariant matters) instead of having to discover ARM by chance.

Usage: fuzz_seeds.py OUTDIR   (writes OUTDIR/corpus_fuzz_can/seed_*, OUTDIR/corpus_fuzz_mav/seed_*)
"""
import math
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from hil import proto  # noqa: E402

CPR, ZERO, NPC = 102400, 32768, 20.0 / 32768


def lc(f):
    return int(round(f / NPC + ZERO))


def can_seed(theta_of_k, n=200) -> bytes:
    db = proto.dbc()
    out = b""

    def rec(sel, name, **f):
        m = db.get_message_by_name(name)
        v = {s.name: 0 for s in m.signals}
        v.update(f)
        data = m.encode(v)
        return struct.pack("<HBB", 0x8000 | sel, 8, 20) + data  # fixup flag: the target sets CRC and counter

    def sample(k, th):
        enc = int(round(th / (2 * math.pi / CPR)))
        return (rec(0, "SENSOR_A", SAMPLE_IDX=k % 16, ENC_COUNT=enc, LC1_COUNT=lc(2.7), LC2_COUNT=lc(2.7))
                + rec(1, "SENSOR_B", SAMPLE_IDX=k % 16, LC3_COUNT=lc(2.7), LC4_COUNT=lc(2.7), AGE_US=0))

    out += b"\x01" * 0  # byte 0 of the first record also selects lockstep (odd id low byte)
    out += sample(0, 0.0) + rec(2, "COMMAND", CMD=1, ARG=0)
    for k in range(1, n):
        out += sample(k, theta_of_k(k))
    return out


def mav_seed(theta_of_k, n=200) -> bytes:
    mav = proto.mavlink_module()
    m = mav.MAVLink(None, 255, 0)
    out = bytearray(b"\x01")  # odd: framed records, lockstep

    def rec(sel, msg):
        payload = msg.pack(m)[10:-2]
        return bytes([sel, len(payload)]) + payload

    def sample(k, th):
        enc = int(round(th / (2 * math.pi / CPR)))
        return rec(0, mav.MAVLink_upr_sensor_sample_message(k, enc, [lc(2.7)] * 4, 0))

    out += sample(0, 0.0) + rec(1, mav.MAVLink_upr_command_message(1, 1, 1))
    for k in range(1, n):
        out += sample(k, theta_of_k(k))
    return bytes(out)


def main(outdir: str) -> int:
    o = Path(outdir)
    for name, make in (("fuzz_can", can_seed), ("fuzz_mav", mav_seed)):
        d = o / f"corpus_{name}"
        d.mkdir(parents=True, exist_ok=True)
        (d / "seed_swing").write_bytes(make(lambda k: 0.3 * math.sin(k / 20)))
        (d / "seed_fall").write_bytes(make(lambda k: 0.01 * k))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
