"""The ctypes binding runs the same C as the firmware: both variants, the
analysis helpers, and clear errors for a bad definition."""

import math

import pytest

from upright import lib as U


def test_defaults_are_paper_gains():
    d = U.default_def()
    assert d["kp"] == 2.5 and d["kd"] == 1.5
    assert d["kf"] == pytest.approx(0.01)


@pytest.mark.parametrize("variant", ["float", "fixed"])
@pytest.mark.parametrize("kf", [0.5, -0.5])
def test_steps_match_eq12_16_17(variant, kf):
    """Ten steps at a constant sample, against (12), (16), (17) by hand:
    tau_theta = K_p (theta_d - theta) = 2.5 (0 - 0.1) = -0.25 N m (the rate
    stays 0 at a constant angle); tau_f = sum (F_H - F_T) dt = 10 * 1 N *
    1 ms = 0.01 N s, so K_f tau_f = +-0.005 N m. The tolerance (2 LSB of
    Q15.16 for the fixed variant) rejects 0 and the flipped sign."""
    c = U.Controller(variant, kf=kf)
    for _ in range(10):
        o = c.step(0.1, 2.0, 3.0)
    tol = 2 / 65536 if variant == "fixed" else 1e-6
    assert o.tau_theta_nm == pytest.approx(-0.25, abs=tol)
    assert o.tau_force_nm == pytest.approx(kf * 0.01, abs=tol)
    assert o.tau_nm == pytest.approx(-0.25 + kf * 0.01, abs=2 * tol)
    assert o.flags == 0


def test_the_fixed_point_controller_follows_the_float_one_over_a_trajectory():
    """The binding converts SI to Q formats the way a port would: the
    fixed-point controller, fed the same trajectory, stays within the
    inputs' rounding of the float one (an asymmetric foot, so that (30)'s
    terms are in it too)."""
    f = U.Controller("float", kf=0.02, toe_m=0.08, heel_m=0.04, foot_com_m=0.01)
    q = U.Controller("fixed", kf=0.02, toe_m=0.08, heel_m=0.04, foot_com_m=0.01)
    worst = 0.0
    for k in range(5000):
        th = 0.2 * math.sin(k * 0.003)
        ft, fh = 5.0 + math.sin(k * 0.01), 5.0 - math.cos(k * 0.007)
        worst = max(worst, abs(f.step(th, ft, fh).tau_nm - q.step(th, ft, fh).tau_nm))
    # inputs rounded to Q3.28 / Q21.10 (< 5e-4 N of force error per tick)
    assert worst < 1e-3


def test_bad_definition_names_the_key():
    with pytest.raises(U.ConfigError) as e:
        U.Controller("float", kp=-1.0)
    assert e.value.key == "kp"
    with pytest.raises(U.ConfigError) as e:
        U.Controller("fixed", toe_m=0.0)
    assert e.value.key == "toe_m"
    with pytest.raises(U.ConfigError) as e:
        U.Controller("fixed", wobble=1)
    assert e.value.key == "wobble"
    with pytest.raises(U.ConfigError):
        U.Controller("double")


@pytest.mark.parametrize("variant", ["float", "fixed"])
def test_nan_gives_zero_torque(variant):
    c = U.Controller(variant)
    o = c.step(float("nan"), 3.0, 3.0)
    assert o.tau_nm == 0.0
    assert o.flags & U.ZERO_TORQUE_FLAGS


def test_analysis_helpers():
    assert U.theta_f(-math.sin(0.3), math.cos(0.3)) == pytest.approx(0.3, abs=1e-6)
    assert U.equilibrium(0.3, 0.0, 2.5, 0.01)[1] == pytest.approx(75.0, rel=1e-5)
    p2, p1, p0 = U.char_poly(2.5, 1.5, 0.01)
    assert p2 == pytest.approx(28.679487, rel=1e-5)
    assert U.gain_check(2.5, 1.5, 0.01).ok
    assert not U.gain_check(0.0, 0.0, 0.01).ok
    assert not U.gain_check(2.5, 1.5, 0.01, env_max=1.5).ok


