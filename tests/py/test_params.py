"""The parameter table exists once (firmware/app/upr_params.def): the C code
includes it (and checks every index against the DBC at compile time), and
here Python's reading of it must agree with the DBC's value tables, the
harness's parameter list and the library's defaults."""

import pytest

from upright import lib as upright_lib
from upright.hil import params, proto
from upright.hil import scenario as scn
from upright.hil.dut import firmware_params
from upright.rig.rig import Rig


def test_the_dbc_index_tables_are_the_parameter_table():
    want = {p.index: p.name for p in params.table()}
    for msg in ("PARAM_SET", "PARAM_VALUE"):
        choices = proto.dbc().get_message_by_name(msg).get_signal_by_name("INDEX").choices
        got = {int(k): str(v) for k, v in choices.items()}
        assert got == want, msg


def test_the_harness_sets_exactly_the_table():
    sc = scn.load("paper_slope")
    plan = scn.resolve(sc)
    keys = list(firmware_params(plan, Rig(plan.rig.config)))
    assert sorted(keys) == sorted(params.names())


def test_defaults_and_ranges_agree_with_the_library():
    d = upright_lib.default_def()
    for name, key in (
        ("KP", "kp"),
        ("KD", "kd"),
        ("KF", "kf"),
        ("THETA_D", "theta_d_rad"),
        ("TAU_LIMIT", "torque_limit_nm"),
        ("RATE_FC", "rate_cutoff_hz"),
        ("THETA_LIMIT", "theta_limit_rad"),
        ("CONTACT_MIN", "contact_min_n"),
        ("CONTACT_TICKS", "contact_loss_ticks"),
        ("MAX_AGE", "max_age_ticks"),
        ("TOE_M", "toe_m"),
        ("HEEL_M", "heel_m"),
        ("FOOT_COM_M", "foot_com_m"),
        ("FOOT_MASS", "foot_mass_kg"),
    ):
        p = params.by_name(name)
        assert p.default == pytest.approx(d[key], rel=1e-6), name
        assert p.min <= p.default <= p.max, name
    for p in params.table():
        assert len(p.name) <= 16 and p.unit and p.text
        assert p.theorem1 in ("GAINS", "ROBOT", "NONE")
    assert [p.name for p in params.table() if p.theorem1 == "GAINS"] == ["KP", "KD", "KF"]


def test_a_malformed_entry_is_an_error(tmp_path):
    bad = tmp_path / "bad.def"
    bad.write_text('UPR_PARAM(KP, 2.5f, 0.0f, 1000.0f, REAL, "N m/rad", GAINS, "K_p")\nUPR_PARAM(KD, 1.5)\n')
    with pytest.raises(ValueError, match=":2:"):
        params.table(str(bad))
