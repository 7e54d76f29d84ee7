"""The harness itself: scenario errors, the CLI, real time, silent DUTs, Ctrl-C."""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from upright.hil import runner
from upright.hil import scenario as scn
from upright.hil.runner import DutSilent
from upright.hil.transports import DutExited, LinkError

ROOT = Path(__file__).resolve().parents[2]
PY = sys.executable


@pytest.mark.parametrize(
    "data,key",
    [
        ({"robot": {"body_mass_kg": -0.5}}, "robot.body_mass_kg"),
        ({"robot": {"toe_m": 0.0}}, "robot.toe_m"),
        ({"controller": {"kp": "high"}}, "controller.kp"),
        ({"controller": {"variant": "double"}}, "controller.variant"),
        ({"scenario": {"plate": [[0, 0], [1, 2.0]]}}, "scenario.plate[1]"),
        ({"scenario": {"duraton_s": 3}}, "scenario.duraton_s"),
        ({"dut": {"kind": "fpga"}}, "dut.kind"),
        ({"transport": {"log": "pcap"}}, "transport.log"),
        ({"bogus": {}}, "bogus"),
        ({"rig": {"substeps": 0}}, "rig.substeps"),
        ({"rig": {"plate_pivot_x_m": 0.0}}, "rig.plate_pivot_x_m"),
        ({"rig": {"dt_s": 0.0}}, "rig.dt_s"),
        ({"rig": {"plate_blend_s": 5.0}}, "rig.plate_blend_s"),  # longer than the profile's 2 s segment
        ({"dut": {"defect": "broken"}}, "dut.defect"),
        ({"dut": {"kind": "sil", "defect": "zero_torque"}}, "dut.defect"),
        ({"dut": {"defect": "zero_torque"}}, "dut.defect"),  # the firmware in-process: broken only on the library
        ({"dut": {"link": "usb"}}, "dut.link"),
        ({"dut": {"link": "direct", "params": {"WDG_MS": 100}}}, "dut.params"),
        ({"controller": {"mode": "magic"}}, "controller.mode"),
        ({"controller": {"mode": "force_only"}}, "controller.mode"),  # no passive ankle to stand on
        ({"controller": {"mode": "force_only", "kd": 0.0}, "robot": {"passive": {"kind": "spring"}}}, "controller.kp"),
        (
            {
                "controller": {"mode": "force_only", "kp": 0.0, "kd": 0.0},
                "robot": {"passive": {"kind": "spring", "stiffness_nm_per_rad": 1.0}},
            },
            "robot.passive",
        ),  # the whole ankle fails (18)
        ({"robot": {"passive": {"kind": "rubber"}}}, "robot.passive.kind"),
        ({"dut": {"kind": "sil"}, "transport": {"spin_us": 1001}}, "transport.spin_us"),
        ({"dut": {"kind": "sil"}, "transport": {"spin_us": True}}, "transport.spin_us"),
        ({"dut": {"kind": "inproc"}, "transport": {"spin_us": 100}}, "transport.spin_us"),
        ({"dut": {"kind": "sil"}, "transport": {"kind": "socketcan", "spin_us": 100}}, "transport.spin_us"),
        ({"dut": {"kind": "sil"}, "transport": {"device": "/dev/ttyUSB0"}}, "transport.device"),
    ],
)
def test_bad_scenario_names_the_key(data, key):
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict(data)
    assert e.value.key == key


def test_defaults_are_the_paper_experiment():
    sc = scn.from_dict({})
    assert (sc.controller.kp, sc.controller.kd, sc.controller.kf) == (2.5, 1.5, 0.01)
    assert max(a for _, a in sc.scenario.plate) == 0.3
    ph = runner.phases(sc.scenario.plate, sc.scenario.duration_s)
    assert [p["plate_rad"] for p in ph] == [0.3, 0.0]
    assert ph[0]["t_end_s"] - ph[0]["t_start_s"] == pytest.approx(10.0)


def test_theta_expected_is_eq9():
    sc = scn.from_dict({})
    assert runner.theta_expected(scn.resolve(sc), 0.3) == pytest.approx(0.3, abs=1e-6)
    sc = scn.from_dict({"environment": {"fx_n": 0.3 * 0.62 * 9.81}})
    assert runner.theta_expected(scn.resolve(sc), 0.0) == pytest.approx(-0.2915, abs=1e-4)


def cli(*args, **kw):
    return subprocess.run([PY, "-m", "upright", *args], capture_output=True, text=True, cwd=ROOT, **kw)


