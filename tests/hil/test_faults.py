"""Faults in the loop: every shipped fault scenario (upright/hil/scenarios/faults/)
against the SIL firmware over its serial link and against the Cortex-M4
image in QEMU (the PIL tier), in lockstep on the simulator's clock, each
with the response it states; the CAN frame scenario against the firmware
on vcan (the vcan tier); negative controls (the same scenario on a node
whose check is switched off by a parameter must fail); and the loader's
errors for bad [[faults]] tables."""

import dataclasses
import json
import tomllib
from pathlib import Path

import pytest

from upright.hil import runner
from upright.hil import scenario as scn

from .conftest import overrides, selected

FAULT_DIR = scn.SCENARIO_DIR / "faults"
FAULT_SCENARIOS = sorted(p.stem for p in FAULT_DIR.glob("*.toml"))

# A node with the check that answers the fault switched off (or made blind) by a
# parameter must fail the scenario: otherwise the scenario does not test the check.
NEGATIVE = {
    "stream_stop": {"WDG_MS": 60000},  # no watchdog: never FAULT
    "bad_values": {"WDG_MS": 60000},  # the rail's samples rejected, but nothing trips
    "stuck_loadcell": {"STUCK_N": 0},  # no stuck-value check
    "unloaded_foot": {"CONTACT_TICKS": 100000},  # no contact-loss latch
    "drop_burst": {"WDG_MS": 4},  # a watchdog shorter than the bursts: FAULT where none is allowed
    "corrupt_frames": {"WDG_MS": 1},  # the same, for the gaps the rejected frames leave
    "out_of_order": {"WDG_MS": 1},
    # that a node boots IDLE and never resumes on its own is the firmware's rule, and no
    # parameter switches it off: firmware test test_never_hearing_a_sample_stays_idle
    "dut_reset": None,
    # bus-off is the firmware's rule too, and no parameter switches it off: firmware test
    # test_bus_off_faults_and_never_resumes_on_its_own and its mutant
    "can_bus_off": None,
    # the anti-windup is the library's, and no parameter switches it off: the in-process
    # controller without it must fail (test_saturation_release_fails_without_anti_windup)
    "saturation_release": None,
    # over CAN no parameter switches the E2E and length checks off (their mutants are
    # killed by the firmware tests), and the node's own clock makes a short watchdog
    # fail at the ARM, not at the gaps; so the control shows that the counts are the
    # damage's: the same schedule with every damaged frame sent intact (twice) must fail
    "can_frames": "intact",
    "can_stuck_cell": {"STUCK_N": 0},  # no stuck-value check: the sums alone never show it
    "can_timed": {"WDG_MS": 60000},  # no watchdog: never FAULT
}
CAN_LINKS = ("sil-socketcan", "ext-socketcand", "ext-socketcand-sim")
# a node on its own clock (the vcan guest's vcan0) cannot keep a timed FAULT's
# expectation; the guest's sim-clock node runs only the scenarios that need it
OWN_CLOCK = ("ext-socketcand",)
SIM_ONLY = ("ext-socketcand-sim",)


def needs_sim_clock(name: str) -> bool:
    """A CAN scenario with a frame fault that expects a FAULT: timed in ticks."""
    with open(FAULT_DIR / f"{name}.toml", "rb") as f:
        d = tomllib.load(f)
    return any(
        f.get("kind") in ("drop", "duplicate", "reorder", "delay", "corrupt")
        and f.get("expect", {}).get("fault", "none") != "none"
        for f in d.get("faults", [])
    )


def can_skip(name: str, link: str) -> str:
    """Why a CAN scenario does not run on this CAN link ("": it does)."""
    if link in OWN_CLOCK and needs_sim_clock(name):
        return f"{name} times a FAULT: it needs a node on the simulated clock, not {link}'s own"
    if link in SIM_ONLY and not needs_sim_clock(name):
        return f"the sim-clock node runs the timed CAN scenarios; {name} runs on the other CAN links"
    return ""


