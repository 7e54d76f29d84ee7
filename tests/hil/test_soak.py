"""The soak's quick version (make soak runs the long one): 30 simulated
seconds of the SIL firmware under a seeded random fault schedule."""

import json

import pytest

from upright.hil import soak

from .conftest import selected


def test_schedule_is_seeded_and_valid():
    from upright.hil import scenario as scn

    a, b = soak.schedule(120, 4), soak.schedule(120, 4)
    assert a == b and a != soak.schedule(120, 5)
    assert len(a) >= 15
    scn.from_dict(soak.scenario_dict(120, 4))  # every fault and expectation loads


@pytest.mark.skipif("sil-serial" not in selected(), reason="UPRIGHT_HIL does not select sil-serial")
def test_quick_soak(tmp_path):
    v = soak.soak(30.0, 3, tmp_path)
    assert v["passed"], v
    assert v["faults"] >= 4 and v["unexplained_resets"] == 0
    assert json.loads((tmp_path / "soak.json").read_text())["passed"]
    assert (tmp_path / "trace.csv").exists() and (tmp_path / "bus.tlog").exists()
