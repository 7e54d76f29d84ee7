"""The interface every placement of the device under test implements; the
runner sees nothing else. A DUT is a context manager that leaves no process
behind."""

from __future__ import annotations

import signal
from collections.abc import Callable
from pathlib import Path
from typing import Any

from upright.rig.rig import Rig
from upright.rig.sample import Sample

from ..scenario import Plan
from ..transports import Reply, Transport

# A fault injector's hook on the decoded inputs (theta, F_T, F_H) of a DUT
# that decodes samples itself (in-process); others take faults on their frames.
Decoded = Callable[[tuple[float, float, float]], tuple[float, float, float]]


class Dut:
    """A device under test. `link` carries the tick's frames; None means a
    DUT stepped directly (`step`), with no frames. A DUT that is ACTIVE from
    its first sample (the bare library) says so with `needs_arming = False`."""

    kind = "dut"
    link: Transport | None = None
    needs_arming = True

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path | None = None) -> None:
        del plan, rig, out_dir  # each placement opens its own link, or none

    def step(self, idx: int, sample: Sample, age_us: int = 0) -> Reply:
        """One control step on this sample with no link (only a DUT whose link is None)."""
        raise NotImplementedError(f"the {self.kind} DUT has a link: its samples go over it")

    def set_input_filter(self, f: Decoded | None) -> bool:
        """Put a fault injector's filter on the decoded inputs, if this DUT
        decodes its samples itself; False: its faults go on the frames."""
        del f
        return False

    def __enter__(self) -> Dut:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        if self.link is not None:
            self.link.close()
            self.link = None

    def exited(self) -> str | None:
        """Why the DUT's process is gone (exit status, signal, the log's tail), or None while it runs."""
        proc = getattr(self, "proc", None)
        if proc is None or proc.poll() is None:
            return None
        rc = proc.returncode
        how = f"killed by signal {-rc} ({signal.Signals(-rc).name})" if rc < 0 else f"exit status {rc}"
        tail = ""
        log = getattr(self, "log_path", None)
        if log is not None and log.exists():
            lines = log.read_text(errors="replace").strip().splitlines()[-3:]
            tail = ("; log: " + " | ".join(lines)) if lines else ""
        return f"the {self.kind} DUT's process ended ({how}){tail}"


def restart_hook(dut: Dut) -> Callable[[], Any] | None:
    """The DUT's restart (a dut_reset fault), if it has one."""
    return getattr(dut, "restart", None)
