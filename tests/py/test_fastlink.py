"""The in-process tick's harness side in C (upright/hil/native/fastlink.c)
must be the Python one's (transports/mav_hot.py, itself held to pymavlink):
the same frames byte for byte, the same replies taken from the front of what
a node writes, the same bytes left for pymavlink, the same tlog records; and
a transport ticking through it must report what one ticking in Python does.
The node here is a ctypes callback in the sim port's exchange signature,
which answers what the test tells it to."""

import ctypes as C
import dataclasses
import random
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_mav_hot import _damaged, _mav, _node_frames

from upright.hil import proto
from upright.hil.dut.fwsim import fastlink
from upright.hil.transports import LoopbackStream, MavlinkTransport
from upright.hil.transports.mav_hot import HotFrames

MOD = proto.mavlink_module()
U8, U16, U32 = st.integers(0, 255), st.integers(0, 65535), st.integers(0, 2**32 - 1)
I32 = st.integers(-(2**31), 2**31 - 1)
EXCHANGE = C.CFUNCTYPE(C.c_size_t, C.c_void_p, C.c_void_p, C.c_size_t, C.c_void_p, C.c_size_t)


class FakeNode:
    """upr_sim_serial_exchange's signature: takes the bytes, answers the next
    of `answers` (held over calls when it is beyond the cap, as the sim port holds it)."""

    def __init__(self, answers: list[bytes] | None = None) -> None:
        self.got: list[bytes] = []
        self.answers = list(answers or [])
        self.held = b""
        self.fn = EXCHANGE(self._exchange)  # kept alive with the node
        self.addr = C.cast(self.fn, C.c_void_p).value

    def _exchange(self, sim, inp, n, out, cap):
        self.got.append(C.string_at(inp, n) if n else b"")
        if n and self.answers:
            self.held += self.answers.pop(0)
        data, self.held = self.held[:cap], self.held[cap:]
        C.memmove(out, data, len(data))
        return len(data)

    def serial(self, data: bytes) -> bytes:  # the same node for the Python path (LoopbackStream's peer)
        self.got.append(data)
        out, self.held = self.held + (self.answers.pop(0) if data and self.answers else b""), b""
        return out


def _tick(node: FakeNode, hot: HotFrames, torque_extra: int | None = None):
    lay = list(hot.layouts())
    if torque_extra is not None:
        lay[2] = (lay[2][0], lay[2][1], torque_extra)
    t = fastlink().MavTick(node.addr, hot.mav.srcSystem, hot.mav.srcComponent, *lay)
    t.bind(1)
    return t


@settings(max_examples=300, deadline=None)
@given(U8, U8, U8, U32, I32, st.tuples(U16, U16, U16, U16), U16, st.none() | st.tuples(st.integers(0, 2**64 - 1), U32))
def test_the_frames_are_the_python_codecs(sysid, compid, seq, idx, enc, lc, age, sim):
    mav = _mav(sysid, compid, seq)
    hot = HotFrames(MOD, mav)
    node = FakeNode()
    replies, rest, log = _tick(node, hot).tick(seq, (idx, enc, *lc, age), sim, True)
    want = hot.sample(idx, enc, lc, age)
    if sim is not None:
        mav.seq = (seq + 1) % 256
        want += hot.sim_tick(*sim)
    assert node.got == [want]
    assert replies == () and rest == b""
    # the tlog: each frame after an 8-byte big-endian time in microseconds
    frames = [want] if sim is None else [want[: len(want) - len(hot.sim_tick(*sim))], hot.sim_tick(*sim)]
    at = 0
    for f in frames:
        (stamp,) = struct.unpack_from(">Q", log, at)
        assert stamp > 1.6e15 and log[at + 8 : at + 8 + len(f)] == f
        at += 8 + len(f)
    assert at == len(log)


def test_a_value_out_of_range_is_refused_as_the_python_codec_refuses_it():
    mav = _mav(255, 0, 0)
    hot = HotFrames(MOD, mav)
    t = _tick(FakeNode(), hot)
    for bad in (
        (2**32, 0, 0, 0, 0, 0, 0),
        (0, 2**31, 0, 0, 0, 0, 0),
        (0, 0, 65536, 0, 0, 0, 0),
        (0, 0, 0, 0, 0, 0, -1),
    ):
        with pytest.raises(struct.error):
            hot.sample(bad[0], bad[1], bad[2:6], bad[6])
        with pytest.raises(OverflowError):
            t.tick(0, bad, None, False)
    with pytest.raises(TypeError):
        t.tick(0, (0, 0, 0), None, False)  # not the layout's count of fields
    unbound = fastlink().MavTick(FakeNode().addr, 255, 0, *hot.layouts())
    with pytest.raises(RuntimeError, match="no node"):
        unbound.tick(0, (0,) * 7, None, False)


def _python_takes(hot: HotFrames, data: bytes):
    """The Python path's split: the UPR_TORQUE frames at the front, and the rest."""
    at, got = 0, []
    while at < len(data):
        one = hot.torque(data, at)
        if one is None:
            break
        fields, seq, n = one
        got.append((*fields, seq))
        at += n
    return got, data[at:], at


