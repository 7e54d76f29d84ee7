"""Faults in the scenario file: what goes wrong, when, and what the node must do.

A scenario's `[[faults]]` list; each fault has a kind, a window (at_s,
duration_s), a target and parameters, and an `[faults.expect]` table with
the response the run asserts:

  kind          what it does                                   target           parameters
  drop          the frames are not sent                        sample           rate (fraction)
  duplicate     each frame is sent twice                       sample           rate
  reorder       each frame swaps with the next one             sample
  delay         the frames arrive late (whole periods)         sample           delay_s, jitter_s
  corrupt       bit flip, bad CRC, or a truncated frame        sample           mode, rate
  stuck         the channel repeats its value at the onset     lc1..lc4, encoder
  saturate      the cell reads its ADC rail                    lc1..lc4
  offset        the cell's force drifts by value newtons       lc1..lc4         value (N)
  gain          the cell's force scales by value               lc1..lc4         value (factor)
  glitch        the encoder jumps by value radians             encoder          value (rad)
  out_of_range  the encoder reads beyond +-pi/2                encoder
  nan           the controller's inputs are NaN (in-process)   theta, toe, heel
  stall         the harness pauses stall_ms of wall time       -                stall_ms
  hold          a fixture holds the body to the plate          body
                (the bench's stand); released at the end
  reset         the DUT is killed and started again            -
  bus_off       the CAN controller reports bus-off, then       -                (SIL --test-hooks: the
                error-active again at the window's end                          HAL path vcan cannot drive)
  error_passive the same with error-passive                    -

Frame faults need a link (dut.kind sil, pil or external, serial or CAN); nan
needs the in-process library (the wire carries integer counts); the rest
work everywhere. In lockstep a node with faults keeps the simulator's clock
(UPR_SIM_TICK over serial, SIM_TICK over CAN; an external node only when
started so: transport.sim_clock), so its watchdog and its counters run on
simulated time and every expectation below is exact, not a race; a CAN
node on its own clock may be given frame faults that expect no FAULT.

expect:
  fault         the FAULT cause the node must report ("watchdog", "stale", "e2e",
                "tilt", "contact", "loop"), "any", "none": it must stay out of FAULT, or
                "idle": it must be IDLE with zero torque from the onset to the clear (a reset:
                a node that restarts never resumes on its own)
  within_ms     the FAULT comes at most this long after the last good tick before the onset
  latched       once in FAULT it stays there (after the fault has ended) until the clear
  zero_torque   the torque is exactly 0 from the FAULT until the clear
  clear_at_s    the harness sends CLEAR_FAULT at this time, and ARM 2 periods later
  clear_refused the node refuses that clear: still FAULT 50 ms after it
  recover       ACTIVE again within 0.1 s of the clear (and the scenario's stand criterion)
  max_dtau_nm   no torque step above this between two ACTIVE ticks, from the onset to
                0.5 s after the fault's end
  saturated     on at least this fraction of the window's ticks the library reports
                saturation (the output clipped, or the integrator held at its clamp by
                the anti-windup: UPR_FLAG_SATURATED, INT_FROZEN, INT_CLAMPED)
  int_within_clamp  the force part K_f tau_f never exceeds the torque limit
  recover_s     after the window, theta is back within 0.01 rad of its final value, for
                good, within this long
  max_excursion_rad  the peak |theta - final| after the window stays below this
  counts        minimum values of the node's counters at the end of the run (UPR_HEALTH
                fields, and rej_unknown, rej_length, rej_crc, rej_seq of UPR_TELEMETRY)
"""

from __future__ import annotations

import dataclasses
import math
import random
import time
from dataclasses import dataclass, field
from typing import Any, Callable

from upright import lib as upright_lib
from upright.rig.config import ConfigError, fill
from upright.rig.rig import Rig, Sample

from .transports.base import Transport