def on_can(name: str) -> bool:
    """A scenario written for a CAN transport (the rest are the serial link's)."""
    with open(FAULT_DIR / f"{name}.toml", "rb") as f:
        return tomllib.load(f).get("transport", {}).get("kind", "serial") != "serial"


needs_sil = pytest.mark.skipif("sil-serial" not in selected(), reason="UPRIGHT_HIL does not select sil-serial")
PLACEMENTS = {
    "inproc": {"dut.kind": "inproc"},  # the firmware's app in-process (the sim port), over MAVLink in memory
    "sil-serial": {"dut.kind": "sil"},
    "sil-socket": {"dut.kind": "sil", "transport.device": "socket", "transport.spin_us": 200},
    "pil": {"dut.kind": "pil", "dut.timeout_s": 20.0},
    "pil-microbit": {"dut.kind": "pil", "dut.board": "microbit", "dut.timeout_s": 20.0},
}


def test_every_fault_scenario_has_a_negative_control():
    assert set(FAULT_SCENARIOS) == set(NEGATIVE)


# the firmware in-process over CAN in memory: the scenarios written for CAN, on the simulated clock
INPROC_CAN = {"dut.kind": "inproc", "dut.link": "can"}


@pytest.mark.parametrize("name", FAULT_SCENARIOS)
def test_fault_scenario(name, link, tmp_path):
    if link == "inproc" and on_can(name):
        sc = scn.load(FAULT_DIR / f"{name}.toml", INPROC_CAN)
        s = runner.run(sc, tmp_path, progress=False, figure=False)
        bad = [(r["kind"], c) for r in s["faults"] for c in r["checks"] if not c["passed"]]
        assert s["as_expected"] and not bad, (bad, s["phases"], s["outcome"])
        assert s["outcome"] == "completed" and s["ticks"] == round(sc.scenario.duration_s / sc.rig.dt_s)
        assert (tmp_path / "bus.asc").stat().st_size > 0
        return
    if on_can(name) != (link in CAN_LINKS):
        pytest.skip(f"{name} is written for {'CAN' if on_can(name) else 'the serial link'}, not {link}")
    if link in CAN_LINKS and can_skip(name, link):
        pytest.skip(can_skip(name, link))
    if link in CAN_LINKS:
        sc = scn.load(FAULT_DIR / f"{name}.toml", overrides(link))
        s = runner.run(sc, tmp_path, progress=False, figure=False)
        bad = [(r["kind"], c) for r in s["faults"] for c in r["checks"] if not c["passed"]]
        assert s["as_expected"] and not bad, (bad, s["phases"], s["outcome"])
        assert s["outcome"] == "completed" and s["ticks"] == round(sc.scenario.duration_s / sc.rig.dt_s)
        # the figures for docs/reliability.md, as the vcan tier prints them
        steps = [c["measured"] for r in s["faults"] for c in r["checks"] if c["check"].startswith("torque step")]
        counts = {k: v for k, v in s["dut_status"].get("rejects", {}).items()}
        out = Path(__file__).resolve().parents[2] / "build" / "vcan"
        out.mkdir(parents=True, exist_ok=True)
        checks = sorted({f"{c['check']}: {c['measured']}" for r in s["faults"] for c in r["checks"]})
        rec = {"link": link, "rejects": counts, "worst_torque_step": max(steps, default=""), "checks": checks}
        (out / f"{name}.json").write_text(json.dumps(rec) + "\n")
        return
    if link not in PLACEMENTS:
        pytest.skip(f"frame and node faults run over serial (SIL, PIL), not {link}")
    if link in ("pil", "pil-microbit") and name in ("dut_reset", "can_bus_off"):
        pytest.skip("a reset restarts the node, and bus states come through the host and sim ports' test hooks")
    sc = scn.load(FAULT_DIR / f"{name}.toml", PLACEMENTS[link])
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    bad = [(r["kind"], c) for r in s["faults"] for c in r["checks"] if not c["passed"]]
    assert s["as_expected"] and not bad, (bad, s["phases"], s["outcome"])
    assert s["outcome"] == "completed" and s["ticks"] == round(sc.scenario.duration_s / sc.rig.dt_s)
    assert (tmp_path / "bus.tlog").stat().st_size > 0


