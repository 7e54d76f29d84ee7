"""Rig configuration: every parameter of the simulated test rig, SI units.

Defaults are the paper's robot (Sec. 3) with the mass split docs/theory.md
suggests, and the paper's experiment (level, lifted to 0.3 rad, held, level
again). `from_dict` builds a config from plain data (a TOML section), and
names the key of anything unknown, of the wrong type or impossible.

The mass split, and why:
  body link 0.62 kg = 0.20 kg structure + the 0.42 kg weight at mid-body.
    Its centre of gravity: the weight at 0.275 m (middle of 0.55 m) and a
    uniform 0.55 m structure also centred at 0.275 m, so L = 0.275 m.
    Inertia about the ankle: weight 0.42*0.275^2 = 0.0318, structure as a
    uniform rod 0.20*0.55^2/3 = 0.0202: I = 0.052 kg m^2.
  foot 0.49 kg: motor with gearbox, loadcells and sole, so that the robot
    weighs 1.11 kg as the paper says. The ankle sits at the middle of the
    0.12 m foot: l_T = l_H = 0.06 m, l_G = 0.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from itertools import pairwise
from typing import Any


class ConfigError(ValueError):
    """A bad configuration value; .key is the dotted key that is wrong."""

    def __init__(self, key: str, msg: str):
        super().__init__(f"{key}: {msg}")
        self.key = key
        self.msg = msg

    def __reduce__(self) -> tuple[type, tuple[str, str]]:  # picklable: it crosses process pools
        return (self.__class__, (self.key, self.msg))


@dataclass
class MotorConfig:
    torque_limit_nm: float = 3.0  # the driver's saturation
    lag_s: float = 0.002  # first-order current/torque lag; 0 = ideal
    coulomb_nm: float = 0.01  # gear friction, Coulomb part (stiction at rest)
    viscous_nms: float = 0.005  # gear friction, viscous part, N m s/rad


@dataclass
class EncoderConfig:
    counts_per_rev: int = 102400  # at the ankle: 512 lines x4 quadrature x 50:1 gear
    fitted: bool = True  # false: no encoder, the count reads 0 (force-only control, eq. 36)
    noise_rad: float = 0.0  # white noise on the angle before quantisation, standard deviation
    backlash_rad: float = 0.0  # play between the encoder and the ankle (a hysteresis of this width)


@dataclass
class PassiveConfig:
    """A passive ankle beside (or instead of) the motor, for force-only control
    (the paper's Discussion, eq. 32-36).

    kind "none":    the motor alone.
    kind "spring":  a spring and damper across the ankle, with the motor in
                    parallel: tau_p = -stiffness (theta - rest) - damping theta'.
    kind "muscles": a flexor-extensor pair replaces the motor, the bilinear
                    model (32)-(34): F = u (1 - k x - b x'), x_f = -x_e =
                    moment_arm (theta - rest); the command is read as the
                    pair's differential u_f - u_e = tau_cmd / moment_arm (36),
                    their sum is the co-activation; activities and forces
                    cannot go negative (muscles pull). Then (35): the pair is a
                    spring of moment_arm^2 U k and a damper of moment_arm^2 U b.
    """

    kind: str = "none"
    stiffness_nm_per_rad: float = 2.5
    damping_nms_per_rad: float = 1.5
    rest_rad: float = 0.0  # the spring's (or the muscles' natural length's) angle
    moment_arm_m: float = 0.03  # l_m
    k_per_m: float = 46.3  # k of (32)-(33), per metre of stretch
    b_per_mps: float = 27.8  # b of (32)-(33), per m/s
    coactivation_n: float = 60.0  # u_f + u_e, N

    def equivalent(self) -> tuple[float, float]:
        """(stiffness N m/rad, damping N m s/rad) of the passive ankle."""
        if self.kind == "spring":
            return self.stiffness_nm_per_rad, self.damping_nms_per_rad
        if self.kind == "muscles":
            l2u = self.moment_arm_m**2 * self.coactivation_n
            return l2u * self.k_per_m, l2u * self.b_per_mps
        return 0.0, 0.0


@dataclass
class LoadcellConfig:
    full_scale_n: float = 20.0  # each cell saturates at +-full scale
    adc_bits: int = 16  # counts 0 .. 2^bits - 1, zero force at mid-scale
    noise_n: float = 0.01  # white noise, standard deviation per cell per sample
    gain_error: list[float] = field(default_factory=lambda: [0.004, -0.003, 0.002, -0.005])  # cells 1..4
    offset_n: list[float] = field(default_factory=lambda: [0.02, -0.015, 0.01, -0.02])  # cells 1..4
    lateral_split: float = 0.5  # share of a pad's force on cell 1 (toe) and 2 (heel)


@dataclass
class RobotConfig:
    body_mass_kg: float = 0.62
    body_com_m: float = 0.275  # ankle to body centre of gravity, L
    body_inertia_kgm2: float = 0.052  # about the ankle, I
    body_height_m: float = 0.55  # for pictures only
    foot_mass_kg: float = 0.49
    toe_m: float = 0.06  # ankle to toe pad, l_T
    heel_m: float = 0.06  # ankle to heel pad, l_H
    foot_com_m: float = 0.0  # ankle to foot centre of mass along the foot, l_G (+ toe)
    foot_com_height_m: float = 0.0  # height of the foot's centre of mass above the ankle
    ankle_height_m: float = 0.0  # ankle above the pads' contact line (the paper's model: 0)
    friction: float = 1.5  # pad-plate Coulomb coefficient (no slip at the slopes used)
    motor: MotorConfig = field(default_factory=MotorConfig)
    encoder: EncoderConfig = field(default_factory=EncoderConfig)
    passive: PassiveConfig = field(default_factory=PassiveConfig)
    loadcell: LoadcellConfig = field(default_factory=LoadcellConfig)


@dataclass
class Push:
    t_s: float
    duration_s: float
    fx_n: float = 0.0
    fy_n: float = 0.0


@dataclass
class EnvironmentConfig:
    fx_n: float = 0.0  # constant force at the body's CoG, + toward the toe (world x)
    fy_n: float = 0.0  # + up (world y)
    gravity_mps2: float = 9.81
    ramp_s: float = 0.0  # the constant force builds up linearly over ramp_s (0: there from t = 0)
    pushes: list[Push] = field(default_factory=list)


def paper_plate_profile() -> list[list[float]]:
    """Level 2 s, lifted to 0.3 rad over 10 s, held 10 s, re-levelled over 10 s, level 10 s.

    The lift is slow on purpose: with the paper's gains the force integrator
    must build K_p/K_f * 0.3 = 75 N s, at a rate e = tau/l that the foot
    caps (a contact lifts beyond |tau| ~ l (M + m) g = 0.65 N m), so in the
    paper's own model (1)-(5) a lift faster than about 7 s unloads the toe
    or heel (docs/rig.md, 'What the rig taught us').
    """
    return [[0.0, 0.0], [2.0, 0.0], [12.0, 0.3], [22.0, 0.3], [32.0, 0.0], [42.0, 0.0]]


@dataclass
class PlateConfig:
    profile: list[list[float]] = field(default_factory=paper_plate_profile)  # [[t_s, angle_rad], ...], + raises the toe
    length_m: float = 0.6
    pivot_x_m: float = -0.3  # hinge under the heel end of the plate, foot centred at x = 0
    blend_s: float = 0.5  # corners rounded by parabolic blends this long (upright/rig/plate.py); 0: sharp


@dataclass
class PhysicsConfig:
    dt_s: float = 0.001  # control step
    substeps: int = 1  # Box2D steps per control step (1 ms is already fine for Box2D)
    # Box2D's semi-implicit Euler step gives a torque's impulse at the start of
    # the step, half a step before the centre of a held torque: a lead of
    # h / 2. True: each step gets the mean of its motor torque and the last
    # step's, which puts the impulse at the held torque's centre (the body's
    # angle then follows the held torque to second order), and the motor's
    # lag gives each step its exact mean torque, not its end value.
    centred_torque: bool = False
    velocity_iterations: int = 20
    position_iterations: int = 8


@dataclass
class RigConfig:
    robot: RobotConfig = field(default_factory=RobotConfig)
    environment: EnvironmentConfig = field(default_factory=EnvironmentConfig)
    plate: PlateConfig = field(default_factory=PlateConfig)
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    seed: int = 1

    def validate(self) -> "RigConfig":
        r = self.robot
        _pos("robot.body_mass_kg", r.body_mass_kg)
        _pos("robot.body_com_m", r.body_com_m)
        _pos("robot.body_inertia_kgm2", r.body_inertia_kgm2)
        ml2 = r.body_mass_kg * r.body_com_m * r.body_com_m  # a product, not **: inf for a huge L, never OverflowError
        if r.body_inertia_kgm2 <= ml2:
            raise ConfigError(
                "robot.body_inertia_kgm2",
                f"{r.body_inertia_kgm2} must exceed M L^2 = {ml2:.4g} "
                "(inertia about the ankle includes the parallel-axis term)",
            )
        _pos("robot.body_height_m", r.body_height_m)
        _pos("robot.foot_mass_kg", r.foot_mass_kg)
        _pos("robot.toe_m", r.toe_m)
        _pos("robot.heel_m", r.heel_m)
        if not -r.heel_m < r.foot_com_m < r.toe_m:
            raise ConfigError("robot.foot_com_m", f"{r.foot_com_m} must lie between -heel_m and toe_m")
        _nonneg("robot.ankle_height_m", r.ankle_height_m)
        _pos("robot.friction", r.friction)
        m = r.motor
        _pos("robot.motor.torque_limit_nm", m.torque_limit_nm)
        _nonneg("robot.motor.lag_s", m.lag_s)
        _nonneg("robot.motor.coulomb_nm", m.coulomb_nm)
        _nonneg("robot.motor.viscous_nms", m.viscous_nms)
        if m.coulomb_nm >= m.torque_limit_nm:
            raise ConfigError("robot.motor.coulomb_nm", "gear friction must be below the torque limit")
        pa = r.passive
        if pa.kind not in ("none", "spring", "muscles"):
            raise ConfigError("robot.passive.kind", f"must be none, spring or muscles, not {pa.kind!r}")
        for k in ("stiffness_nm_per_rad", "damping_nms_per_rad", "k_per_m", "b_per_mps", "coactivation_n"):
            _nonneg(f"robot.passive.{k}", getattr(pa, k))
        _pos("robot.passive.moment_arm_m", pa.moment_arm_m)
        _finite("robot.passive.rest_rad", pa.rest_rad)
        if abs(pa.rest_rad) >= 1.0:
            raise ConfigError("robot.passive.rest_rad", "must lie within +-1 rad")
        _nonneg("robot.encoder.noise_rad", r.encoder.noise_rad)
        _nonneg("robot.encoder.backlash_rad", r.encoder.backlash_rad)
        if int(r.encoder.counts_per_rev) < 4:
            raise ConfigError("robot.encoder.counts_per_rev", "must be >= 4")
        lc = r.loadcell
        _pos("robot.loadcell.full_scale_n", lc.full_scale_n)
        if not 8 <= int(lc.adc_bits) <= 24:
            raise ConfigError("robot.loadcell.adc_bits", "must be 8..24")
        _nonneg("robot.loadcell.noise_n", lc.noise_n)
        for key in ("gain_error", "offset_n"):
            v = getattr(lc, key)
            if (
                not isinstance(v, list)
                or len(v) != 4
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v)
            ):
                raise ConfigError(f"robot.loadcell.{key}", "must be a list of 4 finite numbers (cells 1..4)")
        if any(abs(x) >= 0.5 for x in lc.gain_error):
            raise ConfigError("robot.loadcell.gain_error", "each gain error must be within +-0.5")
        if not 0.0 <= lc.lateral_split <= 1.0:
            raise ConfigError("robot.loadcell.lateral_split", "must be in [0, 1]")
        e = self.environment
        _pos("environment.gravity_mps2", e.gravity_mps2)
        _finite("environment.fx_n", e.fx_n)
        _finite("environment.fy_n", e.fy_n)
        _nonneg("environment.ramp_s", e.ramp_s)
        for i, p in enumerate(e.pushes):
            _nonneg(f"environment.pushes[{i}].t_s", p.t_s)
            _pos(f"environment.pushes[{i}].duration_s", p.duration_s)
        prof = self.plate.profile
        if not isinstance(prof, list) or len(prof) < 1:
            raise ConfigError("plate.profile", "must be a non-empty list of [t_s, angle_rad]")
        last = -math.inf
        for i, pt in enumerate(prof):
            if not (
                isinstance(pt, (list, tuple))
                and len(pt) == 2
                and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in pt)
            ):
                raise ConfigError(f"plate.profile[{i}]", "must be [t_s, angle_rad], two finite numbers")
            if pt[0] <= last:
                raise ConfigError(f"plate.profile[{i}]", "times must increase")
            if abs(pt[1]) > 0.6:
                raise ConfigError(f"plate.profile[{i}]", "|angle| must be <= 0.6 rad (the pads would slip)")
            last = pt[0]
        _pos("plate.length_m", self.plate.length_m)
        _nonneg("plate.blend_s", self.plate.blend_s)
        for (t0, _), (t1, _) in pairwise(prof):
            if t1 - t0 < self.plate.blend_s:
                raise ConfigError(
                    "plate.blend_s",
                    f"{self.plate.blend_s} s is longer than the segment "
                    f"{t0:g}..{t1:g} s of the profile (the blends would overlap)",
                )
        ph = self.physics
        _pos("physics.dt_s", ph.dt_s)
        for k in ("substeps", "velocity_iterations", "position_iterations"):
            if int(getattr(ph, k)) < 1:
                raise ConfigError(f"physics.{k}", "must be >= 1")
        if ph.centred_torque and self.robot.passive.kind == "muscles":
            raise ConfigError("physics.centred_torque", "the muscles' ankle is not a held motor torque: it takes false")
        return self


def _finite(key: str, v: Any) -> None:
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
        raise ConfigError(key, f"must be a finite number, not {v!r}")


def _pos(key: str, v: Any) -> None:
    _finite(key, v)
    if v <= 0:
        raise ConfigError(key, f"must be > 0, not {v!r}")


def _nonneg(key: str, v: Any) -> None:
    _finite(key, v)
    if v < 0:
        raise ConfigError(key, f"must be >= 0, not {v!r}")


def fill(obj: Any, data: dict[str, Any], prefix: str) -> Any:
    """Set dataclass fields of obj from data, recursively; unknown keys and
    wrong types raise ConfigError naming the dotted key."""
    if not isinstance(data, dict):
        raise ConfigError(prefix.rstrip("."), "must be a table")
    fields = {f.name: f for f in dataclasses.fields(obj)}
    for k, v in data.items():
        key = prefix + k
        if k not in fields:
            raise ConfigError(key, f"unknown key (known: {', '.join(sorted(fields))})")
        cur = getattr(obj, k)
        if dataclasses.is_dataclass(cur):
            fill(cur, v, key + ".")
        elif k == "pushes":
            if not isinstance(v, list):
                raise ConfigError(key, "must be a list of tables")
            out = []
            for i, p in enumerate(v):
                push = Push(0.0, 0.0)
                fill(push, p, f"{key}[{i}].")
                out.append(push)
            setattr(obj, k, out)
        elif isinstance(cur, bool):
            if not isinstance(v, bool):
                raise ConfigError(key, f"must be true or false, not {v!r}")
            setattr(obj, k, v)
        elif isinstance(cur, int):
            if isinstance(v, bool) or not isinstance(v, int):
                raise ConfigError(key, f"must be an integer, not {v!r}")
            setattr(obj, k, v)
        elif isinstance(cur, float) or (cur is None and "float" in str(fields[k].type)):  # `float | None`: unset
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ConfigError(key, f"must be a number, not {v!r}")
            if not math.isfinite(v):  # TOML has inf and nan; no key of ours means them
                raise ConfigError(key, f"must be a finite number, not {v!r}")
            setattr(obj, k, float(v))
        elif isinstance(cur, str):
            if not isinstance(v, str):
                raise ConfigError(key, f"must be a string, not {v!r}")
            setattr(obj, k, v)
        elif isinstance(cur, list):
            if not isinstance(v, list):
                raise ConfigError(key, f"must be a list, not {v!r}")
            setattr(obj, k, v)
        else:
            setattr(obj, k, v)
    return obj


def from_dict(data: dict[str, Any]) -> RigConfig:
    cfg: RigConfig = fill(RigConfig(), data, "")
    return cfg.validate()
