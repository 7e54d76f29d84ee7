"""The compiled library and its structures: ctypes mirrors of
lib/include/upright/*.h, checked against the library's own sizes at load
(upr_abi_size), the functions' signatures, the flags as the library names
them, and the Q formats."""

from __future__ import annotations

import ctypes as C
import os
from pathlib import Path

from .._paths import in_checkout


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
