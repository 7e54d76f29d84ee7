"""run.mcap (upright/hil/record/), read back with Foxglove's own reader,
every chunk's CRC checked: what a run leaves must open in Foxglove and
PlotJuggler, and say what the run's other records say."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from upright.hil import record, runner
from upright.hil import scenario as scn
from upright.hil.record import frames as bus_log

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def slope_run(tmp_path_factory):
    """paper_slope's first 14 s in-process over its MAVLink link: level, then
    the plate's lift, so that the body moves."""
    out = tmp_path_factory.mktemp("slope")
    cols: dict = {}
    s = runner.run(
        scn.load("paper_slope", {"scenario.duration_s": 14.0}), out, progress=False, figure=False, arrays=cols
    )
    s["_arrays"] = cols
    return out, s, record.read_back(out / "run.mcap")


def test_every_channel_has_its_schema(slope_run):
    _, _, rb = slope_run
    assert rb.complete
    assert rb.channels == {
        record.TRACE_TOPIC: "upright/Trace",  # a ROS 1 message (ros1msg), binary
        record.EVENTS_TOPIC: "upright.Event",
        record.LOG_TOPIC: "foxglove.Log",
        record.MAV_TOPIC: "upright.Frame",
        record.CAN_TOPIC: "upright.Frame",
        record.TF_TOPIC: "foxglove.FrameTransforms",
        record.SCENE_TOPIC: "foxglove.SceneUpdate",
    }


def test_the_trace_is_one_message_a_tick_on_the_simulated_clock(slope_run):
    out, s, rb = slope_run
    trace = rb.messages[record.TRACE_TOPIC]
    assert len(trace) == s["ticks"] == 14000
    times = [t for t, _ in trace]
    assert all(b > a for a, b in zip(times, times[1:], strict=False))
    assert times[0] == 0 and times[-1] == round(13.999 * 1e9)
    # the values are trace.csv's, column for column
    rows = (out / "trace.csv").read_text().splitlines()
    cols = rows[0].split(",")
    last = dict(zip(cols, rows[-1].split(","), strict=True))
    got = trace[-1][1]
    for c in cols:
        assert float(got[c]) == pytest.approx(float(last[c]), rel=1e-5, abs=1e-9), c
    # and every message is its tick's row exactly, as the run held it (binary: no digits lost)
    arrays = s["_arrays"]
    for c in cols:
        sent = np.array([float(m[c]) for _, m in trace])
        assert np.array_equal(sent, arrays[c], equal_nan=True), c


def test_the_frames_are_the_links_and_decode(slope_run):
    _, s, rb = slope_run
    frames = rb.messages[record.MAV_TOPIC]
    f = s["frames"]
    assert len(frames) == f["sent"] + f["received"]
    assert not [m for _, m in frames if m["rejected"]]
    names = {m["name"] for _, m in frames}
    assert {"UPR_SENSOR_SAMPLE", "UPR_TORQUE"} <= names
    sample = next(m for _, m in frames if m["name"] == "UPR_SENSOR_SAMPLE")
    assert {"enc", "cell1", "age_us"} & set(sample["fields"]) or sample["fields"], sample


def test_events_say_the_outcome_and_the_states(slope_run):
    _, s, rb = slope_run
    ev = [m for _, m in rb.messages[record.EVENTS_TOPIC]]
    assert ev[-1]["kind"] == "outcome" and ev[-1]["detail"]["outcome"] == s["outcome"]
    assert [e for e in ev if e["kind"] == "state"]


def test_the_robot_moves_in_the_scene(slope_run):
    _, _, rb = slope_run
    assert record.robot_moves(rb)
    ents = rb.messages[record.SCENE_TOPIC][0][1]["entities"]
    assert {e["id"] for e in ents} >= {"plate", "foot", "body", "ankle", "f_toe", "f_heel"}


