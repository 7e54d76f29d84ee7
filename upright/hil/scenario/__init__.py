"""Scenario files: one TOML file says everything about a run, in SI units.

Sections and keys (every key has a default; the defaults are the paper's
experiment: the default robot, gains 2.5 / 1.5 / 0.01 at 1 ms, a 0.3 rad
slope held 10 s, then level again):

  [robot]        body_mass_kg, body_com_m, body_inertia_kgm2, body_height_m, foot_mass_kg,
                 toe_m, heel_m, foot_com_m, foot_com_height_m, ankle_height_m,
                 friction, and subsections [robot.motor], [robot.encoder], [robot.loadcell]
                 (see upright/rig/config.py)
  [controller]   kp, kd, kf, theta_d_rad, variant ("fixed" | "float"), compensate_asymmetry,
                 torque_limit_nm, rate_cutoff_hz, theta_limit_rad, contact_min_n, watchdog_ms,
                 gain_check (true: the firmware refuses gains that fail Theorem 1), mode ("pdf" |
                 "force_only"), and [controller.model] (the robot as the controller believes it:
                 body_mass_kg, body_com_m, body_inertia_kgm2, foot_mass_kg, toe_m, heel_m,
                 foot_com_m; unset: the rig's)
  [environment]  fx_n, fy_n (constant force at the body's CoG: + toward the toe, + up),
                 ramp_s (the force builds up over ramp_s), gravity_mps2,
                 pushes = [{t_s, duration_s, fx_n, fy_n}, ...]
  [scenario]     name, description, duration_s, plate = [[t_s, angle_rad], ...] (+ raises
                 the toe), seed, tolerance_rad (0.05), expect ("stand" | "fall" | "offset":
                 stands, but off theta_f by more than the tolerance | "fault": judged by the
                 node's responses to [[faults]] alone),
                 loop ("lockstep" | "realtime"), theta0_rad
  [dut]          kind: "inproc" | "sil" | "pil" | "external"; binary, image (paths), timeout_s;
                 link (inproc only: the firmware's app in this process over "mavlink" (the
                 default) or "can" in memory, or "direct": the bare library called, no frames);
                 defect, defect_at_s (the bare library only: a broken controller, for negative
                 controls);
                 params = {NAME = value} (node parameters over the scenario's, firmware/app/upr_params.def)
  [rig]          plate_length_m, plate_pivot_x_m, plate_blend_s, dt_s (control period), substeps,
                 velocity_iterations, position_iterations (Box2D), sensor_delay_s (transport delay
                 of the samples to the controller, whole periods), centred_torque (each Box2D
                 step gets its held torque's impulse at the step's centre, not its start)
  [transport]    kind: "serial" | "socketcan" | any other python-can interface (e.g. "slcan");
                 device ("pty", a tty path, or "tcp:HOST:PORT") for serial, or "socket" (a SIL
                 node on a UNIX socket pair: SITL's serial port as a socket); spin_us (a SIL
                 node, and the harness on a socket pair, reads without sleeping this long
                 before it waits: lockstep without wake-ups, a core busy meanwhile); channel, bitrate
                 for CAN; host ("HOST:PORT") for socketcand; log ("auto" | "asc" | "blf" | "none");
                 mav_key (MAVLink 2 signing: 64 hex digits; the harness signs, a SIL node is given it);
                 sim_clock (an external node started in sim-clock mode: the harness keeps its
                 time with SIM_TICK or UPR_SIM_TICK; a SIL or PIL node's mode the harness chooses)
  [[faults]]     what goes wrong, when, and the response expected: upright/hil/faults/

An unknown key, a wrong type or an impossible value raises ScenarioError
naming the dotted key, before anything starts.
"""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path
from typing import Any

from upright.rig.config import ConfigError, fill

from .check import validate
from .plan import ControllerPlan, DutPlan, LinkPlan, Plan, RigPlan, RunPlan, resolve
from .sections import (
    DEFECTS,
    MAX_DURATION_S,
    SCENARIO_DIR,
    ControllerSection,
    DutSection,
    ModelSection,
    RigSection,
    Scenario,
    ScenarioError,
    ScenarioSection,
    TransportSection,
    effective_pd,
    failed_conditions,
)


def from_dict(data: dict[str, Any], source: str = "<dict>") -> Scenario:
    from .. import faults as fl

    sc = Scenario(source=source)
    rest = {k: v for k, v in data.items() if k != "faults"}
    try:
        fill(sc, rest, "")
    except ConfigError as e:
        raise ScenarioError(e.key, str(e).split(": ", 1)[1]) from None
    validate(sc)
    if "faults" in data:
        try:
            sc.faults = fl.parse(
                data["faults"],
                sc.scenario.duration_s,
                sc.placement(),
                sc.link_kind(),
                sim_clock=sc.keeps_sim_clock(with_faults=True),
            )
        except fl.FaultError as e:
            raise ScenarioError(e.key, e.msg) from None
        validate(sc)
    return sc


def load(path: str | Path, overrides: dict[str, Any] | None = None) -> Scenario:
    p = Path(path)
    if not p.exists():
        cand = SCENARIO_DIR / f"{path}.toml"
        if cand.exists():
            p = cand
        else:
            raise ScenarioError("config", f"{path}: no such file (and no shipped scenario of that name)")
    try:
        data = tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError("config", f"{p}: {e}") from None
    sec = data.get("scenario")
    if isinstance(sec, dict) and "name" not in sec:
        sec["name"] = p.stem  # a file without a name is called after itself, not "paper_slope"
        if "description" not in sec:
            sec["description"] = f"{p.name}"
    elif "scenario" not in data:
        data["scenario"] = {"name": p.stem, "description": p.name}
    for dotted, v in (overrides or {}).items():
        d = data
        *head, last = dotted.split(".")
        for h in head:
            if not isinstance(d.setdefault(h, {}), dict):
                raise ScenarioError(".".join(head), f"is not a table (while setting {dotted})")
            d = d[h]
        d[last] = v
    return from_dict(data, source=str(p))


def shipped() -> list[Path]:
    return sorted(SCENARIO_DIR.glob("*.toml"))


def to_dict(sc: Scenario) -> dict[str, Any]:
    d = dataclasses.asdict(sc)
    d.pop("source", None)
    return d


__all__ = [
    "ControllerPlan",
    "ControllerSection",
    "DEFECTS",
    "DutPlan",
    "DutSection",
    "LinkPlan",
    "MAX_DURATION_S",
    "ModelSection",
    "Plan",
    "RigPlan",
    "RigSection",
    "RunPlan",
    "SCENARIO_DIR",
    "Scenario",
    "ScenarioError",
    "ScenarioSection",
    "TransportSection",
    "effective_pd",
    "failed_conditions",
    "from_dict",
    "load",
    "resolve",
    "shipped",
    "to_dict",
    "validate",
]
