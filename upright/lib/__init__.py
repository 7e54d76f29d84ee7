"""Python binding (ctypes) of the Upright controller library.

It runs the same compiled C as the firmware (build/host/libupright.so, from
`make lib`), both variants, so the harness can sweep the real controller
in-process. Structures mirror lib/include/upright/*.h; their sizes are checked
against the library at load time (upr_abi_size), so a header change the
binding missed fails at import instead of corrupting memory.

    from upright.lib import Controller, default_def
    ctl = Controller(variant="fixed", kp=2.5, kd=1.5, kf=0.01)
    out = ctl.step(theta_rad=0.01, f_toe_n=5.4, f_heel_n=5.5)
    out.tau_nm, out.flags
"""

from __future__ import annotations

import ctypes as C
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .._paths import in_checkout

__all__ = [
    "Controller",
    "ConfigError",
    "Output",
    "FLAGS",
    "FLAG_NAMES",
    "ZERO_TORQUE_FLAGS",
    "default_def",
    "theta_f",
    "equilibrium",
    "char_poly",
    "gain_check",
    "discrete_check",
    "discrete_causes",
    "discrete_check_delays",
    "DiscreteMargin",
    "DiscreteCauses",
    "GainMargin",
    "lib_path",
]


def flag_names(flags: int) -> list[str]:
    return [n for bit, n in FLAG_NAMES.items() if flags & bit]


class DefF32(C.Structure):
    _fields_ = [
        ("kp", C.c_float),
        ("kd", C.c_float),
        ("kf", C.c_float),
        ("theta_d_rad", C.c_float),
        ("dt_s", C.c_float),
        ("rate_cutoff_hz", C.c_float),
        ("toe_m", C.c_float),
        ("heel_m", C.c_float),
        ("foot_com_m", C.c_float),
        ("foot_mass_kg", C.c_float),
        ("gravity_mps2", C.c_float),
        ("compensate_asymmetry", C.c_bool),
        ("torque_limit_nm", C.c_float),
        ("theta_limit_rad", C.c_float),
        ("force_max_n", C.c_float),
        ("contact_min_n", C.c_float),
        ("contact_loss_ticks", C.c_uint32),
        ("max_age_ticks", C.c_uint32),
        ("ankle_height_m", C.c_float),
        ("foot_com_height_m", C.c_float),
        ("compensate_slope", C.c_bool),
    ]


class InF32(C.Structure):
    _fields_ = [("theta_rad", C.c_float), ("f_toe_n", C.c_float), ("f_heel_n", C.c_float), ("age_ticks", C.c_uint32)]


class OutF32(C.Structure):
    _fields_ = [
        ("tau_nm", C.c_float),
        ("tau_theta_nm", C.c_float),
        ("tau_force_nm", C.c_float),
        ("tau_f_ns", C.c_float),
        ("error_n", C.c_float),
        ("theta_dot_radps", C.c_float),
        ("flags", C.c_uint32),
    ]


class CtlF32(C.Structure):
    _fields_ = [
        ("def_", DefF32),
        ("tau_f_ns", C.c_float),
        ("tau_f_max_ns", C.c_float),
        ("theta_prev_rad", C.c_float),
        ("theta_dot_radps", C.c_float),
        ("rate_alpha", C.c_float),
        ("asym_ratio", C.c_float),
        ("mass_diff_g_n", C.c_float),
        ("mass_sum_g_n", C.c_float),
        ("contact_low_ticks", C.c_uint32),
        ("latched", C.c_uint32),
        ("skipped_ticks", C.c_uint32),
        ("primed", C.c_bool),
        ("ready", C.c_bool),
    ]


