"""The scenario's sections as dataclasses (the keys the loader validates
against, and their defaults), the Scenario with what it derives for each
part, and the error that names a key."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from upright.rig.config import EnvironmentConfig, RigConfig, RobotConfig, paper_plate_profile

SCENARIO_DIR = Path(__file__).resolve().parents[1] / "scenarios"
DEFECTS = ("none", "zero_torque", "flip_kf", "frozen_integrator", "windup")  # dut.defect: the negative controls
MAX_DURATION_S = 3600.0  # one run at most an hour of simulated time (a soak is many runs)


class ScenarioError(ValueError):
    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}")
        self.key = key
        self.msg = msg

    def __reduce__(self) -> tuple[type[ScenarioError], tuple[str, str]]:  # picklable: it crosses process pools
        return (self.__class__, (self.key, self.msg))


@dataclass
class ModelSection:
    """What the controller believes about the robot (its compensation (30)
    and its gain check use it). A value left unset (None) is the rig's own."""

    body_mass_kg: float | None = None
    body_com_m: float | None = None
    body_inertia_kgm2: float | None = None
    foot_mass_kg: float | None = None
    toe_m: float | None = None
    heel_m: float | None = None
    foot_com_m: float | None = None
    ankle_height_m: float | None = None
    foot_com_height_m: float | None = None


@dataclass
class ControllerSection:
    kp: float = 2.5
    kd: float = 1.5
    kf: float = 0.01
    theta_d_rad: float = 0.0
    variant: str = "fixed"
    compensate_asymmetry: bool = True
    torque_limit_nm: float = 3.0
    rate_cutoff_hz: float = 30.0
    theta_limit_rad: float = 1.0
    contact_min_n: float = 0.2
    watchdog_ms: float = 20.0
    gain_check: bool = True  # false: the firmware does not enforce Theorem 1 (to show what unsafe gains do)
    mode: str = "pdf"  # "force_only": the controller commands K_f tau_f alone (eq. 36); a passive ankle
    # (robot.passive) supplies the PD part; kp and kd must be 0
    model: ModelSection = field(default_factory=ModelSection)  # the controller's robot, if not the rig's
    compensate_ankle: bool = False  # option: the moments of the forces along the sole at a raised ankle
    compensate_slope: bool = False  # option: (30)-(31) with the foot's weight m g cos(theta)


@dataclass
class ScenarioSection:
    name: str = "paper_slope"
    description: str = "The paper's experiment: level, lifted to a 0.3 rad slope, held, re-levelled (Fig. 5)."
    duration_s: float = 42.0
    plate: list[Any] = field(default_factory=paper_plate_profile)
    seed: int = 1
    tolerance_rad: float = 0.05
    expect: str = "stand"
    loop: str = "lockstep"
    theta0_rad: float = 0.0


@dataclass
class RigSection:
    plate_length_m: float = 0.6
    plate_pivot_x_m: float = -0.3  # the plate's hinge, from the foot's centre (+ toward the toe)
    plate_blend_s: float = 0.5  # the profile's corners rounded over this long (no velocity steps)
    dt_s: float = 0.001  # control period (the firmware's too)
    substeps: int = 1  # Box2D steps per control period
    velocity_iterations: int = 20
    position_iterations: int = 8
    sensor_delay_s: float = 0.0  # the sample reaches the controller this late (whole control periods)
    centred_torque: bool = False  # each Box2D step gets its held torque's impulse at its centre (upright/rig/config.py)


@dataclass
class DutSection:
    kind: str = "inproc"
    binary: str = ""  # SIL: default build/host/upright_fw_host (fixed) or _f32
    image: str = ""  # PIL: default the board's image (build/mps2/..., build/stm32f4/..._qemu.elf)
    board: str = "mps2-an386"  # PIL: the QEMU machine, "mps2-an386", "netduinoplus2" (the STM32F4 port) or "microbit" (Cortex-M0)
    timeout_s: float = 5.0  # a DUT silent this long is an error (lockstep)
    defect: str = "none"  # the bare library only (inproc, link "direct"), negative controls: "zero_torque", "flip_kf", "frozen_integrator", "windup"
    defect_at_s: float = 2.0  # frozen_integrator: K_f tau_f is held from this time on
    link: str = (
        "mavlink"  # inproc only: the firmware over "mavlink" or "can" in memory, or "direct" (the bare library called)
    )
    params: dict[str, Any] = field(
        default_factory=dict
    )  # node parameters over the scenario's (firmware/app/upr_params.def):
    # experiments, and negative controls (WDG_MS = 60000 disables the watchdog)


