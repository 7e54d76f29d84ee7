"""What a claim is: its runs, its checks, its result, and the constants its criteria share."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

DEFECTS = ("zero_torque", "flip_kf", "frozen_integrator")
SETTLE_CONSTANTS = 5.0  # a hold lasts at least this many slowest time constants
RATE_TOL = 0.25  # decay and growth rates within 25 % of the prediction
FALL_TOL = 0.25  # fall times within 25 % of the prediction
GROWTH_MIN = 0.02  # 1/s: the map calls a point unstable when its envelope grows faster than this


@dataclass
class RunSpec:
    key: str
    overrides: dict[str, Any]
    under_test: bool = True  # a negative control replaces this run's controller
    base: str = "paper_slope"


@dataclass
class Check:
    name: str
    expected: str
    measured: str
    passed: bool

    def __post_init__(self) -> None:
        self.passed = bool(self.passed)  # numpy's bool is not JSON


@dataclass
class ClaimResult:
    id: str
    title: str
    paper: str
    scenario: str
    checks: list[Any] = field(default_factory=list)
    figure: str = ""
    notes: list[Any] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return bool(self.checks) and all(c.passed for c in self.checks)


@dataclass
class RunOut:
    key: str
    spec: RunSpec
    summary: dict[str, Any]
    a: dict[str, Any]  # trace columns (numpy), every tick

    @property
    def t(self) -> np.ndarray:
        return np.asarray(self.a["t_s"])

    @property
    def theta(self) -> np.ndarray:
        return np.asarray(self.a["theta_rad"])

    @property
    def fell_at(self) -> float | None:
        s = self.summary
        return s["fell_at_s"] if s["fell"] else None


class Claim:
    id = ""
    title = ""
    paper = ""
    must_fail: tuple[Any, ...] = ()  # the broken controllers that must fail this claim

    def runs(self, quick: bool) -> list[RunSpec]:
        raise NotImplementedError

    def evaluate(self, res: dict[str, RunOut], out: Path, quick: bool) -> ClaimResult:
        raise NotImplementedError

    def result(self, scenario: str) -> ClaimResult:
        return ClaimResult(self.id, self.title, self.paper, scenario)