class DefQ(C.Structure):
    _fields_ = [
        ("kp", C.c_int32),
        ("kd", C.c_int32),
        ("kf", C.c_int32),
        ("theta_d_rad", C.c_int32),
        ("dt_us", C.c_uint32),
        ("rate_cutoff_hz", C.c_int32),
        ("toe_m", C.c_int32),
        ("heel_m", C.c_int32),
        ("foot_com_m", C.c_int32),
        ("foot_mass_kg", C.c_int32),
        ("gravity_mps2", C.c_int32),
        ("compensate_asymmetry", C.c_bool),
        ("torque_limit_nm", C.c_int32),
        ("theta_limit_rad", C.c_int32),
        ("force_max_n", C.c_int32),
        ("contact_min_n", C.c_int32),
        ("contact_loss_ticks", C.c_uint32),
        ("max_age_ticks", C.c_uint32),
        ("ankle_height_m", C.c_int32),
        ("foot_com_height_m", C.c_int32),
        ("compensate_slope", C.c_bool),
    ]


class InQ(C.Structure):
    _fields_ = [("theta_rad", C.c_int32), ("f_toe_n", C.c_int32), ("f_heel_n", C.c_int32), ("age_ticks", C.c_uint32)]


class OutQ(C.Structure):
    _fields_ = [
        ("tau_nm", C.c_int32),
        ("tau_theta_nm", C.c_int32),
        ("tau_force_nm", C.c_int32),
        ("tau_f_sum", C.c_int32),
        ("error_n", C.c_int32),
        ("theta_dot_radps", C.c_int32),
        ("flags", C.c_uint32),
    ]


class Gain(C.Structure):
    _fields_ = [("m", C.c_int32), ("half", C.c_int32), ("shift", C.c_uint16), ("short_shift", C.c_uint16)]


class Limits(C.Structure):
    _fields_ = [
        ("theta_d_rad", C.c_int32),
        ("torque_limit_nm", C.c_int32),
        ("theta_limit_rad", C.c_int32),
        ("force_max_n", C.c_int32),
        ("contact_min_n", C.c_int32),
        ("max_age_ticks", C.c_uint32),
    ]


class CtlQ(C.Structure):
    _fields_ = [
        ("fast", C.c_bool),
        ("primed", C.c_bool),
        ("rate_pre", C.c_uint8),
        ("ready", C.c_bool),
        ("kp_g", Gain),
        ("kd_g", Gain),
        ("kf_dt", Gain),
        ("alpha_g", Gain),
        ("asym_g", Gain),
        ("theta_prev_rad", C.c_int32),
        ("theta_dot_radps", C.c_int32),
        ("tau_f_sum", C.c_int32),
        ("latched", C.c_uint32),
        ("skipped_ticks", C.c_uint32),
        ("contact_low_ticks", C.c_uint32),
        ("rate_fast_max", C.c_int32),
        ("e_bias_n", C.c_int32),
        ("tau_f_max_sum", C.c_int32),
        ("lim", Limits),
        ("rate_scale", Gain),
        ("def_", DefQ),
        ("rate_alpha_q30", C.c_int32),
        ("asym_ratio_q30", C.c_int32),
        ("weight_n", C.c_int32),
        ("along_k_q16", C.c_int32),
        ("foot_w_n", C.c_int32),
    ]


class Robot(C.Structure):
    _fields_ = [
        ("body_mass_kg", C.c_float),
        ("body_com_m", C.c_float),
        ("body_inertia_kgm2", C.c_float),
        ("toe_m", C.c_float),
        ("heel_m", C.c_float),
        ("gravity_mps2", C.c_float),
    ]


class Margin(C.Structure):
    _fields_ = [
        ("m18", C.c_float),
        ("m19_upper", C.c_float),
        ("m19_lower", C.c_float),
        ("m20", C.c_float),
        ("hurwitz", C.c_float),
        ("ok", C.c_bool),
    ]


class Loop(C.Structure):
    _fields_ = [
        ("kp", C.c_float),
        ("kd", C.c_float),
        ("kf", C.c_float),
        ("dt_s", C.c_float),
        ("rate_cutoff_hz", C.c_float),
        ("motor_lag_s", C.c_float),
        ("delay_ticks", C.c_uint32),
    ]


class DiscreteMarginC(C.Structure):
    _fields_ = [
        ("radius", C.c_float),
        ("slow_mode_per_s", C.c_float),
        ("order", C.c_uint32),
        ("ok", C.c_bool),
    ]


