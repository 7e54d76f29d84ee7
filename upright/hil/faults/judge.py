"""Each fault's expectations against the run: one checker per expectation,
each giving rows of what was expected, what was measured, and whether it
passed."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from upright import lib as upright_lib

from .spec import Expect, Fault

# a command at its limit: within the wire's resolution (CAN's 1e-4 N m) of it
LIMIT_TOL_NM = 1.5e-4
# the library's own flags (its binding reads them from the library)
SATURATION_FLAGS = upright_lib.FLAGS["SATURATED"] | upright_lib.FLAGS["INT_FROZEN"] | upright_lib.FLAGS["INT_CLAMPED"]
SETTLED_RAD = 0.01  # recovered: within this of the final angle, for good

Row = dict[str, Any]


def _row(check: str, expected: str, measured: str, passed: bool) -> Row:
    return {"check": check, "expected": expected, "measured": measured, "passed": bool(passed)}


@dataclass
class Window:
    """One fault seen in the run: its ticks, the run's columns and what the
    node reported, and the states the checks compare with."""

    f: Fault
    cols: dict[str, Any]
    dt: float
    k0: int  # the fault's first tick
    k1: int  # its end
    kc: int  # the clear's tick (n without one)
    n: int  # the run's ticks
    reach: int  # until the next fault starts (for "none" at most 0.5 s past its end)
    kf: int | None  # the first FAULT tick within the reach
    counters: dict[str, Any]
    causes: list[Any]
    state_fault: int
    state_active: int
    state_idle: int
    torque_limit_nm: float

    @property
    def e(self) -> Expect:
        return self.f.expect

    @property
    def t(self) -> Any:
        return self.cols["t_s"]

    @property
    def state(self) -> Any:
        return self.cols["state"].astype(int)

    @property
    def tau(self) -> Any:
        return self.cols["tau_nm"]


def idle_check(w: Window) -> list[Row]:
    """fault = "idle": IDLE with zero torque from the onset to the clear."""
    if w.e.fault != "idle":
        return []
    state, tau = w.state, w.tau
    after_reset = slice(w.k0 + 1, min(w.kc, w.n))  # the tick of the reset itself may still answer from before it
    some = w.kc > w.k0 + 1
    ok_state = bool(np.all(state[after_reset] == w.state_idle)) if some else False
    ok_tau = bool(np.all(tau[after_reset] == 0.0)) if some else False
    return [
        _row(
            "IDLE",
            "IDLE, torque exactly 0, until the ARM",
            f"states {sorted(set(int(x) for x in state[after_reset]))}, max |tau| "
            f"{float(np.abs(tau[after_reset]).max()) if some else 0:.3g}",
            ok_state and ok_tau,
        )
    ]


def no_fault_check(w: Window) -> list[Row]:
    """fault = "none": no FAULT within the fault's reach."""
    if w.e.fault != "none":
        return []
    t = w.t
    return [
        _row(
            "no FAULT",
            f"none until {t[w.reach - 1]:.3f} s",
            "never" if w.kf is None else f"FAULT at {t[w.kf]:.4f} s",
            w.kf is None,
        )
    ]


