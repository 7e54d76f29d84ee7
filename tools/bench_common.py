"""What make bench's modules share: the goals, the noise bands, the
machine's description, and one run of the harness."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

SCHEMA = 1
# Goals from the performance work; the table shows each figure against them.
GOALS = {
    "mcu.m4.q.nominal": 150,
    "mcu.m0.q.nominal": 300,
    "mcu.m4.tick.can": 900,
    "mcu.m4.tick.mavlink": 1500,
    # the fixed-point firmware's tick on the Cortex-M0, integer from end to end
    "mcu.m0.tick.can": 2000,
    "mcu.m0.tick.mavlink": 2500,
    "rig.realtime_factor": 100.0,
}
# Noise bands for --check: instruction counts come from emulation and are
# exact for one compiler; timings on a shared machine move by tens of percent.
BAND_EXACT = 0.0
BAND_TIMING = 0.35


def tool_version(cmd: list[str]) -> str:
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "missing"
    return out.splitlines()[0].strip() if out else "unknown"


def machine_info() -> dict[str, object]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "system": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "qemu": tool_version(["qemu-system-arm", "--version"]),
        "arm_gcc": tool_version(["arm-none-eabi-gcc", "--version"]),
    }


PLACEMENTS = {
    "inproc": {"dut.kind": "inproc"},  # the default: the firmware in-process, MAVLink in memory
    "inproc-can": {"dut.kind": "inproc", "dut.link": "can"},  # the firmware in-process, CAN frames in memory
    "inproc-direct": {"dut.kind": "inproc", "dut.link": "direct"},  # the bare library, called
    "sil-serial": {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "pty"},
    # the same firmware on a UNIX socket pair, node and harness reading without sleep for up
    # to 200 us once bytes came (transport.spin_us): lockstep without the kernel's wake-ups
    "sil-socket": {
        "dut.kind": "sil",
        "transport.kind": "serial",
        "transport.device": "socket",
        "transport.spin_us": 200,
    },
    "pil-mps2": {"dut.kind": "pil", "transport.kind": "serial", "dut.timeout_s": 20.0},
    "pil-microbit": {"dut.kind": "pil", "dut.board": "microbit", "transport.kind": "serial", "dut.timeout_s": 20.0},
}
LOOP_SCENARIO = "push_recovery"


def _run(overrides: dict, mcap: bool = True) -> dict:
    import tempfile

    from upright.hil import runner
    from upright.hil import scenario as scn

    sc = scn.load(LOOP_SCENARIO, overrides)
    with tempfile.TemporaryDirectory(prefix="upr-bench-") as d:
        return runner.run(sc, d, progress=False, figure=False, mcap=mcap)
