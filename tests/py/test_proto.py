"""Cross-language golden vectors: C encodes, Python decodes with cantools and
pymavlink, and back. Also checks that the schemas agree with each other."""

import json
import subprocess
from pathlib import Path

import pytest
from crccheck.crc import Crc8SaeJ1850

from upright.hil import proto

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "build" / "host" / "proto_vectors"


def run(mode: str, stdin: str = "") -> list:
    out = subprocess.run([str(TOOL), mode], input=stdin, capture_output=True, text=True, check=True).stdout
    return out.splitlines()


def test_crc_is_sae_j1850():
    assert proto.crc8_j1850(b"123456789") ^ 0xFF == 0x4B
    assert Crc8SaeJ1850.calc(b"123456789") == 0x4B


def test_can_c_encodes_python_decodes():
    db = proto.dbc()
    lines = [json.loads(x) for x in run("can-encode")]
    assert len(lines) == 40
    for v in lines:
        data = bytes.fromhex(v["data"])
        m = db.get_message_by_frame_id(v["id"])
        got = m.decode(data, decode_choices=False)
        for k, want in v["fields"].items():
            assert got[k] == pytest.approx(want, abs=1e-9), (v["name"], k)
        assert len(data) == m.length, v["name"]
        # CRC by an independent implementation (crccheck) over data ID + bytes 1..len-1
        did = proto.data_id(v["name"])
        assert data[0] == Crc8SaeJ1850.calc(bytes([did & 0xFF, did >> 8]) + data[1:])


def test_can_python_encodes_c_decodes():
    codec = proto.CanCodec()
    sent, lines = [], []
    for k in range(10):
        f = {"AGE_MS": k, "ENC_COUNT": -32768 + 6553 * k, "FT_SUM": 32768 + 6000 * k, "FH_SUM": 98303 - k}
        fid, data = codec.encode("SENSOR", **f)
        sent.append(f)
        lines.append(f"{fid:x} {data.hex()}")
        g = {"LC1_COUNT": 7 * k, "LC2_COUNT": 40000}
        fid, data = codec.encode("SENSOR_CELLS_A", **g)
        sent.append(g)
        lines.append(f"{fid:x} {data.hex()}")
        g = {"LC3_COUNT": 65535 - k, "LC4_COUNT": 1}
        fid, data = codec.encode("SENSOR_CELLS_B", **g)
        sent.append(g)
        lines.append(f"{fid:x} {data.hex()}")
        c = {"CMD": 1 + k % 3, "ARG": 123456 * k}
        fid, data = codec.encode("COMMAND", **c)
        sent.append(c)
        lines.append(f"{fid:x} {data.hex()}")
    out = [json.loads(x) for x in run("can-decode", "\n".join(lines) + "\n")]
    assert len(out) == len(sent)
    for want, got in zip(sent, out, strict=True):
        assert got["e2e_ok"] == 1
        for k, v in want.items():
            assert got["fields"][k] == v


def test_mavlink_c_encodes_pymavlink_decodes():
    mav = proto.mavlink_module()
    m = mav.MAVLink(None)
    lines = run("mav-encode")
    assert len(lines) == 10
    for meta, hx in zip(lines[::2], lines[1::2], strict=True):
        want = json.loads(meta)
        msgs = m.parse_buffer(bytes.fromhex(hx))
        assert msgs and len(msgs) == 1
        got = msgs[0]
        assert got.get_type() == want.pop("msg")
        for k, v in want.items():
            g = getattr(got, k)
            if isinstance(g, bytes):
                g = g.decode()
            assert g == pytest.approx(v) if isinstance(v, float) else g == v, k


