"""What a firmware node is told before a run: its parameters, derived from
the scenario once and pushed as one set, and why a refused set was refused."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from upright import lib as upright_lib
from upright.rig.rig import Rig

from .. import params
from ..scenario import Plan, failed_conditions
from ..transports import CanTransport, LinkError, MavlinkTransport, Transport, open_stream


def param_in_force(plan: Plan, name: str, derived: float) -> float:
    """What a node runs with for one parameter: the scenario's `[dut] params`
    over what the harness derives. The run's checks read their limits through
    here; firmware_params applies the same rule to the whole set at once."""
    return float(plan.dut.params.get(name, derived))


# The library definition's fields (Plan.controller.definition) as the firmware's parameters
# (firmware/app/upr_params.def), which upr_params.c turns back into the same definition;
# dt_s and gravity are the node's own (its period, 9.81).
DEF_PARAMS = {
    "kp": "KP",
    "kd": "KD",
    "kf": "KF",
    "theta_d_rad": "THETA_D",
    "torque_limit_nm": "TAU_LIMIT",
    "rate_cutoff_hz": "RATE_FC",
    "theta_limit_rad": "THETA_LIMIT",
    "contact_min_n": "CONTACT_MIN",
    "compensate_asymmetry": "COMP_ASYM",
    "toe_m": "TOE_M",
    "heel_m": "HEEL_M",
    "foot_com_m": "FOOT_COM_M",
    "foot_mass_kg": "FOOT_MASS",
    "ankle_height_m": "ANKLE_H",
    "foot_com_height_m": "FOOT_COM_H",
    "compensate_slope": "COMP_SLOPE",
}


def firmware_params(plan: Plan, rig: Rig, sim_clock: bool = False) -> dict[str, Any]:
    """Parameters the firmware needs for this scenario: gains, limits, the
    robot and motor it checks its gains against (Theorem 1 and the discrete
    loop), and the rig's sensor calibration.
    sim_clock: the node keeps the harness's time, so its watchdog keeps the
    scenario's value even in lockstep."""
    c, r = plan.controller, plan.rig.robot
    md, d, env = c.model, c.definition, c.env_magnitude
    out: dict[str, Any] = {
        "GAIN_CHECK": 1.0 if c.gain_check and r.passive.kind == "none" else 0.0,
        # with a passive ankle the harness checks Theorem 1 for the whole ankle (scenario/check.py): the node
        # sees only its own part, which in force_only mode has no PD term
        **{p: float(d[k]) for k, p in DEF_PARAMS.items()},  # the definition, as the in-process one's
        # In lockstep the harness sets the pace, and a shared or emulated host can pause it
        # for longer than 20 ms: a node on its own wall clock then gets its watchdog widened
        # to the harness's silence timeout. A sim-clock node and real-time runs keep the
        # scenario's watchdog.
        "WDG_MS": c.watchdog_ms
        if plan.run.loop == "realtime" or sim_clock
        else max(c.watchdog_ms, 1000.0 * plan.dut.timeout_s),
        "BODY_MASS": md["body_mass_kg"],
        "BODY_COM": md["body_com_m"],
        "BODY_INERTIA": md["body_inertia_kgm2"],
        "ENV_MAX": max(1.0, math.ceil(env * 1000) / 1000),
        "MOTOR_LAG": r.motor.lag_s,  # the motor the discrete check models: the rig's
        "ENC_CPR": float(r.encoder.counts_per_rev),
        "LC_NPC": rig.calibration.n_per_count,
        "LC_ZERO": float(rig.calibration.zero_count),
        # A rig whose loadcell noise is below two ADC counts repeats values honestly:
        # the stuck-value check would call that STALE, so it is off there.
        "STUCK_N": 100.0 if r.loadcell.noise_n >= 2 * rig.calibration.n_per_count else 0.0,
    }
    out.update({k: float(v) for k, v in plan.dut.params.items()})  # [dut] params: the scenario's own word
    # every other parameter at the table's default: a node flashed with other values
    # then still runs exactly this scenario
    table = params.table()
    unknown = set(out) - {p.name for p in table}
    if unknown:
        raise LinkError(f"firmware_params: {sorted(unknown)} are not in firmware/app/upr_params.def")
    # GAIN_CHECK first: set at launch, the gains that follow are then checked against it
    order = ["GAIN_CHECK"] + [p.name for p in table if p.name != "GAIN_CHECK"]
    defaults = {p.name: p.default for p in table}
    return {k: out.get(k, defaults[k]) for k in order}


