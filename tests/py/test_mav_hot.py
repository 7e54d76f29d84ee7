"""The tick's frames packed and taken without pymavlink's objects
(upright/hil/transports/mav_hot.py) must be pymavlink's, byte for byte out and
field for field in; and a transport with that path must see any byte
stream, in any chunks, as one without it does: the same replies, rejects,
losses and everything else it reports."""

import dataclasses
import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_decoders_property import ChunkStream  # a stream handing out given chunks, one per read

from upright.hil import proto
from upright.hil.transports import MavlinkTransport
from upright.hil.transports.mav_hot import HotFrames

MOD = proto.mavlink_module()
U8, U16, U32 = st.integers(0, 255), st.integers(0, 65535), st.integers(0, 2**32 - 1)
I32 = st.integers(-(2**31), 2**31 - 1)
F32 = st.floats(width=32, allow_nan=False) | st.sampled_from([0.0, -0.0, float("inf"), float("nan")])


def _mav(sysid: int, compid: int, seq: int):
    mav = MOD.MAVLink(None, srcSystem=sysid, srcComponent=compid)
    mav.seq = seq
    return mav


@settings(max_examples=400, deadline=None)
@given(U8, U8, U8, U32, I32, st.tuples(U16, U16, U16, U16), U16)
def test_a_sample_is_packed_as_pymavlink_packs_it(sysid, compid, seq, idx, enc, lc, age):
    mav = _mav(sysid, compid, seq)
    want = MOD.MAVLink_upr_sensor_sample_message(idx, enc, list(lc), age).pack(mav)
    assert HotFrames(MOD, mav).sample(idx, enc, lc, age) == want


@settings(max_examples=300, deadline=None)
@given(U8, U8, U8, st.integers(0, 2**64 - 1), U32)
def test_a_sim_tick_is_packed_as_pymavlink_packs_it(sysid, compid, seq, sim_us, tick):
    mav = _mav(sysid, compid, seq)
    want = MOD.MAVLink_upr_sim_tick_message(sim_us, tick).pack(mav)
    assert HotFrames(MOD, mav).sim_tick(sim_us, tick) == want


def test_zeros_at_the_end_are_truncated_as_pymavlink_truncates_them():
    """All-zero fields leave one payload byte; pymavlink's frame is the reference."""
    mav = _mav(255, 0, 0)
    hot = HotFrames(MOD, mav)
    assert hot.sample(0, 0, (0, 0, 0, 0), 0) == MOD.MAVLink_upr_sensor_sample_message(0, 0, [0] * 4, 0).pack(mav)
    assert hot.sim_tick(0, 0) == MOD.MAVLink_upr_sim_tick_message(0, 0).pack(mav)
    assert len(hot.sim_tick(0, 0)) == 10 + 1 + 2


@settings(max_examples=400, deadline=None)
@given(U8, U8, U8, U32, F32, F32, F32, U16, U8, U32)
def test_a_torque_is_taken_as_pymavlink_parses_it(sysid, compid, seq, idx, tau, t_th, t_f, flags, state, tick):
    node = _mav(sysid, compid, seq)
    raw = MOD.MAVLink_upr_torque_message(idx, tau, t_th, t_f, flags, state, tick).pack(node)
    rx = MOD.MAVLink(None)
    (m,) = rx.parse_buffer(raw)
    got = HotFrames(MOD, _mav(255, 0, 0)).torque(b"junk" + raw, 4)
    assert got is not None
    fields, got_seq, n = got
    want = (m.sample_idx, m.tau_nm, m.tau_theta_nm, m.tau_force_nm, m.flags, m.state, m.tick)
    assert repr(fields) == repr(want)  # repr: NaN equal to NaN, -0.0 not to 0.0
    assert (got_seq, n) == (seq, len(raw))


def test_a_torque_is_refused_when_it_is_not_whole_or_not_valid():
    raw = MOD.MAVLink_upr_torque_message(1, 0.5, 0.25, 0.25, 3, 2, 7).pack(_mav(1, 1, 0))
    hot = HotFrames(MOD, _mav(255, 0, 0))
    assert hot.torque(raw, 0) is not None
    assert hot.torque(raw[:-1], 0) is None  # not yet whole
    for i in range(1, len(raw)):  # any single bit flipped after the STX: the CRC, or the header's checks
        bad = bytearray(raw)
        bad[i] ^= 0x10
        assert hot.torque(bytes(bad), 0) is None, i
    other = MOD.MAVLink_heartbeat_message(6, 8, 0, 0, 4, 3).pack(_mav(1, 1, 0))
    assert hot.torque(other, 0) is None


# ------------------------------------------------------------------ whole streams


