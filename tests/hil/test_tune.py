"""`upright tune`: gains for the loop that runs, with the margins of
Theorem 1, checked apart from the tuner (the library's checks, the Box2D
rig)."""

import pytest

from upright import lib as upright_lib
from upright.hil import cli, tune
from upright.hil import scenario as scn


@pytest.fixture(scope="module")
def paper_tuned():
    """One tune of the paper's experiment (a few seconds of the reference
    model), shared by the tests that judge it."""
    sc = scn.load("paper_slope")
    best, own = tune.tune(sc, margin=0.25)
    return sc, best, own


def test_tuned_gains_keep_their_margins_and_beat_the_papers(paper_tuned):
    _, best, own = paper_tuned
    m = upright_lib.gain_check(best.kp, best.kd, best.kf)  # the library's check, not the tuner's
    assert m.ok
    assert best.kp >= 1.25 * 0.62 * 0.275 * 9.81  # (18) with its margin
    assert min(best.margins.values()) >= 0.25
    assert best.sigma < 5 * own.sigma  # at least five times faster than the paper's gains
    assert best.max_tau_nm <= 0.8 * 0.06 * 1.11 * 9.81 and best.min_load_n >= 0.4


def test_tuned_for_the_loop_that_runs(paper_tuned):
    """The tuner ranks by the discrete loop's slowest mode and keeps only
    gains a node accepts: the library's discrete check (not the tuner's call
    of it) holds at every delay to MAX_AGE 5 with the rig's 2 ms motor, and
    the rate the tuner reports is the check's."""
    _, best, _ = paper_tuned
    m, at = upright_lib.discrete_check_delays(best.kp, best.kd, best.kf, 0.001, 30.0, 0.002, 5)
    assert m.ok and at == 5 and best.discrete_ok
    assert best.sigma == pytest.approx(m.slow_mode_per_s, abs=1e-4)
    assert best.sigma != pytest.approx(best.sigma_continuous, abs=1e-3)  # the two models differ here


def test_verified_on_the_rig(paper_tuned, tmp_path):
    sc, best, own = paper_tuned
    v_best = tune.verify(sc, best, tmp_path / "t")
    v_own = tune.verify(sc, own, tmp_path / "o")
    assert v_best["passed"] and not v_best["fell"]
    # the slope adapts: within 10 mrad of theta_f sooner than with the paper's gains
    for a, b in zip(v_best["phases"], v_own["phases"], strict=True):
        assert a["within_10mrad_after_s"] < b["within_10mrad_after_s"]


def test_verify_keeps_the_scenarios_overrides(paper_tuned, tmp_path):
    """verify() runs the scenario it is given, overrides and all, not its
    file again: a run made 4 s long is verified over 4 s, and a plate held
    level in it stays level (negative control: the verify() that reloaded
    the file ran all 42 s of the paper's slope and fails this)."""
    sc, best, _ = paper_tuned
    short = scn.load(sc.source, {"scenario.duration_s": 4.0, "scenario.plate": [[0.0, 0.0]]})
    v = tune.verify(short, best, tmp_path / "v")
    rows = (tmp_path / "v" / "trace.csv").read_text().splitlines()
    assert len(rows) - 1 == 4000
    assert [p["plate_rad"] for p in v["phases"]] == [0.0]


def test_impossible_limits_are_an_error():
    sc = scn.load("paper_slope", {"controller.torque_limit_nm": 0.05, "scenario.duration_s": 6.0})  # below any step
    with pytest.raises(ValueError, match="no gains"):
        tune.tune(sc)


def test_cli_writes_a_scenario_that_runs(tmp_path, capsys):
    out = tmp_path / "tuned.toml"
    assert cli.main(["tune", "--config", "asym_foot_comp", "--no-verify", "--write", str(out)]) == 0
    sc = scn.load(out)
    assert sc.robot.toe_m == 0.08 and sc.controller.kp > 2.5
    assert "speed-up" in capsys.readouterr().out
    assert cli.main(["tune", "--config", "paper_slope", "--margin", "-1"]) == 2


MY_ROBOT = """\
# A robot of one's own: a heavier, taller body than the paper's, with the paper's gains,
# which violate (18) for it (K_p 2.5 < M L g = 2.65): it falls on the rig.
[scenario]
name = "my_robot"
description = "A heavier body than the paper's, with the paper's gains"
duration_s = 20.0

[robot]
body_mass_kg = 0.9
body_com_m = 0.30
body_inertia_kgm2 = 0.09
"""


def test_a_newcomers_robot_tune_write_then_run(tmp_path, capsys, monkeypatch):
    """The README's path for a robot of one's own: a scenario file with its
    masses and lengths, `upright tune --write`, then `upright run` of the
    written file. The given gains fall on the rig, so every branch of the
    report is taken: an unstable pole, a phase never reached, an angle never
    within 10 mrad. The tuned gains must stand and reach theta_f: a tuner that
    ignores the integrator's clamp (K_p theta_f > torque limit on the slope)
    chose gains that stood 79 mrad short of it on this robot."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "my_robot.toml").write_text(MY_ROBOT)
    assert cli.main(["tune", "--config", "my_robot.toml", "--write", "tuned.toml"]) == 0
    out = capsys.readouterr().out
    assert "given gains are unstable as the loop runs" in out and "unstable by Theorem 1: the slowest pole grows" in out
    assert "unstable as it runs: the slowest mode grows" in out  # the discrete loop's verdict, reported too
    assert "discrete loop (period, filter, motor): slowest mode -" in out  # the tuned gains' mode decays
    assert "rig       tuned: passed" in out and "rig       given: FAILED, fell" in out
    assert "error - rad, within 10 mrad never" in out
    assert "written   tuned.toml" in out
    sc = scn.load(tmp_path / "tuned.toml")
    assert sc.robot.body_mass_kg == 0.9 and sc.controller.kp > 2.65  # (18) for this robot
    assert cli.main(["run", "--config", "tuned.toml", "--out", "run", "--no-progress"]) == 0
    import json

    s = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert s["as_expected"] and not s["fell"]
    slope = [p for p in s["phases"] if p["plate_rad"] == 0.3][0]
    assert abs(slope["theta_final_rad"] - 0.3) <= sc.scenario.tolerance_rad