def fault_check(w: Window) -> list[Row]:
    """fault = a cause or "any": the FAULT, and within_ms, latched, zero_torque."""
    e, t, kf = w.e, w.t, w.kf
    if e.fault in ("idle", "none"):
        return []
    out = [
        _row(
            "FAULT",
            e.fault,
            "none" if kf is None else f"at {t[kf]:.4f} s, causes {sorted(set(w.causes)) or ['?']}",
            kf is not None and (e.fault == "any" or e.fault in w.causes),
        )
    ]
    if e.within_ms is not None:
        lat = None if kf is None else (t[kf] - t[max(0, w.k0 - 1)]) * 1000.0
        out.append(
            _row(
                "latency",
                f"<= {e.within_ms:g} ms after the last good tick",
                "no FAULT" if lat is None else f"{lat:.1f} ms",
                lat is not None and lat <= e.within_ms + 1e-6,
            )
        )
    if kf is not None and e.latched:
        seg = w.state[kf : min(w.kc, w.n)]
        ok = bool(np.all(seg == w.state_fault))
        left = "held" if ok else f"left FAULT at {t[kf + int(np.argmax(seg != w.state_fault))]:.4f} s"
        out.append(_row("latched", "FAULT until the clear", left, ok))
    if kf is not None and e.zero_torque:
        seg = w.tau[kf : min(w.kc, w.n)]
        worst = float(np.abs(seg).max()) if seg.size else 0.0
        out.append(_row("zero torque", "exactly 0 in FAULT", f"max |tau| {worst:.3g}", worst == 0.0))
    return out


def clear_refused_check(w: Window) -> list[Row]:
    if not w.e.clear_refused:
        return []
    kc, n = w.kc, w.n
    seg = w.state[kc : min(n, kc + int(round(0.05 / w.dt)) + 1)] if kc < n else np.array([])
    ok = bool(seg.size) and bool(np.all(seg == w.state_fault))
    measured = "still FAULT" if ok else "not FAULT" if seg.size else "the run ended"
    return [_row("clear refused", "FAULT 50 ms after the clear", measured, ok)]


def recover_check(w: Window) -> list[Row]:
    if not w.e.recover:
        return []
    kc, n = w.kc, w.n
    if kc >= n:
        return [_row("recover", "a clear within the run", "the run ended", False)]
    after = np.nonzero(w.state[kc : min(n, kc + int(round(0.1 / w.dt)) + 1)] == w.state_active)[0]
    measured = f"ACTIVE at {w.t[kc + int(after[0])]:.4f} s" if after.size else "not ACTIVE"
    return [_row("recover", "ACTIVE within 0.1 s of the clear", measured, bool(after.size))]


def torque_step_check(w: Window) -> list[Row]:
    e, k0, state, tau = w.e, w.k0, w.state, w.tau
    if e.max_dtau_nm is None:
        return []
    hi = min(w.n, w.k1 + int(round(0.5 / w.dt)))
    a = slice(max(1, k0), hi)
    both = (state[a] == w.state_active) & (state[max(0, k0 - 1) : hi - 1] == w.state_active)
    steps = np.abs(np.diff(tau[max(0, k0 - 1) : hi]))[both] if hi > k0 else np.array([])
    worst = float(steps.max()) if steps.size else 0.0
    return [_row("torque step", f"<= {e.max_dtau_nm:g} N m", f"{worst:.4g} N m", worst <= e.max_dtau_nm)]


def saturation_check(w: Window) -> list[Row]:
    """saturated through the window, and the integrator within its clamp."""
    e, k0 = w.e, w.k0
    flags = w.cols["flags"].astype(int)
    out = []
    if e.saturated is not None:
        at = (flags[k0 : min(w.k1, w.n)] & SATURATION_FLAGS) != 0
        frac = float(at.mean()) if at.size else 0.0
        out.append(
            _row(
                "saturated",
                f">= {e.saturated:.0%} of the window's ticks (clipped, or the integrator at its clamp)",
                f"{frac:.1%} of {at.size}",
                bool(at.size and frac >= e.saturated),
            )
        )
    if e.int_within_clamp:
        seg = np.abs(w.cols["tau_force_nm"][k0:])
        seg = seg[np.isfinite(seg)]
        worst = float(seg.max()) if seg.size else 0.0
        out.append(
            _row(
                "integrator within its clamp",
                f"|K_f tau_f| <= {w.torque_limit_nm:g} N m",
                f"max {worst:.4g} N m",
                worst <= w.torque_limit_nm + LIMIT_TOL_NM,
            )
        )
    return out