FRAME_KINDS = ("drop", "duplicate", "reorder", "delay", "corrupt")
SENSOR_KINDS = ("stuck", "saturate", "offset", "gain", "glitch", "out_of_range", "nan")
BUS_KINDS = ("bus_off", "error_passive")
KINDS = FRAME_KINDS + SENSOR_KINDS + ("stall", "reset", "hold") + BUS_KINDS
CELLS = ("lc1", "lc2", "lc3", "lc4")
CAUSES = ("watchdog", "tilt", "contact", "stale", "e2e", "loop", "bus_off")
OTHER_EXPECT = ("any", "none", "idle")
CORRUPT_MODES = ("bitflip", "crc", "truncate")
TARGETS = {
    "drop": ("sample",),
    "duplicate": ("sample",),
    "reorder": ("sample",),
    "delay": ("sample",),
    "corrupt": ("sample",),
    "stuck": CELLS + ("encoder",),
    "saturate": CELLS,
    "offset": CELLS,
    "gain": CELLS,
    "glitch": ("encoder",),
    "out_of_range": ("encoder",),
    "nan": ("theta", "toe", "heel"),
    "stall": ("-",),
    "hold": ("body",),
    "reset": ("-",),
    "bus_off": ("-",),
    "error_passive": ("-",),
}
MAX_FAULTS = 10000  # an hour's soak has about 900


class FaultError(ValueError):
    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}")
        self.key, self.msg = key, msg


@dataclass
class Expect:
    fault: str = "any"
    within_ms: float = -1.0  # < 0: not checked
    latched: bool = True
    zero_torque: bool = True
    clear_at_s: float = -1.0  # < 0: no clear
    clear_refused: bool = False  # the clear must be refused (posture or contact still bad)
    recover: bool = False
    max_dtau_nm: float = -1.0  # < 0: not checked
    saturated: float = -1.0  # < 0: not checked; else the least fraction of the window's ticks at the limit
    int_within_clamp: bool = False
    recover_s: float = -1.0  # < 0: not checked
    max_excursion_rad: float = -1.0  # < 0: not checked
    counts: dict[str, Any] = field(default_factory=dict)


@dataclass
class Fault:
    kind: str = ""
    at_s: float = 0.0
    duration_s: float = 0.0  # 0: one period
    target: str = ""  # "" : the kind's first target
    rate: float = 1.0
    mode: str = "bitflip"
    delay_s: float = 0.0
    jitter_s: float = 0.0
    value: float = 0.0
    stall_ms: float = 0.0
    expect: Expect = field(default_factory=Expect)

    def window(self, dt: float) -> tuple[int, int]:
        """[first, end) tick of the fault."""
        k0 = int(round(self.at_s / dt))
        return k0, k0 + max(1, int(round(self.duration_s / dt)))