@pytest.mark.parametrize("name", FAULT_SCENARIOS)
def test_fault_scenario_fails_on_a_node_without_the_check(name, link, tmp_path):
    if NEGATIVE[name] is None:
        pytest.skip("no parameter switches this check off (see NEGATIVE)")
    inproc = link == "inproc"  # the firmware in-process, over CAN for the CAN scenarios
    if not inproc and (on_can(name) != (link in CAN_LINKS) or link not in ("sil-serial",) + CAN_LINKS):
        pytest.skip(f"the negative control of {name} runs on {'CAN' if on_can(name) else 'sil-serial'} and inproc")
    if link in CAN_LINKS and can_skip(name, link):
        pytest.skip(can_skip(name, link))
    o = overrides(link) if link in CAN_LINKS else {}
    if inproc:
        o = INPROC_CAN if on_can(name) else PLACEMENTS["inproc"]
    if NEGATIVE[name] == "intact":
        sc = scn.load(FAULT_DIR / f"{name}.toml", o)
        sc.faults = [dataclasses.replace(f, kind="duplicate") if f.kind == "corrupt" else f for f in sc.faults]
    else:
        sc = scn.load(FAULT_DIR / f"{name}.toml", {**o, "dut.params": NEGATIVE[name]})
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    assert not s["as_expected"], s["faults"]


@pytest.mark.parametrize(
    "fault, key",
    [
        ({"kind": "melt", "at_s": 1.0}, "faults[0].kind"),
        ({"kind": "stuck", "target": "lc9", "at_s": 1.0}, "faults[0].target"),
        ({"kind": "drop", "at_s": 99.0}, "faults[0].at_s"),
        ({"kind": "drop", "at_s": 1.0, "duration_s": -1.0}, "faults[0].duration_s"),
        ({"kind": "drop", "at_s": 1.0, "rate": 1.5}, "faults[0].rate"),
        ({"kind": "drop", "at_s": 1.0, "rate": float("nan")}, "faults[0].rate"),
        ({"kind": "corrupt", "mode": "fire", "at_s": 1.0}, "faults[0].mode"),
        ({"kind": "gain", "target": "lc1", "value": 0.0, "at_s": 1.0}, "faults[0].value"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"fault": "bored"}}, "faults[0].expect.fault"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"clear_at_s": 0.5}}, "faults[0].expect.clear_at_s"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"recover": True, "fault": "watchdog"}}, "faults[0].expect.recover"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"counts": {"rej_crc": -1}}}, "faults[0].expect.counts"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"within_ms": -1.0}}, "faults[0].expect.within_ms"),
        ({"kind": "drop", "at_s": 1.0, "expect": {"fault": "none", "recover_s": -1}}, "faults[0].expect.recover_s"),
        ({"kind": "drop", "at_s": 1.0, "typo": 1}, "faults[0].typo"),
    ],
)
def test_bad_fault_tables_name_the_key(fault, key):
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict({"dut": {"kind": "sil"}, "faults": [fault]})
    assert e.value.key == key, str(e.value)