def test_layout_check_catches_a_wrong_mirror(monkeypatch):
    """The binding checks every field by name, offset and size against the
    library's offsetof table: a mirror with two fields swapped must not load."""
    import ctypes as C

    class Swapped(C.Structure):
        _fields_ = [
            ("f_toe_n", C.c_float),
            ("theta_rad", C.c_float),
            ("f_heel_n", C.c_float),
            ("age_ticks", C.c_uint32),
        ]

    monkeypatch.setitem(U._ABI, "upr_input_f32_t", Swapped)
    with pytest.raises(ImportError, match="upr_input_f32_t.theta_rad"):
        U._check_abi(U._lib)


def test_flag_names_come_from_the_library():
    assert U.FLAG_NAMES[1 << 6] == "FALL" and U.FLAGS["TILT"] == 1 << 8
    assert len(U.FLAG_NAMES) == 10


@pytest.mark.parametrize("variant", ["float", "fixed"])
def test_force_error_is_eq30(variant):
    """e = F_H - F_T - (m_H - m_T) g - r fbar_y, by hand for toe 0.08, heel
    0.04, l_G 0.01, m 0.49: r = 1/3, so e = (2/3) 6 - (4/3) 5 + 2 (0.01)(0.49)(9.81)/0.12
    = -1.86552 N for F_T = 5, F_H = 6; and (16), F_H - F_T, without compensation."""
    c = U.Controller(variant, toe_m=0.08, heel_m=0.04, foot_com_m=0.01, foot_mass_kg=0.49)
    tol = 2 / 1024 if variant == "fixed" else 1e-5
    assert c.force_error(5.0, 6.0) == pytest.approx(-1.865517, abs=tol)
    c = U.Controller(variant, toe_m=0.08, heel_m=0.04, foot_com_m=0.01, compensate_asymmetry=False)
    assert c.force_error(5.0, 6.0) == pytest.approx(1.0, abs=tol)


@pytest.mark.parametrize("variant", ["float", "fixed"])
def test_force_error_options(variant):
    """The options, by hand. A raised ankle (h_a = 0.05 m) and foot centre of
    mass (h_f = 0.05 m): e += (2 / span)(-h_a fbar_y tan(theta) - h_f m g sin(theta));
    F_T = 5, F_H = 6, theta = 0.3: fbar_y = 11 - 0.49 * 9.81 = 6.1931, so
    e = 1 + 16.667 (-0.05 * 6.1931 * 0.30934 - 0.05 * 4.8069 * 0.29552) = -1.78024 N.
    The slope option scales the foot's weight by cos(theta) in (30)-(31):
    asymmetric foot, e = (2/3) 6 - (4/3) 5 + 0.80115 cos(0.3) = -1.90130 N."""
    tol = 3 / 1024 if variant == "fixed" else 1e-4
    c = U.Controller(variant, ankle_height_m=0.05, foot_com_height_m=0.05)
    assert c.force_error(5.0, 6.0, 0.3) == pytest.approx(-1.78024, abs=tol)
    assert c.force_error(5.0, 6.0, -0.3) == pytest.approx(3.78024, abs=tol)
    assert c.force_error(5.0, 6.0, 0.0) == pytest.approx(1.0, abs=tol)
    c = U.Controller(variant, toe_m=0.08, heel_m=0.04, foot_com_m=0.01, compensate_slope=True)
    assert c.force_error(5.0, 6.0, 0.3) == pytest.approx(-1.90130, abs=tol)
    off = U.Controller(variant)  # the options off: (16)-(30) exactly as before, whatever the angle
    assert off.force_error(5.0, 6.0, 0.3) == off.force_error(5.0, 6.0, 0.0)
