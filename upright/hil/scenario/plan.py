"""A scenario resolved once into what each part of a run needs: `resolve(sc)`.

The sections of a `Scenario` are the file's keys, as written. A run's parts
take their definitions from a `Plan` instead, made once, in SI units, with
every default, placement and derived figure settled here and `None` where a
value is not given:

  run         the run itself: name, duration, plate profile, expectations, loop
  rig         the rig's complete definition (upright/rig/config.py), its
              period and the samples' delay
  controller  the library's definition (`definition`: upright.lib arguments,
              the one mapping from the scenario's keys; the firmware's
              parameters derive from it too), the controller's robot, its
              variant and mode, and the environment's magnitude the checks take
  dut         what runs the controller (placement) and how it is started
  link        the link to it: kind ("none" for the bare library), its
              settings, the signing key as bytes, whether the node keeps the
              harness's clock
  faults      the scenario's [[faults]], as validated

No module outside this package reads a scenario's sections
(tests/py/test_structure.py holds that): they read the plan.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from upright.rig.config import RigConfig

from .sections import Scenario, effective_pd


@dataclass(frozen=True)
class RunPlan:
    name: str
    description: str
    source: str  # the file it came from, or "<dict>"
    duration_s: float
    plate: tuple[tuple[float, float], ...]  # (t_s, angle_rad): + raises the toe
    seed: int
    tolerance_rad: float
    expect: str  # "stand" | "fall" | "offset" | "fault"
    loop: str  # "lockstep" | "realtime"
    theta0_rad: float


@dataclass(frozen=True)
class RigPlan:
    config: RigConfig  # the rig's complete definition: robot, environment, plate, physics
    dt_s: float  # the control period (the firmware's too)
    delay_ticks: int  # the samples reach the controller this many periods late

    @property
    def robot(self) -> Any:
        return self.config.robot

    @property
    def environment(self) -> Any:
        return self.config.environment


@dataclass(frozen=True)
class ControllerPlan:
    definition: dict[str, Any]  # upright.lib.default_def() keys, SI units
    model: dict[str, Any]  # the robot as the controller knows it (the rig's, [controller.model] on top)
    variant: str  # "fixed" | "float"
    mode: str  # "pdf" | "force_only"
    gain_check: bool  # the firmware refuses gains that fail Theorem 1 or the discrete check
    watchdog_ms: float
    env_magnitude: float  # |gravity + the constant force| over m g: what the gain checks take (at least 1)
    effective_pd: tuple[float, float, float]  # (K_p, K_d, theta_d) of the ankle as a whole (a passive ankle adds)

    @property
    def kp(self) -> float:
        return float(self.definition["kp"])

    @property
    def kd(self) -> float:
        return float(self.definition["kd"])

    @property
    def kf(self) -> float:
        return float(self.definition["kf"])

    @property
    def rate_cutoff_hz(self) -> float:
        return float(self.definition["rate_cutoff_hz"])

    @property
    def torque_limit_nm(self) -> float:
        return float(self.definition["torque_limit_nm"])

    @property
    def theta_limit_rad(self) -> float:
        return float(self.definition["theta_limit_rad"])

    @property
    def contact_min_n(self) -> float:
        return float(self.definition["contact_min_n"])

    def robot(self) -> dict[str, Any]:
        """The five figures the gain checks take, from the controller's robot."""
        return {k: self.model[k] for k in ("body_mass_kg", "body_com_m", "body_inertia_kgm2", "toe_m", "heel_m")}


@dataclass(frozen=True)
class DutPlan:
    placement: str  # "library" | "firmware-inproc" | "sil" | "pil" | "external"
    kind: str  # dut.kind as given: "inproc" | "sil" | "pil" | "external"
    link: str  # in-process: "mavlink" | "can" | "direct"
    binary: str | None  # SIL: None for the default build
    image: str | None  # PIL: None for the board's default image
    board: str
    timeout_s: float
    defect: str | None  # a broken controller (the bare library only), or None
    defect_at_s: float
    params: dict[str, Any] = field(default_factory=dict)  # node parameters over the scenario's