def test_cli_scenarios_run_report(tmp_path):
    r = cli("scenarios")
    assert r.returncode == 0 and "paper_slope" in r.stdout and "flow_field" in r.stdout
    r = cli(
        "run", "--config", "push_recovery", "--out", str(tmp_path), "--set", "scenario.duration_s=6.0", "--no-progress"
    )
    assert r.returncode == 0, r.stderr
    assert "fig5.png" in r.stdout
    s = json.loads((tmp_path / "summary.json").read_text())
    for k in ("passed", "fell", "ticks", "phases", "frames"):
        assert k in s
    assert set(s["frames"]) == {"sent", "received", "rejected", "lost"}
    (tmp_path / "fig5.png").unlink()
    r = cli("report", str(tmp_path))
    assert r.returncode == 0 and (tmp_path / "fig5.png").exists()
    r = cli("run", "--config", "push_recovery", "--out", str(tmp_path), "--set", "robot.body_mass_kg=-1")
    assert r.returncode == 2 and "robot.body_mass_kg" in r.stderr


def test_a_reply_is_matched_to_its_sample():
    """The real-time loop's latency: a reply pairs with the oldest
    outstanding sample of its 4-bit index. Replies in order, some lost,
    up to 16 outstanding: each latency is the true one. More outstanding
    is reported (index_wrapped), since the index then no longer tells a
    prompt reply from one 16 ticks late."""
    import collections

    from upright.hil.transports import Reply

    def reply(i: int, t: float) -> Reply:
        return Reply(i % 16, 0.0, 0.0, 0.0, 0, 2, t_rx=t)

    st = runner.RunState(scn.resolve(scn.load("push_recovery", {})), Path("."), 0.001, None)  # type: ignore[arg-type]
    # sixteen samples 1 ms apart, all sent before the first reply; each answered 15.5 ms after it, but 4 and 9
    pending: collections.deque = collections.deque((i, i * 1e-3) for i in range(16))
    for i in range(16):
        if i not in (4, 9):
            runner.match_reply(pending, reply(i, i * 1e-3 + 15.5e-3), st)
    assert st.lat == pytest.approx([15.5e-3] * 14) and not pending and st.outstanding_max == 16
    runner.match_reply(collections.deque((i, 0.0) for i in range(17)), reply(0, 0.0), st)
    assert st.outstanding_max == 17  # beyond what the index tells apart: the summary says so


def test_realtime_over_serial(tmp_path):
    """The real-time loop (1 kHz wall clock) on the host over the serial
    link: it records latency, jitter and deadline misses (reported, not
    asserted: this machine is shared) and the robot stands. The firmware's
    watchdog is widened to 1 s here: on a shared machine the harness can be
    descheduled for more than 20 ms (87 ms was seen), and the watchdog doing
    its job then is tested in the fw tier with a fake clock, not here."""
    sc = scn.load(
        "push_recovery",
        {"dut.kind": "sil", "scenario.loop": "realtime", "scenario.duration_s": 8.0, "controller.watchdog_ms": 1000.0},
    )
    s = runner.run(sc, tmp_path, progress=False)
    rt = s["realtime"]
    assert rt["latency_us"]["mean"] is not None and rt["jitter_us"]["p99"] is not None
    assert rt["latency_us"]["mean"] > 0  # each reply is timed against its own sample (a reply cannot precede it)
    assert isinstance(rt["deadline_misses"], int)
    assert not s["fell"] and s["dut_fault"] is None
    print(f"realtime: {rt}")


def _stub(tmp_path, body: str) -> str:
    p = tmp_path / "stub_fw.sh"
    p.write_text("#!/bin/sh\n" + body)
    p.chmod(0o755)
    return str(p)


def test_silent_dut_is_an_error_not_a_hang(tmp_path):
    binary = _stub(tmp_path, 'echo "stub: ready" >&2\nexec sleep 60\n')
    sc = scn.load("push_recovery", {"dut.kind": "sil", "dut.binary": binary, "dut.timeout_s": 1.0})
    t0 = time.monotonic()
    with pytest.raises(DutSilent, match="did not answer"):
        runner.run(sc, tmp_path / "out", progress=False)
    assert time.monotonic() - t0 < 10


