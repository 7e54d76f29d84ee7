#!/usr/bin/env python3
"""Seed inputs for the fuzz targets: inputs that arm the controller and then
stream samples, so the fuzzer starts from the ACTIVE paths (where the torque
invariant matters) instead of having to discover ARM by chance; one that
pushes a parameter set over each link; one with a stuck loadcell; and, on
CAN, one whose per-cell frames show a cell stuck while the sums move, and
one in sim-clock mode (each sample followed by a SIM_TICK); on MAVLink, the
parameter push signed to a node that checks signatures, and unsigned to it,
and a raw stream of what the frame scanner must resynchronise on.

The seeds live in the repository (firmware/fuzz/corpus/); this script
writes them there, and a test checks that they are what it writes.

Usage: fuzz_seeds.py [OUTDIR]   (default firmware/fuzz/corpus: OUTDIR/fuzz_can/seed_*, OUTDIR/fuzz_mav/seed_*)
"""

import math
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from upright.hil import proto  # noqa: E402

CPR, ZERO, NPC = 102400, 32768, 20.0 / 32768


def lc(f):
    return int(round(f / NPC + ZERO))


def noisy(k: int, i: int) -> int:
    """A cell's count at 2.7 N with a few counts of deterministic ADC noise
    (a constant value would be a stuck loadcell: STALE after 100 samples)."""
    return lc(2.7) + ((k * 7 + i * 3) % 5) - 2


def can_seed(theta_of_k, n=200) -> bytes:
    db = proto.dbc()
    out = b""

    def rec(sel, name, **f):
        m = db.get_message_by_name(name)
        v = {s.name: 0 for s in m.signals}
        v.update(f)
        data = m.encode(v)
        # fixup flag: the target sets CRC, counter and the DBC's length
        return struct.pack("<HBB", 0x8000 | sel, m.length, 20) + bytes(data).ljust(8, b"\0")

    def sample(k, th, stuck=False, cell_stuck=False):
        enc = int(round(th / (2 * math.pi / CPR)))
        c = [lc(2.7)] * 4 if stuck else [noisy(k, i) for i in range(4)]
        cells = b""
        if k % 20 == 0:  # the per-cell frames, every 20th sample
            cells = rec(3, "SENSOR_CELLS_A", LC1_COUNT=c[0], LC2_COUNT=c[1])
            cells += rec(4, "SENSOR_CELLS_B", LC3_COUNT=lc(2.7) if cell_stuck else c[2], LC4_COUNT=c[3])
        ft, fh = proto.sensor_sum(c[0], c[2]), proto.sensor_sum(c[1], c[3])
        return cells + rec(0, "SENSOR", AGE_MS=0, ENC_COUNT=enc, FT_SUM=ft, FH_SUM=fh)

    if theta_of_k == "sim":  # sim-clock mode: the first record's bit 13 (0x2003 selects SIM_TICK, 8195 % 6 = 5)
        out += struct.pack("<HBB", 0x8000 | 0x2003, 6, 20) + bytes(
            db.get_message_by_name("SIM_TICK").encode({"CRC": 0, "COUNTER": 0, "TIME_US": 0})
        ).ljust(8, b"\0")
        out += sample(0, 0.0) + rec(5, "SIM_TICK", TIME_US=1000) + rec(1, "COMMAND", CMD=1, ARG=0)
        for k in range(1, n):
            out += sample(k, 0.3 * math.sin(k / 20)) + rec(5, "SIM_TICK", TIME_US=(k + 1) * 1000)
        return out
    if theta_of_k is None:  # a parameter push: BEGIN, KP and BODY_MASS, COMMIT, then one refused alone
        idx = {str(v): k for k, v in db.get_message_by_name("PARAM_SET").get_signal_by_name("INDEX").choices.items()}
        bits = lambda v: struct.unpack("<I", struct.pack("<f", v))[0]  # noqa: E731
        out += rec(1, "COMMAND", CMD=4, ARG=0)
        out += rec(2, "PARAM_SET", INDEX=idx["KP"], VALUE_BITS=bits(5.0))
        out += rec(2, "PARAM_SET", INDEX=idx["BODY_MASS"], VALUE_BITS=bits(1.2))
        out += rec(1, "COMMAND", CMD=5, ARG=0)
        out += rec(2, "PARAM_SET", INDEX=idx["KP"], VALUE_BITS=bits(1.0))
        return out
    cell_stuck = n == 0  # one cell stuck on the per-cell frames, with STUCK_N 3: STALE at the 3rd
    if cell_stuck:
        idx = {str(v): k for k, v in db.get_message_by_name("PARAM_SET").get_signal_by_name("INDEX").choices.items()}
        out += rec(1, "COMMAND", CMD=4, ARG=0)
        out += rec(2, "PARAM_SET", INDEX=idx["STUCK_N"], VALUE_BITS=struct.unpack("<I", struct.pack("<f", 3.0))[0])
        out += rec(1, "COMMAND", CMD=5, ARG=0)
        n = 100
    stuck = n < 0
    out += sample(0, 0.0) + rec(1, "COMMAND", CMD=1, ARG=0)
    for k in range(1, abs(n)):
        out += sample(k, theta_of_k(k), stuck, cell_stuck)
    return out