@dataclass(frozen=True)
class LinkPlan:
    kind: str  # "serial" (MAVLink), a python-can interface name (CAN), or "none" (the bare library)
    device: str
    channel: str
    bitrate: int
    host: str
    log: str | None  # "auto", "asc", "blf", "tlog"...; None: no bus log
    mav_key: bytes | None  # MAVLink 2 signing
    sim_clock: bool  # the node runs on the harness's clock (lockstep sim-clock mode)
    spin_us: int


@dataclass(frozen=True)
class Plan:
    run: RunPlan
    rig: RigPlan
    controller: ControllerPlan
    dut: DutPlan
    link: LinkPlan
    faults: tuple[Any, ...]
    scenario: Scenario  # as loaded: for the record (scenario.json) and the fault parser alone

    def loop(self) -> tuple[float, float, float, float, float, float, int]:
        """The sampled loop this run runs, as upright.lib.discrete_check takes
        it: the gains, the period, the rate filter, the rig's motor lag and
        the samples' delay in periods."""
        c, r = self.controller, self.rig
        return (c.kp, c.kd, c.kf, r.dt_s, c.rate_cutoff_hz, r.robot.motor.lag_s, r.delay_ticks)

    def gain_check(self, kp: float, kd: float) -> Any:
        """Theorem 1's margins for these K_p and K_d with the plan's K_f
        (Scenario.gain_check: what the firmware checks too)."""
        return self.scenario.gain_check(kp, kd)


def resolve(sc: Scenario) -> Plan:
    """The scenario's one plan (see the module's docstring)."""
    from upright import lib as upright_lib

    s, c, d, t, r = sc.scenario, sc.controller, sc.dut, sc.transport, sc.rig
    md = sc.model()
    env = upright_lib.env_magnitude(
        sc.environment.fx_n, sc.environment.fy_n, md["body_mass_kg"], sc.environment.gravity_mps2
    )
    link_kind = sc.link_kind()
    return Plan(
        run=RunPlan(
            name=s.name,
            description=s.description,
            source=sc.source,
            duration_s=float(s.duration_s),
            plate=tuple((float(a), float(b)) for a, b in s.plate),
            seed=int(s.seed),
            tolerance_rad=float(s.tolerance_rad),
            expect=s.expect,
            loop=s.loop,
            theta0_rad=float(s.theta0_rad),
        ),
        rig=RigPlan(
            config=sc.rig_config(),
            dt_s=float(r.dt_s),
            delay_ticks=int(round(r.sensor_delay_s / r.dt_s)),
        ),
        controller=ControllerPlan(
            definition=sc.controller_def(),
            model=md,
            variant=c.variant,
            mode=c.mode,
            gain_check=bool(c.gain_check),
            watchdog_ms=float(c.watchdog_ms),
            env_magnitude=max(1.0, float(env)),
            effective_pd=effective_pd(sc),
        ),
        dut=DutPlan(
            placement=sc.placement(),
            kind=d.kind,
            link=d.link,
            binary=d.binary or None,
            image=d.image or None,
            board=d.board,
            timeout_s=float(d.timeout_s),
            defect=None if d.defect == "none" else d.defect,
            defect_at_s=float(d.defect_at_s),
            params=dict(d.params),
        ),
        link=LinkPlan(
            kind=link_kind,
            device=t.device,
            channel=t.channel,
            bitrate=int(t.bitrate),
            host=t.host,
            log=None if t.log == "none" else t.log,
            mav_key=bytes.fromhex(t.mav_key) if t.mav_key else None,
            sim_clock=sc.keeps_sim_clock(),
            spin_us=int(t.spin_us),
        ),
        faults=tuple(sc.faults),
        scenario=sc,
    )
