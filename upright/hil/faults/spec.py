"""A fault as the scenario file states it: its kind, window, target and
parameters, and the response it expects (the keys are in this package's
docstring, which is their reference)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from upright.rig.config import ConfigError, fill

FRAME_KINDS = ("drop", "duplicate", "reorder", "delay", "corrupt")
SENSOR_KINDS = ("stuck", "saturate", "offset", "gain", "glitch", "out_of_range", "nan")
BUS_KINDS = ("bus_off", "error_passive")
HOOKED = ("sil", "firmware-inproc")  # the ports with test hooks and a restart: host and sim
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
    within_ms: float | None = None  # None: not checked
    latched: bool = True
    zero_torque: bool = True
    clear_at_s: float | None = None  # None: no clear
    clear_refused: bool = False  # the clear must be refused (posture or contact still bad)
    recover: bool = False
    max_dtau_nm: float | None = None  # None: not checked
    saturated: float | None = None  # None: not checked; else the least fraction of the window's ticks at the limit
    int_within_clamp: bool = False
    recover_s: float | None = None  # None: not checked
    max_excursion_rad: float | None = None  # None: not checked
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
    items: object, duration_s: float, placement: str, transport_kind: str, *, sim_clock: bool, prefix: str = "faults"
) -> list[Fault]:
    """The `[[faults]]` list, validated; FaultError names the dotted key.
    placement: Scenario.placement() (the bare library, the firmware in-process,
    sil, pil or external); transport_kind: Scenario.link_kind()."""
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
        if f.kind in BUS_KINDS and placement not in HOOKED:
            raise FaultError(
                f"{key}.kind",
                f"{f.kind} is injected through the host and sim ports' test hooks: "
                'dut.kind = "sil", or "inproc" with the firmware',
            )
        if f.kind == "reset" and placement not in HOOKED:
            raise FaultError(
                f"{key}.kind", 'a reset restarts the firmware: dut.kind = "sil", or "inproc" with the firmware'
            )
        for name in ("within_ms", "max_dtau_nm", "saturated", "recover_s", "max_excursion_rad"):
            v = getattr(ex, name)
            if v is not None and v < 0:
                raise FaultError(f"{key}.expect.{name}", f"must be >= 0, not {v:g} (leave it out: not checked)")
        if ex.clear_at_s is not None and not f.at_s < ex.clear_at_s < duration_s:
            raise FaultError(f"{key}.expect.clear_at_s", f"must come after the onset ({f.at_s:g} s) and within the run")
        if ex.clear_refused and (ex.clear_at_s is None or ex.recover):
            raise FaultError(f"{key}.expect.clear_refused", "needs expect.clear_at_s, and excludes recover")
        if ex.recover and ex.clear_at_s is None and ex.fault != "none":
            raise FaultError(f"{key}.expect.recover", "needs expect.clear_at_s: a FAULT is latched until it is cleared")
        if not isinstance(ex.counts, dict) or not all(
            isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in ex.counts.values()
        ):
            raise FaultError(f"{key}.expect.counts", "must be a table of counter = least value (whole numbers >= 0)")
        if f.kind in FRAME_KINDS and placement == "library":
            raise FaultError(f"{key}.kind", f'a {f.kind} fault needs frames on a link: not dut.link = "direct"')
        if f.kind in FRAME_KINDS and transport_kind != "serial" and ex.fault != "none" and not sim_clock:
            # a CAN node on its own clock: a FAULT's timing in ticks would depend on the
            # host's speed (a SIL node, or an external one started in sim-clock mode,
            # keeps the harness's time through SIM_TICK)
            raise FaultError(
                f"{key}.expect.fault",
                f'on CAN ({transport_kind}) this node keeps its own clock: a frame fault may expect fault = "none" '
                "only; a timed FAULT needs a node on the simulated clock (dut.kind sil, or transport.sim_clock)",
            )
        if f.kind == "nan" and placement != "library":
            raise FaultError(
                f"{key}.kind",
                'the wire carries integer counts: a nan fault needs the bare library (dut.link = "direct")',
            )
        node_only = ex.fault not in ("none", "any") or ex.clear_at_s is not None or ex.counts
        if placement == "library" and node_only:
            raise FaultError(
                f"{key}.expect",
                "FAULT states, clears and counters are the firmware's: on the bare library only "
                'fault = "none" and what the trace shows (max_dtau_nm, saturated, int_within_clamp, '
                "recover_s, max_excursion_rad) can be checked",
            )
        out.append(f)
    starts = [f.at_s for f in out]
    if starts != sorted(starts):
        raise FaultError(prefix, "faults must be listed in the order they start (at_s ascending)")
    return out
