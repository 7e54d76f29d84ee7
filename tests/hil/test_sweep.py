"""upright sweep: seeded, replayable, the same on every executor, and its
criterion fails a broken controller."""

import json

import pytest

from upright.hil import cli, sweep

SHORT = {"scenario.duration_s": 3.0, "scenario.plate": [[0.0, 0.0]], "scenario.theta0_rad": 0.02}
VARY = [
    sweep.parse_vary("robot.body_mass_kg=+-10%"),
    sweep.parse_vary("robot.loadcell.gain_error=+-0.02"),
    sweep.parse_vary("robot.loadcell.noise_n=0.005:0.02"),
]


def rows(out):
    import csv

    with open(out / "runs.csv") as f:
        return list(csv.DictReader(f))


def test_plan_is_seeded_and_replayable():
    a = sweep.plan("paper_slope", VARY, 6, 11, SHORT)
    b = sweep.plan("paper_slope", VARY, 6, 11, SHORT)
    assert a == b and len({p["seed"] for p in a}) == 6
    assert sweep.plan("paper_slope", VARY, 6, 12, SHORT) != a
    m = [p["set"]["robot.body_mass_kg"] for p in a]
    assert all(0.62 * 0.9 <= x <= 0.62 * 1.1 for x in m)
    assert a[0]["set"]["scenario.duration_s"] == 3.0


def test_process_pool_matches_serial_and_replay(tmp_path):
    s1 = sweep.sweep("paper_slope", VARY, 4, 5, tmp_path / "serial", jobs=1, progress=False, fixed=SHORT)
    s2 = sweep.sweep("paper_slope", VARY, 4, 5, tmp_path / "pool", jobs=2, progress=False, fixed=SHORT)
    r1, r2 = rows(tmp_path / "serial"), rows(tmp_path / "pool")
    key = lambda r: {k: v for k, v in r.items() if k != "wall_s"}  # noqa: E731
    assert sorted(map(json.dumps, map(key, r1))) == sorted(map(json.dumps, map(key, r2)))
    assert s1["pass_rate"] == s2["pass_rate"] == 1.0
    # the replay command of a run gives that run's result
    p = sweep.plan("paper_slope", VARY, 4, 5, SHORT)[2]
    cmd = sweep.replay_command("paper_slope", p, str(tmp_path / "replay"))
    import shlex

    argv = shlex.split(cmd)[1:]
    assert cli.main(argv + ["--no-progress"]) == 0
    got = json.loads((tmp_path / "replay" / "summary.json").read_text())
    want = [r for r in r1 if int(r["run"]) == 2][0]
    err = max(abs(ph["theta_final_rad"] - ph["theta_expected_rad"]) for ph in got["phases"])
    assert err == pytest.approx(float(want["worst_theta_err_rad"]), abs=1e-12)


def test_dask_local_cluster_gives_the_same_rows(tmp_path):
    pytest.importorskip("dask.distributed")
    sweep.sweep("paper_slope", VARY, 3, 9, tmp_path / "p", jobs=1, progress=False, fixed=SHORT)
    sweep.sweep("paper_slope", VARY, 3, 9, tmp_path / "d", jobs=2, executor="dask", progress=False, fixed=SHORT)
    key = lambda r: (r["run"], r["passed"], r["worst_theta_err_rad"])  # noqa: E731
    assert sorted(map(key, rows(tmp_path / "p"))) == sorted(map(key, rows(tmp_path / "d")))


def test_a_dead_controller_fails_the_sweep(tmp_path):
    """Negative control: the sweep's pass rate with tau = 0 is 0, and every
    failure comes with the command that replays it."""
    dead = {**SHORT, "dut.link": "direct", "dut.defect": "zero_torque"}  # broken on the bare library
    s = sweep.sweep("paper_slope", VARY, 3, 5, tmp_path, jobs=1, progress=False, fixed=dead)
    assert s["pass_rate"] == 0.0 and len(s["failures"]) == 3
    assert all("dut.defect=zero_torque" in f["replay"] for f in s["failures"])


@pytest.mark.parametrize(
    "text, key",
    [
        ("robot.body_mass_kg", "--vary"),
        ("robot.body_mass_kg=+-x%", "--vary robot.body_mass_kg"),
        ("robot.body_mass_kg=+-200%", "--vary robot.body_mass_kg"),
        ("robot.body_mass_kg=3:1", "--vary robot.body_mass_kg"),
        ("robot.body_mass_kg=+-inf", "--vary robot.body_mass_kg"),
    ],
)
def test_bad_ranges_name_the_key(text, key):
    with pytest.raises(sweep.SweepError) as e:
        sweep.parse_vary(text)
    assert e.value.key == key


def test_plan_errors_name_the_key():
    with pytest.raises(sweep.SweepError) as e:
        sweep.plan("paper_slope", [sweep.parse_vary("robot.nope=+-1")], 2, 1)
    assert e.value.key == "--vary robot.nope"
    with pytest.raises(sweep.SweepError) as e:  # the range leaves the valid space
        sweep.plan("paper_slope", [sweep.parse_vary("robot.body_mass_kg=-1:-0.5")], 2, 1)
    assert e.value.key == "robot.body_mass_kg"
    with pytest.raises(sweep.SweepError) as e:
        sweep.plan("paper_slope", [], 10**7, 1)
    assert e.value.key == "--runs"
    with pytest.raises(sweep.SweepError) as e:
        sweep.plan("paper_slope", [sweep.parse_vary("scenario.name=+-1")], 2, 1)
    assert e.value.key == "--vary scenario.name"


def test_false_fall_detections_are_counted(tmp_path):
    """Negative control for the sweep's false-fall count: a contact threshold
    set near the foot's nominal load (4.5 N of 5.4) makes the library's
    contact latch trip during the push while both contacts hold: counted as
    false detections, and failed."""
    fixed = {"scenario.duration_s": 7.0, "controller.contact_min_n": 4.5}
    s = sweep.sweep(
        "push_recovery",
        [sweep.parse_vary("robot.loadcell.noise_n=0.005:0.02")],
        2,
        3,
        tmp_path,
        jobs=1,
        progress=False,
        fixed=fixed,
    )
    assert s["false_falls"] == 2 and s["pass_rate"] == 0.0
    ok = sweep.sweep(
        "push_recovery",
        [sweep.parse_vary("robot.loadcell.noise_n=0.005:0.02")],
        2,
        3,
        tmp_path / "ok",
        jobs=1,
        progress=False,
        fixed={"scenario.duration_s": 7.0},
    )
    assert ok["false_falls"] == 0 and ok["pass_rate"] == 1.0
