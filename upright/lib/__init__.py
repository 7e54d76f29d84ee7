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

from ._native import _ABI as _ABI
from ._native import (
    FLAG_NAMES,
    FLAGS,
    Q16,
    Q_ANG,
    Q_FORCE,
    Q_KF,
    Q_RATE,
    Q_TORQUE,
    ZERO_TORQUE_FLAGS,
    ConfigError,
    CtlF32,
    CtlQ,
    DefF32,
    DefQ,
    DiscreteCausesC,
    DiscreteMarginC,
    Gain,
    InF32,
    InQ,
    Limits,
    Loop,
    Margin,
    OutF32,
    OutQ,
    Robot,
    flag_names,
    lib_path,
)
from ._native import _check_abi as _check_abi
from ._native import _lib as _lib
from .analysis import (
    DISCRETE_MAX_DELAY,
    DiscreteCauses,
    DiscreteMargin,
    GainMargin,
    char_poly,
    discrete_causes,
    discrete_check,
    discrete_check_delays,
    env_magnitude,
    equilibrium,
    gain_check,
    loop_from_def,
    theta_f,
)
from .controller import Controller, Output, default_def

# _ABI, _check_abi and _lib are imported for the tests (the ABI check, the
# library's handle); they are not in __all__.
__all__ = [
    "ConfigError",
    "Controller",
    "CtlF32",
    "CtlQ",
    "DISCRETE_MAX_DELAY",
    "DefF32",
    "DefQ",
    "DiscreteCauses",
    "DiscreteCausesC",
    "DiscreteMargin",
    "DiscreteMarginC",
    "FLAGS",
    "FLAG_NAMES",
    "Gain",
    "GainMargin",
    "InF32",
    "InQ",
    "Limits",
    "Loop",
    "Margin",
    "OutF32",
    "OutQ",
    "Output",
    "Q16",
    "Q_ANG",
    "Q_FORCE",
    "Q_KF",
    "Q_RATE",
    "Q_TORQUE",
    "Robot",
    "ZERO_TORQUE_FLAGS",
    "char_poly",
    "default_def",
    "discrete_causes",
    "discrete_check",
    "discrete_check_delays",
    "env_magnitude",
    "equilibrium",
    "flag_names",
    "gain_check",
    "lib_path",
    "loop_from_def",
    "theta_f",
]