def parse(
    items: object, duration_s: float, dut_kind: str, transport_kind: str, *, sim_clock: bool, prefix: str = "faults"
) -> list[Fault]:
    """The `[[faults]]` list, validated; FaultError names the dotted key."""
    if not isinstance(items, list) or not all(isinstance(x, dict) for x in items):
        raise FaultError(prefix, "must be a list of tables ([[faults]])")
    if len(items) > MAX_FAULTS:
        raise FaultError(prefix, f"at most {MAX_FAULTS} faults in one scenario, not {len(items)}")
    out: list[Fault] = []
    for i, d in enumerate(items):
        key = f"{prefix}[{i}]"
        f = Fault()
        try:
            fill(f, d, key + ".")
        except ConfigError as e:
            raise FaultError(e.key, str(e).split(": ", 1)[1]) from None
        if f.kind not in KINDS:
            raise FaultError(f"{key}.kind", f"must be one of {', '.join(KINDS)}, not {f.kind!r}")
        f.target = f.target or TARGETS[f.kind][0]
        if f.target not in TARGETS[f.kind]:
            raise FaultError(
                f"{key}.target", f"a {f.kind} fault targets {', '.join(TARGETS[f.kind])}, not {f.target!r}"
            )
        if not 0 <= f.at_s < duration_s:
            raise FaultError(f"{key}.at_s", f"must lie within the run, [0, {duration_s:g}) s, not {f.at_s}")
        if not 0 <= f.duration_s <= duration_s - f.at_s:
            raise FaultError(f"{key}.duration_s", f"must be >= 0 and end within the run, not {f.duration_s}")
        if not 0 < f.rate <= 1:
            raise FaultError(f"{key}.rate", f"must be in (0, 1], not {f.rate}")
        if f.mode not in CORRUPT_MODES:
            raise FaultError(f"{key}.mode", f"must be one of {', '.join(CORRUPT_MODES)}, not {f.mode!r}")
        if not (0 <= f.delay_s <= 0.1 and 0 <= f.jitter_s <= 0.01):
            raise FaultError(f"{key}.delay_s", "delay_s must be in [0, 0.1] s and jitter_s in [0, 0.01] s")
        if not 0 <= f.stall_ms <= 10000:
            raise FaultError(f"{key}.stall_ms", f"must be in [0, 10000] ms, not {f.stall_ms}")
        if f.kind == "gain" and not 0 < f.value < 10:
            raise FaultError(f"{key}.value", f"a gain fault scales by a factor in (0, 10), not {f.value}")
        if f.kind in ("offset", "glitch") and f.value == 0:
            raise FaultError(f"{key}.value", f"a {f.kind} fault needs a value ({'N' if f.kind == 'offset' else 'rad'})")
        ex = f.expect
        if ex.fault not in CAUSES + OTHER_EXPECT:
            raise FaultError(
                f"{key}.expect.fault", f"must be one of {', '.join(CAUSES + OTHER_EXPECT)}, not {ex.fault!r}"
            )
        if f.kind in BUS_KINDS and dut_kind != "sil":
            raise FaultError(
                f"{key}.kind", f'{f.kind} is injected through the SIL host port\'s test hooks: dut.kind = "sil" only'
            )
        if f.kind == "reset" and dut_kind != "sil":
            raise FaultError(f"{key}.kind", 'a reset restarts the DUT\'s process: dut.kind = "sil" only so far')
        if ex.clear_at_s >= 0 and not f.at_s < ex.clear_at_s < duration_s:
            raise FaultError(f"{key}.expect.clear_at_s", f"must come after the onset ({f.at_s:g} s) and within the run")
        if ex.clear_refused and (ex.clear_at_s < 0 or ex.recover):
            raise FaultError(f"{key}.expect.clear_refused", "needs expect.clear_at_s, and excludes recover")
        if ex.recover and ex.clear_at_s < 0 and ex.fault != "none":
            raise FaultError(f"{key}.expect.recover", "needs expect.clear_at_s: a FAULT is latched until it is cleared")
        if not isinstance(ex.counts, dict) or not all(
            isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in ex.counts.values()
        ):
            raise FaultError(f"{key}.expect.counts", "must be a table of counter = least value (whole numbers >= 0)")
        if f.kind in FRAME_KINDS and dut_kind == "inproc":
            raise FaultError(f"{key}.kind", f"a {f.kind} fault needs frames on a link: dut.kind sil, pil or external")
        if f.kind in FRAME_KINDS and transport_kind != "serial" and ex.fault != "none" and not sim_clock:
            # a CAN node on its own clock: a FAULT's timing in ticks would depend on the
            # host's speed (a SIL node, or an external one started in sim-clock mode,
            # keeps the harness's time through SIM_TICK)
            raise FaultError(
                f"{key}.expect.fault",
                f'on CAN ({transport_kind}) this node keeps its own clock: a frame fault may expect fault = "none" '
                "only; a timed FAULT needs a node on the simulated clock (dut.kind sil, or transport.sim_clock)",
            )
        if f.kind == "nan" and dut_kind != "inproc":
            raise FaultError(f"{key}.kind", 'the wire carries integer counts: a nan fault needs dut.kind = "inproc"')
        node_only = ex.fault not in ("none", "any") or ex.clear_at_s >= 0 or ex.counts
        if dut_kind == "inproc" and node_only:
            raise FaultError(
                f"{key}.expect",
                "FAULT states, clears and counters are the firmware's: in-process only "
                'fault = "none" and what the trace shows (max_dtau_nm, saturated, int_within_clamp, '
                "recover_s, max_excursion_rad) can be checked",
            )
        out.append(f)
    starts = [f.at_s for f in out]
    if starts != sorted(starts):
        raise FaultError(prefix, "faults must be listed in the order they start (at_s ascending)")
    return out


