"""The paper's claims, each as simulations on the rig and criteria that a
dead or wrong controller fails.

A claim names the runs it needs (scenario overrides on top of the paper's
defaults) and, given their traces, returns checks: what the paper says,
what the independent reference model (upright/hil/reference/) predicts, what the
rig measured, and whether it passed. Criteria scale with the predicted
dynamics: holds last at least five of the slowest time constants, final
values must lie within the residual that the slowest pole leaves plus the
bias that the rig's stated imperfections explain (the gear's Coulomb
friction, the loadcells' gain and offset errors), decay rates must match
the predicted pole within 25 %, trajectories must follow the reference
within a stated RMS.

Every claim also says which of the three broken controllers (dut.defect:
zero_torque, flip_kf, frozen_integrator) must fail it; `make test` runs
them (tests/hil/test_reproduce.py).
"""

from __future__ import annotations

from .base import DEFECTS, Check, Claim, ClaimResult, RunOut, RunSpec
from .discrete_map import DiscreteMap
from .eq11 import Eq11
from .flow import Flow
from .force_only import ForceOnly
from .impulse import Impulse
from .independence import Independence
from .measure import plan_of, scenario_of
from .pd_only import PdOnly
from .robustness import Robustness
from .slope import Slope
from .stability_map import Map
from .theorem2 import Theorem2

CLAIMS = [
    Slope(),
    Eq11(),
    PdOnly(),
    Map(),
    Theorem2(),
    Independence(),
    Flow(),
    Impulse(),
    ForceOnly(),
    Robustness(),
    DiscreteMap(),
]

__all__ = [
    "CLAIMS",
    "DEFECTS",
    "Check",
    "Claim",
    "ClaimResult",
    "RunOut",
    "RunSpec",
    "plan_of",
    "scenario_of",
]