def mav_seed(theta_of_k, n=200, mode=1) -> bytes:
    mav = proto.mavlink_module()
    m = mav.MAVLink(None, 255, 0)
    out = bytearray(bytes([mode]))  # odd: framed records, lockstep; | 8 | 16: signed

    def rec(sel, msg):
        payload = msg.pack(m)[10:-2]
        return bytes([sel, len(payload)]) + payload

    def sample(k, th, stuck=False):
        enc = int(round(th / (2 * math.pi / CPR)))
        c = [lc(2.7)] * 4 if stuck else [noisy(k, i) for i in range(4)]
        return rec(0, mav.MAVLink_upr_sensor_sample_message(k, enc, c, 0))

    if theta_of_k is None:  # a parameter push over MAVLink, then a read-back and a sim tick
        out += rec(1, mav.MAVLink_upr_command_message(1, 1, 4))
        out += rec(2, mav.MAVLink_param_set_message(1, 1, b"KP", 5.0, 9))
        out += rec(2, mav.MAVLink_param_set_message(1, 1, b"BODY_MASS", 1.2, 9))
        out += rec(1, mav.MAVLink_upr_command_message(1, 1, 5))
        out += rec(3, mav.MAVLink_param_request_read_message(1, 1, b"KP", -1))
        out += rec(8, mav.MAVLink_upr_sim_tick_message(1000, 1))
        return bytes(out)
    stuck = n < 0
    out += sample(0, 0.0) + rec(1, mav.MAVLink_upr_command_message(1, 1, 1))
    for k in range(1, abs(n)):
        s = sample(k, theta_of_k(k), stuck)
        if k % 50 == 25:  # a frame lost before this one: the sample stream's sequence check
            s = bytes([s[0] | 0x80]) + s[1:]
        out += s
    return bytes(out)