def recovery_check(w: Window) -> list[Row]:
    """After the window: how long until theta is back within SETTLED_RAD of
    its final value for good (recover_s), and the peak excursion."""
    e, t, theta, n, k1 = w.e, w.t, w.cols["theta_rad"], w.n, w.k1
    if e.recover_s is None and e.max_excursion_rad is None:
        return []
    dt = float(t[1] - t[0]) if n > 1 else 1.0
    if n < k1 + int(round(1.0 / dt)):
        return [_row("recovery", "a second of run after the window", "the run ended", False)]
    final = float(theta[n - int(round(1.0 / dt)) :].mean())  # the last second
    after = theta[k1:] - final
    off = np.nonzero(np.abs(after) > SETTLED_RAD)[0]
    settled_at = int(off[-1]) + 1 if off.size else 0
    settled = settled_at < after.size
    rec_s = settled_at * dt
    peak = float(np.max(np.abs(after)))
    out = []
    if e.recover_s is not None:
        out.append(
            _row(
                "recovery time",
                f"within {SETTLED_RAD} rad of the final {final:+.4f} rad for good, in <= {e.recover_s:g} s",
                f"{rec_s:.3f} s" if settled else "never settled",
                settled and rec_s <= e.recover_s,
            )
        )
    if e.max_excursion_rad is not None:
        out.append(
            _row(
                "excursion after the release",
                f"peak |theta - final| <= {e.max_excursion_rad:g} rad",
                f"{peak:.4f} rad",
                peak <= e.max_excursion_rad,
            )
        )
    return out


def counts_check(w: Window) -> list[Row]:
    out = []
    for name, least in sorted(w.e.counts.items()):
        got = w.counters.get(name)
        out.append(
            _row(
                f"count {name}",
                f">= {least}",
                "not reported" if got is None else str(got),
                got is not None and got >= least,
            )
        )
    return out


# in the order their rows appear
CHECKERS: list[Callable[[Window], list[Row]]] = [
    idle_check,
    no_fault_check,
    fault_check,
    clear_refused_check,
    recover_check,
    torque_step_check,
    saturation_check,
    recovery_check,
    counts_check,
]


def evaluate(
    faults: Sequence[Fault],
    cols: dict[str, Any],
    dt: float,
    counters: dict[str, Any],
    causes: list[Any],
    state_fault: int,
    state_active: int,
    state_idle: int = 1,
    torque_limit_nm: float = math.inf,
) -> list[Row]:
    """Each fault's expectations against the run: a row per fault with what
    was expected, what was measured, and whether it passed."""
    t, state = cols["t_s"], cols["state"].astype(int)
    n = len(t)
    rows = []
    for i, f in enumerate(faults):
        e = f.expect
        k0, k1 = f.window(dt)
        if k0 >= n:
            reached = _row("reached", f"tick {k0}", f"run ended at {n}", False)
            rows.append({"fault": i, "kind": f.kind, "at_s": f.at_s, "passed": False, "checks": [reached]})
            continue
        kc = int(round(e.clear_at_s / dt)) if e.clear_at_s is not None else n
        later = [g.window(dt)[0] for g in faults if g.at_s > f.at_s]
        reach = min([n] + later)
        if e.fault == "none":
            reach = min(reach, k1 + int(round(0.5 / dt)))
        in_fault = np.nonzero(state[k0:reach] == state_fault)[0]
        kf = k0 + int(in_fault[0]) if in_fault.size else None
        w = Window(
            f, cols, dt, k0, k1, kc, n, reach, kf, counters, causes, state_fault, state_active, state_idle,
            torque_limit_nm,
        )  # fmt: skip
        checks = [row for checker in CHECKERS for row in checker(w)]
        rows.append(
            {
                "fault": i,
                "kind": f.kind,
                "target": f.target,
                "at_s": f.at_s,
                "duration_s": f.duration_s,
                "passed": bool(all(c["passed"] for c in checks)),
                "checks": checks,
            }
        )
    return rows
