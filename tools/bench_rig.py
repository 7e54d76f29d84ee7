#!/usr/bin/env python3
"""Benchmark (not a test): physics steps per second of the rig alone, with a
PD torque computed in Python, on the default config (1 ms, 1 sub-step).
Prints the real-time factor; the target is >= 50x."""

import statistics
import sys
import time

from upright.rig.config import RigConfig
from upright.rig.rig import Rig


def once(substeps: int, seconds: float = 10.0) -> float:
    cfg = RigConfig()
    cfg.physics.substeps = substeps
    rig = Rig(cfg)
    n = int(seconds / cfg.physics.dt_s)
    t0 = time.perf_counter()
    for _ in range(n):
        s = rig.sample()
        rig.step(-2.5 * s.theta_rad - 1.5 * s.theta_dot_radps)
    return seconds / (time.perf_counter() - t0)


def main() -> int:
    for sub in (1, 2, 4):
        runs = [once(sub) for _ in range(3)]
        print(
            f"rig bench: substeps={sub}: {statistics.median(runs):6.1f}x real time "
            f"({statistics.median(runs) * 1000 * sub:,.0f} Box2D steps/s; runs {', '.join(f'{r:.1f}' for r in runs)})"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