def test_mavlink_pymavlink_encodes_c_decodes():
    mav = proto.mavlink_module()
    m = mav.MAVLink(None, srcSystem=255, srcComponent=0)
    buf = b""
    for msg in (
        m.upr_sensor_sample_encode(4000000001, -123456, [1, 2, 65535, 32768], 999),
        m.upr_command_encode(1, 1, proto.CMD_CLEAR_FAULT),
        m.param_set_encode(1, 1, b"KF", 0.02, 9),
    ):
        buf += msg.pack(m)
        m.seq = (m.seq + 1) % 256  # pack() leaves the sequence to send()
    out = [json.loads(x) for x in run("mav-decode", buf.hex() + "\n")]
    assert out[0] == {
        "msg": "UPR_SENSOR_SAMPLE",
        "seq": 0,
        "sample_idx": 4000000001,
        "encoder_count": -123456,
        "loadcell_count": [1, 2, 65535, 32768],
        "age_us": 999,
    }
    assert out[1] == {"msg": "UPR_COMMAND", "seq": 1, "command": 3}
    assert out[2]["msg"] == "PARAM_SET" and out[2]["param_id"] == "KF"
    assert out[2]["param_value"] == pytest.approx(0.02)


def test_copied_standard_messages_match_common_xml():
    """STATUSTEXT, PARAM_* and FILE_TRANSFER_PROTOCOL are copies of common.xml's: same id, same CRC_EXTRA."""
    from pymavlink.dialects.v20 import common

    mav = proto.mavlink_module()
    for name in (
        "STATUSTEXT",
        "PARAM_REQUEST_READ",
        "PARAM_REQUEST_LIST",
        "PARAM_VALUE",
        "PARAM_SET",
        "HEARTBEAT",
        "FILE_TRANSFER_PROTOCOL",
    ):
        ours = getattr(mav, f"MAVLink_{name.lower()}_message")
        theirs = getattr(common, f"MAVLink_{name.lower()}_message")
        assert (ours.id, ours.crc_extra) == (theirs.id, theirs.crc_extra), name


def test_dbc_and_dialect_enums_agree():
    mav = proto.mavlink_module()
    db = proto.dbc()
    states = db.get_message_by_name("STATUS").get_signal_by_name("STATE").choices
    for v, name in states.items():
        assert getattr(mav, f"UPR_STATE_{name}") == v
    cmds = db.get_message_by_name("COMMAND").get_signal_by_name("CMD").choices
    for v, name in cmds.items():
        assert getattr(mav, f"UPR_CMD_{name}") == v


def test_bus_load_with_worst_case_stuffing():
    # 8-byte base frame: 47 + 64 + floor(97 / 4) = 135 bits
    assert proto.can_frame_bits_worst(8) == 135
    # 4 and 6 bytes: 47 + 32 + floor(65 / 4) = 95, 47 + 48 + floor(81 / 4) = 115
    assert proto.can_frame_bits_worst(4) == 95 and proto.can_frame_bits_worst(6) == 115
    # SENSOR (8 bytes) and TORQUE (4) at 1 kHz, TORQUE_PARTS (6) and STATUS (8)
    # at 100 Hz, SENSOR_CELLS_A and _B (6 each) at 50 Hz, the heartbeat at 1 Hz
    load = proto.bus_load(500_000)
    assert load["bits_per_s"] == pytest.approx((135 + 95) * 1000 + (115 + 135) * 100 + 2 * 115 * 50 + 135)
    assert proto.bus_load(1_000_000)["load"] <= 0.30  # the frame set's goal, at 1 Mbit/s
    assert proto.bus_load(1_000_000)["load"] == pytest.approx(load["load"] / 2)
    doc = (ROOT / "docs" / "protocol.md").read_text()
    for rate in (500_000, 1_000_000):
        pct = f"{100 * proto.bus_load(rate)['load']:.1f} %"
        assert pct in doc, f"docs/protocol.md must state the bus load {pct} at {rate} bit/s"


def _random_signals(m, rnd) -> dict:
    """A value for each of a DBC message's signals, on its grid, within its range."""
    vals = {}
    for sg in m.signals:
        lo, hi = sg.minimum, sg.maximum
        raw = rnd.randint(round((lo - sg.offset) / sg.scale), round((hi - sg.offset) / sg.scale))
        vals[sg.name] = raw * sg.scale + sg.offset if (sg.scale != 1 or sg.offset) else raw
    return vals


