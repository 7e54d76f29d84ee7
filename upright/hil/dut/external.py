"""A node already on a bus (a real MCU, or the vcan tier's guest): nothing
to launch."""

from __future__ import annotations

from pathlib import Path

from upright.rig.rig import Rig

from ..scenario import Plan
from .base import Dut
from .firmware import open_transport, push_params


class ExternalDut(Dut):
    kind = "external"

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path) -> None:
        # a node started in sim-clock mode (transport.sim_clock) keeps the harness's time
        sim_clock = plan.link.sim_clock
        self.link = open_transport(plan, out_dir, sim_clock_period_us=int(round(rig.dt * 1e6)) if sim_clock else None)
        try:
            push_params(self.link, plan, rig, sim_clock=sim_clock)
        except BaseException:
            self.close()
            raise