class Injector:
    """Applies a scenario's faults tick by tick: to the sample (sensor faults),
    to the sample's bytes on the link (frame faults), and to the harness (stall,
    and the clear/arm commands of the expectations). Random choices (rate,
    jitter, which bit) come from the scenario's seed: a run replays exactly."""

    def __init__(
        self, faults: list[Fault], dt: float, seed: int, rig: Rig, on_reset: Callable[[], None] | None = None
    ) -> None:
        self.faults, self.dt, self.rig, self.on_reset = faults, dt, rig, on_reset
        self.rng = random.Random(seed * 7919 + 17)
        self.windows = [f.window(dt) for f in faults]
        self._now: list[tuple[Fault, int]] = []  # (fault, index) active at tick self.k
        self._next = 0  # the first fault not started yet
        self.k = -1
        self.held: dict[int, int] = {}  # fault index -> the value held by a stuck fault
        self.frames_from, self.frames_until = 1 << 62, -(1 << 62)  # the frame faults' span so far, in ticks
        self.delayed: list[tuple[int, bytes]] = []  # (due tick, raw bytes)
        self.swap: bytes | None = None  # reorder: the frame waiting for the next one
        # where a corruption lands in the link's frame: the link's own layout
        # (Transport.frame_layout; the runner sets the link's), MAVLink's by default
        self.layout: tuple[int, int, int] = Transport.frame_layout
        self.events: list[tuple[float, str, str]] = []  # (t_s, kind, what)
        self.hold_ends: list[int] = []  # the end ticks of the holds in force
        self.commands: dict[
            int, list[str | int]
        ] = {}  # tick -> the commands to send before its sample: "clear", "arm", or a code
        for i, f in enumerate(faults):
            if f.expect.clear_at_s >= 0:
                kc = int(round(f.expect.clear_at_s / dt))
                self.commands.setdefault(kc, []).append("clear")
                self.commands.setdefault(kc + 2, []).append("arm")
            if f.kind in BUS_KINDS:
                a, b = self.windows[i]
                self.commands.setdefault(a, []).append(0xF1 if f.kind == "bus_off" else 0xF2)
                self.commands.setdefault(b, []).append(0xF3)

    def frames_unsettled(self, k: int, after: int = 10) -> bool:
        """A frame fault is on at tick k, or ended fewer than `after` ticks ago:
        the node may reject an intact frame now (over CAN, the first after a gap
        beyond MaxDeltaCounter, or after a swap, is a wrong sequence)."""
        assert k == self.k, "frames_unsettled() answers for the current tick only"
        return self.frames_from <= k < self.frames_until + after

    def active(self, k: int) -> list[tuple[Fault, int]]:
        """The faults whose window holds tick k, the tick begin_tick started."""
        assert k == self.k, "active() answers for the current tick only"
        return self._now

    # ---------------------------------------------------------------- per tick

    def begin_tick(self, k: int) -> list[str | int]:
        """Start tick k: a stall or a reset happens now; returns the commands
        ("clear", "arm", or a test-hook code) to send before this tick's sample."""
        self.k = k
        if self.hold_ends and min(self.hold_ends) <= k:
            self.hold_ends = [e for e in self.hold_ends if e > k]
            if not self.hold_ends:
                self.events.append((k * self.dt, "hold", "released"))
                self.rig.hold(False)
        # the faults are listed by their start: keep the ones still running, add the ones
        # starting now (once per tick, not a scan of every fault: a soak has hundreds)
        self._now = [(f, i) for f, i in self._now if k < self.windows[i][1]]
        while self._next < len(self.faults) and self.windows[self._next][0] <= k:
            i = self._next
            if k < self.windows[i][1]:
                self._now.append((self.faults[i], i))
                if self.faults[i].kind in FRAME_KINDS:
                    self.frames_from = min(self.frames_from, k)
                    self.frames_until = max(self.frames_until, self.windows[i][1])
            self._next += 1
        for f, i in self._now:
            if f.kind == "stall" and k == self.windows[i][0]:
                self.events.append((k * self.dt, "stall", f"{f.stall_ms:g} ms"))
                time.sleep(f.stall_ms / 1000.0)
            if f.kind == "hold" and k == self.windows[i][0]:
                self.events.append((k * self.dt, "hold", "the body held to the plate"))
                self.rig.hold(True)
                self.hold_ends.append(self.windows[i][1])
            if f.kind == "reset" and k == self.windows[i][0] and self.on_reset is not None:
                self.events.append((k * self.dt, "reset", "killed and restarted"))
                self.on_reset()
        return self.commands.get(k, [])

    def sample(self, s: Sample) -> Sample:
        """The sample as the faulty sensors report it."""
        enc, lc = s.encoder_count, list(s.loadcell_counts)
        cal = self.rig.calibration
        for f, i in self.active(self.k):
            if f.kind not in SENSOR_KINDS or f.kind == "nan":
                continue
            if f.target == "encoder":
                if f.kind == "stuck":
                    enc = self.held.setdefault(i, enc)
                elif f.kind == "glitch":
                    enc = enc + int(round(f.value / self.rig.enc_res))
                elif f.kind == "out_of_range":
                    enc = int(math.copysign(self.rig.cfg.robot.encoder.counts_per_rev // 4 + 64, enc or 1))
            else:
                c = CELLS.index(f.target)
                if f.kind == "stuck":
                    lc[c] = self.held.setdefault(i, lc[c])
                elif f.kind == "saturate":
                    lc[c] = cal.max_count
                elif f.kind in ("offset", "gain"):
                    force = (lc[c] - cal.zero_count) * cal.n_per_count
                    force = force + f.value if f.kind == "offset" else force * f.value
                    lc[c] = min(cal.max_count, max(0, int(round(force / cal.n_per_count)) + cal.zero_count))
        if enc == s.encoder_count and lc == list(s.loadcell_counts):
            return s
        return dataclasses.replace(s, encoder_count=enc, loadcell_counts=(lc[0], lc[1], lc[2], lc[3]))

    def decoded(self, values: tuple[float, float, float]) -> tuple[float, float, float]:
        """In-process: the controller's inputs (theta, F_T, F_H), NaN where a nan fault says."""
        th, ft, fh = values
        for f, _ in self.active(self.k):
            if f.kind == "nan":
                th = math.nan if f.target == "theta" else th
                ft = math.nan if f.target == "toe" else ft
                fh = math.nan if f.target == "heel" else fh
        return th, ft, fh

    def frames(self, raw: bytes) -> list[bytes]:
        """The byte strings to write for this tick's sample frame: the link's tx_filter."""
        k = self.k
        out = [b for due, b in self.delayed if due <= k]
        self.delayed = [(due, b) for due, b in self.delayed if due > k]
        if self.swap is not None:
            held, self.swap = self.swap, None
            out += [raw, held]  # the reorder: this frame overtakes the one held back
            return out
        for f, _ in self.active(k):
            if f.kind not in FRAME_KINDS or self.rng.random() >= f.rate:
                continue
            if f.kind == "drop":
                self.events.append((k * self.dt, "drop", ""))
                return out
            if f.kind == "duplicate":
                return out + [raw, raw]
            if f.kind == "reorder":
                self.swap = raw
                return out
            if f.kind == "delay":
                d = f.delay_s + self.rng.uniform(0.0, f.jitter_s)
                self.delayed.append((k + max(1, int(round(d / self.dt))), raw))
                return out
            if f.kind == "corrupt":
                b = bytearray(raw)
                lo, hi, crc_at = self.layout
                if f.mode == "bitflip":
                    pos = self.rng.randrange(lo, len(b) + hi)  # a payload bit: the CRC must catch it
                    b[pos] ^= 1 << self.rng.randrange(8)
                elif f.mode == "crc":
                    b[crc_at] ^= 0xFF
                else:  # truncate: the frame ends early (MAVLink: the parser reads into the next; CAN: a short DLC)
                    b = b[: max(1, len(b) // 2)]
                return out + [bytes(b)]
        return out + [raw]


# -------------------------------------------------------------------- checks


def evaluate(
    faults: list[Fault],
    cols: dict[str, Any],
    dt: float,
    counters: dict[str, Any],
    causes: list[Any],
    state_fault: int,
    state_active: int,
    state_idle: int = 1,
    torque_limit_nm: float = math.inf,
) -> list[dict[str, Any]]:
    """Each fault's expectations against the run: a row per fault with what
    was expected, what was measured, and whether it passed."""
    import numpy as np

    t, state, tau = cols["t_s"], cols["state"].astype(int), cols["tau_nm"]
    n = len(t)
    rows = []
    for i, f in enumerate(faults):
        e = f.expect
        k0, k1 = f.window(dt)
        checks = []
        if k0 >= n:
            rows.append(
                {
                    "fault": i,
                    "kind": f.kind,
                    "at_s": f.at_s,
                    "passed": False,
                    "checks": [
                        {"check": "reached", "expected": f"tick {k0}", "measured": f"run ended at {n}", "passed": False}
                    ],
                }
            )
            continue
        kc = int(round(e.clear_at_s / dt)) if e.clear_at_s >= 0 else n
        # this fault's reach: until the next fault starts, and for "none" at most 0.5 s past its end
        later = [g.window(dt)[0] for g in faults if g.at_s > f.at_s]
        reach = min([n] + later)
        if e.fault == "none":
            reach = min(reach, k1 + int(round(0.5 / dt)))
        in_fault = np.nonzero(state[k0:reach] == state_fault)[0]
        kf = k0 + int(in_fault[0]) if in_fault.size else None
        if e.fault == "idle":
            after_reset = slice(k0 + 1, min(kc, n))  # the tick of the reset itself may still answer from before it
            ok_state = bool(np.all(state[after_reset] == state_idle)) if kc > k0 + 1 else False
            ok_tau = bool(np.all(tau[after_reset] == 0.0)) if kc > k0 + 1 else False
            checks.append(
                {
                    "check": "IDLE",
                    "expected": "IDLE, torque exactly 0, until the ARM",
                    "measured": f"states {sorted(set(int(x) for x in state[after_reset]))}, max |tau| "
                    f"{float(np.abs(tau[after_reset]).max()) if kc > k0 + 1 else 0:.3g}",
                    "passed": ok_state and ok_tau,
                }
            )
        elif e.fault == "none":
            checks.append(
                {
                    "check": "no FAULT",
                    "expected": f"none until {t[reach - 1]:.3f} s",
                    "measured": "never" if kf is None else f"FAULT at {t[kf]:.4f} s",
                    "passed": kf is None,
                }
            )
        else:
            checks.append(
                {
                    "check": "FAULT",
                    "expected": e.fault,
                    "measured": "none" if kf is None else f"at {t[kf]:.4f} s, causes {sorted(set(causes)) or ['?']}",
                    "passed": bool(kf is not None and (e.fault == "any" or e.fault in causes)),
                }
            )
            if e.within_ms >= 0:
                lat = None if kf is None else (t[kf] - t[max(0, k0 - 1)]) * 1000.0
                checks.append(
                    {
                        "check": "latency",
                        "expected": f"<= {e.within_ms:g} ms after the last good tick",
                        "measured": "no FAULT" if lat is None else f"{lat:.1f} ms",
                        "passed": bool(lat is not None and lat <= e.within_ms + 1e-6),
                    }
                )
            if kf is not None and e.latched:
                seg = state[kf : min(kc, n)]
                ok = bool(np.all(seg == state_fault))
                checks.append(
                    {
                        "check": "latched",
                        "expected": "FAULT until the clear",
                        "measured": "held"
                        if ok
                        else f"left FAULT at {t[kf + int(np.argmax(seg != state_fault))]:.4f} s",
                        "passed": ok,
                    }
                )
            if kf is not None and e.zero_torque:
                seg = tau[kf : min(kc, n)]
                worst = float(np.abs(seg).max()) if seg.size else 0.0
                checks.append(
                    {
                        "check": "zero torque",
                        "expected": "exactly 0 in FAULT",
                        "measured": f"max |tau| {worst:.3g}",
                        "passed": bool(worst == 0.0),
                    }
                )
        if e.clear_refused:
            seg = state[kc : min(n, kc + int(round(0.05 / dt)) + 1)] if kc < n else np.array([])
            ok = bool(seg.size) and bool(np.all(seg == state_fault))
            checks.append(
                {
                    "check": "clear refused",
                    "expected": "FAULT 50 ms after the clear",
                    "measured": "still FAULT" if ok else "not FAULT" if seg.size else "the run ended",
                    "passed": ok,
                }
            )
        if e.recover and kc < n:
            after = np.nonzero(state[kc : min(n, kc + int(round(0.1 / dt)) + 1)] == state_active)[0]
            checks.append(
                {
                    "check": "recover",
                    "expected": "ACTIVE within 0.1 s of the clear",
                    "measured": f"ACTIVE at {t[kc + int(after[0])]:.4f} s" if after.size else "not ACTIVE",
                    "passed": bool(after.size),
                }
            )
        elif e.recover:
            checks.append(
                {"check": "recover", "expected": "a clear within the run", "measured": "the run ended", "passed": False}
            )
        if e.max_dtau_nm >= 0:
            hi = min(n, k1 + int(round(0.5 / dt)))
            a = slice(max(1, k0), hi)
            both = (state[a] == state_active) & (state[max(0, k0 - 1) : hi - 1] == state_active)
            steps = np.abs(np.diff(tau[max(0, k0 - 1) : hi]))[both] if hi > k0 else np.array([])
            worst = float(steps.max()) if steps.size else 0.0
            checks.append(
                {
                    "check": "torque step",
                    "expected": f"<= {e.max_dtau_nm:g} N m",
                    "measured": f"{worst:.4g} N m",
                    "passed": bool(worst <= e.max_dtau_nm),
                }
            )
        checks += _saturation_checks(e, cols, k0, k1, torque_limit_nm)
        for name, least in sorted(e.counts.items()):
            got = counters.get(name)
            checks.append(
                {
                    "check": f"count {name}",
                    "expected": f">= {least}",
                    "measured": "not reported" if got is None else str(got),
                    "passed": bool(got is not None and got >= least),
                }
            )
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


# a command at its limit: within the wire's resolution (CAN's 1e-4 N m) of it
LIMIT_TOL_NM = 1.5e-4
# the library's own flags (its binding reads them from the library)
SATURATION_FLAGS = upright_lib.FLAGS["SATURATED"] | upright_lib.FLAGS["INT_FROZEN"] | upright_lib.FLAGS["INT_CLAMPED"]
SETTLED_RAD = 0.01  # recovered: within this of the final angle, for good


def _saturation_checks(e: Expect, cols: dict[str, Any], k0: int, k1: int, limit: float) -> list[dict[str, Any]]:
    """Check 10: saturated through the window, the integrator within its
    clamp, and after the window the recovery: how long until theta is back
    within SETTLED_RAD of its final value for good, and the peak excursion."""
    import numpy as np

    t, theta, tau_f, flags = cols["t_s"], cols["theta_rad"], cols["tau_force_nm"], cols["flags"].astype(int)
    n = len(t)
    out: list[dict[str, Any]] = []
    if e.saturated >= 0:
        at = (flags[k0 : min(k1, n)] & SATURATION_FLAGS) != 0
        frac = float(at.mean()) if at.size else 0.0
        out.append(
            {
                "check": "saturated",
                "expected": f">= {e.saturated:.0%} of the window's ticks (clipped, or the integrator at its clamp)",
                "measured": f"{frac:.1%} of {at.size}",
                "passed": bool(at.size and frac >= e.saturated),
            }
        )
    if e.int_within_clamp:
        seg = np.abs(tau_f[k0:])
        seg = seg[np.isfinite(seg)]
        worst = float(seg.max()) if seg.size else 0.0
        out.append(
            {
                "check": "integrator within its clamp",
                "expected": f"|K_f tau_f| <= {limit:g} N m",
                "measured": f"max {worst:.4g} N m",
                "passed": bool(worst <= limit + LIMIT_TOL_NM),
            }
        )
    if e.recover_s < 0 and e.max_excursion_rad < 0:
        return out
    dt = float(t[1] - t[0]) if n > 1 else 1.0
    if n < k1 + int(round(1.0 / dt)):
        out.append(
            {
                "check": "recovery",
                "expected": "a second of run after the window",
                "measured": "the run ended",
                "passed": False,
            }
        )
        return out
    final = float(theta[n - int(round(1.0 / dt)) :].mean())  # the last second
    after = theta[k1:] - final
    off = np.nonzero(np.abs(after) > SETTLED_RAD)[0]
    settled_at = int(off[-1]) + 1 if off.size else 0
    settled = settled_at < after.size
    rec_s = settled_at * dt
    peak = float(np.max(np.abs(after)))
    if e.recover_s >= 0:
        out.append(
            {
                "check": "recovery time",
                "expected": f"within {SETTLED_RAD} rad of the final {final:+.4f} rad for good, in <= {e.recover_s:g} s",
                "measured": f"{rec_s:.3f} s" if settled else "never settled",
                "passed": bool(settled and rec_s <= e.recover_s),
            }
        )
    if e.max_excursion_rad >= 0:
        out.append(
            {
                "check": "excursion after the release",
                "expected": f"peak |theta - final| <= {e.max_excursion_rad:g} rad",
                "measured": f"{peak:.4f} rad",
                "passed": bool(peak <= e.max_excursion_rad),
            }
        )
    return out
