"""What a run has gathered so far: enough to write its record on any exit."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..scenario import Plan
from .trace import TraceWriter


@dataclass
class RunState:
    """What a run has gathered so far: enough to write its record on any exit."""

    plan: Plan
    out: Path
    dt: float
    trace: TraceWriter
    fell: bool = False
    fell_t: float | None = None
    dut_fault: str | None = None
    interrupted: bool = False
    abort_reason: str | None = None  # dut_exited, link_error, silence, interrupted, harness_error
    abort_detail: str | None = None
    lat: list[Any] = field(default_factory=list)
    outstanding_max: int = 0  # most samples awaiting a reply at once (match_reply)
    jit: list[Any] = field(default_factory=list)
    misses: int = 0
    counters: dict[str, Any] = field(default_factory=lambda: {"sent": 0, "received": 0, "rejected": 0, "lost": 0})
    dut_status: dict[str, Any] = field(default_factory=dict)
    dut_health: dict[str, Any] = field(default_factory=dict)
    fault_causes: list[Any] = field(default_factory=list)
    fall_truth: dict[str, Any] | None = None
    dut_resets: int = 0
    fault_events: list[Any] = field(default_factory=list)
    texts: list[Any] = field(default_factory=list)
    t_wall0: float = field(default_factory=time.monotonic)
    loop_wall_s: float | None = None  # the tick loop alone, without setup, arming and teardown
