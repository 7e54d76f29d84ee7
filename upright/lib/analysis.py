"""The offline helpers: theta_f (9), the equilibrium (25), Theorem 1's
check (18)-(20) and (29), and the discrete check of the loop as it runs."""

from __future__ import annotations

import ctypes as C
import math
from dataclasses import dataclass
from typing import Any

from ._native import DefF32, DiscreteCausesC, DiscreteMarginC, Loop, Margin, Robot, _lib
from .controller import Controller


def theta_f(alpha: float, beta: float) -> float:
    """eq. (9)"""
    return float(_lib.upr_theta_f(alpha, beta))


def equilibrium(theta_f_rad: float, theta_d_rad: float, kp: float, kf: float) -> tuple[float, float]:
    """eq. (25): (theta_bar, tau_f_bar)"""
    a, b = C.c_float(), C.c_float()
    _lib.upr_equilibrium(theta_f_rad, theta_d_rad, kp, kf, C.byref(a), C.byref(b))
    return a.value, b.value


def _robot(robot: dict[str, Any] | None) -> Robot:
    r: Robot = _lib.upr_default_robot()
    for k, v in (robot or {}).items():
        setattr(r, k, v)
    return r


def char_poly(
    kp: float, kd: float, kf: float, env: float = 1.0, robot: dict[str, Any] | None = None
) -> tuple[float, float, float]:
    """eq. (28): (p2, p1, p0)"""
    p2, p1, p0 = C.c_float(), C.c_float(), C.c_float()
    r = _robot(robot)
    _lib.upr_char_poly(C.byref(r), kp, kd, kf, env, C.byref(p2), C.byref(p1), C.byref(p0))
    return p2.value, p1.value, p0.value


@dataclass
class GainMargin:
    m18: float
    m19_upper: float
    m19_lower: float
    m20: float
    hurwitz: float
    ok: bool


def gain_check(
    kp: float, kd: float, kf: float, env_max: float = 1.0, robot: dict[str, Any] | None = None
) -> GainMargin:
    """Margins of (18)-(20) and (29) at env_max >= sqrt(alpha^2 + beta^2)."""
    m = Margin()
    r = _robot(robot)
    _lib.upr_gain_check(C.byref(r), kp, kd, kf, env_max, C.byref(m))
    return GainMargin(m.m18, m.m19_upper, m.m19_lower, m.m20, m.hurwitz, bool(m.ok))


@dataclass
class DiscreteMargin:
    """upr_discrete_check: the verdict on the loop as the step runs it."""

    radius: float  # spectral radius of the closed loop's transition matrix
    slow_mode_per_s: float  # ln(radius)/dt: the slowest mode goes as e^(rate t); < 0 decays
    order: int  # the closed loop's order
    ok: bool  # every mode strictly inside the unit circle


@dataclass
class DiscreteCauses:
    """upr_discrete_causes: the slowest mode's rate (1/s) with each cause taken away."""

    full_per_s: float
    no_delay_per_s: float
    no_motor_per_s: float
    no_filter_per_s: float
    continuous_per_s: float  # Theorem 1's loop (27)


def _loop(
    kp: float, kd: float, kf: float, dt_s: float, rate_cutoff_hz: float, motor_lag_s: float, delay_ticks: int
) -> Loop:
    if not 0 <= delay_ticks < 2**32:
        raise ValueError(f"delay_ticks must be a count of periods, not {delay_ticks}")
    return Loop(kp, kd, kf, dt_s, rate_cutoff_hz, motor_lag_s, delay_ticks)


DISCRETE_MAX_DELAY = 16  # UPR_DISCRETE_MAX_DELAY (upr_analysis.h)


def loop_from_def(variant: str, d: dict[str, Any], motor_lag_s: float = 0.0, delay_ticks: int = 0) -> dict[str, Any]:
    """upr_loop_from_def_f32 / _q: the loop the discrete check sees for a
    definition (default_def() keys), converted to the variant first."""
    c = Controller(variant, **d)  # the definition as the variant holds it (a Q one rounded)
    if isinstance(c._def, DefF32):
        lp = _lib.upr_loop_from_def_f32(C.byref(c._def), motor_lag_s, delay_ticks)
    else:
        lp = _lib.upr_loop_from_def_q(C.byref(c._def), motor_lag_s, delay_ticks)
    return {f[0]: getattr(lp, f[0]) for f in Loop._fields_}


def _discrete(fn: str, loop: Loop, env: float, robot: dict[str, Any] | None, *out: Any) -> None:
    """One of the library's discrete checks; a refused loop raises ValueError naming its field."""
    err = getattr(_lib, fn)(C.byref(_robot(robot)), C.byref(loop), env, *(C.byref(o) for o in out))
    if err != 0:
        raise ValueError(f"discrete check refuses {_lib.upr_err_field(err).decode()}")


def discrete_check(kp: float, kd: float, kf: float, *args: Any, **kw: Any) -> DiscreteMargin:
    """The exact stability check of the sampled loop (upr_discrete_check):
    gains, then dt_s (0.001), rate_cutoff_hz (30), motor_lag_s (0),
    delay_ticks (0), env (1) and robot (the default), as _loop_args takes them."""
    loop, env, robot = _loop_args(kp, kd, kf, *args, **kw)
    m = DiscreteMarginC()
    _discrete("upr_discrete_check", loop, env, robot, m)
    return DiscreteMargin(m.radius, m.slow_mode_per_s, int(m.order), bool(m.ok))


def discrete_check_delays(kp: float, kd: float, kf: float, *args: Any, **kw: Any) -> tuple[DiscreteMargin, int]:
    """upr_discrete_check_delays, with discrete_check's arguments: the loop
    must hold with samples 0 to delay_ticks late (what the firmware checks,
    with MAX_AGE). Returns the margin of the first delay that fails, or of
    delay_ticks, and that delay."""
    loop, env, robot = _loop_args(kp, kd, kf, *args, **kw)
    m, at = DiscreteMarginC(), C.c_uint32()
    _discrete("upr_discrete_check_delays", loop, env, robot, m, at)
    return DiscreteMargin(m.radius, m.slow_mode_per_s, int(m.order), bool(m.ok)), int(at.value)


def discrete_causes(kp: float, kd: float, kf: float, *args: Any, **kw: Any) -> DiscreteCauses:
    """The slowest mode's rate with each cause removed (upr_discrete_causes),
    with discrete_check's arguments."""
    loop, env, robot = _loop_args(kp, kd, kf, *args, **kw)
    c = DiscreteCausesC()
    _discrete("upr_discrete_causes", loop, env, robot, c)
    return DiscreteCauses(c.full_per_s, c.no_delay_per_s, c.no_motor_per_s, c.no_filter_per_s, c.continuous_per_s)


def _loop_args(
    kp: float,
    kd: float,
    kf: float,
    dt_s: float = 0.001,
    rate_cutoff_hz: float = 30.0,
    motor_lag_s: float = 0.0,
    delay_ticks: int = 0,
    env: float = 1.0,
    robot: dict[str, Any] | None = None,
) -> tuple[Loop, float, dict[str, Any] | None]:
    return _loop(kp, kd, kf, dt_s, rate_cutoff_hz, motor_lag_s, delay_ticks), env, robot


def env_magnitude(fx_n: float, fy_n: float, body_mass_kg: float, g: float = 9.81) -> float:
    """sqrt(alpha^2 + beta^2) of (7)-(8) for a constant force on the body."""
    alpha = fx_n / (body_mass_kg * g)
    beta = 1.0 - fy_n / (body_mass_kg * g)
    return math.hypot(alpha, beta)