def test_can_frame_faults_time_a_fault_only_on_the_simulated_clock():
    """A CAN node on its own clock (an external node not started in sim-clock
    mode) may not be given a frame fault that states a FAULT: its timing in
    ticks would be the host's speed. A SIL node keeps the harness's clock
    over CAN (SIM_TICK) when the scenario has faults, and an external one
    when transport.sim_clock says it was started so."""
    watchdog = [{"kind": "drop", "at_s": 1.0, "expect": {"fault": "watchdog"}}]
    own = {"dut": {"kind": "external"}, "transport": {"kind": "socketcand", "channel": "vcan0"}}
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict({**own, "faults": watchdog})
    assert e.value.key == "faults[0].expect.fault" and "own clock" in str(e.value)
    sc = scn.from_dict({**own, "faults": [{"kind": "drop", "at_s": 1.0, "expect": {"fault": "none"}}]})
    assert sc.faults[0].kind == "drop" and not sc.keeps_sim_clock()
    sim = {"dut": {"kind": "external"}, "transport": {"kind": "socketcand", "channel": "vcan1", "sim_clock": True}}
    assert scn.from_dict({**sim, "faults": watchdog}).keeps_sim_clock()
    sil = scn.from_dict({"dut": {"kind": "sil"}, "transport": {"kind": "socketcan"}, "faults": watchdog})
    assert sil.keeps_sim_clock()
    assert not scn.from_dict({"dut": {"kind": "sil"}, "transport": {"kind": "socketcan"}}).keeps_sim_clock()
    with pytest.raises(scn.ScenarioError) as e:  # real time: no simulated clock
        scn.from_dict({**sim, "scenario": {"loop": "realtime"}, "faults": watchdog})
    assert e.value.key == "faults[0].expect.fault"


def test_fault_placement_and_order_are_checked():
    with pytest.raises(scn.ScenarioError) as e:  # frames need a link: the bare library has none
        scn.from_dict({"dut": {"link": "direct"}, "faults": [{"kind": "drop", "at_s": 1.0}]})
    assert e.value.key == "faults[0].kind"
    with pytest.raises(scn.ScenarioError) as e:  # the wire carries integer counts
        scn.from_dict({"dut": {"kind": "sil"}, "faults": [{"kind": "nan", "at_s": 1.0}]})
    assert e.value.key == "faults[0].kind"
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict(
            {"dut": {"kind": "sil"}, "faults": [{"kind": "drop", "at_s": 2.0}, {"kind": "drop", "at_s": 1.0}]}
        )
    assert e.value.key == "faults"
    with pytest.raises(scn.ScenarioError) as e:  # FAULT states are the firmware's
        scn.from_dict(
            {
                "dut": {"link": "direct"},
                "faults": [{"kind": "stuck", "target": "lc1", "at_s": 1.0, "expect": {"fault": "stale"}}],
            }
        )
    assert e.value.key == "faults[0].expect"
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict({"dut": {"kind": "sil", "params": {"NOPE": 1}}})
    assert e.value.key == "dut.params.NOPE"
    with pytest.raises(scn.ScenarioError) as e:
        scn.from_dict({"dut": {"kind": "sil", "params": {"WDG_MS": 0}}})
    assert e.value.key == "dut.params.WDG_MS"


def test_inproc_sensor_fault_runs_and_is_replayable(tmp_path):
    """A sensor fault in-process (the library alone): a loadcell offset drift,
    which the force integral of (17) absorbs into a small posture bias; the
    run is deterministic, so two runs give the same trace."""
    data = {
        "dut": {"link": "direct"},
        "scenario": {"duration_s": 3.0, "plate": [[0.0, 0.0]], "seed": 3},
        "faults": [
            {
                "kind": "offset",
                "target": "lc2",
                "value": 0.2,
                "at_s": 1.0,
                "duration_s": 1.0,
                "expect": {"fault": "none", "max_dtau_nm": 0.05},
            }
        ],
    }
    a, b = {}, {}
    s1 = runner.run(scn.from_dict(data), tmp_path / "a", progress=False, figure=False, arrays=a)
    runner.run(scn.from_dict(data), tmp_path / "b", progress=False, figure=False, arrays=b)
    assert s1["faults"][0]["passed"], s1["faults"]
    assert (a["tau_nm"] == b["tau_nm"]).all()
    assert Path(tmp_path / "a" / "trace.csv").exists()


