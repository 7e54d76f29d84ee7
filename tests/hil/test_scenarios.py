"""Every shipped scenario, each with its pass criterion, over each selected DUT/link."""

import math

import numpy as np
import pytest

from upright.hil import record, runner
from upright.hil import scenario as scn
from upright.hil.transports import LinkError

from .conftest import overrides

SCENARIOS = [p.stem for p in scn.shipped()]


def test_the_shipped_set_covers_the_paper():
    for name in ("paper_slope", "flow_field", "asym_foot_comp", "asym_foot_nocomp", "force_only", "violates_18"):
        assert name in SCENARIOS


# Over CAN the flags and the state come with STATUS, by the node's own clock, and the
# parts with every 10th reply, counted since the node booted (an external node has
# served earlier sessions): the columns a lockstep CAN run decides alone are these
CAN_IDENTICAL = tuple(c for c in runner.Trace.cols if c not in ("flags", "state", "tau_theta_nm", "tau_force_nm"))


@pytest.mark.parametrize("name", SCENARIOS)
def test_scenario(name, link, tmp_path):
    sc = scn.load(name, overrides(link))
    ref: dict = {}
    s = runner.run(sc, tmp_path, progress=False, arrays=ref)
    assert s["as_expected"], s
    if link in CAN_LINKS:
        # the firmware in-process over CAN in memory runs the same node: the same trace
        got: dict = {}
        o = {"dut.kind": "inproc", "dut.link": "can", "controller.variant": sc.controller.variant}
        runner.run(scn.load(name, o), tmp_path / "inproc", progress=False, figure=False, mcap=False, arrays=got)
        bad = [c for c in CAN_IDENTICAL if not np.array_equal(ref[c], got[c], equal_nan=True)]
        assert len(got["t_s"]) == len(ref["t_s"]) and bad == [], bad
    f = s["frames"]  # in-process too: the default placement's frames cross an in-memory MAVLink link
    assert f["sent"] > 0 and f["received"] >= s["ticks"]  # a reply per sample, plus status
    assert f["rejected"] == 0 and f["lost"] == 0
    for p in s["phases"]:
        if sc.scenario.expect == "stand":
            assert abs(p["theta_final_rad"] - p["theta_expected_rad"]) <= sc.scenario.tolerance_rad
    if name == "paper_slope":
        slope = [p for p in s["phases"] if p["plate_rad"] == 0.3][0]
        assert slope["theta_expected_rad"] == pytest.approx(0.3, abs=1e-6)
    if name == "asym_foot_nocomp":
        # the bias eq. (4)-(6) predict: tau = -(l_T+l_H)/2 ((m_H - m_T) g + r M g) = -0.170 N m,
        # theta = asin(0.170 / (M L g)) = 0.102 rad; friction and sensor errors move it a little
        th = s["phases"][0]["theta_final_rad"]
        assert 0.08 < th < 0.12
    if name in ("force_only", "violates_18"):
        # fell, and when the paper's model says (as_expected checks it within 25 %)
        assert s["fell"] and s["fall_expected_at_s"] is not None
        assert abs(s["fell_at_s"] - s["fall_expected_at_s"]) <= 0.25 * s["fall_expected_at_s"]
    assert (tmp_path / "fig5.png").stat().st_size > 10000
    assert (tmp_path / "trace.csv").exists()
    # run.mcap, read back with its CRCs: a tick a trace message, every frame of the link in it
    rb = record.read_back(tmp_path / "run.mcap")
    assert len(rb.messages[record.TRACE_TOPIC]) == s["ticks"]
    if link in CAN_LINKS:
        frames = rb.messages[record.CAN_TOPIC]
        assert len(frames) >= s["ticks"] and not [m for _, m in frames if m["rejected"]]  # each decodes by the DBC
    else:
        assert len(rb.messages[record.MAV_TOPIC]) == f["sent"] + f["received"]
    if link.startswith("sil") or link in ("pil", "inproc"):
        logs = list(tmp_path.glob("bus.*"))
        assert logs and logs[0].stat().st_size > 0


