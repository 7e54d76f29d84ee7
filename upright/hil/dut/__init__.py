"""Devices under test: one module a placement, imported when a scenario asks
for it (as python-can loads an interface by name), each a context manager
that leaves no process behind. The runner sees only the Dut interface
(base.py).

  inproc    the firmware's app in this process (the sim port, loaded with
            ctypes), over MAVLink or CAN in memory (fwsim.py); with
            dut.link = "direct" the bare library through its Python binding,
            called with each sample (inproc.py)
  sil       the host firmware process (build/host/upright_fw_host), over a
            pty, a UNIX socket pair or SocketCAN (sil.py)
  pil       a firmware image in qemu-system-arm, MAVLink on its UART over
            TCP (pil.py)
  external  a real node already on the bus: nothing to launch (external.py)

firmware.py holds what every firmware node is told (its parameters, pushed
as one set); process.py the child-process helpers of SIL and PIL.
"""

from __future__ import annotations

import importlib
from pathlib import Path

from upright.rig.rig import Rig

from ..scenario import Plan
from .base import Dut
from .firmware import explain_gains, firmware_params, param_in_force, push_params

__all__ = [
    "PLACEMENTS",
    "Dut",
    "dut_class",
    "explain_gains",
    "firmware_params",
    "make_dut",
    "param_in_force",
    "push_params",
]

# dut.kind -> (module, class): the registry, read only when a placement is made
PLACEMENTS = {
    "firmware-inproc": ("fwsim", "FirmwareInprocDut"),
    "library": ("inproc", "InprocDut"),
    "sil": ("sil", "SilDut"),
    "pil": ("pil", "PilDut"),
    "external": ("external", "ExternalDut"),
}


def dut_class(kind: str) -> type[Dut]:
    """The class of a placement (Plan.dut.placement), its module imported on first use."""
    try:
        mod, name = PLACEMENTS[kind]
    except KeyError:
        raise ValueError(f"dut.kind: unknown placement {kind!r}; known: {', '.join(PLACEMENTS)}") from None
    cls: type[Dut] = getattr(importlib.import_module(f"{__name__}.{mod}"), name)
    return cls


def make_dut(plan: Plan, rig: Rig, out_dir: Path) -> Dut:
    return dut_class(plan.dut.placement)(plan, rig, out_dir)