def _record(out):
    """The run directory's record: summary, the trace's rows, the bus log's messages (pymavlink)."""
    import csv
    import json

    # pymavlink's own tlog reader, with the project's dialect as generated at build time
    import pymavlink.dialects.v20 as v20
    from pymavlink import mavutil

    from upright.hil import proto

    v20.upright = sys.modules.setdefault("pymavlink.dialects.v20.upright", proto.mavlink_module())
    os.environ["MAVLINK20"] = "1"
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trace.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    msgs = 0
    if (out / "bus.tlog").exists():
        mlog = mavutil.mavlink_connection(str(out / "bus.tlog"), dialect="upright")
        while mlog.recv_match() is not None:
            msgs += 1
    return summary, rows, msgs


def test_dut_that_dies_mid_run_leaves_its_record(tmp_path):
    """SIGKILL the SIL firmware mid-run: the harness notices from the process
    at once, not after its 5 s silence timeout, and the run directory keeps
    a summary with the reason, the trace up to the last tick and a readable
    bus log."""
    fw = ROOT / "build" / "host" / "upright_fw_host"
    binary = _stub(tmp_path, f'exec timeout -s KILL 1.5 {fw} "$@"\n')
    sc = scn.load("paper_slope", {"dut.kind": "sil", "dut.binary": binary, "dut.timeout_s": 5.0})
    out = tmp_path / "out"
    with pytest.raises(DutExited, match="signal 9"):
        runner.run(sc, out, progress=False)
    s, rows, msgs = _record(out)
    # the loop ended with the process, well inside the 5 s timeout: the firmware lives 1.5 s of
    # wall time, however slowly the ticks go, so a loop that waited for the silence would last
    # at least 5 s (the loop alone: the record written after it is not the notice's time)
    assert s["loop_wall_s"] < 4.5, s["loop_wall_s"]
    assert s["outcome"] == "aborted" and s["abort_reason"] == "dut_exited"
    assert s["ticks"] > 100 and len(rows) == s["ticks"]
    assert float(rows[-1]["t_s"]) == pytest.approx(s["last_tick_s"])
    assert msgs > 2 * s["ticks"]  # a sample and a reply per tick, logged and readable


def test_a_cut_link_leaves_its_record(tmp_path, monkeypatch):
    from upright.hil import transports as transport

    real = transport.MavlinkTransport.send_sample
    calls = {"n": 0}

    def cut_after_500(self, *a, **k):
        calls["n"] += 1
        if calls["n"] == 500:
            os.close(self.stream.master)  # the cable is pulled
        return real(self, *a, **k)

    monkeypatch.setattr(transport.MavlinkTransport, "send_sample", cut_after_500)
    sc = scn.load("push_recovery", {"dut.kind": "sil", "dut.timeout_s": 2.0})
    out = tmp_path / "out"
    with pytest.raises(LinkError, match="link is gone"):
        runner.run(sc, out, progress=False)
    s, rows, _ = _record(out)
    assert s["abort_reason"] == "link_error" and "link is gone" in s["abort_detail"]
    assert len(rows) == s["ticks"] > 400


def test_a_harness_that_raises_leaves_its_record(tmp_path, monkeypatch):
    from upright.rig import rig as rig_mod

    real = rig_mod.Rig.step

    def broken(self, tau):
        if self.index == 777:
            raise ZeroDivisionError("a bug in the harness")
        return real(self, tau)

    monkeypatch.setattr(rig_mod.Rig, "step", broken)
    out = tmp_path / "out"
    with pytest.raises(ZeroDivisionError):
        runner.run(scn.load("push_recovery"), out, progress=False)
    s, rows, _ = _record(out)
    assert s["outcome"] == "aborted" and s["abort_reason"] == "harness_error"
    assert "ZeroDivisionError" in s["abort_detail"] and len(rows) == s["ticks"] == 778


def test_summary_is_written_atomically(tmp_path):
    runner.run(scn.load("push_recovery", {"scenario.duration_s": 1.0}), tmp_path, progress=False, figure=False)
    assert not list(tmp_path.glob(".*.tmp"))
    assert (tmp_path / "summary.json").read_text().endswith("}\n")