class DiscreteCausesC(C.Structure):
    _fields_ = [
        ("full_per_s", C.c_float),
        ("no_delay_per_s", C.c_float),
        ("no_motor_per_s", C.c_float),
        ("no_filter_per_s", C.c_float),
        ("continuous_per_s", C.c_float),
    ]


# ctypes structure <-> C type; the binding's field "def_" is C's "def" (a Python keyword)
_ABI = {
    "upr_controller_def_f32_t": DefF32,
    "upr_input_f32_t": InF32,
    "upr_output_f32_t": OutF32,
    "upr_controller_f32_t": CtlF32,
    "upr_controller_def_q_t": DefQ,
    "upr_input_q_t": InQ,
    "upr_output_q_t": OutQ,
    "upr_qgain_t": Gain,
    "upr_qlimits_t": Limits,
    "upr_controller_q_t": CtlQ,
    "upr_robot_t": Robot,
    "upr_gain_margin_t": Margin,
    "upr_loop_t": Loop,
    "upr_discrete_margin_t": DiscreteMarginC,
    "upr_discrete_causes_t": DiscreteCausesC,
}


def _check_abi(lib: C.CDLL) -> None:
    """Every field of every mirrored structure, by name, offset and size, against the
    library's own offsetof/sizeof table (lib/python/upr_abi.c); and no field missing."""
    lib.upr_abi_count.restype = C.c_size_t
    lib.upr_abi_field.argtypes = [
        C.c_size_t,
        C.POINTER(C.c_char_p),
        C.POINTER(C.c_char_p),
        C.POINTER(C.c_size_t),
        C.POINTER(C.c_size_t),
    ]
    lib.upr_abi_field.restype = C.c_int
    seen: dict[str, set[str]] = {name: set() for name in _ABI}
    for i in range(lib.upr_abi_count()):
        t, f, off, size = C.c_char_p(), C.c_char_p(), C.c_size_t(), C.c_size_t()
        lib.upr_abi_field(i, C.byref(t), C.byref(f), C.byref(off), C.byref(size))
        tname, fname = (t.value or b"").decode(), (f.value or b"").decode()
        cls = _ABI.get(tname)
        if cls is None:
            raise ImportError(f"the library describes {tname}, which the binding does not mirror")
        if not fname:
            if C.sizeof(cls) != size.value:
                raise ImportError(f"{tname}: binding has {C.sizeof(cls)} bytes, library {size.value}")
            continue
        mine = getattr(cls, "def_" if fname == "def" else fname, None)
        if mine is None:
            raise ImportError(f"{tname}.{fname}: not in the binding's {cls.__name__}")
        if (mine.offset, mine.size) != (off.value, size.value):
            raise ImportError(
                f"{tname}.{fname}: binding at offset {mine.offset} size {mine.size}, "
                f"library at offset {off.value} size {size.value}"
            )
        seen[tname].add("def_" if fname == "def" else fname)
    for tname, cls in _ABI.items():
        missing = {f[0] for f in cls._fields_} - seen[tname]
        if missing:
            raise ImportError(f"{tname}: the binding has {sorted(missing)}, which the library does not describe")


def lib_path() -> Path:
    """UPRIGHT_LIB if set; in a checkout, the library `make lib` builds (kept
    current by make); else the one built into the installed package."""
    env = os.environ.get("UPRIGHT_LIB")
    if env:
        return Path(env)
    checkout = in_checkout("build", "host", "libupright.so")
    if checkout is not None and checkout.exists():
        return checkout
    packaged = sorted(Path(__file__).resolve().parent.glob("_libupright*.so"))
    if packaged:
        return packaged[0]
    return checkout if checkout is not None else Path(__file__).resolve().parent / "_libupright.so"