@dataclass
class TransportSection:
    kind: str = "serial"
    device: str = "pty"
    channel: str = "vcan0"
    bitrate: int = 1000000
    host: str = "127.0.0.1:29536"  # socketcand: HOST:PORT of the daemon (or of upr_socketcand)
    log: str = "auto"
    mav_key: str = ""  # MAVLink 2 signing: the shared key, 64 hex digits; the harness signs, a SIL node gets it
    sim_clock: bool = False  # an external node in sim-clock mode (a test build option): the harness keeps its time
    spin_us: int = 0  # a SIL node (and the harness on a socket pair) reads without sleeping this long first


@dataclass
class Scenario:
    robot: RobotConfig = field(default_factory=RobotConfig)
    controller: ControllerSection = field(default_factory=ControllerSection)
    environment: EnvironmentConfig = field(default_factory=EnvironmentConfig)
    scenario: ScenarioSection = field(default_factory=ScenarioSection)
    dut: DutSection = field(default_factory=DutSection)
    transport: TransportSection = field(default_factory=TransportSection)
    rig: RigSection = field(default_factory=RigSection)
    faults: list[Any] = field(default_factory=list)  # upright/hil/faults/: [[faults]], each with its expected response
    source: str = "<defaults>"

    def rig_config(self) -> RigConfig:
        cfg = RigConfig(robot=self.robot, environment=self.environment, seed=self.scenario.seed)
        cfg.plate.profile = self.scenario.plate
        cfg.plate.length_m = self.rig.plate_length_m
        cfg.plate.pivot_x_m = self.rig.plate_pivot_x_m
        cfg.plate.blend_s = self.rig.plate_blend_s
        ph = cfg.physics
        ph.dt_s, ph.substeps = self.rig.dt_s, self.rig.substeps
        ph.centred_torque = self.rig.centred_torque
        ph.velocity_iterations, ph.position_iterations = self.rig.velocity_iterations, self.rig.position_iterations
        return cfg

    def model(self) -> dict[str, Any]:
        """The robot as the controller knows it: the rig's, with [controller.model] on top."""
        r, m = self.robot, self.controller.model
        return {k: getattr(r, k) if v is None else v for k, v in vars(m).items()}

    def options(self) -> dict[str, Any]:
        """The library's compensation options for this scenario (off unless asked for)."""
        c, md = self.controller, self.model()
        on = c.compensate_ankle
        return {
            "ankle_height_m": md["ankle_height_m"] if on else 0.0,
            "foot_com_height_m": (md["ankle_height_m"] + md["foot_com_height_m"]) if on else 0.0,
            "compensate_slope": bool(c.compensate_slope),
        }

    def controller_def(self, dt_s: float | None = None) -> dict[str, Any]:
        """The controller as the library defines it (upright.lib.default_def()
        keys, SI units): the one mapping from the scenario's keys. The
        in-process controller is built from it, and the firmware's parameters
        are derived from it (dut/firmware.py, DEF_PARAMS). dt_s: the period
        it runs at, the rig's by default."""
        c, md = self.controller, self.model()
        return {
            "kp": c.kp,
            "kd": c.kd,
            "kf": c.kf,
            "theta_d_rad": c.theta_d_rad,
            "dt_s": self.rig.dt_s if dt_s is None else dt_s,
            "rate_cutoff_hz": c.rate_cutoff_hz,
            "toe_m": md["toe_m"],
            "heel_m": md["heel_m"],
            "foot_com_m": md["foot_com_m"],
            "foot_mass_kg": md["foot_mass_kg"],
            "gravity_mps2": self.environment.gravity_mps2,
            "compensate_asymmetry": c.compensate_asymmetry,
            "torque_limit_nm": c.torque_limit_nm,
            "theta_limit_rad": c.theta_limit_rad,
            "contact_min_n": c.contact_min_n,
            **self.options(),
        }

    def gain_check(self, kp: float, kd: float) -> Any:
        """Theorem 1, by the library's check, for these K_p and K_d with the
        scenario's K_f, environment and robot (what the firmware checks too)."""
        from upright import lib as upright_lib

        r = self.robot
        env = upright_lib.env_magnitude(
            self.environment.fx_n, self.environment.fy_n, r.body_mass_kg, self.environment.gravity_mps2
        )
        return upright_lib.gain_check(
            kp,
            kd,
            self.controller.kf,
            max(1.0, env),
            robot={
                "body_mass_kg": r.body_mass_kg,
                "body_com_m": r.body_com_m,
                "body_inertia_kgm2": r.body_inertia_kgm2,
                "toe_m": r.toe_m,
                "heel_m": r.heel_m,
            },
        )

    def _check_with_passive(self) -> None:
        """Theorem 1 for the ankle as a whole (controller + passive ankle)."""
        kp, kd, _ = effective_pd(self)
        m = self.gain_check(kp, kd)
        if not m.ok:
            bad = failed_conditions(m, hurwitz=False)
            raise ScenarioError(
                "robot.passive",
                f"the ankle as a whole (K_p {kp:.3g}, K_d {kd:.3g}, K_f "
                f"{self.controller.kf:.3g}) fails {', '.join(bad)} of Theorem 1 "
                "(set controller.gain_check = false to run it anyway)",
            )

    def keeps_sim_clock(self, with_faults: bool | None = None) -> bool:
        """Whether the node will run on the harness's clock (sim-clock mode): in
        lockstep, a SIL or PIL node over serial always; a SIL node over CAN
        when the scenario has faults (SIM_TICK); an external node when
        transport.sim_clock says it was started so. with_faults: as if the
        scenario had faults (or none), while they are being read."""
        faults = bool(self.faults) if with_faults is None else with_faults
        if self.scenario.loop != "lockstep":
            return False
        if self.dut.kind == "external":
            return self.transport.sim_clock
        if self.dut.kind == "pil":
            return faults
        if self.placement() == "firmware-inproc":
            return self.dut.link == "mavlink" or faults  # as a SIL node on the same link
        return self.dut.kind == "sil" and (self.transport.kind == "serial" or faults)

    def placement(self) -> str:
        """What runs the controller: "library" (the bare library in-process,
        dut.link = "direct"), "firmware-inproc" (the firmware's app in-process,
        the sim port), "sil", "pil" or "external"."""
        if self.dut.kind == "inproc":
            return "library" if self.dut.link == "direct" else "firmware-inproc"
        return self.dut.kind

    def link_kind(self) -> str:
        """The link the node is reached over: "serial" (MAVLink), a python-can
        interface name (CAN), or "none" (the bare library, called)."""
        if self.dut.kind == "inproc":
            return {"direct": "none", "mavlink": "serial"}.get(self.dut.link, "can")
        return self.transport.kind


def effective_pd(sc: "Scenario") -> tuple[float, float, float]:
    """(K_p, K_d, theta_d) of the ankle as a whole: the controller's PD and a
    passive spring-damper in parallel add (12)."""
    c = sc.controller
    k, b = sc.robot.passive.equivalent()
    kp, kd = c.kp + k, c.kd + b
    th_d = (c.kp * c.theta_d_rad + k * sc.robot.passive.rest_rad) / kp if kp > 0 else c.theta_d_rad
    return kp, kd, th_d


def failed_conditions(m: Any, hurwitz: bool = True) -> list[str]:
    """The conditions of Theorem 1 a gain check (upright.lib.gain_check) fails:
    (18), (19) (either side), (20), and with hurwitz the characteristic
    polynomial's (29)."""
    conds = [("(18)", m.m18), ("(19)", min(m.m19_upper, m.m19_lower)), ("(20)", m.m20)]
    if hurwitz:
        conds.append(("(29)", m.hurwitz))
    return [name for name, v in conds if not v > 0]