@pytest.mark.parametrize(
    "name,why",
    [
        ("violates_18", r"\(18\)"),
        ("force_only", r"\(18\)"),
        # Theorem 1 accepts these; the sampled loop with samples 3 ticks late does not
        ("refused/delay_unstable", r"discrete: radius 1\.00[0-9]+ slow \+[0-9.]+/s delay 3"),
    ],
)
def test_firmware_refuses_unsafe_gains(name, why, link, tmp_path):
    """With its gain check on (the default), the firmware refuses gains that
    fail Theorem 1 or the discrete check before the run starts, and says
    which condition, or how fast the sampled loop's slow mode grows and at
    what delay. The in-process placement applies the same checks."""
    sc = scn.load(name, {**overrides(link), "controller.gain_check": True})
    with pytest.raises(LinkError, match=why):
        runner.run(sc, tmp_path, progress=False)


def test_delay_unstable_falls_with_the_check_off(link, tmp_path):
    """What the refusal above prevents, on the rig: with the check off, the
    loop's oscillation grows until the foot lifts, and the body falls within
    half a second. Negative controls: the same gains with samples 2 ms late
    (which the check accepts) stand, and a dead controller takes three times
    as long to fall, so the fall is the loop's, not the absence of one.
    (In-process, direct: the rig is the subject.)"""
    if link != "inproc":
        pytest.skip("the rig's side of the refusal: once, in-process")
    base = {"dut.kind": "inproc", "dut.link": "direct", "controller.gain_check": False}
    s = runner.run(scn.load("refused/delay_unstable", base), tmp_path / "late", progress=False, figure=False)
    assert s["fell"] and s["fell_at_s"] < 0.5, s
    # the run's record says what the model of the loop that runs predicts: Theorem 1 holds, the sampled loop grows
    st = s["stability"]
    assert st["theorem1_stable"] and st["delay_ticks"] == 5 and st["discrete_stable"] is False, st
    assert st["slow_mode_per_s"] > 0
    from upright import lib as upright_lib

    assert upright_lib.discrete_check(8.0, 12.0, 0.01, 0.001, 30.0, 0.002, 2).ok  # 2 ticks late: accepted
    sc = scn.load("refused/delay_unstable", {**base, "rig.sensor_delay_s": 0.002})
    s2 = runner.run(sc, tmp_path / "2ms", progress=False, figure=False)
    assert not s2["fell"] and abs(s2["phases"][0]["theta_final_rad"]) < 0.01, s2
    assert s2["stability"]["discrete_stable"] is True and s2["stability"]["delay_ticks"] == 2, s2["stability"]
    dead = runner.run(
        scn.load("refused/delay_unstable", {**base, "dut.defect": "zero_torque"}),
        tmp_path / "dead",
        progress=False,
        figure=False,
    )
    assert dead["fell_at_s"] > 3 * s["fell_at_s"], (dead["fell_at_s"], s["fell_at_s"])


