"""bus.asc by the harness's own writer (upright/hil/transports/asclog.py) is
python-can's file: line for line what python-can's ASCWriter writes for the
same frames, and read back by python-can's reader frame for frame."""

import can

from upright.hil.transports.asclog import AscLog

T0 = 1_766_500_000.25  # a wall-clock time, as time.time() gives the link's frames
FRAMES = [  # (time after T0, id, data, received)
    (0.0, 0x100, bytes([0x12, 0x01, 0x00, 0x80, 0xFF, 0x7F, 0x00, 0x00]), False),
    (0.0, 0x101, bytes([0xA5, 0x00, 0x34]), True),
    (0.001, 0x7FF, b"", False),
    (0.0015, 0x0A, bytes(range(8)), True),
]


def _write_both(tmp_path):
    ours = AscLog(tmp_path / "ours.asc")
    for dt, fid, data, rx in FRAMES:
        ours.frames(T0 + dt, [(fid, data)], rx)
    ours.stop()
    theirs = can.ASCWriter(str(tmp_path / "theirs.asc"))
    for dt, fid, data, rx in FRAMES:
        theirs.on_message_received(
            can.Message(timestamp=T0 + dt, arbitration_id=fid, data=data, is_extended_id=False, is_rx=rx)
        )
    theirs.stop()
    return (tmp_path / "ours.asc").read_text().splitlines(), (tmp_path / "theirs.asc").read_text().splitlines()


def test_the_log_is_python_cans_line_for_line(tmp_path):
    ours, theirs = _write_both(tmp_path)
    assert ours[0].startswith("date ") and theirs[0].startswith("date ")  # the time each was opened
    assert ours[1:] == theirs[1:]


def test_python_can_reads_it_frame_for_frame(tmp_path):
    _write_both(tmp_path)
    got = list(can.ASCReader(str(tmp_path / "ours.asc")))
    assert [(m.arbitration_id, bytes(m.data), m.is_rx) for m in got] == [(f, d, rx) for _, f, d, rx in FRAMES]
    assert [round(m.timestamp, 6) for m in got] == [round(dt, 6) for dt, *_ in FRAMES]


def test_a_frame_logged_wrong_is_told_apart(tmp_path):
    """Negative control: a direction flipped or the bytes reversed is a log
    that differs from python-can's."""
    _, theirs = _write_both(tmp_path)
    for flip, rev in ((True, False), (False, True)):
        wrong = AscLog(tmp_path / "wrong.asc")
        for dt, fid, data, rx in FRAMES:
            wrong.frames(T0 + dt, [(fid, data[::-1] if rev else data)], rx != flip)
        wrong.stop()
        assert (tmp_path / "wrong.asc").read_text().splitlines()[1:] != theirs[1:]
