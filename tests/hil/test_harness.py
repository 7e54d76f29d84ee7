"""The harness itself: scenario errors, the CLI, real time, silent DUTs, Ctrl-C."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hil import runner
from hil import scenario as scn
from hil.runner import DutSilent

ROOT = Path(__file__).resolve().parents[2]
PY = sys.executable


@pytest.mark.parametrize("data,key", [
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
    ({"controller": {"mode": "magic"}}, "controller.mode"),
    ({"controller": {"mode": "force_only"}}, "controller.mode"),  # no passive ankle to stand on
    ({"controller": {"mode": "force_only", "kd": 0.0}, "robot": {"passive": {"kind": "spring"}}}, "controller.kp"),
    ({"controller": {"mode": "force_only", "kp": 0.0, "kd": 0.0}, "robot": {"passive": {"kind": "spring",
      "stiffness_nm_per_rad": 1.0}}}, "robot.passive"),  # the whole ankle fails (18)
    ({"robot": {"passive": {"kind": "rubber"}}}, "robot.passive.kind"),
])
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
    assert runner.theta_expected(sc, 0.3) == pytest.approx(0.3, abs=1e-6)
    sc = scn.from_dict({"environment": {"fx_n": 0.3 * 0.62 * 9.81}})
    assert runner.theta_expected(sc, 0.0) == pytest.approx(-0.2915, abs=1e-4)


def cli(*args, **kw):
    return subprocess.run([PY, "-m", "hil", *args], capture_output=True, text=True, cwd=ROOT, **kw)


def test_cli_scenarios_run_report(tmp_path):
    r = cli("scenarios")
    assert r.returncode == 0 and "paper_slope" in r.stdout and "flow_field" in r.stdout
    r = cli("run", "--config", "push_recovery", "--out", str(tmp_path), "--set", "scenario.duration_s=6.0", "--no-progress")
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


def test_realtime_over_serial(tmp_path):
    """The real-time loop (1 kHz wall clock) on the host over the serial
    link: it records latency, jitter and deadline misses (reported, not
    asserted: this machine is shared) and the robot stands. The firmware's
    watchdog is widened to 1 s here: on a shared machine the harness can be
    descheduled for more than 20 ms (87 ms was seen), and the watchdog doing
    its job then is tested in the fw tier with a fake clock, not here."""
    sc = scn.load("push_recovery", {"dut.kind": "sil", "scenario.loop": "realtime", "scenario.duration_s": 8.0,
                                    "controller.watchdog_ms": 1000.0})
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


def test_dut_that_dies_mid_run_is_an_error(tmp_path):
    fw = ROOT / "build" / "host" / "upright_fw_host"
    binary = _stub(tmp_path, f'exec timeout -s KILL 1.5 {fw} "$@"\n')
    sc = scn.load("paper_slope", {"dut.kind": "sil", "dut.binary": binary, "dut.timeout_s": 1.0})
    with pytest.raises(DutSilent, match="stopped answering"):
        runner.run(sc, tmp_path / "out", progress=False)


def _fw_processes() -> set:
    out = subprocess.run(["pgrep", "-f", "upright_fw_host"], capture_output=True, text=True).stdout
    return set(out.split())


def test_ctrl_c_stops_cleanly_and_leaves_no_process(tmp_path):
    before = _fw_processes()
    p = subprocess.Popen([PY, "-m", "hil", "run", "--config", "paper_slope", "--out", str(tmp_path),
                          "--set", 'dut.kind="sil"', "--no-progress"], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 20
    while not (_fw_processes() - before) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _fw_processes() - before, "the firmware never started"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=20)
    assert p.returncode == 130, err
    time.sleep(0.2)
    assert not (_fw_processes() - before), "a firmware process was left behind"
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["interrupted"] and s["ticks"] > 0