def test_fast_layout_matches_cantools():
    """The harness's compiled bit layouts give cantools' bytes, both ways."""
    import random

    rnd = random.Random(5)
    codec = proto.CanCodec()
    for m in proto.dbc().messages:
        lay = codec.by_name[m.name]
        for _ in range(300):
            vals = _random_signals(m, rnd)
            a = bytes(lay.encode(vals))
            b = m.encode(vals, scaling=True, strict=True)
            assert a == b, m.name
            back = lay.decode(a)
            ref = m.decode(b, decode_choices=False)
            for k in vals:
                assert back[k] == pytest.approx(ref[k], abs=1e-9)
        with pytest.raises(ValueError):
            lay.encode({m.signals[-1].name: m.signals[-1].maximum + 1e3})


def test_pack_by_position_is_encode():
    """CanCodec.pack (the tick's frames, by position) gives encode()'s frame:
    the same bytes, counters and E2E CRC; the CRC with its kept data-ID state
    is the CRC over the ID and the bytes together (Crc8SaeJ1850)."""
    import random

    rnd = random.Random(7)
    by_kw, by_pos = proto.CanCodec(), proto.CanCodec()
    for m in proto.dbc().messages:
        lay = by_kw.by_name[m.name]
        for _ in range(50):
            vals = _random_signals(m, rnd)
            data = {g[0]: vals[g[0]] for g in lay.data_sigs}
            a = by_kw.encode(m.name, **data)
            b = by_pos.pack(m.name, tuple(data.values()))
            assert a == b, m.name
            did = by_kw.data_ids[m.name]
            if did:
                frame = a[1]
                want = Crc8SaeJ1850.calc(bytes([did & 0xFF, did >> 8]) + frame[1:8])
                assert frame[0] == want == proto.e2e_crc(did, frame), m.name
        with pytest.raises(ValueError):
            by_pos.pack(m.name, tuple(g[7] + 1e3 if g[7] is not None else 0 for g in lay.data_sigs))
    # negative control: two values swapped are another frame
    sensor = (3, 1234, 40000, 50000)
    assert proto.CanCodec().pack("SENSOR", sensor) != proto.CanCodec().pack("SENSOR", (3, 1234, 50000, 40000))


def test_serial_load_and_baud_rate():
    """921600 baud carries the 1 kHz loop both ways with room to spare; docs/protocol.md says so."""
    assert proto.mav_frame_bytes("UPR_SENSOR_SAMPLE") == 30
    assert proto.mav_frame_bytes("UPR_TORQUE") == 35  # 31 on the real link: a zero tick extension is dropped
    ld = proto.serial_load(921600)
    assert ld["to_node"] < 0.5 and ld["to_host"] < 0.5
    assert proto.serial_load(460800)["to_host"] > 0.6  # half the rate would run at ~70 %
    doc = (ROOT / "docs" / "protocol.md").read_text()
    for k in ("to_node", "to_host"):
        assert f"{100 * ld[k]:.1f} %" in doc


def test_dbc_value_tables_are_the_dialect_enums():
    """States and commands are defined once, as the dialect's enums (the C code
    uses them through mavgen's headers); the DBC's value tables must agree."""
    db = proto.dbc()
    for msg, sig, prefix in (
        ("STATUS", "STATE", "UPR_STATE_"),
        ("HEARTBEAT", "STATE", "UPR_STATE_"),
        ("COMMAND", "CMD", "UPR_CMD_"),
        ("HEARTBEAT", "FAULT_CAUSE", "UPR_FAULT_"),
    ):
        choices = db.get_message_by_name(msg).get_signal_by_name(sig).choices
        assert {int(k): str(v) for k, v in choices.items()} == proto._dialect_enum(prefix), (msg, sig)
    assert proto.APP_FLAG_WATCHDOG == 1 << 12 and proto.STATE_FAULT == 3
