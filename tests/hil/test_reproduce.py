"""`upright reproduce --quick`: every claim passes with the controller as
built, and each broken controller fails every claim that lists it
(negative controls: a criterion is only worth something if a broken
controller fails it)."""

import json

import pytest

from upright.hil import claims as C
from upright.hil import reproduce


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    return out, reproduce.run_claims(out, quick=True, progress=False)


def test_every_claim_passes(quick):
    out, s = quick
    ok, bad = reproduce.verdict(s)
    failed = [
        (c["id"], k["name"], k["expected"], k["measured"]) for c in s["claims"] for k in c["checks"] if not k["passed"]
    ]
    assert ok, (bad, failed)
    assert {c["id"] for c in s["claims"]} == {c.id for c in C.CLAIMS}
    report = (out / "report.md").read_text()
    for c in s["claims"]:
        assert c["figure"] and (out / c["figure"]).stat().st_size > 10000
        assert f"![claim {c['id']}]({c['figure']})" in report
    assert json.loads((out / "results.json").read_text())["claims"]


@pytest.mark.parametrize("defect", C.DEFECTS)
def test_broken_controllers_fail_their_claims(defect, tmp_path):
    must = [c for c in C.CLAIMS if defect in c.must_fail]
    assert must, f"no claim would catch {defect}"
    s = reproduce.run_claims(tmp_path, quick=True, defect=defect, only=[c.id for c in must], progress=False)
    passed = [c["id"] for c in s["claims"] if c["passed"]]
    assert not passed, f"{defect} passed claims {passed}: their criteria cannot tell it from the real controller"
    ok, bad = reproduce.verdict(s)
    assert ok, bad


def test_every_claim_has_a_negative_control():
    """Each claim says which broken controllers must fail it; a claim that
    lists none would be a claim without a negative control."""
    for c in C.CLAIMS:
        assert c.must_fail, c.id
        assert set(c.must_fail) <= set(C.DEFECTS)


def test_the_claims_run_on_the_firmware(tmp_path):
    """`upright reproduce --firmware`: the same claims on the firmware
    in-process (each simulation through the node's MAVLink link, its state
    machine and checks), here two of them quick; a broken controller is the
    bare library's, so --defect excludes it."""
    s = reproduce.run_claims(tmp_path, quick=True, only=["1", "3"], progress=False, firmware=True)
    assert s["placement"] == "firmware-inproc" and len(s["claims"]) == 2
    assert all(c["passed"] for c in s["claims"]), [(c["id"], c["checks"]) for c in s["claims"] if not c["passed"]]
    runs = [json.loads(p.read_text()) for p in (tmp_path / "runs").rglob("summary.json")]
    assert runs and all(r["placement"] == "firmware-inproc" and r["frames"]["received"] >= r["ticks"] for r in runs)
    with pytest.raises(ValueError, match="bare library"):
        reproduce.run_claims(
            tmp_path / "x", quick=True, only=["1"], progress=False, firmware=True, defect="zero_torque"
        )


def test_a_node_fault_is_judged_not_holding():
    """Claim 11 on the firmware: a loop gone wild has its samples rejected by
    the node's guard until its watchdog trips, and the run ends at once. Such
    a run is judged unstable, "fault (watchdog)", not handed to the mode fit
    with no samples after the release (which raised, and stopped `upright
    reproduce --firmware`). Negative control: the same motion without the
    fault, run on for 4 s and decaying, is judged on its modes, stable."""
    import numpy as np

    from upright.hil.claims.base import RunOut
    from upright.hil.claims.modes import outcome

    pole = complex(-1.0, 5.0)
    t = np.arange(4000) * 0.001
    theta = 0.05 * np.exp(pole.real * t) * np.cos(pole.imag * t)
    arrays = {"t_s": t, "theta_rad": theta, "tau_nm": -0.5 * theta}
    base = {"fell": False, "fell_at_s": None}
    short = {k: v[:65] for k, v in arrays.items()}
    faulted = RunOut("k", None, {**base, "dut_fault": "watchdog"}, short)  # type: ignore[arg-type]
    assert outcome(faulted, 0.0, pole) == (False, None, None, "fault (watchdog)")
    held = RunOut("k", None, {**base, "dut_fault": None}, arrays)  # type: ignore[arg-type]
    assert outcome(held, 0.0, pole)[0] is True
