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
  nan           the controller's inputs are NaN (bare library) theta, toe, heel
  stall         the harness pauses stall_ms of wall time       -                stall_ms
  hold          a fixture holds the body to the plate          body
                (the bench's stand); released at the end
  reset         the DUT is killed and started again            -
  bus_off       the CAN controller reports bus-off, then       -                (the host and sim ports'
                error-active again at the window's end                          test hooks: the HAL path
                                                                                vcan cannot drive)
  error_passive the same with error-passive                    -

Frame faults need a link (any placement but the bare library, dut.link =
"direct"); nan needs the bare library (the wire carries integer counts);
reset and the bus states need the host or sim port (dut.kind sil, or inproc
with the firmware); the rest work everywhere. In lockstep a node with faults keeps the simulator's clock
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

from .inject import Injector
from .judge import LIMIT_TOL_NM, SATURATION_FLAGS, SETTLED_RAD, evaluate
from .spec import (
    BUS_KINDS,
    CAUSES,
    CELLS,
    CORRUPT_MODES,
    FRAME_KINDS,
    KINDS,
    MAX_FAULTS,
    OTHER_EXPECT,
    SENSOR_KINDS,
    TARGETS,
    Expect,
    Fault,
    FaultError,
    parse,
)

__all__ = [
    "BUS_KINDS",
    "CAUSES",
    "CELLS",
    "CORRUPT_MODES",
    "FRAME_KINDS",
    "KINDS",
    "LIMIT_TOL_NM",
    "MAX_FAULTS",
    "OTHER_EXPECT",
    "SATURATION_FLAGS",
    "SENSOR_KINDS",
    "SETTLED_RAD",
    "TARGETS",
    "Expect",
    "Fault",
    "FaultError",
    "Injector",
    "evaluate",
    "parse",
]
