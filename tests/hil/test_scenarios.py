"""Every shipped scenario, each with its pass criterion, over each selected DUT/link."""
import math

import pytest

from hil import runner
from hil import scenario as scn
from hil.transport import LinkError

from .conftest import overrides

SCENARIOS = [p.stem for p in scn.shipped()]


def test_the_shipped_set_covers_the_paper():
    for name in ("paper_slope", "flow_field", "asym_foot_comp", "asym_foot_nocomp", "force_only", "violates_18"):
        assert name in SCENARIOS


@pytest.mark.parametrize("name", SCENARIOS)
def test_scenario(name, link, tmp_path):
    sc = scn.load(name, overrides(link))
    s = runner.run(sc, tmp_path, progress=False)
    assert s["as_expected"], s
    if link != "inproc":
        f = s["frames"]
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
        assert s["fell"]
    assert (tmp_path / "fig5.png").stat().st_size > 10000
    assert (tmp_path / "trace.csv").exists()
    if link.startswith("sil") or link == "pil":
        logs = list(tmp_path.glob("bus.*"))
        assert logs and logs[0].stat().st_size > 0


@pytest.mark.parametrize("name", ["violates_18", "force_only"])
def test_firmware_refuses_unsafe_gains(name, link, tmp_path):
    """With its gain check on (the default), the firmware refuses gains that
    fail Theorem 1 before the run starts, and says which condition."""
    sc = scn.load(name, {**overrides(link), "controller.gain_check": True})
    if link == "inproc":
        # the bare library runs any gains; its gain check is what the firmware calls
        import upright_lib

        c = sc.controller
        m = upright_lib.gain_check(c.kp, c.kd, c.kf)
        assert not m.ok and m.m18 < 0
        return
    with pytest.raises(LinkError, match=r"\(18\)"):
        runner.run(sc, tmp_path, progress=False)


def test_results_agree_across_links(link, tmp_path):
    """The same scenario gives the same posture in-process and over a link
    (lockstep: only the link differs)."""
    ref = runner.run(scn.load("push_recovery", overrides("inproc")), tmp_path / "ref", progress=False)
    got = runner.run(scn.load("push_recovery", overrides(link)), tmp_path / "got", progress=False)
    a, b = ref["phases"][0]["theta_final_rad"], got["phases"][0]["theta_final_rad"]
    assert math.isclose(a, b, abs_tol=2e-3), (a, b)
