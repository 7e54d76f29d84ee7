"""One controller, either variant, with SI floats in and out."""

from __future__ import annotations

import ctypes as C
from dataclasses import dataclass
from typing import Any

from ._native import (
    _FORCE_ONE,
    _RATE_ONE,
    _TORQUE_ONE,
    Q_ANG,
    Q_FORCE,
    ConfigError,
    CtlF32,
    CtlQ,
    DefF32,
    DefQ,
    InF32,
    InQ,
    OutQ,
    _lib,
    flag_names,
)


def default_def() -> dict[str, Any]:
    """The float defaults (the paper's robot and gains) as a dict of SI values."""
    d = _lib.upr_default_controller_def_f32()
    return {f[0]: getattr(d, f[0]) for f in DefF32._fields_}


@dataclass
class Output:
    tau_nm: float
    tau_theta_nm: float
    tau_force_nm: float
    tau_f_ns: float
    error_n: float
    theta_dot_radps: float
    flags: int

    @property
    def flag_names(self) -> list[str]:
        return flag_names(self.flags)


class Controller:
    """One controller, either variant, with SI floats in and out.

    variant "float" runs upr_controller_step_f32; "fixed" scales the
    definition with the library's upr_controller_def_q_from_f32 (as the
    firmware does), converts the sample to Q3.28 / Q21.10 (round to
    nearest, as a port's scaling would) and runs upr_controller_step_q. Keyword arguments override fields of the
    float default definition (see upr_f32.h); unknown keys raise ConfigError.
    """

    def __init__(self, variant: str = "fixed", **fields: Any) -> None:
        if variant not in ("float", "fixed"):
            raise ConfigError("variant", f"must be 'float' or 'fixed', not {variant!r}")
        self.variant = variant
        d = default_def()
        for k, v in fields.items():
            if k not in d:
                raise ConfigError(k, "unknown controller field")
            d[k] = v
        self.defn = d
        self.dt_s = float(d["dt_s"])
        self._def: DefF32 | DefQ
        self._ctl: CtlF32 | CtlQ
        if variant == "float":
            self._def = DefF32(**d)
            self._ctl = CtlF32()
            err = _lib.upr_controller_init_f32(C.byref(self._ctl), C.byref(self._def))
        else:
            self._def = DefQ()
            err = _lib.upr_controller_def_q_from_f32(C.byref(self._def), C.byref(DefF32(**d)))
            if err != 0:  # the library's scaling, as the firmware's (upr_convert.h)
                key = _lib.upr_err_field(err).decode()
                raise ConfigError(key, f"{d.get(key, '?')} does not fit its Q format (int32) or is not finite")
            self._ctl = CtlQ()
            err = _lib.upr_controller_init_q(C.byref(self._ctl), C.byref(self._def))
        if err != 0:
            name = _lib.upr_err_field(err).decode()
            raise ConfigError(
                name, f"refused by upr_controller_init_{'f32' if variant == 'float' else 'q'} (error {err})"
            )
        self._in_f = InF32()
        self._in_q = InQ()
        self._dt_q = self._def.dt_us * 1e-6 if isinstance(self._def, DefQ) else self.dt_s
        # the step's arguments, made once (they stay valid while self holds the structures)
        self._ctl_ref = C.byref(self._ctl)
        self._in_f_ref, self._in_q_ref = C.byref(self._in_f), C.byref(self._in_q)

    def reset(self) -> None:
        if self.variant == "float":
            _lib.upr_controller_reset_f32(C.byref(self._ctl))
        else:
            _lib.upr_controller_reset_q(C.byref(self._ctl))

    def step(self, theta_rad: float, f_toe_n: float, f_heel_n: float, age_ticks: int = 0) -> Output:
        if self.variant == "float":
            i = self._in_f
            i.theta_rad, i.f_toe_n, i.f_heel_n, i.age_ticks = theta_rad, f_toe_n, f_heel_n, age_ticks
            o = _lib.upr_controller_step_f32(self._ctl_ref, self._in_f_ref)
            return Output(o.tau_nm, o.tau_theta_nm, o.tau_force_nm, o.tau_f_ns, o.error_n, o.theta_dot_radps, o.flags)
        iq = self._in_q
        iq.theta_rad = _sat32(theta_rad, Q_ANG)
        iq.f_toe_n = _sat32(f_toe_n, Q_FORCE)
        iq.f_heel_n = _sat32(f_heel_n, Q_FORCE)
        iq.age_ticks = age_ticks
        o = _lib.upr_controller_step_q(self._ctl_ref, self._in_q_ref)
        return Output(
            o.tau_nm / _TORQUE_ONE,
            o.tau_theta_nm / _TORQUE_ONE,
            o.tau_force_nm / _TORQUE_ONE,
            o.tau_f_sum * self._dt_q / _FORCE_ONE,
            o.error_n / _FORCE_ONE,
            o.theta_dot_radps / _RATE_ONE,
            o.flags,
        )

    def force_error(self, f_toe_n: float, f_heel_n: float, theta_rad: float = 0.0) -> float:
        """The integrand of (16) or (30) for this angle and these loads, as the
        library computes it (the angle matters only with the options)."""
        if self.variant == "float":
            return float(_lib.upr_controller_error_f32(C.byref(self._ctl), theta_rad, f_toe_n, f_heel_n))
        e = _lib.upr_controller_error_q(
            C.byref(self._ctl), _sat32(theta_rad, Q_ANG), _sat32(f_toe_n, Q_FORCE), _sat32(f_heel_n, Q_FORCE)
        )
        return float(e) / (1 << Q_FORCE)

    def step_raw_q(self, theta_q28: int, f_toe_q10: int, f_heel_q10: int, age_ticks: int = 0) -> OutQ:
        """Fixed variant only: integer inputs, the raw upr_output_q_t back."""
        i = self._in_q
        i.theta_rad, i.f_toe_n, i.f_heel_n, i.age_ticks = theta_q28, f_toe_q10, f_heel_q10, age_ticks
        out: OutQ = _lib.upr_controller_step_q(C.byref(self._ctl), C.byref(i))
        return out


def _sat32(x: float, frac: int) -> int:
    """Round to the Q format; NaN and out-of-int32 values saturate (they then
    fail the library's range check, as a port's saturating conversion would)."""
    if x != x:
        return 2**31 - 1
    v = x * (1 << frac)
    if v >= 2**31 - 1:
        return 2**31 - 1
    if v <= -(2**31 - 1):
        return -(2**31 - 1)
    return int(round(v))