def test_a_scene_that_does_not_move_fails_the_check(tmp_path, monkeypatch):
    """Negative control: transforms written once and never updated, or
    updated with the body held upright, must fail robot_moves."""
    sc = scn.load("paper_slope", {"scenario.duration_s": 14.0})
    real = record.Recorder.scene

    def frozen(self, t_s, plate_rad, theta_rad, f_toe_n, f_heel_n):
        real(self, t_s, 0.0, 0.0, f_toe_n, f_heel_n)

    monkeypatch.setattr(record.Recorder, "scene", frozen)
    runner.run(sc, tmp_path / "held", progress=False, figure=False)
    assert not record.robot_moves(record.read_back(tmp_path / "held" / "run.mcap"))
    once = {"n": 0}

    def first_only(self, *a):
        once["n"] += 1
        if once["n"] == 1:
            real(self, *a)

    monkeypatch.setattr(record.Recorder, "scene", first_only)
    runner.run(sc, tmp_path / "once", progress=False, figure=False)
    assert not record.robot_moves(record.read_back(tmp_path / "once" / "run.mcap"))


def _indexed(path: Path) -> tuple[dict[str, int], int]:
    """What Foxglove's indexed reader finds through the summary (its chunk
    indexes and message indexes, not a pass over the file): messages by
    topic, and the count the summary's statistics give."""
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        r = make_reader(f)
        stats = r.get_summary().statistics
        got: dict[str, int] = {}
        last = -1
        for _, ch, m in r.iter_messages(log_time_order=True):
            assert m.log_time >= last, "the indexed reader's messages are not in time order"
            last = m.log_time
            got[ch.topic] = got.get(ch.topic, 0) + 1
    return got, stats.message_count


def test_the_summary_indexes_every_message(slope_run, tmp_path, monkeypatch):
    """The writer (record/mcapfile.py) is held to Foxglove's indexed reader:
    through the summary it finds every message the stream reader found, and
    the statistics count them. Negative control: a file whose summary lost a
    chunk's index is found short."""
    out, _, rb = slope_run
    streamed = {t: len(m) for t, m in rb.messages.items()}
    got, count = _indexed(out / "run.mcap")
    assert got == streamed and count == sum(streamed.values())
    from upright.hil.record import mcapfile

    real = mcapfile.McapFile._close_chunk
    lossy = []

    def lose_second(self):
        real(self)
        if len(self._chunk_indexes) == 2 and not lossy:
            lossy.append(self._chunk_indexes.pop())

    monkeypatch.setattr(mcapfile.McapFile, "_close_chunk", lose_second)
    runner.run(scn.load("paper_slope", {"scenario.duration_s": 14.0}), tmp_path / "lossy", progress=False, figure=False)
    assert lossy, "the run wrote fewer than two chunks: the control removed nothing"
    got, count = _indexed(tmp_path / "lossy" / "run.mcap")
    assert sum(got.values()) < count


