"""A run's motion judged by its modes (claim 11): does what the release set
going decay, in its slow part (the body's lean) and in its fast part (the
torque's oscillation), or does it grow or hold on?"""

from __future__ import annotations

from itertools import pairwise

import numpy as np
from scipy.optimize import curve_fit

from .base import GROWTH_MIN, RunOut

SETTLE_S = 1.0  # the release's fast transients are over: the modes are judged after it
FAST_WINDOW = 25  # ticks: the moving mean taken off the torque leaves what is faster than about 20 Hz
FAST_FLOOR_NM = 2e-3  # the fast part's envelope below this has died out (the clean rig's residual is about 1e-3)
THETA_FLOOR_RAD = 2e-3


def _envelope(t: np.ndarray, y: np.ndarray, win: float) -> tuple[np.ndarray, np.ndarray]:
    edges = np.arange(0.0, t[-1] + 1e-9, win)
    idx = np.searchsorted(t, edges)
    env = np.array([y[a:b].max() for a, b in pairwise(idx) if b > a])
    return edges[: len(env)] + win / 2, env


def fit_mode(t: np.ndarray, y: np.ndarray, pole: complex) -> float | None:
    """The rate of the one mode that y (a deviation from rest) follows,
    exp(s t) (a cos w t + b sin w t), or a exp(s t) for a real pole; a least
    squares fit that starts from the predicted pole of (27). None when it
    does not converge."""
    t = t - t[0]
    w0 = abs(pole.imag)
    try:
        if w0 > 1e-6:

            def f(tt: np.ndarray, a: float, b: float, s_: float, w_: float) -> np.ndarray:
                return np.exp(s_ * tt) * (a * np.cos(w_ * tt) + b * np.sin(w_ * tt))

            p, _ = curve_fit(f, t, y, p0=[y[0], 0.0, pole.real, w0], maxfev=20000)
            return float(p[2])

        def g(tt: np.ndarray, a: float, s_: float) -> np.ndarray:
            return a * np.exp(s_ * tt)

        p, _ = curve_fit(g, t, y, p0=[y[0] or 1e-6, pole.real], maxfev=20000)
        return float(p[1])
    except (RuntimeError, ValueError):
        return None


def outcome(r: RunOut, rest: float, slow_pole: complex) -> tuple[bool, float | None, float | None, str]:
    """(stable, slow rate, fast rate, why), from the motion after the release
    (t >= SETTLE_S), in two parts:
    - slow: theta - rest, fitted by one mode (fit_mode, from the slowest
      pole of (27)); its envelope alone cannot judge a mode whose period is
      longer than the run, which crosses zero and then rises on its way to a
      decaying peak. Growing faster than GROWTH_MIN above THETA_FLOOR_RAD is
      unstable; when the fit fails, the log-slope of the envelope decides.
    - fast: the torque less its moving mean over FAST_WINDOW ticks, its
      envelope in 0.25 s windows: a fast mode that does not decay (log-slope
      above -GROWTH_MIN) and stands above FAST_FLOOR_NM is unstable, whether
      it grows or has saturated into a limit cycle.
    A fall is unstable, and so is a run that a FAULT of the node's own
    ended: on the firmware, a loop gone wild has its samples rejected by the
    receive guard until the watchdog trips (the bare library has no latch)."""
    if r.fell_at is not None:
        return False, None, None, "fell" if r.summary["fell"] else "fault"
    t = r.t
    if r.summary.get("dut_fault"):
        return False, None, None, f"fault ({r.summary['dut_fault']})"
    after = t >= SETTLE_S
    dev = r.theta[after] - rest
    slow = fit_mode(t[after], dev, slow_pole)
    if slow is None:
        tc, env = _envelope(t[after] - SETTLE_S, np.abs(dev), 0.5)
        slow = float(np.polyfit(tc, np.log(np.maximum(env, 1e-9)), 1)[0])
    late = t >= t[-1] / 2
    if slow > GROWTH_MIN and np.abs(r.theta[late] - rest).max() > THETA_FLOOR_RAD:
        return False, slow, None, "slow mode grows"
    tau = np.asarray(r.a["tau_nm"], dtype=float)
    k = FAST_WINDOW
    mean = np.convolve(tau, np.ones(k) / k, mode="valid")
    hp = np.abs(tau[k // 2 : k // 2 + len(mean)] - mean)
    tf = t[k // 2 : k // 2 + len(mean)]
    tcf, envf = _envelope(tf[tf >= SETTLE_S] - SETTLE_S, hp[tf >= SETTLE_S], 0.25)
    fast = float(np.polyfit(tcf, np.log(np.maximum(envf, 1e-9)), 1)[0])
    if fast > -GROWTH_MIN and envf[-1] > FAST_FLOOR_NM:
        return False, slow, fast, "fast mode does not decay"
    return True, slow, fast, "decays"