def _load() -> C.CDLL:
    path = lib_path()
    if not path.exists():
        raise ImportError(f"{path} not found: build it with `make lib`, install the package, or set UPRIGHT_LIB")
    lib = C.CDLL(str(path))
    _check_abi(lib)
    sig = {
        "upr_default_controller_def_f32": ([], DefF32),
        "upr_default_controller_def_q": ([], DefQ),
        "upr_controller_init_f32": ([C.POINTER(CtlF32), C.POINTER(DefF32)], C.c_int),
        "upr_controller_init_q": ([C.POINTER(CtlQ), C.POINTER(DefQ)], C.c_int),
        "upr_controller_step_f32": ([C.POINTER(CtlF32), C.POINTER(InF32)], OutF32),
        "upr_controller_step_q": ([C.POINTER(CtlQ), C.POINTER(InQ)], OutQ),
        "upr_controller_reset_f32": ([C.POINTER(CtlF32)], None),
        "upr_controller_reset_q": ([C.POINTER(CtlQ)], None),
        "upr_controller_error_f32": ([C.POINTER(CtlF32), C.c_float, C.c_float, C.c_float], C.c_float),
        "upr_controller_error_q": ([C.POINTER(CtlQ), C.c_int32, C.c_int32, C.c_int32], C.c_int32),
        "upr_err_field": ([C.c_int], C.c_char_p),
        "upr_flag_name": ([C.c_uint32], C.c_char_p),
        "upr_default_robot": ([], Robot),
        "upr_theta_f": ([C.c_float, C.c_float], C.c_float),
        "upr_equilibrium": (
            [C.c_float, C.c_float, C.c_float, C.c_float, C.POINTER(C.c_float), C.POINTER(C.c_float)],
            None,
        ),
        "upr_char_poly": (
            [
                C.POINTER(Robot),
                C.c_float,
                C.c_float,
                C.c_float,
                C.c_float,
                C.POINTER(C.c_float),
                C.POINTER(C.c_float),
                C.POINTER(C.c_float),
            ],
            None,
        ),
        "upr_gain_check": ([C.POINTER(Robot), C.c_float, C.c_float, C.c_float, C.c_float, C.POINTER(Margin)], C.c_int),
        "upr_discrete_check": (
            [C.POINTER(Robot), C.POINTER(Loop), C.c_float, C.POINTER(DiscreteMarginC)],
            C.c_int,
        ),
        "upr_discrete_causes": (
            [C.POINTER(Robot), C.POINTER(Loop), C.c_float, C.POINTER(DiscreteCausesC)],
            C.c_int,
        ),
        "upr_discrete_check_delays": (
            [C.POINTER(Robot), C.POINTER(Loop), C.c_float, C.POINTER(DiscreteMarginC), C.POINTER(C.c_uint32)],
            C.c_int,
        ),
        "upr_loop_from_def_f32": ([C.POINTER(DefF32), C.c_float, C.c_uint32], Loop),
        "upr_loop_from_def_q": ([C.POINTER(DefQ), C.c_float, C.c_uint32], Loop),
        "upr_controller_def_q_from_f32": ([C.POINTER(DefQ), C.POINTER(DefF32)], C.c_int),
    }
    for name, (args, res) in sig.items():
        fn = getattr(lib, name)
        fn.argtypes = args
        fn.restype = res
    return lib


_lib = _load()

# the library's flags, named by the library (upr_flag_name)
FLAG_NAMES = {1 << i: _lib.upr_flag_name(1 << i).decode() for i in range(32) if _lib.upr_flag_name(1 << i)}
FLAGS = {v: k for k, v in FLAG_NAMES.items()}
ZERO_TORQUE_FLAGS = FLAGS["NONFINITE"] | FLAGS["RANGE"] | FLAGS["STALE"] | FLAGS["FALL"] | FLAGS["NOT_INIT"]

# Q formats (upr_q.h)
Q_ANG, Q_RATE, Q_FORCE, Q_TORQUE, Q16, Q_KF = 28, 23, 10, 16, 16, 24
_TORQUE_ONE, _FORCE_ONE, _RATE_ONE = 2**Q_TORQUE, 2**Q_FORCE, 2**Q_RATE  # one unit of each Q format, in LSB


class ConfigError(ValueError):
    """A definition field the library refused; .key names it."""

    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}")
        self.key = key
        self.msg = msg

    def __reduce__(self) -> tuple[type[ConfigError], tuple[str, str]]:  # picklable: it crosses process pools
        return (self.__class__, (self.key, self.msg))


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