def _node_frames(rnd: random.Random, n: int) -> list[bytes]:
    """What a node sends, mostly torque replies, with the other frames a
    node sends between them; seq numbers with gaps now and then."""
    node = _mav(1, 1, rnd.randrange(256))
    signing = _mav(1, 1, 0)  # now and then a signed frame (a link without a key takes it unchecked)
    signing.signing.secret_key = bytes(32)
    signing.signing.sign_outgoing = True
    signing.signing.timestamp = 1
    out = []
    for i in range(n):
        k = rnd.random()
        if k < 0.7:
            msg = MOD.MAVLink_upr_torque_message(
                i, rnd.uniform(-1, 1), rnd.uniform(-1, 1), 0.0, rnd.randrange(4), rnd.randrange(5), rnd.randrange(9)
            )
        elif k < 0.8:
            msg = MOD.MAVLink_statustext_message(4, b"text %d" % i, 0, 0)
        elif k < 0.9:
            msg = MOD.MAVLink_heartbeat_message(6, 8, 0, 0, 4, 3)
        else:
            msg = MOD.MAVLink_param_value_message(b"KP", rnd.uniform(0, 9), 9, 31, 0)
        if rnd.random() < 0.1:
            signing.seq = node.seq
            out.append(msg.pack(signing))
        else:
            out.append(msg.pack(node))
        node.seq = (node.seq + (1 if rnd.random() < 0.95 else rnd.randrange(2, 9))) % 256
    return out


def _damaged(rnd: random.Random, frames: list[bytes]) -> bytes:
    """The frames in a row, some with a bit flipped or bytes cut, junk between some."""
    out = bytearray()
    for f in frames:
        f = bytearray(f)
        k = rnd.random()
        if k < 0.1:
            f[rnd.randrange(len(f))] ^= 1 << rnd.randrange(8)
        elif k < 0.15:
            f = f[: rnd.randrange(len(f))]
        elif k < 0.2:
            out += bytes(rnd.randrange(256) for _ in range(rnd.randrange(1, 12)))
        out += f
    return bytes(out)


def _chunks(rnd: random.Random, data: bytes) -> list[bytes]:
    out, at = [], 0
    while at < len(data):
        n = rnd.choice([1, 3, 17, 32, 64, 200, len(data)])
        out.append(data[at : at + n])
        at += n
    return out


def _seen(hot: bool, chunks: list[bytes]):
    t = MavlinkTransport(ChunkStream(chunks), hot=hot)
    assert (t.hot is not None) == hot
    for _ in range(len(chunks) + 1):
        t._pump(0.0)
    replies = [dataclasses.replace(r, t_rx=0.0) for r in t.replies]
    return (
        repr(replies),
        dataclasses.asdict(t.counters),
        t.texts,
        t.heartbeats,
        t.params,
        t.status,
        t._dut_seq,
    )


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**32 - 1), st.integers(1, 60), st.booleans())
def test_a_stream_is_seen_alike_with_and_without_the_hot_path(seed, n, damage):
    rnd = random.Random(seed)
    frames = _node_frames(rnd, n)
    data = _damaged(rnd, frames) if damage else b"".join(frames)
    chunks = _chunks(rnd, data)
    assert _seen(True, chunks) == _seen(False, chunks)


def test_the_hot_path_takes_the_replies_of_a_clean_stream():
    """Not a path never taken: whole replies at the front of a read go
    through it, and the stream's other frames still reach pymavlink."""
    rnd = random.Random(5)
    frames = _node_frames(rnd, 40)
    t = MavlinkTransport(ChunkStream(frames), hot=True)
    calls = []
    orig = t.hot.torque
    t.hot.torque = lambda data, at: calls.append(at) or orig(data, at)
    for _ in range(len(frames) + 1):
        t._pump(0.0)
    n_torque = sum(1 for f in frames if f[7] | f[8] << 8 | f[9] << 16 == MOD.MAVLINK_MSG_ID_UPR_TORQUE)
    assert len(t.replies) == n_torque and n_torque > 20
    assert calls and t.texts and t.heartbeats


def test_a_signed_link_goes_through_pymavlink_whole():
    t = MavlinkTransport(ChunkStream([]), key=bytes(range(32)))
    assert t.hot is None


def test_without_fastcrc_the_module_s_own_crc_gives_the_same_frames():
    """pymavlink falls back to a Python CRC when fastcrc is missing; so do the hot frames."""

    class NoFastCrc:
        def __getattr__(self, name):
            return None if name == "mcrf4xx" else getattr(MOD, name)

    mav = _mav(255, 0, 7)
    hot = HotFrames(NoFastCrc(), mav)
    assert hot.sample(9, -5, (1, 2, 3, 4), 0) == MOD.MAVLink_upr_sensor_sample_message(9, -5, [1, 2, 3, 4], 0).pack(mav)
    raw = MOD.MAVLink_upr_torque_message(1, 0.5, 0.25, 0.25, 3, 2, 7).pack(_mav(1, 1, 0))
    assert hot.torque(raw, 0) is not None