@needs_sil
def test_silent_boot_stays_idle_with_zero_torque(tmp_path):
    """Check 2: a node that never hears a sample stays IDLE with exactly zero
    torque, through 2 s of ticks and repeated ARMs."""
    from upright.hil import proto
    from upright.hil.dut.sil import SilDut
    from upright.rig.rig import Rig

    sc = scn.from_dict({"dut": {"kind": "sil"}, "transport": {"kind": "serial"}, "scenario": {"duration_s": 2.0}})
    rig = Rig(sc.rig_config())
    with SilDut(scn.resolve(sc), rig, tmp_path) as dut:
        link = dut.link
        assert link.sim_clock
        states, taus = set(), set()
        for k in range(2000):
            if k % 100 == 0:
                link.command(proto.CMD_ARM)
            link.send_tick()
            r = runner.recv_tick(dut, 5.0)
            assert r is not None, k
            states.add(r.state)
            taus.add(r.tau_nm)
        assert states == {proto.STATE_IDLE} and taus == {0.0}
        assert any("ARM refused" in t for t in link.texts)


@pytest.mark.skipif("pil" not in selected(), reason="UPRIGHT_HIL does not select pil")
def test_pil_hardware_watchdog_zeroes_torque_when_the_loop_blocks(tmp_path):
    """Check 13 on the Cortex-M4 image: the loop is blocked (the test image's
    hang command); the CMSDK watchdog, fed only by the live loop, takes the
    NMI, zeroes the torque and says how long after the last feed (by the
    node's own clock: at most 15 ms), then resets the chip, which comes back
    IDLE."""
    import re
    import time

    from upright.hil import proto
    from upright.hil.dut.pil import PilDut
    from upright.rig.rig import Rig

    sc = scn.from_dict(
        {
            "dut": {"kind": "pil", "timeout_s": 20.0},
            "transport": {"kind": "serial"},
            "scenario": {"duration_s": 2.0},
            "faults": [{"kind": "stall", "at_s": 1.0, "expect": {"fault": "none"}}],
        }
    )
    rig = Rig(sc.rig_config())
    with PilDut(scn.resolve(sc), rig, tmp_path) as dut:  # a fault scenario: the sim-clock test image
        link = dut.link
        runner.arm(dut, rig, 20.0)
        hb0 = len(link.texts)
        link.command(0xF0)  # UPR_TEST_CMD_HANG
        deadline = time.monotonic() + 10.0
        text = None
        while time.monotonic() < deadline and text is None:
            link.drain(0.05)
            text = next((t for t in link.texts[hb0:] if t.startswith("HW WATCHDOG")), None)
        assert text is not None, link.texts[-5:]
        us = int(re.search(r"(\d+)$", text).group(1))
        print(f"hardware watchdog: {text}")
        assert 0 < us <= 15000, text
        # the chip resets and comes back: IDLE, announcing itself
        link.health = {}
        deadline = time.monotonic() + 10.0
        state = None
        while time.monotonic() < deadline and state is None:
            link.send_tick()
            r = link.recv_reply(0.2)
            state = r.state if r is not None else None
        assert state == proto.STATE_IDLE