@pytest.mark.parametrize("seed", range(40))
def test_the_replies_are_taken_as_the_python_codec_takes_them(seed):
    """What a node writes (torque replies among other frames, some damaged,
    junk between): the replies at the front, field for field and seq, and
    every byte after them handed on; the tlog holds the frames taken."""
    rnd = random.Random(seed)
    data = _damaged(rnd, _node_frames(rnd, rnd.randrange(1, 12)))
    hot = HotFrames(MOD, _mav(255, 0, 0))
    replies, rest, log = _tick(FakeNode([data]), hot).tick(0, (0,) * 7, None, True)
    want, want_rest, taken = _python_takes(hot, data)
    assert repr(list(replies)) == repr(want)  # repr: NaN equal to NaN, -0.0 not to 0.0
    assert rest == want_rest
    sample = hot.sample(0, 0, (0, 0, 0, 0), 0)
    assert len(log) == 8 + len(sample) + 8 * len(want) + taken


def test_a_wrong_crc_extra_takes_nothing():
    """Negative control: a layout whose CRC_EXTRA is not the dialect's takes
    no reply; every byte is left for pymavlink, as a damaged frame is."""
    hot = HotFrames(MOD, _mav(255, 0, 0))
    raw = MOD.MAVLink_upr_torque_message(1, 0.5, 0.25, 0.25, 3, 2, 7).pack(_mav(1, 1, 0))
    good = _tick(FakeNode([raw]), hot).tick(0, (0,) * 7, None, False)
    assert len(good[0]) == 1 and good[1] == b""
    extra = hot.layouts()[2][2]
    bad = _tick(FakeNode([raw]), hot, torque_extra=(extra + 1) % 256).tick(0, (0,) * 7, None, False)
    assert bad[0] == () and bad[1] == raw


def test_more_than_one_call_returns_is_all_taken():
    """A node that wrote more than the sim port returns in one call (16 KiB):
    the C side reads until it has all of it, as SimNode.serial does."""
    hot = HotFrames(MOD, _mav(255, 0, 0))
    node = _mav(1, 1, 0)
    frames = [MOD.MAVLink_upr_torque_message(i, 0.5, 0.0, 0.0, 0, 2, i).pack(node) for i in range(1200)]
    data = b"".join(frames)
    assert len(data) > 16384
    replies, rest, _ = _tick(FakeNode([data]), hot).tick(0, (0,) * 7, None, False)
    assert [r[0] for r in replies[:64]] == list(range(64))  # at most 64 taken here: the rest is pymavlink's
    assert b"".join(frames[len(replies) :]) == rest


def _transport(node: FakeNode, fast: bool, sim_clock: bool, log):
    t = MavlinkTransport(LoopbackStream(node.serial), log, sim_clock_period_us=1000 if sim_clock else None)
    t.synchronous = True
    if fast:
        assert t.hot is not None
        t.fast = fastlink().MavTick(node.addr, t.mav.srcSystem, t.mav.srcComponent, *t.hot.layouts())
        t.fast.bind(1)
    return t


@pytest.mark.parametrize("sim_clock", [False, True])
@pytest.mark.parametrize("seed", range(12))
def test_a_transport_ticking_in_c_reports_what_one_in_python_does(seed, sim_clock, tmp_path):
    """The same answers to the same ticks: the replies each tick returns and
    every reply, counter, text and parameter the transport keeps; the same
    frames sent; the same tlog, but for its times."""
    seen = []
    for fast in (False, True):
        rnd = random.Random(seed)
        answers = [_damaged(rnd, _node_frames(rnd, rnd.randrange(0, 4))) for _ in range(60)]
        node = FakeNode(answers)
        log = tmp_path / f"{fast}.tlog"
        t = _transport(node, fast, sim_clock, log)
        got = []
        for k in range(60):
            r = t.tick(k, rnd.randrange(-1000, 1000), (1, 2, 3, rnd.randrange(65536)), 1000 * (k % 3))
            got.append(None if r is None else dataclasses.replace(r, t_rx=0.0))
        t.close()
        raw = log.read_bytes()
        seen.append(
            (
                repr(got),
                repr([dataclasses.replace(r, t_rx=0.0) for r in t.replies]),
                dataclasses.asdict(t.counters),
                t.texts,
                t.params,
                t.heartbeats,
                t.mav.seq,
                node.got,
                _untimed(raw),
            )
        )
    assert seen[0] == seen[1]
    assert seen[0][2]["received"] > 0  # the comparison saw replies


def _untimed(tlog: bytes) -> list[bytes]:
    """A tlog's records without their times: each a whole frame (only whole
    frames are logged) after its 8-byte time."""
    out, at = [], 0
    while at < len(tlog):
        at += 8
        stx, plen = tlog[at], tlog[at + 1]
        n = 8 + plen if stx == 0xFE else 12 + plen + (13 if tlog[at + 2] & 1 else 0)
        assert stx in (0xFD, 0xFE) and at + n <= len(tlog), at
        out.append(tlog[at : at + n])
        at += n
    return out