def open_transport(
    plan: Plan, out_dir: Path, device: str | None = None, sim_clock_period_us: int | None = None
) -> Transport:
    t = plan.link
    if t.kind == "serial":
        stream = open_stream(device or t.device)
        log = out_dir / "bus.tlog" if t.log is not None else None
        return MavlinkTransport(stream, log, sim_clock_period_us=sim_clock_period_us, key=t.mav_key)
    ext = "blf" if t.log == "blf" else "asc"
    log = out_dir / f"bus.{ext}" if t.log is not None else None
    link = CanTransport(t.kind, t.channel, t.bitrate, log, socketcand=t.host, sim_clock_period_us=sim_clock_period_us)
    link.sync()
    return link


def explain_gains(plan: Plan) -> str:
    """Which of Theorem 1's conditions the scenario's gains fail, from the library,
    or the discrete check's verdict."""
    bad = failed_conditions(plan.gain_check(plan.controller.kp, plan.controller.kd))
    if bad:
        return "the library's gain check fails " + ", ".join(bad)
    why = discrete_refusal(plan)
    return f"the library's {why}" if why else "the gains pass Theorem 1 and the discrete check"


def node_discrete_check(plan: Plan, kp: float, kd: float, kf: float) -> tuple[Any, int]:
    """upr_discrete_check_delays for these gains on the loop a node runs for
    this scenario (its period, RATE_FC, MOTOR_LAG, MAX_AGE, the controller's
    robot at the scenario's environment): what a commit checks. Raises
    ValueError naming a field the library refuses."""
    c = plan.controller
    defaults = {p.name: p.default for p in params.table()}
    max_age = int(param_in_force(plan, "MAX_AGE", defaults["MAX_AGE"]))
    lag = param_in_force(plan, "MOTOR_LAG", plan.rig.robot.motor.lag_s)
    return upright_lib.discrete_check_delays(
        kp, kd, kf, plan.rig.dt_s, c.rate_cutoff_hz, lag, max_age, env=c.env_magnitude, robot=c.robot()
    )


def discrete_refusal(plan: Plan) -> str | None:
    """What the firmware's discrete check says of this scenario's loop, in
    the firmware's words; None when it holds."""
    c = plan.controller
    try:
        m, at = node_discrete_check(plan, c.kp, c.kd, c.kf)
    except ValueError as e:
        return f"discrete check: {e}"
    if m.ok:
        return None
    return f"discrete: radius {m.radius:.4f} slow {m.slow_mode_per_s:+.4f}/s delay {at}"


def gain_refusal(plan: Plan) -> str | None:
    """Why a node with its gain check on (the default) would refuse this
    scenario's gains, or None: what the in-process placement applies, so that
    it refuses what every firmware placement refuses."""
    if not plan.controller.gain_check or param_in_force(plan, "GAIN_CHECK", 1.0) < 0.5:
        return None
    if plan.rig.robot.passive.kind != "none":
        return None  # a passive ankle: the scenario checks the ankle as a whole when it loads
    bad = failed_conditions(plan.gain_check(plan.controller.kp, plan.controller.kd))
    if bad:
        return "unsafe gains: " + ", ".join(bad) + " of Theorem 1"
    return discrete_refusal(plan)


def push_params(link: Transport, plan: Plan, rig: Rig, sim_clock: bool = False) -> None:
    """Every parameter as one push (Transport.push_params): the node checks the
    complete set once, and a push that dies half way changes nothing."""
    try:
        link.push_params(firmware_params(plan, rig, sim_clock), timeout_s=plan.dut.timeout_s)
    except LinkError as e:
        raise LinkError(f"{e}; {explain_gains(plan)}") from None