@pytest.mark.skipif("pil-stm32" not in selected(), reason="UPRIGHT_HIL does not select pil-stm32")
def test_stm32_production_image_faults_on_a_missing_clock_instead_of_hanging(tmp_path):
    """The STM32F4 production image on QEMU's netduinoplus2, whose RCC is not
    modelled: the crystal never reports ready. The bounded wait makes that a
    permanent port fault (zero torque, CLEAR refused, the reason said), and
    the node still answers on its USART instead of hanging in the wait."""
    import shutil
    import subprocess
    import time

    from upright.hil import proto
    from upright.hil.dut.process import ROOT, free_port, terminate
    from upright.hil.transports import MavlinkTransport, TcpStream

    image = ROOT / "build" / "stm32f4" / "upright_fw_stm32f4.elf"
    port = free_port()
    qemu = subprocess.Popen(
        [
            shutil.which("qemu-system-arm"),
            "-M",
            "netduinoplus2",
            "-nographic",
            "-monitor",
            "none",
            "-kernel",
            str(image),
            "-serial",
            "null",
            "-serial",
            f"tcp:127.0.0.1:{port},server=on,wait=on,nodelay=on",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    try:
        link = MavlinkTransport(TcpStream("127.0.0.1", port))
        hb = None
        deadline = time.monotonic() + 15.0
        while hb is None and time.monotonic() < deadline:
            data = link.stream.read(0.2)
            for m in (link.mav.parse_buffer(data) or []) if data else []:
                if m.get_type() == "HEARTBEAT":
                    hb = m
        assert hb is not None, "no HEARTBEAT: the image hung"
        assert hb.custom_mode == proto.STATE_FAULT
        link.command(proto.CMD_CLEAR_FAULT)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not any("CLEAR refused" in t for t in link.texts):
            link.drain(0.1)
        assert any("CLEAR refused: port: HSE crystal never ready" in t for t in link.texts), link.texts
        link.close()
    finally:
        terminate(qemu)


@needs_sil
@pytest.mark.parametrize("delay_ms", [0, 2, 5, 6, 10])
def test_delay_sweep_against_the_samples_age(delay_ms, tmp_path):
    """Check 14's delay sweep: samples reach the SIL node delay_ms late, each
    stamped with its age (the sensor's latency, UPR_SENSOR_SAMPLE.age_us). Up
    to the stated delay, MAX_AGE = 5 periods, the node takes them and the body
    stands through push_recovery's push; beyond it every sample is stale by its
    age, rejected and counted (rej_age), never fed to the watchdog, which
    faults 20 ms after the last fresh one. Negative control: at 10 ms on a node
    whose MAX_AGE is 100 periods, nothing is rejected and nothing faults."""
    o = {"dut.kind": "sil", "scenario.duration_s": 8.0, "rig.sensor_delay_s": delay_ms / 1000.0}
    s = runner.run(scn.load("push_recovery", o), tmp_path / "run", progress=False, figure=False)
    rej_age = s["dut_health"].get("rej_age")
    if delay_ms <= 5:
        assert s["as_expected"] and s["outcome"] == "completed", (s["outcome"], s["phases"])
        assert rej_age == 0
        return
    assert s["outcome"] == "dut_fault" and s["dut_fault"] == "watchdog", s["outcome"]
    assert s["fault_causes"] == ["watchdog"]
    # the first delay_ms ticks fill the delay line with younger samples: the last fresh one is 5 ms old
    assert s["dut_fault_at_s"] == pytest.approx(0.005 + 0.020, abs=0.0015), s["dut_fault_at_s"]
    assert rej_age is not None and rej_age >= 15
    if delay_ms == 10:
        # GAIN_CHECK 0: the discrete check covers delays to 16 periods and refuses a MAX_AGE beyond
        o["dut.params"] = {"MAX_AGE": 100, "GAIN_CHECK": 0}
        s = runner.run(scn.load("push_recovery", o), tmp_path / "control", progress=False, figure=False)
        assert s["outcome"] != "dut_fault" and s["dut_health"].get("rej_age") == 0, s["outcome"]


def test_saturation_release_fails_without_anti_windup(tmp_path):
    """Check 10's negative control: the same scenario in-process passes with the
    library's controller and fails with one whose integrator has no clamp
    (dut.defect = "windup"): K_f tau_f runs far past TAU_LIMIT while the body
    is held, and once released the body falls."""
    path = FAULT_DIR / "saturation_release.toml"
    lib = {"dut.kind": "inproc", "dut.link": "direct"}  # the broken controllers are built on the bare library
    good = runner.run(scn.load(path, lib), tmp_path / "good", progress=False, figure=False)
    assert good["as_expected"], [c for r in good["faults"] for c in r["checks"] if not c["passed"]]
    bad = runner.run(scn.load(path, {**lib, "dut.defect": "windup"}), tmp_path / "bad", progress=False, figure=False)
    failed = {c["check"] for r in bad["faults"] for c in r["checks"] if not c["passed"]}
    assert not bad["as_expected"] and "integrator within its clamp" in failed, failed
    assert bad["fell"]