def test_results_agree_across_links(link, tmp_path):
    """Whole traces, not one final angle, against the SIL firmware over a pty
    (lockstep, fixed point). The same firmware build on another link (the
    Cortex-M4 image over its UART, or a socket pair) must give a bit-identical trace: same
    integer code, same bytes in, lockstep. Over CAN the torque travels at
    1e-4 N m resolution, and in-process the sample is scaled by the binding
    rather than by the firmware (SI float, then rounded to the Q formats):
    those traces may differ, by at most one encoder count of theta anywhere
    (6.1e-5 rad at 102400 counts/rev), which the rig's stick-slip friction
    decides."""
    import numpy as np

    from .conftest import overrides as ov

    ref_o = {**ov("sil-serial"), "scenario.duration_s": 12.0}
    got_o = {**ov(link), "scenario.duration_s": 12.0}
    ref, got = {}, {}
    runner.run(scn.load("push_recovery", ref_o), tmp_path / "ref", progress=False, figure=False, arrays=ref)
    runner.run(scn.load("push_recovery", got_o), tmp_path / "got", progress=False, figure=False, arrays=got)
    assert len(ref["t_s"]) == len(got["t_s"]) == 12000
    if link in ("sil-serial", "sil-socket", "pil", "pil-stm32", "pil-microbit"):
        for col in ("theta_rad", "tau_nm", "tau_theta_nm", "tau_force_nm", "f_toe_n", "f_heel_n", "flags"):
            assert np.array_equal(ref[col], got[col]), (col, float(np.abs(ref[col] - got[col]).max()))
    else:
        count = 2 * math.pi / 102400
        worst = float(np.abs(ref["theta_rad"] - got["theta_rad"]).max())
        assert worst <= count, worst


@pytest.mark.parametrize(
    "name", ["violates_18", "paper_slope", "flow_field", "asym_foot_comp", "asym_foot_nocomp", "push_recovery"]
)
def test_a_dead_controller_fails_the_shipped_criteria(name, tmp_path):
    """Negative control: tau = 0 must not pass a shipped scenario (violates_18
    included: it falls, but at once, not after the predicted growing
    oscillation). force_only, eq. (11), is the exception the paper makes:
    (11) is no better than no control. (In-process only: the broken
    controller is built there; it runs once per tier.)"""
    sc = scn.load(name, {"dut.kind": "inproc", "dut.link": "direct", "dut.defect": "zero_torque"})
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    assert not s["as_expected"], s


CAN_LINKS = ("sil-socketcan", "ext-socketcand")
# the vcan guest's sim-clock node runs the timed CAN fault scenarios (test_faults.py)
EXCLUDE_LINKS = ("ext-socketcand-sim",)


def test_bus_load_measured_from_the_log(link, tmp_path):
    """The bus load of the 1 kHz loop, counted from the run's own CAN log
    (python-can's LogReader, every frame's exact bits with its stuffing;
    upright/hil/busload.py), not only bounded from the DBC: every tick's frames must
    be in the log, and the measured load below the DBC's worst-case bound.
    The figure goes to build/vcan/bus_load.json (the vcan tier prints it)."""
    import json
    from pathlib import Path

    from upright.hil import busload, proto

    if link not in CAN_LINKS:
        pytest.skip(f"a CAN bus log: {', '.join(CAN_LINKS)}, not {link}")
    sc = scn.load("push_recovery", {**overrides(link), "scenario.duration_s": 2.0, "transport.log": "asc"})
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    assert s["outcome"] == "completed", s.get("abort_reason")
    db = proto.dbc()
    sensor = db.get_message_by_name("SENSOR").frame_id
    # the loop's steady load: the periodic frames; the parameter push and the
    # commands of the setup are on demand (and the arming sends a few samples)
    on_demand = tuple(m.frame_id for m in db.messages if not m.cycle_time or proto.test_only(m))
    m = busload.measure(tmp_path / "bus.asc", tick_id=sensor, skip_ids=on_demand)
    assert s["ticks"] == 2000 and s["ticks"] <= m.ticks <= s["ticks"] + 20, (m.ticks, s["ticks"])
    per_tick = {db.get_message_by_frame_id(i).name: round(n / m.ticks, 3) for i, n in m.by_id.items()}
    assert per_tick["SENSOR"] == 1.0 and per_tick["TORQUE"] == pytest.approx(1.0, abs=0.01), per_tick
    assert per_tick["SENSOR_CELLS_A"] == pytest.approx(0.05, abs=0.002), per_tick
    assert per_tick["TORQUE_PARTS"] == pytest.approx(0.1, abs=0.005), per_tick
    bound = proto.bus_load(1_000_000)["load"]
    # STATUS and HEARTBEAT go by the node's own clock: in lockstep slower than real time they come
    # more often per tick than the 1 kHz loop sends them, so they count per second of the log's
    # (the node's) clock, everything else per tick (busload.BusLoad.loop_load)
    clock = tuple(db.get_message_by_name(n).frame_id for n in ("STATUS", "HEARTBEAT"))
    loop = m.loop_load(1_000_000, clock)
    assert loop <= bound + 1e-9, (loop, bound, m.load(1_000_000))
    # the frame set's goal, measured: at most 30 % of 1 Mbit/s, worst-case stuffing too
    assert m.loop_load(1_000_000, clock, worst=True) <= 0.30, m.loop_load(1_000_000, clock, worst=True)
    rec = {
        "link": link,
        "ticks": m.ticks,
        "frames_per_tick": per_tick,
        "bits_per_tick": m.per_tick(),
        "load_1mbit": loop,
        "load_500kbit": m.loop_load(500_000, clock),
        "load_1mbit_per_lockstep_tick": m.load(1_000_000),
        "worst_case_bound_1mbit": bound,
    }
    out = Path(__file__).resolve().parents[2] / "build" / "vcan"
    out.mkdir(parents=True, exist_ok=True)
    (out / "bus_load.json").write_text(json.dumps(rec, indent=1) + "\n")


