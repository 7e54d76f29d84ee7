"""The bus load measured from a log (upright/hil/busload.py): exact frame lengths,
bit stuffing as a transmitter inserts it, and the load per control tick."""

import random

import can
import pytest
from hypothesis import given
from hypothesis import strategies as st

from upright.hil import busload, proto


def test_crc15_check_value():
    # CRC-15/CAN's catalogue check: the bits of ASCII "123456789" give 0x059E
    bits = [b for ch in b"123456789" for b in busload._bits(ch, 8)]
    assert busload.crc15(bits) == 0x059E


def test_an_all_zero_frame_by_hand():
    # id 0, DLC 0: 19 zero bits then a CRC of 0, 34 zeros in all; a stuff bit
    # after every 5 equal bits (each stuff bit is a 1, which the next zeros
    # do not continue): 6 stuff bits; then 10 tail bits and 3 interframe
    assert busload.stuff_count([0] * 34) == 6
    assert busload.frame_bits(0, 0, b"") == 34 + 6 + 13


def test_stuffing_counts_the_stuff_bit_into_the_next_run():
    # 00000 (stuff 1) 1111 (stuff 0): the stuff bit and four ones make five
    assert busload.stuff_count([0] * 5 + [1] * 4) == 2
    assert busload.stuff_count([0, 1] * 20) == 0


@given(st.integers(0, 0x7FF), st.binary(min_size=0, max_size=8))
def test_every_frame_lies_between_no_stuffing_and_the_worst_case(frame_id, data):
    n = len(data)
    bits = busload.frame_bits(frame_id, n, data)
    assert 47 + 8 * n <= bits <= busload.worst_frame_bits(n) == proto.can_frame_bits_worst(n)


def test_a_bad_dlc_is_refused():
    with pytest.raises(ValueError, match="DLC 0..8"):
        busload.frame_bits(1, 9, bytes(9))


def _log(path, ticks: int, extra_per_tick: int = 0) -> None:
    rng = random.Random(3)
    with can.Logger(str(path)) as w:
        for k in range(ticks):
            t = k * 1e-3
            for fid in (0x100, 0x101, 0x180) + (0x181,) * extra_per_tick:
                w(
                    can.Message(
                        timestamp=t,
                        arbitration_id=fid,
                        is_extended_id=False,
                        data=bytes(rng.getrandbits(8) for _ in range(8)),
                    )
                )
        w(can.Message(timestamp=ticks * 1e-3, is_error_frame=True))


def test_the_load_of_a_log_per_tick(tmp_path):
    _log(tmp_path / "bus.asc", 200)
    m = busload.measure(tmp_path / "bus.asc", tick_id=0x100)
    assert m.ticks == 200 and m.frames == 600  # the error frame is not a frame on the wire
    assert set(m.by_id) == {0x100, 0x101, 0x180}
    # three 8-byte frames a tick: between 3 x 111 and 3 x 135 bits
    assert 333 <= m.per_tick() <= 405 and m.worst_bits == 600 * 135
    assert m.load(1_000_000) == pytest.approx(m.per_tick() * 1000 / 1e6)


def test_a_frame_more_per_tick_shows(tmp_path):
    """Negative control: one more 8-byte frame every tick must raise the
    measured load by about 11-13 % of 1 Mbit/s."""
    _log(tmp_path / "a.asc", 200)
    _log(tmp_path / "b.asc", 200, extra_per_tick=1)
    a = busload.measure(tmp_path / "a.asc", tick_id=0x100)
    b = busload.measure(tmp_path / "b.asc", tick_id=0x100)
    assert 0.111 <= b.load(1_000_000) - a.load(1_000_000) <= 0.135


def test_the_nodes_clock_frames_count_by_its_clock_not_by_tick(tmp_path):
    """A lockstep log at a third of real time: a tick every 3 ms of the
    log's clock, and the node's status every 10 ms of it. Per tick the
    status shows 0.3 times a tick; in the 1 kHz loop run in real time it is
    0.1. loop_load counts it per second of the log's clock, the tick's
    frames per tick."""
    rng = random.Random(4)
    with can.Logger(str(tmp_path / "slow.asc")) as w:
        for k in range(600):
            t = k * 3e-3
            for fid in (0x100, 0x180):
                w(
                    can.Message(
                        timestamp=t,
                        arbitration_id=fid,
                        is_extended_id=False,
                        data=bytes(rng.getrandbits(8) for _ in range(8)),
                    )
                )
        for j in range(int(600 * 3e-3 / 10e-3)):
            w(can.Message(timestamp=j * 10e-3, arbitration_id=0x181, is_extended_id=False, data=bytes(8)))
    m = busload.measure(tmp_path / "slow.asc", tick_id=0x100)
    status_bits = m.bits_by_id[0x181] / m.by_id[0x181]
    assert m.by_id[0x181] / m.ticks == pytest.approx(0.3, abs=0.01)  # per tick: three times the real loop's
    tick_part = (m.bits_by_id[0x100] + m.bits_by_id[0x180]) / m.ticks * 1000
    assert m.loop_load(1_000_000, (0x181,)) == pytest.approx((tick_part + 100 * status_bits) / 1e6, rel=0.01)
    assert m.loop_load(1_000_000, (0x181,)) < m.load(1_000_000)
    assert m.loop_load(1_000_000, (), worst=True) == pytest.approx(m.worst_load(1_000_000))