def _fw_children(p: subprocess.Popen) -> set:
    """The SIL firmware processes the run `p` started (its descendants):
    not every upright_fw_host on the machine, which another tier running
    beside this one may own."""
    import psutil

    try:
        kids = psutil.Process(p.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return set()
    out = set()
    for c in kids:
        try:
            if "upright_fw_host" in " ".join(c.cmdline()):
                out.add(c)
        except psutil.NoSuchProcess:
            pass
    return out


def _alive(procs: set) -> set:
    """Those of procs still running (a process object compares its pid and
    start time, so a reused pid is not mistaken for it)."""
    import psutil

    return {c for c in procs if c.is_running() and c.status() != psutil.STATUS_ZOMBIE}


def _sigint_default() -> None:
    """In the child, before exec: SIGINT back to its default. A test runner
    started in the background without job control (`nohup make test &`)
    hands its children SIGINT ignored, and a Python started so installs no
    KeyboardInterrupt handler: Ctrl-C could then not reach the harness at
    all, which is not what this test asks about."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("after_s", [0.0, 0.3, 1.0])
def test_ctrl_c_stops_cleanly_and_leaves_no_process(tmp_path, after_s):
    """SIGINT while the firmware starts, while it is armed, and mid-run: exit
    130, no process left, and a summary that says interrupted."""
    p = subprocess.Popen(
        [
            PY,
            "-m",
            "upright",
            "run",
            "--config",
            "paper_slope",
            "--out",
            str(tmp_path),
            "--set",
            'dut.kind="sil"',
            "--no-progress",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_sigint_default,
    )
    deadline = time.monotonic() + 20
    started: set = set()
    while not started and time.monotonic() < deadline:
        started = _fw_children(p)
        time.sleep(0.1)
    assert started, "the firmware never started"
    time.sleep(after_s)
    started |= _fw_children(p)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=20)
    assert p.returncode == 130, err
    time.sleep(0.2)
    assert not _alive(started), "a firmware process was left behind"
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["interrupted"] and s["abort_reason"] == "interrupted" and s["outcome"] == "aborted"
    if after_s >= 1.0:
        assert s["ticks"] > 0


def test_bad_config_leaves_a_record_naming_the_key(tmp_path):
    r = cli("run", "--config", "paper_slope", "--out", str(tmp_path), "--set", "robot.body_mass_kg=-1")
    assert r.returncode == 2
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["abort_reason"] == "config" and s["key"] == "robot.body_mass_kg"


def test_a_scenario_without_a_name_is_named_after_its_file(tmp_path):
    p = tmp_path / "my_robot.toml"
    p.write_text("[robot]\nbody_mass_kg = 0.6\n")
    assert scn.load(p).scenario.name == "my_robot"
    p.write_text("[scenario]\nduration_s = 5.0\n")
    assert scn.load(p).scenario.name == "my_robot"


def _through_the_codec(out) -> list[str]:
    """What is missing for a run to have gone through the MAVLink codec: every
    tick's sample and torque in the bus log, parsed by pymavlink, and the
    torque the rig applied equal to the logged one (float32 on the wire)."""
    import numpy as np
    import pymavlink.dialects.v20 as v20
    from pymavlink import mavutil

    from upright.hil import proto

    v20.upright = sys.modules.setdefault("pymavlink.dialects.v20.upright", proto.mavlink_module())
    os.environ["MAVLINK20"] = "1"
    summary, rows, _ = _record(out)
    problems = []
    ticks = summary["ticks"]
    if summary["frames"]["received"] < ticks or summary["frames"]["sent"] < ticks:
        problems.append(f"frames {summary['frames']} for {ticks} ticks")
    if not (out / "bus.tlog").exists():
        return problems + ["no bus.tlog"]
    mlog = mavutil.mavlink_connection(str(out / "bus.tlog"), dialect="upright")
    samples, taus = 0, []
    while (m := mlog.recv_match(type=["UPR_SENSOR_SAMPLE", "UPR_TORQUE"])) is not None:
        if m.get_type() == "UPR_SENSOR_SAMPLE":
            samples += 1
        else:
            taus.append(m.tau_nm)
    if samples < ticks or len(taus) < ticks:
        problems.append(f"{samples} samples and {len(taus)} torques logged for {ticks} ticks")
    else:
        # a node also answers the arming's samples and the teardown's ticks: the loop's
        # torques are one run of `ticks` consecutive replies among them
        applied = np.array([float(r["tau_nm"]) for r in rows])
        logged = np.array(taus, dtype=np.float32).astype(float)
        worst = min(
            float(np.max(np.abs(applied - logged[k : k + ticks]) / np.maximum(np.abs(logged[k : k + ticks]), 1e-3)))
            for k in range(len(logged) - ticks + 1)
        )
        if worst > 1e-5:  # trace.csv keeps 6 significant digits
            problems.append(f"the applied torque is not the logged one (relative {worst:.2g})")
    return problems


def test_inproc_default_placement_goes_through_the_codec(tmp_path):
    """The default placement (in-process) is the firmware itself, reached as
    any node is: every sample packed as UPR_SENSOR_SAMPLE into the node's own
    MAVLink link, and every torque parsed from its UPR_TORQUE, logged to a
    bus.tlog that pymavlink reads. The bare library (dut.link = "direct")
    sends no frame, and the same check must fail on it (negative control);
    the two end within an encoder count of each other (the firmware scales
    the counts itself, the binding takes SI floats)."""
    import numpy as np

    sc = scn.load("push_recovery", {"scenario.duration_s": 2.0})
    assert sc.dut.kind == "inproc" and sc.dut.link == "mavlink"  # the defaults
    a, b = {}, {}
    runner.run(sc, tmp_path / "codec", progress=False, figure=False, arrays=a)
    assert _through_the_codec(tmp_path / "codec") == []
    runner.run(
        scn.load("push_recovery", {"scenario.duration_s": 2.0, "dut.link": "direct"}),
        tmp_path / "direct",
        progress=False,
        figure=False,
        arrays=b,
    )
    assert _through_the_codec(tmp_path / "direct") != []
    assert np.max(np.abs(a["theta_rad"] - b["theta_rad"])) <= 2 * math.pi / 102400


def test_inproc_link_is_checked_by_the_scenario(tmp_path):
    with pytest.raises(scn.ScenarioError, match="dut.link"):
        scn.load("push_recovery", {"dut.link": "uart"})
    with pytest.raises(scn.ScenarioError, match="dut.link"):
        scn.load("push_recovery", {"dut.kind": "sil", "dut.link": "direct"})


def test_trace_writer_writes_what_the_csv_writer_would(tmp_path):
    """TraceWriter formats a row with one % per row type: the bytes must be
    the csv writer's for the same rows (floats as %.6g, anything else as
    its int, CR LF, no quoting), whatever the values."""
    import csv
    import io
    import random

    import numpy as np

    rng = random.Random(3)
    rows = []
    for k in range(3000):
        v = [rng.uniform(-1e7, 1e7) * 10 ** rng.randint(-12, 3) for _ in range(9)]
        v[3] = float("nan") if k % 50 == 0 else v[3]
        v[4] = float("inf") if k % 77 == 0 else v[4]
        v[5] = -0.0 if k % 91 == 0 else v[5]
        flags = rng.randint(0, 2**20) if k % 13 else 0
        rows.append((*v, flags, rng.randint(-1, 4), rng.random() < 0.5, True, np.float64(v[0])))
    w = runner.TraceWriter(tmp_path / "t.csv", 100)
    for r in rows:
        w.add(*r)
    w.close()
    ref = io.StringIO(newline="")
    cw = csv.writer(ref)
    cw.writerow(runner.Trace.cols)
    for r in rows:
        cw.writerow([f"{v:.6g}" if isinstance(v, float) else int(v) for v in r])
    assert (tmp_path / "t.csv").read_bytes().decode() == ref.getvalue()


def test_resolve_makes_one_plan_with_none_for_not_given():
    """scenario.resolve: every part's definition once, in SI units, None
    where the scenario gives nothing (no binary, no defect, no bus log, no
    signing key), the placement and the delay settled."""
    plan = scn.resolve(scn.load("paper_slope"))
    assert plan.dut.placement == "firmware-inproc" and plan.link.kind == "serial" and plan.link.sim_clock
    assert plan.dut.binary is None and plan.dut.image is None and plan.dut.defect is None
    assert plan.link.mav_key is None and plan.link.log == "auto"
    assert plan.rig.delay_ticks == 0 and plan.rig.dt_s == 0.001
    assert plan.controller.definition == scn.load("paper_slope").controller_def()
    assert plan.controller.kp == 2.5 and plan.controller.env_magnitude == 1.0
    assert plan.run.plate[0] == (0.0, 0.0) and plan.faults == ()
    other = scn.resolve(
        scn.load(
            "paper_slope",
            {
                "dut.link": "direct",
                "dut.defect": "flip_kf",
                "transport.log": "none",
                "transport.mav_key": "ab" * 32,
                "rig.sensor_delay_s": 0.003,
                "controller.model.body_mass_kg": 0.7,
            },
        )
    )
    assert other.dut.placement == "library" and other.link.kind == "none" and other.dut.defect == "flip_kf"
    assert other.link.log is None and other.link.mav_key == bytes([0xAB]) * 32 and other.rig.delay_ticks == 3
    assert other.controller.model["body_mass_kg"] == 0.7 and other.rig.robot.body_mass_kg == 0.62
