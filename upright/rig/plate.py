"""The plate's motion: a piecewise-linear schedule of (t_s, angle_rad) whose
corners are rounded by parabolic blends, so that the angle and its rate are
continuous and the acceleration is bounded (a plate moved by hand or by an
actuator has no velocity steps).

Each corner i at (t_i, a_i), with the rate w_in before it and w_out after it
(0 before the first point and after the last), is replaced on
[t_i - b/2, t_i + b/2] by

    a(t) = a_i + w_in (t - t_i) + (w_out - w_in) (t - t_i + b/2)^2 / (2 b),

the constant acceleration (w_out - w_in) / b that joins the two lines with
matching rates at both ends of the window. With b = 0 the schedule is the
plain piecewise-linear one. The windows of two corners must not overlap:
b is at most the shortest segment.

This is the input that the Box2D rig and the reference model share; each
integrates its own dynamics under it.
"""

from __future__ import annotations

import math
from itertools import pairwise


class PlateProfile:
    def __init__(self, points: list[list[float]] | list[tuple[float, float]], blend_s: float = 0.0):
        pts = [(float(t), float(a)) for t, a in points]
        if not pts:
            raise ValueError("a plate profile needs at least one point")
        if not math.isfinite(blend_s) or blend_s < 0:
            raise ValueError(f"blend_s must be a finite number >= 0, not {blend_s}")
        for (t0, _), (t1, _) in pairwise(pts):
            if not t1 > t0:
                raise ValueError("profile times must increase")
            if t1 - t0 < blend_s:
                raise ValueError(f"the segment {t0:g}..{t1:g} s is shorter than blend_s = {blend_s:g} s")
        self.points = pts
        self.blend_s = float(blend_s)
        rates = [(a1 - a0) / (t1 - t0) for (t0, a0), (t1, a1) in pairwise(pts)]
        # corners: (t_i, a_i, w_in, w_out)
        self.corners = [(t, a, ([0.0] + rates)[i], (rates + [0.0])[i]) for i, (t, a) in enumerate(pts)]
        self._i = 0  # cursor: the corner at or before the last t asked for

    def _corner(self, t: float) -> int:
        """Index of the last corner whose window starts at or before t."""
        c, h = self.corners, self.blend_s / 2
        i = self._i
        if i > 0 and t < c[i][0] - h:
            i = 0  # time went back: search from the start
        while i + 1 < len(c) and t >= c[i + 1][0] - h:
            i += 1
        self._i = i
        return i

    def at(self, t: float) -> tuple[float, float, float]:
        """(angle, rate, acceleration) at time t."""
        i = self._corner(t)
        ti, ai, w_in, w_out = self.corners[i]
        b, h = self.blend_s, self.blend_s / 2
        if t < ti - h:  # before the first window: held at the first point
            return ai, 0.0, 0.0
        if b > 0 and t <= ti + h:
            u = t - ti + h
            dw = w_out - w_in
            return ai + w_in * (t - ti) + dw * u * u / (2 * b), w_in + dw * u / b, dw / b
        return ai + w_out * (t - ti), w_out, 0.0

    def angle(self, t: float) -> float:
        return self.at(t)[0]

    def breakpoints(self) -> list[float]:
        """Times where the acceleration steps (window edges; the corners when b = 0)."""
        h = self.blend_s / 2
        out: set[float] = set()
        for t, *_ in self.corners:
            out.update((t - h, t + h) if h > 0 else (t,))
        return sorted(out)
