"""Who may change the node: MAVLink 2 signing. With a key, the node refuses
unsigned and badly signed PARAM_SET and COMMAND frames (and counts them),
while unsigned sensor samples still flow; the harness signs when given the
key, and a run then goes as it would unsigned."""

import pytest

from upright.hil import proto, runner
from upright.hil import scenario as scn
from upright.hil.dut.sil import SilDut
from upright.hil.transports import LinkError

from .conftest import selected

KEY = "4f" * 32
needs_sil = pytest.mark.skipif("sil-serial" not in selected(), reason="UPRIGHT_HIL does not select sil-serial")


def health_after_ticks(link, dut, n=110):
    for _ in range(n):
        link.send_tick()
        runner.recv_tick(dut, 5.0)
    return link.health


@needs_sil
def test_a_signed_run_goes_as_an_unsigned_one(tmp_path):
    o = {"dut.kind": "sil", "scenario.duration_s": 3.0, "scenario.plate": [[0.0, 0.0]], "scenario.theta0_rad": 0.02}
    a, b = {}, {}
    runner.run(scn.load("paper_slope", o), tmp_path / "plain", progress=False, figure=False, arrays=a)
    s = runner.run(
        scn.load("paper_slope", {**o, "transport.mav_key": KEY}),
        tmp_path / "signed",
        progress=False,
        figure=False,
        arrays=b,
    )
    assert s["as_expected"] and s["dut_health"]["rej_signature"] == 0
    assert (a["tau_nm"] == b["tau_nm"]).all()


@needs_sil
def test_an_unkeyed_ground_station_is_refused(tmp_path):
    from upright.rig.rig import Rig

    sc = scn.load("paper_slope", {"dut.kind": "sil", "transport.mav_key": KEY})
    rig = Rig(sc.rig_config())
    with SilDut(scn.resolve(sc), rig, tmp_path) as dut:
        link = dut.link
        s = rig.sample()
        key = link.mav.signing.secret_key
        # an unkeyed sender: its PARAM_SET and its ARM are refused and counted
        link.mav.signing.secret_key, link.mav.signing.sign_outgoing = None, False
        with pytest.raises(LinkError, match="no PARAM_VALUE"):
            link.set_param("KP", 3.0, timeout_s=1.0)
        for k in range(30):  # unsigned samples still flow
            link.send_sample(k, s.encoder_count, s.loadcell_counts)
            link.send_tick()
            r = runner.recv_tick(dut, 5.0)
        assert r.sample_idx == 29
        link.command(proto.CMD_ARM)
        h = health_after_ticks(link, dut)
        assert h["rej_signature"] >= 2 and h["state"] == proto.STATE_IDLE
        # with the key: accepted
        link.mav.signing.secret_key, link.mav.signing.sign_outgoing = key, True
        ok, got, _ = link.set_param("KP", 3.0, timeout_s=2.0)
        assert ok and got == 3.0
        # a badly signed frame: refused too
        link.mav.signing.secret_key = b"\x00" * 32
        with pytest.raises(LinkError, match="no PARAM_VALUE"):
            link.set_param("KP", 4.0, timeout_s=1.0)
        link.mav.signing.secret_key = key
        assert health_after_ticks(link, dut)["rej_signature"] >= 3


def test_a_bad_key_names_the_key():
    with pytest.raises(scn.ScenarioError) as e:
        scn.load("paper_slope", {"transport.mav_key": "abc"})
    assert e.value.key == "transport.mav_key"
