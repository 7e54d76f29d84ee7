"""The harness's own decoders under arbitrary input (hypothesis): what the
node or the bus sends may be damaged, and the harness must count it, not
crash. The MAVLink side: any byte stream, in any chunks, into the
transport's parser; the CAN side: any id and payload into the DBC codec and
the transport's frame handler."""

import struct

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from upright.hil import proto
from upright.hil.transports import CanTransport, MavlinkTransport


class ChunkStream:
    """A byte stream that hands out the given chunks, one per read."""

    def __init__(self, chunks):
        self.chunks = list(chunks)

    def read(self, timeout_s):
        return self.chunks.pop(0) if self.chunks else b""

    def write(self, data):
        pass

    def close(self):
        pass


def good_frames() -> bytes:
    mod = proto.mavlink_module()
    mav = mod.MAVLink(None, srcSystem=1, srcComponent=1)
    out = b""
    for msg in (
        mod.MAVLink_upr_torque_message(1, 0.5, 0.25, 0.25, 0, 2, 7),
        mod.MAVLink_statustext_message(4, b"hello", 0, 0),
        mod.MAVLink_param_value_message(b"KP", 2.5, 9, 31, 0),
    ):
        out += msg.pack(mav)
        mav.seq += 1
    return out


GOOD = good_frames()


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.binary(max_size=300), max_size=8), st.booleans())
def test_mavlink_parser_survives_any_bytes(chunks, with_good):
    t = MavlinkTransport(ChunkStream(chunks + ([GOOD] if with_good else [])))
    for _ in range(len(chunks) + 2):
        t._pump(0.0)
    c = t.counters
    assert c.received >= 0 and c.rejected >= 0 and c.lost >= 0
    for r in t.replies:
        assert isinstance(r.tau_nm, float)


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=200))
def test_good_frames_after_garbage_are_still_read(garbage):
    """Garbage costs at most the frames it overlaps: a stray start byte makes
    the parser take the next bytes for a frame of up to 280 bytes (MAVLink 2's
    largest), so after 280 bytes of good frames the stream is read again."""
    n = 280 // len(GOOD) + 2
    t = MavlinkTransport(ChunkStream([garbage] + [GOOD] * n))
    for _ in range(n + 2):
        t._pump(0.0)
    assert "KP" in t.params
    assert t.counters.received >= 3


class FakeMsg:
    def __init__(self, fid, data, ext=False, err=False):
        self.arbitration_id, self.data, self.is_extended_id, self.is_error_frame = fid, data, ext, err


def _can_transport_without_a_bus() -> CanTransport:
    """A CanTransport's receive side as __init__ leaves it, with no bus."""
    t = CanTransport.__new__(CanTransport)
    t.__dict__.update(
        counters=proto_counters(),
        replies=[],
        status={},
        texts=[],
        health={},
        fault_causes=[],
        writer=None,
        codec=proto.CanCodec(),
        param_replies={},
        sample_of_ctr={},
        parts=(0.0, 0.0),
        rejects_base=None,
        sim_clock=False,
        tick_of_ctr={},
        last_sample_idx=-1,
    )
    return t


def test_can_handler_takes_every_frame_the_node_sends():
    """Each frame the node sends, validly protected, is read and counted
    once: the branches that random bytes reach only when their CRC happens
    to be right (a STATUS frame once failed so, on an attribute the test's
    transport lacked), every run."""
    t = _can_transport_without_a_bus()
    sender = proto.CanCodec()
    names = [m.name for m in sender.db.messages if m.name not in sender.host_to_node]
    assert {"TORQUE", "TORQUE_PARTS", "STATUS", "HEARTBEAT", "PARAM_VALUE"} <= set(names)
    for _ in range(2):  # twice: the E2E counters move on
        for name in names:
            fid, data = sender.encode(name)
            t._handle(FakeMsg(fid, data))
    assert t.counters.received == 2 * len(names) and t.counters.rejected == 0
    assert t.status["rejects"] == {"unknown": 0, "length": 0, "crc": 0, "seq": 0}
    assert len(t.replies) == 2


@settings(max_examples=500, deadline=None)
@given(
    st.sampled_from([0x180, 0x181, 0x182, 0x7F0, 0x100, 0x101, 0x080, 0x081, 0x555, 0x7FF]),
    st.binary(min_size=0, max_size=8),
    st.booleans(),
    st.booleans(),
)
def test_can_handler_counts_what_it_cannot_use(fid, data, ext, err):
    t = _can_transport_without_a_bus()
    before = (t.counters.received, t.counters.rejected)
    t._handle(FakeMsg(fid, data, ext, err))
    after = (t.counters.received, t.counters.rejected)
    assert after[0] + after[1] <= before[0] + before[1] + 1  # one frame counts once at most
    for acc, v in t.param_replies.values():
        assert isinstance(v, float) and acc in (True, False)


def proto_counters():
    from upright.hil.transports import Counters

    return Counters()


def test_can_e2e_decode_of_every_single_bit_flip_is_not_ok():
    """The harness's E2E check (upright/hil/proto.py) catches every single-bit flip of
    a TORQUE, TORQUE_PARTS and SENSOR frame, as the node's does."""
    for name, fields in (
        ("TORQUE", {"SAMPLE_CTR": 3, "TAU": 0.5}),
        ("TORQUE_PARTS", {"SAMPLE_CTR": 3, "TAU_THETA": 0.25, "TAU_FORCE": 0.25}),
        ("SENSOR", {"AGE_MS": 1, "ENC_COUNT": 7, "FT_SUM": 70000, "FH_SUM": 60000}),
    ):
        fid, data = proto.CanCodec().encode(name, **fields)
        for bit in range(8 * len(data)):
            rx = proto.CanCodec()
            bad = bytearray(data)
            bad[bit // 8] ^= 1 << (bit % 8)
            _, _, status = rx.decode(fid, bytes(bad))
            assert status != "ok", (name, bit)
    assert struct.calcsize("<f") == 4