def test_a_cut_or_damaged_file_fails_the_read_back(slope_run, tmp_path):
    """Negative controls: half the file, or one byte flipped inside a chunk or
    between two chunks."""
    out, _, _ = slope_run
    data = (out / "run.mcap").read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match="not a whole MCAP file"):
        record.read_back(cut)
    # a byte in the middle of the largest chunk's data (the records are opcode, u64 length,
    # content; a Chunk is opcode 0x06): where the messages are, and their CRC covers them
    chunks, at = [], 8  # after the leading magic
    while at + 9 <= len(data) and data[at] != 0x0F:  # 0x0F: the footer
        n = int.from_bytes(data[at + 1 : at + 9], "little")
        if data[at] == 0x06:
            chunks.append((n, at + 9))
        at += 9 + n
    assert chunks, "no chunk found in run.mcap"
    n, start = max(chunks)
    # inside the largest chunk's records, past its header fields (the chunk's CRC), and
    # between the first two chunks, in the message indexes (the data section's CRC)
    between = next(s for _, s in chunks if s > chunks[0][1] + chunks[0][0]) - 9 - 4
    assert between > chunks[0][1] + chunks[0][0], "no bytes between the chunks"
    # (inside a compressed chunk the flip may fail its decompression before its CRC)
    for at, why in ((start + n - n // 3, "CRC|Data corruption"), (between, "CRC")):
        bad = bytearray(data)
        bad[at] ^= 0x55
        damaged = tmp_path / "damaged.mcap"
        damaged.write_bytes(bytes(bad))
        for allow in (False, True):  # damage is never taken for a cut end
            with pytest.raises(ValueError, match=why):
                record.read_back(damaged, allow_truncated=allow)


def test_a_killed_run_leaves_a_readable_file(tmp_path):
    """SIGKILL mid-run: run.mcap opens up to its last flushed chunk, its
    trace a prefix of what trace.csv kept."""
    p = subprocess.Popen(
        [sys.executable, "-m", "upright", "run", "--config", "paper_slope", "--out", str(tmp_path), "--no-progress"],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:  # until a few chunks are on disk
            mc = tmp_path / "run.mcap"
            if mc.exists() and mc.stat().st_size > 600_000:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGKILL)
    finally:
        p.wait(10)
    rb = record.read_back(tmp_path / "run.mcap", allow_truncated=True)
    assert not rb.complete
    n = len(rb.messages[record.TRACE_TOPIC])
    assert n > 1000
    kept = len((tmp_path / "trace.csv").read_text().splitlines()) - 1
    assert n <= kept + 1000  # chunks and the csv are flushed together, every 100 ms of simulated time
    with pytest.raises(ValueError):
        record.read_back(tmp_path / "run.mcap")


def test_export_writes_run_mcap_from_a_run_without_it(tmp_path):
    out = tmp_path / "run"
    s = runner.run(
        scn.load("push_recovery", {"scenario.duration_s": 2.0}), out, progress=False, figure=False, mcap=False
    )
    assert not (out / "run.mcap").exists()
    from upright.hil import cli

    assert cli.main(["export", str(out)]) == 0
    rb = record.read_back(out / "run.mcap")
    assert len(rb.messages[record.TRACE_TOPIC]) == s["ticks"] == 2000
    assert len(rb.messages[record.MAV_TOPIC]) == s["frames"]["sent"] + s["frames"]["received"]
    assert record.robot_moves(rb, min_rad=0.0)
    assert cli.main(["export", str(tmp_path / "nothing")]) == 2


def test_can_frames_decode_by_the_dbc(tmp_path):
    """A CAN bus log (the harness's own transport, python-can's virtual bus)
    becomes decoded frames; a frame of an id the DBC lacks is kept, marked."""
    import can

    from upright.hil.transports import CanTransport

    log = tmp_path / "bus.asc"
    t = CanTransport("virtual", "upr-mcap", 1_000_000, log)
    try:
        for k in range(20):
            t.send_sample(k, 100 + k, (32768, 32800, 32768, 32800), age_us=10)
    finally:
        t.close()
    frames = list(record.bus_frames(log))
    assert len(frames) == 22 and not [m for _, _, m in frames if m["rejected"]]
    assert [t_s for _, t_s, m in frames if m["name"] == "SENSOR"] == pytest.approx([k * 0.001 for k in range(20)])
    with can.ASCWriter(str(tmp_path / "odd.asc")) as w:
        w.on_message_received(can.Message(arbitration_id=0x555, data=b"\x01\x02", is_extended_id=False))
    odd = list(record.bus_frames(tmp_path / "odd.asc"))
    assert len(odd) == 1 and odd[0][2]["rejected"] and odd[0][2]["id"] == 0x555


def test_no_mcap_writes_none(tmp_path):
    from upright.hil import cli

    assert cli.main(["run", "--config", "force_only", "--out", str(tmp_path), "--no-progress", "--no-mcap"]) in (0, 1)
    assert (tmp_path / "summary.json").exists() and not (tmp_path / "run.mcap").exists()
    assert json.loads((tmp_path / "summary.json").read_text())["ticks"] > 0


def test_a_held_ticks_nan_is_kept_in_the_file_and_null_live(tmp_path):
    """A held tick's parts are nan in the trace (no reply). run.mcap's trace
    is binary and keeps them, and the values around them, exactly; the live
    view's JSON has them as null, JSON every reader parses (no NaN token)."""
    cols = runner.Trace.cols
    rec = record.Recorder(tmp_path / "run.mcap", cols)
    row = [0.0, 0.01, 0.0, 0.1, float("nan"), float("inf"), 5.0, 5.0, 0.0, 0, -1, 1, 1, 0.1]
    rec.tick(row)
    rec.tick([0.001, *row[1:4], 0.2, 0.3, *row[6:]])
    live = json.loads(rec._trace_json(tuple(row)), parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    rec.finish(tmp_path, None)
    (a, m0), (_, m1) = record.read_back(tmp_path / "run.mcap").messages[record.TRACE_TOPIC]
    assert np.isnan(m0["tau_theta_nm"]) and m0["tau_force_nm"] == float("inf") and m0["theta_rad"] == 0.01
    assert m1["tau_theta_nm"] == 0.2 and m1["state"] == -1
    assert live["tau_theta_nm"] is None and live["tau_force_nm"] is None and live["theta_rad"] == 0.01


def test_the_fast_frame_decoder_is_pymavlinks(slope_run):
    """record's decoder unpacks a frame with its message's struct (the end
    of a run decodes every frame of its log): it must give pymavlink's name
    and fields for every frame, strings and arrays included, and reject a
    frame whose CRC is wrong."""
    from upright.hil import proto

    out, _, _ = slope_run
    mod = proto.mavlink_module()
    mav = mod.MAVLink(None, srcSystem=1, srcComponent=1)
    made = [
        mod.MAVLink_statustext_message(4, b"ARM refused: not IDLE", 0, 0).pack(mav),
        mod.MAVLink_heartbeat_message(18, 0, 0, 0, 3, 3).pack(mav),
        mod.MAVLink_param_set_message(1, 1, b"KP", 2.5, 9).pack(mav),
        mod.MAVLink_param_value_message(b"TAU_LIMIT", 0.5, 9, 40, 3).pack(mav),
    ]
    frames = [bytes.fromhex(m["data"]) for _, _, m in record.bus_frames(out / "bus.tlog")][:2000] + made
    parser = mod.MAVLink(None)
    parser.robust_parsing = True
    dec = bus_log._MavDecoder(mod)
    for f in frames:
        ref = parser.parse_buffer(f)[0]
        name, msgid, fields = dec(f)
        assert (name, msgid) == (ref.get_type(), ref.get_msgId())
        want = {k: v for k, v in ref.to_dict().items() if k != "mavpackettype"}
        assert bus_log._jsonable(fields) == bus_log._jsonable(want), name
    broken = bytearray(made[0])
    broken[-1] ^= 0xFF
    assert dec(bytes(broken)) == ("BAD_DATA", -1, {})


def test_a_truncated_frame_in_the_bus_log_costs_only_itself(tmp_path):
    """A corrupt fault's truncated frame is logged with a length byte that
    claims more than it has. The frames after it must still decode: the
    reader resynchronises on the next record (a timestamp, then a frame's
    start byte), where it once took the whole rest of the log for one frame."""
    import struct

    from upright.hil import proto

    mav = proto.mavlink_module().MAVLink(None, srcSystem=200, srcComponent=1)
    frames = [mav.heartbeat_encode(6, 8, 0, 0, 0).pack(mav) for _ in range(3)]
    stamp = struct.Struct(">Q")
    t0 = 1_700_000_000_000_000
    cut = frames[1][:6]  # its length byte still says the whole payload
    log = b"".join(stamp.pack(t0 + i * 1000) + f for i, f in enumerate([frames[0], cut, frames[2], frames[0]]))
    p = tmp_path / "bus.tlog"
    p.write_bytes(log)
    got = [m for _topic, _t, m in bus_log.bus_frames(p)]
    assert [m["name"] for m in got] == ["HEARTBEAT", "BAD_DATA", "HEARTBEAT", "HEARTBEAT"], got
    assert got[1]["rejected"] and got[1]["dlc"] == len(cut)


def test_the_bus_log_reader_without_its_resync_loses_frames(tmp_path, monkeypatch):
    """Negative control: read by the length bytes alone, the same log loses
    the frame after the cut one (it is swallowed into it)."""
    import struct

    from upright.hil import proto

    mav = proto.mavlink_module().MAVLink(None, srcSystem=200, srcComponent=1)
    frames = [mav.heartbeat_encode(6, 8, 0, 0, 0).pack(mav) for _ in range(3)]
    stamp = struct.Struct(">Q")
    log = b"".join(
        stamp.pack(1_700_000_000_000_000 + i) + f for i, f in enumerate([frames[0], frames[1][:6], frames[2]])
    )
    p = tmp_path / "bus.tlog"
    p.write_bytes(log)
    monkeypatch.setattr(bus_log, "_record_at", lambda *a: True)
    names = [m["name"] for _topic, _t, m in bus_log.bus_frames(p)]
    assert names.count("HEARTBEAT") < 2, names
