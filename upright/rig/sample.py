"""What the rig's sensors report each tick (Sample, with the ground truth
beside it), and the loadcells' nominal calibration."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(slots=True)
class Sample:
    """What the sensors report, plus the ground truth beside it."""

    t_s: float
    index: int
    encoder_count: int
    loadcell_counts: tuple[int, int, int, int]  # cells 1..4 (1, 3 toe; 2, 4 heel), raw ADC counts
    # ground truth
    theta_rad: float
    theta_dot_radps: float
    f_toe_n: float  # true normal force at the toe
    f_heel_n: float
    plate_rad: float
    toe_contact: bool
    heel_contact: bool
    tau_applied_nm: (
        float  # torque across the ankle: motor after lag and limit, plus a passive ankle's (before gear friction)
    )


class Calibration:
    """Nominal loadcell calibration, as a data sheet would give it: force =
    (count - zero_count) * n_per_count. The cells' real gain and offset
    errors are not in it, as on a real bench."""

    def __init__(self, full_scale_n: float, adc_bits: int):
        self.zero_count = 1 << (adc_bits - 1)
        self.max_count = (1 << adc_bits) - 1
        self.n_per_count = full_scale_n / self.zero_count

    def to_newton(self, counts: tuple[int, ...] | list[int] | np.ndarray) -> np.ndarray:
        return (np.asarray(counts, dtype=float) - self.zero_count) * self.n_per_count