def test_a_pil_setup_that_fails_leaves_no_emulator(link, tmp_path, monkeypatch):
    """Any failure while the board is set up (here a harness bug raised
    during the parameter push) closes the link and stops QEMU: no
    emulator keeps running behind a run that died."""
    import psutil

    from upright.hil.dut import pil as pil_mod

    if not link.startswith("pil"):
        pytest.skip(f"a QEMU board: pil placements, not {link}")

    def broken(*args, **kwargs):
        raise RuntimeError("injected: the harness failed during the push")

    monkeypatch.setattr(pil_mod, "push_params", broken)
    sc = scn.load("push_recovery", {**overrides(link), "scenario.duration_s": 1.0})
    with pytest.raises(RuntimeError, match="injected"):
        runner.run(sc, tmp_path, progress=False, figure=False)
    left = [p for p in psutil.Process().children(recursive=True) if "qemu" in p.name()]
    assert not left, left
    assert (tmp_path / "summary.json").exists()


def test_a_pd_only_run_is_judged_against_theta_0(link, tmp_path):
    """The expectation comes from the model of the controller that runs: with
    the PD law alone (K_f = 0) the body rests at theta_0 of (15), not at
    theta_f, and the run is judged there. On a 0.1 rad slope with K_p 8,
    theta_0 = -0.026 rad; theta_f would be 0.1 rad, beyond the tolerance, so
    judging against theta_f (the negative control: the same run's angle
    against it) fails."""
    if link != "inproc":
        pytest.skip("the runner's judgement: once, in-process")
    o = {
        "dut.kind": "inproc",
        "dut.link": "direct",
        "controller.kf": 0.0,
        "controller.kp": 8.0,
        "controller.gain_check": False,  # K_f = 0 is outside Theorem 1
        "scenario.plate": [[0.0, 0.0], [2.0, 0.0], [6.0, 0.1], [20.0, 0.1]],
        "scenario.duration_s": 20.0,
    }
    sc = scn.load("paper_slope", o)
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    (ph,) = s["phases"]
    k = 0.62 * 0.275 * 9.81
    assert ph["theta_expected_rad"] == pytest.approx(-k * 0.1 / (8.0 - k), rel=0.02)  # (15), linearised
    assert s["as_expected"] and abs(ph["theta_final_rad"] - ph["theta_expected_rad"]) < 0.005, s
    theta_f = runner.theta_expected(scn.resolve(scn.load("paper_slope", {**o, "controller.kf": 0.01})), 0.1)
    assert abs(ph["theta_final_rad"] - theta_f) > sc.scenario.tolerance_rad
