"""The firmware in-process (the sim port, upright/hil/dut/fwsim.py): the same
node as the SIL host port, so the same trace, bit for bit, on every shipped
scenario and both variants; its own end of the API (bad arguments, a node
per call, output held between calls)."""

import numpy as np
import pytest

from upright.hil import proto, runner
from upright.hil import scenario as scn
from upright.hil.dut import fwsim
from upright.hil.dut.process import ROOT
from upright.hil.transports import LinkError

SCENARIOS = [p.stem for p in scn.shipped()]
SIL = {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "socket"}
COLUMNS = runner.Trace.cols  # every column the loop writes (none is the wall clock)

needs_sil = pytest.mark.skipif(
    not (ROOT / "build" / "host" / "upright_fw_host").exists(), reason="build the SIL firmware with make fw-host"
)


def _differs(ref: dict, got: dict) -> list[str]:
    cols = [c for c in COLUMNS if c in ref]
    assert len(cols) == len(COLUMNS), sorted(ref)
    return [c for c in cols if len(ref[c]) != len(got[c]) or not np.array_equal(ref[c], got[c], equal_nan=True)]


@needs_sil
@pytest.mark.parametrize("variant", ["fixed", "float"])
@pytest.mark.parametrize("name", SCENARIOS)
def test_inproc_firmware_is_bit_identical_to_sil(name, variant, tmp_path):
    """Every shipped scenario, each variant: the in-process firmware over its
    in-memory MAVLink link gives the SIL node's trace (over a socket pair),
    every column, every tick."""
    ref, got = {}, {}
    o = {"controller.variant": variant}
    s_ref = runner.run(scn.load(name, {**o, **SIL}), tmp_path / "sil", progress=False, figure=False, arrays=ref)
    s = runner.run(
        scn.load(name, {**o, "dut.kind": "inproc"}), tmp_path / "inproc", progress=False, figure=False, arrays=got
    )
    assert s["placement"] == "firmware-inproc" and s["transport"] == "mavlink-inproc"
    assert s["as_expected"] == s_ref["as_expected"] and s["outcome"] == s_ref["outcome"]
    assert len(got["t_s"]) == len(ref["t_s"]) > 0
    assert _differs(ref, got) == []
    assert s["frames"]["rejected"] == 0 and s["frames"]["received"] >= s["ticks"]


@needs_sil
def test_a_node_told_otherwise_is_not_identical(tmp_path):
    """Negative control of the identity: the same in-process node with its
    rate filter at 29 Hz instead of 30 (one parameter) gives another trace
    (push_recovery is at rest until its push at 5 s)."""
    ref, got = {}, {}
    o = {"scenario.duration_s": 6.0}
    runner.run(scn.load("push_recovery", {**o, **SIL}), tmp_path / "sil", progress=False, figure=False, arrays=ref)
    runner.run(
        scn.load("push_recovery", {**o, "dut.kind": "inproc", "dut.params": {"RATE_FC": 29.0}}),
        tmp_path / "inproc",
        progress=False,
        figure=False,
        arrays=got,
    )
    assert "tau_nm" in _differs(ref, got)


@pytest.mark.parametrize("over", ["mavlink", "can"])
def test_the_tick_in_c_follows_a_restarted_node(over, tmp_path):
    """The one-pass tick in C (MavTick, CanTick) goes to the node in force:
    after a reset fault's restart the new node answers (IDLE, its samples
    counted from 0), and a closed DUT's link lets go of it (no tick reaches
    a freed node)."""
    from upright.hil.runner.exchange import arm
    from upright.hil.scenario import resolve
    from upright.rig.rig import Rig

    plan = resolve(scn.load("push_recovery", {"dut.kind": "inproc", "dut.link": over}))
    rig = Rig(plan.rig.config, theta0_rad=plan.run.theta0_rad)
    with fwsim.FirmwareInprocDut(plan, rig, tmp_path) as dut:
        link = dut.link
        assert link.fast is not None and link.one_pass()
        idx = arm(dut, rig, 1.0)
        s = rig.sample()
        for k in range(5):
            r = link.tick(idx + k, s.encoder_count, s.loadcell_counts, 0)
            assert r is not None and link.status.get("state", r.state) == proto.STATE_ACTIVE
        dut.restart()
        samples = int(dut.node.info().split(", ")[1].split()[0])
        r = link.tick(idx + 5, s.encoder_count, s.loadcell_counts, 0)
        assert r is not None and dut.node.info().startswith("state IDLE"), dut.node.info()
        assert int(dut.node.info().split(", ")[1].split()[0]) == samples + 1 == 1, dut.node.info()
    assert link.fast is None  # closed with its DUT: nothing holds the freed node


def test_over_can_in_memory_the_frames_are_the_dbcs(tmp_path):
    """The firmware in-process over CAN: the harness's CanTransport through
    the DBC's codec and E2E, every frame logged (bus.asc), none rejected, a
    TORQUE a sample; and the rig stands as over MAVLink."""
    s = runner.run(
        scn.load("push_recovery", {"dut.kind": "inproc", "dut.link": "can", "scenario.duration_s": 3.0}),
        tmp_path,
        progress=False,
        figure=False,
    )
    assert s["as_expected"] and s["transport"] == "can-inproc"
    f = s["frames"]
    assert f["rejected"] == 0 and f["lost"] == 0 and f["received"] >= s["ticks"]
    assert (tmp_path / "bus.asc").stat().st_size > 100 * s["ticks"]


def test_the_sim_port_refuses_bad_arguments_and_holds_its_output():
    lib = fwsim.load("fixed")
    assert not lib.upr_sim_create(0, fwsim.LINK_MAV, 1, 1, 0)  # period 0
    assert not lib.upr_sim_create(1000, 7, 1, 1, 0)  # no such link
    assert not lib.upr_sim_create(1000, fwsim.LINK_MAV, 1, 0, 0)  # sysid 0
    with (
        fwsim.SimNode("fixed", 1000, fwsim.LINK_MAV, True, {}) as a,
        fwsim.SimNode("fixed", 1000, fwsim.LINK_MAV, True, {}) as b,
    ):
        # a node boots and says so (HEARTBEAT, STATUSTEXT); what one node writes is its own
        first = a.serial(b"")
        assert first and first[0] == 0xFD
        assert b.serial(b"") == first
        assert a.serial(b"") == b""  # nothing new within the same microsecond of simulated time
        # a sample with a bad CRC is rejected and counted, never answered; the same sample whole is
        mod = proto.mavlink_module()
        mav = mod.MAVLink(None, srcSystem=255, srcComponent=0)
        good = mod.MAVLink_upr_sensor_sample_message(0, 0, [32768] * 4, 0).pack(mav)
        assert a.serial(good[:-1] + bytes([good[-1] ^ 1])) == b""
        assert "mav 0/0/1/0" in a.info(), a.info()
        assert "samples" in a.info() and a.info().startswith("state IDLE, 0 samples")
    with pytest.raises(LinkError, match="KP"):
        fwsim.SimNode("fixed", 1000, fwsim.LINK_MAV, True, {"KP": -1.0})