def mav_raw_seed() -> bytes:
    """A raw stream (even mode byte: chunks of at most 64 bytes, as a UART
    delivers them) of what the scanner must resynchronise on: a sample split
    across reads, a MAVLink 1 heartbeat, a frame with an incompatibility
    flag the node does not know, noise holding start bytes, a bad CRC."""
    mav = proto.mavlink_module()
    m = mav.MAVLink(None, 255, 0)
    sample = mav.MAVLink_upr_sensor_sample_message(0, 0, [lc(2.7)] * 4, 0).pack(m)
    hb1 = mav.MAVLink_heartbeat_message(0, 0, 0, 0, 0, 3).pack(m, force_mavlink1=True)
    odd = bytearray(mav.MAVLink_heartbeat_message(0, 0, 0, 0, 0, 3).pack(m))
    odd[2] |= 0x02  # an incompatibility flag MAVLink 2 does not define
    bad = bytearray(mav.MAVLink_upr_sensor_sample_message(1, 0, [lc(2.7)] * 4, 0).pack(m))
    bad[-1] ^= 0x01
    stream = sample + hb1 + b"\xfd\x07\xfe" + bytes(odd) + bytes(bad) + sample
    out = bytearray(b"\x00")  # even: raw, lockstep
    cuts = [7, 20, 3, 64, 1, 40]
    k = i = 0
    while k < len(stream):
        n = min(cuts[i % len(cuts)], len(stream) - k)
        out += bytes([n - 1]) + stream[k : k + n]
        k += n
        i += 1
    return bytes(out)


CORPUS = Path(__file__).resolve().parents[1] / "firmware" / "fuzz" / "corpus"


def seeds() -> dict:
    """{(target, seed name): bytes}"""
    out = {}
    for name, make in (("fuzz_can", can_seed), ("fuzz_mav", mav_seed)):
        out[(name, "seed_swing")] = make(lambda k: 0.3 * math.sin(k / 20))
        out[(name, "seed_fall")] = make(lambda k: 0.01 * k)
        out[(name, "seed_stuck")] = make(lambda k: 0.001 * math.sin(k / 20), -150)
        out[(name, "seed_params")] = make(None)
    out[("fuzz_can", "seed_stuck_cell")] = can_seed(lambda k: 0.001 * math.sin(k / 20), 0)
    out[("fuzz_can", "seed_sim_clock")] = can_seed("sim", 100)
    out[("fuzz_mav", "seed_signed")] = mav_seed(None, mode=25)  # the parameter push, signed, to a node with the key
    out[("fuzz_mav", "seed_unsigned")] = mav_seed(None, mode=9)  # the same unsigned: refused
    out[("fuzz_mav", "seed_raw")] = mav_raw_seed()
    out[("fuzz_mav", "seed_sim_clock")] = mav_sim_clock_seed()
    out[("fuzz_can", "seed_e2e_repeated_invalid")] = can_e2e_seed()
    return out


def mav_sim_clock_seed() -> bytes:
    """Framed records (bit 0) to a lockstep node (bit 1 clear) on the simulator's
    clock (bit 2): three UPR_SIM_TICKs (selector 8; time_us, tick), so that the
    coverage check's sim-clock path is the corpus's own, not a mutation's."""
    out = bytes([0x05])
    for k in (1, 2, 3):
        out += bytes([0x08, 12]) + struct.pack("<QI", 1000 * k, k)
    return out


def can_e2e_seed() -> bytes:
    """Raw records (no fix-up): one SENSOR frame twice (E2E REPEATED), then six
    with a bad CRC, which make the sample channel invalid."""
    codec = proto.CanCodec()

    def raw(fid: int, data: bytes) -> bytes:
        return bytes([fid & 0xFF, (fid >> 8) & 0x07, len(data), 20]) + bytes(data).ljust(8, b"\0")

    sums = {"FT_SUM": proto.sensor_sum(40000, 40000), "FH_SUM": proto.sensor_sum(40000, 40000)}
    fid, first = codec.encode("SENSOR", AGE_MS=0, ENC_COUNT=0, **sums)
    out = raw(fid, first) + raw(fid, first)
    for k in range(6):
        fid, d = codec.encode("SENSOR", AGE_MS=0, ENC_COUNT=k, **sums)
        out += raw(fid, bytes([d[0] ^ 0xFF]) + d[1:])
    return out


def main(outdir: str | None = None) -> int:
    o = Path(outdir) if outdir else CORPUS
    for (name, seed), data in seeds().items():
        d = o / name
        d.mkdir(parents=True, exist_ok=True)
        (d / seed).write_bytes(data)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else None))
