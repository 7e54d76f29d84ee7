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
                 defect, defect_at_s (inproc only: a broken controller, for negative controls);
                 link (inproc only: "mavlink", frames through the codec in memory, or "direct");
                 params = {NAME = value} (node parameters over the scenario's, firmware/app/upr_params.def)
  [rig]          plate_length_m, plate_pivot_x_m, plate_blend_s, dt_s (control period), substeps,
                 velocity_iterations, position_iterations (Box2D), sensor_delay_s (transport delay
                 of the samples to the controller, whole periods)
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
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from upright.rig.config import ConfigError, EnvironmentConfig, RigConfig, RobotConfig, fill, paper_plate_profile

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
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


@dataclass
class DutSection:
    kind: str = "inproc"
    binary: str = ""  # SIL: default build/host/upright_fw_host (fixed) or _f32
    image: str = ""  # PIL: default the board's image (build/mps2/..., build/stm32f4/..._qemu.elf)
    board: str = "mps2-an386"  # PIL: the QEMU machine, "mps2-an386", "netduinoplus2" (the STM32F4 port) or "microbit" (Cortex-M0)
    timeout_s: float = 5.0  # a DUT silent this long is an error (lockstep)
    defect: str = "none"  # inproc only, negative controls: "zero_torque", "flip_kf", "frozen_integrator", "windup"
    defect_at_s: float = 2.0  # frozen_integrator: K_f tau_f is held from this time on
    link: str = "mavlink"  # inproc only: "mavlink" (frames through the dialect's codec, in memory) or "direct" (calls)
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
        return self.dut.kind == "sil" and (self.transport.kind == "serial" or faults)

    def validate(self) -> "Scenario":
        try:
            self.rig_config().validate()
        except ConfigError as e:
            key = e.key
            key = "scenario.plate" + key[len("plate.profile") :] if key.startswith("plate.profile") else key
            key = {
                "plate.length_m": "rig.plate_length_m",
                "plate.blend_s": "rig.plate_blend_s",
                "physics.dt_s": "rig.dt_s",
            }.get(key, key)
            key = "rig." + key.split(".", 1)[1] if key.startswith("physics.") else key
            raise ScenarioError(key, str(e).split(": ", 1)[1]) from None
        r = self.rig
        if not -r.plate_length_m < r.plate_pivot_x_m <= -max(self.robot.heel_m, 0.0):
            raise ScenarioError(
                "rig.plate_pivot_x_m", "the foot must stand on the plate: pivot in (-plate_length_m, -heel_m]"
            )
        if not -r.plate_pivot_x_m + self.robot.toe_m <= r.plate_length_m:
            raise ScenarioError("rig.plate_length_m", "the toe must stand on the plate")
        if not (math.isfinite(r.sensor_delay_s) and 0.0 <= r.sensor_delay_s <= 0.1):
            raise ScenarioError("rig.sensor_delay_s", f"must be in [0, 0.1] s, not {r.sensor_delay_s}")
        if abs(r.dt_s * 1e6 - round(r.dt_s * 1e6)) > 1e-6 or not 1e-4 <= r.dt_s <= 0.01:
            raise ScenarioError("rig.dt_s", "must be a whole number of microseconds in [0.1, 10] ms")
        c = self.controller
        for k in ("kp", "kd", "torque_limit_nm", "rate_cutoff_hz", "theta_limit_rad", "contact_min_n", "watchdog_ms"):
            v = getattr(c, k)
            if not math.isfinite(v) or v < 0 or (v == 0 and k not in ("kp", "kd", "contact_min_n")):
                raise ScenarioError(
                    f"controller.{k}", f"must be {'>= 0' if k in ('kp', 'kd', 'contact_min_n') else '> 0'}, not {v}"
                )
        if not math.isfinite(c.kf):
            raise ScenarioError("controller.kf", f"must be a finite number, not {c.kf}")
        for k, v in vars(c.model).items():
            signed = k in ("foot_com_m", "foot_com_height_m")
            if v is None:
                continue
            lo_ok = (v >= 0) if k == "ankle_height_m" else (True if signed else v > 0)
            if not math.isfinite(v) or not lo_ok:
                need = "" if signed else (" >= 0" if k == "ankle_height_m" else " > 0")
                raise ScenarioError(f"controller.model.{k}", f"must be a finite number{need}, not {v}")
        mdl = self.model()
        if not -mdl["heel_m"] < mdl["foot_com_m"] < mdl["toe_m"]:
            raise ScenarioError("controller.model.foot_com_m", "must lie between -heel_m and toe_m")
        if c.mode not in ("pdf", "force_only"):
            raise ScenarioError("controller.mode", f"must be 'pdf' or 'force_only', not {c.mode!r}")
        if c.mode == "force_only":
            if self.robot.passive.kind == "none":
                raise ScenarioError(
                    "controller.mode", "force_only needs a passive ankle to stand on: set robot.passive.kind"
                )
            if c.kp != 0 or c.kd != 0:
                raise ScenarioError(
                    "controller.kp" if c.kp != 0 else "controller.kd",
                    "must be 0 in force_only mode (the passive ankle is the PD part)",
                )
        if c.gain_check and self.robot.passive.kind != "none":
            self._check_with_passive()
        if c.variant not in ("fixed", "float"):
            raise ScenarioError("controller.variant", f"must be 'fixed' or 'float', not {c.variant!r}")
        if not abs(c.theta_d_rad) < c.theta_limit_rad:
            raise ScenarioError("controller.theta_d_rad", "must lie within +-theta_limit_rad")
        s = self.scenario
        if not 0 < s.duration_s <= MAX_DURATION_S:
            raise ScenarioError("scenario.duration_s", f"must be in (0, {MAX_DURATION_S:g}] s, not {s.duration_s}")
        if not 0 < s.tolerance_rad <= 0.5:
            raise ScenarioError(
                "scenario.tolerance_rad",
                f"must be in (0, 0.5] rad (a wider band accepts any posture), not {s.tolerance_rad}",
            )
        for i, p in enumerate(self.environment.pushes):
            if p.t_s + p.duration_s > MAX_DURATION_S:
                raise ScenarioError(f"environment.pushes[{i}]", f"ends after {MAX_DURATION_S:g} s")
        if self.environment.ramp_s > MAX_DURATION_S:
            raise ScenarioError("environment.ramp_s", f"must be at most {MAX_DURATION_S:g} s")
        if s.expect not in ("stand", "fall", "offset", "fault"):
            raise ScenarioError(
                "scenario.expect",
                f"must be 'stand', 'fall', 'offset' or 'fault' (the node's "
                f"responses to [[faults]] are all it is judged by), not {s.expect!r}",
            )
        if s.loop not in ("lockstep", "realtime"):
            raise ScenarioError("scenario.loop", f"must be 'lockstep' or 'realtime', not {s.loop!r}")
        if not abs(s.theta0_rad) < c.theta_limit_rad:
            raise ScenarioError("scenario.theta0_rad", "must lie within +-controller.theta_limit_rad")
        if self.dut.kind not in ("inproc", "sil", "pil", "external"):
            raise ScenarioError("dut.kind", f"must be inproc, sil, pil or external, not {self.dut.kind!r}")
        if not self.dut.timeout_s > 0:
            raise ScenarioError("dut.timeout_s", "must be > 0")
        if self.dut.defect not in DEFECTS:
            raise ScenarioError("dut.defect", f"must be one of {', '.join(DEFECTS)}, not {self.dut.defect!r}")
        if self.dut.defect != "none" and self.dut.kind != "inproc":
            raise ScenarioError("dut.defect", 'a broken controller is built in-process only: set dut.kind = "inproc"')
        if self.dut.link not in ("mavlink", "direct"):
            raise ScenarioError("dut.link", f"must be 'mavlink' or 'direct', not {self.dut.link!r}")
        if self.dut.link != "mavlink" and self.dut.kind != "inproc":
            raise ScenarioError(
                "dut.link", "only an in-process DUT is called directly; a node's link is transport.kind"
            )
        if not (math.isfinite(self.dut.defect_at_s) and self.dut.defect_at_s >= 0):
            raise ScenarioError("dut.defect_at_s", f"must be a finite number >= 0, not {self.dut.defect_at_s}")
        t = self.transport
        if not t.kind or not isinstance(t.kind, str):
            raise ScenarioError("transport.kind", "must name a transport")
        if t.log not in ("auto", "asc", "blf", "none"):
            raise ScenarioError("transport.log", f"must be auto, asc, blf or none, not {t.log!r}")
        if t.mav_key and not (len(t.mav_key) == 64 and all(c in "0123456789abcdefABCDEF" for c in t.mav_key)):
            raise ScenarioError("transport.mav_key", "must be 64 hex digits (a 32-byte key), or empty for no signing")
        if not (isinstance(t.spin_us, int) and not isinstance(t.spin_us, bool) and 0 <= t.spin_us <= 1000):
            raise ScenarioError("transport.spin_us", f"must be a whole number of us in 0..1000, not {t.spin_us!r}")
        if t.spin_us and not (self.dut.kind == "sil" and t.kind == "serial"):
            raise ScenarioError("transport.spin_us", "only a SIL node on a serial link spins; set it to 0")
        if self.dut.kind == "sil" and t.kind == "serial" and t.device not in ("pty", "socket"):
            raise ScenarioError(
                "transport.device",
                f"a SIL node runs on a link the harness creates: 'pty' or 'socket', not {t.device!r}",
            )
        if self.dut.kind in ("pil", "external") and abs(self.rig.dt_s - 0.001) > 1e-12:
            raise ScenarioError(
                "rig.dt_s", f"a {self.dut.kind} node runs its own 1 ms period; only inproc and sil take another"
            )
        if self.dut.board not in ("mps2-an386", "netduinoplus2", "microbit"):
            raise ScenarioError(
                "dut.board", f"must be 'mps2-an386', 'netduinoplus2' or 'microbit', not {self.dut.board!r}"
            )
        if self.dut.kind == "pil" and t.kind != "serial":
            raise ScenarioError("transport.kind", "the PIL image speaks MAVLink on its UART: use 'serial'")
        if self.dut.kind == "inproc" and s.loop == "realtime":
            raise ScenarioError("scenario.loop", "an in-process DUT has no link to time: use lockstep")
        if not isinstance(self.dut.params, dict):
            raise ScenarioError("dut.params", "must be a table of NAME = value")
        if self.dut.params:
            from . import params as ptable

            table = {p.name: p for p in ptable.table()}
            for k, v in self.dut.params.items():
                if k not in table:
                    raise ScenarioError(f"dut.params.{k}", "not a node parameter (firmware/app/upr_params.def)")
                if (
                    isinstance(v, bool)
                    or not isinstance(v, (int, float))
                    or not math.isfinite(v)
                    or not table[k].min <= v <= table[k].max
                ):
                    raise ScenarioError(
                        f"dut.params.{k}", f"must be a number in [{table[k].min:g}, {table[k].max:g}], not {v!r}"
                    )
            if self.dut.kind == "inproc":
                raise ScenarioError("dut.params", "node parameters need the firmware: dut.kind sil, pil or external")
        if self.faults and s.expect == "offset":
            raise ScenarioError("scenario.expect", "a fault scenario expects 'stand' (it recovers) or 'fault'")
        if s.expect == "fault" and not self.faults:
            raise ScenarioError("scenario.expect", "'fault' needs a [[faults]] list")
        return self


def effective_pd(sc: "Scenario") -> tuple[float, float, float]:
    """(K_p, K_d, theta_d) of the ankle as a whole: the controller's PD and a
    passive spring-damper in parallel add (12)."""
    c = sc.controller
    k, b = sc.robot.passive.equivalent()
    kp, kd = c.kp + k, c.kd + b
    th_d = (c.kp * c.theta_d_rad + k * sc.robot.passive.rest_rad) / kp if kp > 0 else c.theta_d_rad
    return kp, kd, th_d


def from_dict(data: dict[str, Any], source: str = "<dict>") -> Scenario:
    from . import faults as fl

    sc = Scenario(source=source)
    rest = {k: v for k, v in data.items() if k != "faults"}
    try:
        fill(sc, rest, "")
    except ConfigError as e:
        raise ScenarioError(e.key, str(e).split(": ", 1)[1]) from None
    sc.validate()
    if "faults" in data:
        try:
            sc.faults = fl.parse(
                data["faults"],
                sc.scenario.duration_s,
                sc.dut.kind,
                sc.transport.kind,
                sim_clock=sc.keeps_sim_clock(with_faults=True),
            )
        except fl.FaultError as e:
            raise ScenarioError(e.key, e.msg) from None
        sc.validate()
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


def failed_conditions(m: Any, hurwitz: bool = True) -> list[str]:
    """The conditions of Theorem 1 a gain check (upright.lib.gain_check) fails:
    (18), (19) (either side), (20), and with hurwitz the characteristic
    polynomial's (29)."""
    conds = [("(18)", m.m18), ("(19)", min(m.m19_upper, m.m19_lower)), ("(20)", m.m20)]
    if hurwitz:
        conds.append(("(29)", m.hurwitz))
    return [name for name, v in conds if not v > 0]
