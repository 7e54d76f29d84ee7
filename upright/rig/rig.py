"""The simulated test rig: tilting plate, two-link robot, motor, encoder, loadcells.

Box2D (pybox2d) integrates the mechanics; this module adds what Box2D does
not model: the actuator (lag, limit, gear friction), the encoder's
quantisation and the four loadcells with their errors. One call to `step`
advances one control period (default 1 ms) in `substeps` Box2D steps.

Frames and signs (docs/theory.md): the toe points to +x. theta is the body's
angle from the foot normal, + toward the toe, i.e. clockwise, so
theta = -(body angle - foot angle) in Box2D's counter-clockwise convention;
likewise tau + toward the toe is a clockwise torque on the body. The plate
angle + raises the toe (counter-clockwise).

Geometry notes:
  - Box2D keeps a 'skin' of b2_polygonRadius (1 cm) around polygons. The
    sole is placed so that the contact line (where the skins meet) lies
    ankle_height_m below the ankle; with the default 0 the ankle is on the
    contact line, as in the paper's eq. (4)-(5), where horizontal forces
    exert no moment. Toe and heel are the sole's two corners.
  - The body link has no collision shape: the rig's interest ends when the
    robot falls, and the harness stops the run there.

Over 400 lines on purpose: one job, a tick of the bench. The step, the
actuator and the sensors share the Box2D bodies and the per-tick proxies
read once in __init__; split apart they would reach into each other's
state on every tick, in the loop the harness runs faster than real time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import Box2D as B
import numpy as np
from Box2D import _Box2D as _b2

from .config import RigConfig
from .plate import PlateProfile
from .sample import Calibration, Sample

# pybox2d's own functions behind the properties and methods the step calls
# each tick (pybox2d is pinned): the same calls, without the property's
# Python frame around each (about 0.03 us a call, some 30 calls a tick)
_ANGLE: Callable[[Any], float] = _b2.b2Body___GetAngle
_OMEGA: Callable[[Any], float] = _b2.b2Body___GetAngularVelocity
_SET_OMEGA = _b2.b2Body___SetAngularVelocity
_TORQUE = _b2.b2Body_ApplyTorque
_WORLD_STEP = _b2.b2World_Step
_EDGE_CONTACT = _b2.b2ContactEdge_contact_get
_EDGE_NEXT = _b2.b2ContactEdge_next_get
_TOUCHING = _b2.b2Contact___IsTouching
_MANIFOLD = _b2.b2Contact___GetManifold
_FIXTURE_A = _b2.b2Contact___GetFixtureA
_FIXTURE_B = _b2.b2Contact___GetFixtureB
_MF_TYPE = _b2.b2Manifold_type__get
_MF_COUNT = _b2.b2Manifold_pointCount_get
_MF_POINT = _b2.b2Manifold___GetPoint
_MP_LOCAL = _b2.b2ManifoldPoint_localPoint_get
_MP_IMPULSE: Callable[[Any], float] = _b2.b2ManifoldPoint_normalImpulse_get
_VEC_X: Callable[[Any], float] = _b2.b2Vec2_x_get
_FACE_A = B.b2Manifold.e_faceA

SKIN_M = 0.01  # b2_polygonRadius in pybox2d 2.3
SOLE_M = 0.01  # thickness of the sole polygon (drawn)
SINK_M = 0.0025  # the sole rests this far into the plate's skin: half of b2_linearSlop


class Rig:
    def __init__(self, cfg: RigConfig | None = None, theta0_rad: float = 0.0):
        self.cfg = cfg = (cfg or RigConfig()).validate()
        r = cfg.robot
        self.dt = cfg.physics.dt_s
        self.h = self.dt / cfg.physics.substeps
        self.rng = np.random.default_rng(cfg.seed)
        lc = r.loadcell
        self.calibration = Calibration(lc.full_scale_n, lc.adc_bits)
        self._gain = [1.0 + float(x) for x in lc.gain_error]
        self._offset = [float(x) for x in lc.offset_n]
        self._split = [lc.lateral_split, lc.lateral_split, 1 - lc.lateral_split, 1 - lc.lateral_split]
        self._noise_block: list[list[float]] = []
        self._noise_i = 0
        self.enc_res = 2 * math.pi / r.encoder.counts_per_rev

        self.world = B.b2World(gravity=(0.0, -cfg.environment.gravity_mps2), doSleep=False)
        self.profile = PlateProfile(cfg.plate.profile, cfg.plate.blend_s)
        plate_angle0 = self.profile.angle(0.0)
        pivot = (cfg.plate.pivot_x_m, 0.0)
        self.plate = self.world.CreateKinematicBody(position=pivot, angle=plate_angle0)
        # plate surface along the plate body's local x axis from the pivot
        self.plate.CreatePolygonFixture(
            box=(cfg.plate.length_m / 2, 0.01, (cfg.plate.length_m / 2, -0.01), 0.0), friction=r.friction
        )

        # The sole: one box whose bottom face runs from heel to toe. Box2D then
        # makes one two-point manifold of the sole and the plate, with its points
        # at the sole's corners (x = -l_H and +l_T), and solves the two normal
        # impulses together (its block solver). Two separate pad fixtures were
        # solved one after the other, and the pair, loaded through the ankle by a
        # body of 90 times the foot's inertia, occasionally lost both contacts
        # for a tick in the middle of a smooth ramp (the force glitches).
        # Where the skins meet exactly, float rounding toggles the manifold on
        # and off (both contacts were lost for a tick now and then). So the sole
        # starts SINK_M into the plate's skin, half of Box2D's linear slop, which
        # its position correction leaves alone: the contact is then always
        # made. The contact line is the middle of that overlap, and the ankle
        # sits ankle_height_m above it.
        contact_y = SKIN_M - SINK_M / 2  # plate frame, above the plate's drawn top
        ankle_local = (-cfg.plate.pivot_x_m, contact_y + r.ankle_height_m)
        ankle = self.plate.GetWorldPoint(ankle_local)
        self.foot = self.world.CreateDynamicBody(position=ankle, angle=plate_angle0)
        y0 = (2 * SKIN_M - SINK_M) - ankle_local[1]  # the sole's drawn bottom, relative to the ankle
        self.sole_fx = self.foot.CreatePolygonFixture(
            vertices=[(-r.heel_m, y0), (r.toe_m, y0), (r.toe_m, y0 + SOLE_M), (-r.heel_m, y0 + SOLE_M)],
            density=0.0,
            friction=r.friction,
        )
        foot_len = r.toe_m + r.heel_m
        i_foot_cm = r.foot_mass_kg * foot_len**2 / 12.0
        c = (r.foot_com_m, r.foot_com_height_m)
        self.foot.massData = B.b2MassData(
            mass=r.foot_mass_kg, center=c, I=i_foot_cm + r.foot_mass_kg * (c[0] ** 2 + c[1] ** 2)
        )
        self.body = self.world.CreateDynamicBody(position=ankle, angle=plate_angle0 - theta0_rad)
        self.body.massData = B.b2MassData(mass=r.body_mass_kg, center=(0.0, r.body_com_m), I=r.body_inertia_kgm2)
        for b in (self.plate, self.foot, self.body):
            b.sleepingAllowed = False  # Box2D would zero slow bodies after 0.5 s at rest
        self.joint = self.world.CreateRevoluteJoint(
            bodyA=self.foot,
            bodyB=self.body,
            anchor=ankle,
            collideConnected=False,
            enableMotor=r.motor.coulomb_nm > 0,
            motorSpeed=0.0,
            maxMotorTorque=r.motor.coulomb_nm,
        )
        self.hold_joint: Any = None  # a fixture holding the body to the plate (hold())
        self.t = 0.0
        self._vel_it = cfg.physics.velocity_iterations
        self._pos_it = cfg.physics.position_iterations
        self.index = 0
        self.tau_motor = 0.0
        self.tau_ankle = 0.0  # what acts across the ankle: motor, or motor + spring, or the muscles
        self._enc_angle = theta0_rad
        self.rng_enc = np.random.default_rng([cfg.seed, 1])  # its own stream: the loadcells' noise is unchanged
        self._theta0 = theta0_rad
        self._f_toe = 0.0
        self._f_heel = 0.0
        self._touch = (False, False)
        # Per-step constants, from the config validated above (a Rig's config
        # does not change after construction): the same values the step
        # would compute each time, looked up once.
        m = r.motor
        self._lag_k = 1.0 - math.exp(-self.h / m.lag_s) if m.lag_s > 0 else 0.0
        self._centred = bool(cfg.physics.centred_torque)
        # the lag's mean torque over a step that starts at tau: cmd + (tau - cmd) _lag_avg
        self._lag_avg = (m.lag_s / self.h) * self._lag_k if m.lag_s > 0 else 0.0
        self._tau_prev = 0.0  # centred_torque: the motor torque of the last step
        self._neg_viscous = -m.viscous_nms
        e = cfg.environment
        self._forced = bool(e.fx_n or e.fy_n or e.pushes)
        self._substeps = cfg.physics.substeps
        self._lagged = m.lag_s > 0
        self._tau_max = m.torque_limit_nm
        self._passive = r.passive.kind
        # pybox2d's own accessors, without the lists its properties build on
        # every call (pybox2d is pinned): the foot's first contact edge, and
        # the sole fixture's address, to know it in a contact
        self._contacts = self.foot._b2Body__GetContactList_internal
        self._sole_ptr = int(self.sole_fx.this)
        self._contact_views: dict[int, tuple[Any, ...]] = {}  # by contact edge address (see _loads)
        self._settle()

    # ------------------------------------------------------------------ physics
    def _settle(self) -> None:
        """Let the contacts form with the ankle locked at theta0 (a joint limit
        of zero width), so that the first sample shows the static forces, not
        a drop, and the release starts from rest."""
        self.joint.limitEnabled = True
        self.joint.limits = (0.0, 0.0)  # joint angles count from the start pose (its reference angle)
        toe = heel = 0.0
        for _ in range(100):
            toe, heel = self._substep_once(0.0)
        self.joint.limitEnabled = False
        self._f_toe, self._f_heel = toe / self.h, heel / self.h
        self._touch = (toe > 0.0, heel > 0.0)
        self.t = 0.0

    def _force_at(self, t: float) -> tuple[float, float]:
        e = self.cfg.environment
        k = min(1.0, t / e.ramp_s) if e.ramp_s > 0 else 1.0
        fx, fy = e.fx_n * k, e.fy_n * k
        for p in e.pushes:
            if p.t_s <= t < p.t_s + p.duration_s:
                fx += p.fx_n
                fy += p.fy_n
        return fx, fy

    def _substep_once(self, tau: float) -> tuple[float, float]:
        h = self.h
        t_next = self.t + h
        # plate: angular velocity that lands exactly on the profile at t_next
        target = self.profile.angle(t_next)
        plate = self.plate
        _SET_OMEGA(plate, (target - _ANGLE(plate)) / h)
        body, foot = self.body, self.foot
        w_foot = _OMEGA(foot)
        # motor torque pair: + tau toward the toe is clockwise on the body
        tau_visc = self._neg_viscous * (_OMEGA(body) - w_foot)  # counter-clockwise on the body
        _TORQUE(body, -tau + tau_visc, True)
        _TORQUE(foot, tau - tau_visc, True)
        if self._forced:
            fx, fy = self._force_at(self.t)
            if fx or fy:
                body.ApplyForce((fx, fy), body.worldCenter, True)
        _WORLD_STEP(self.world, h, self._vel_it, self._pos_it)
        self.t = t_next
        return self._loads()

    def _loads(self) -> tuple[float, float]:
        """Normal impulses of this step at the toe and the heel: the points of
        the sole's manifold, told apart by where they lie along the foot.

        A manifold point's localPoint is in the frame of the incident
        polygon's body (fixture B of a faceA manifold, A of a faceB one).
        When that is the sole, as it is whenever the sole rests on the plate
        (the plate's face is the reference), its x is the point's place along
        the foot; otherwise the points are placed through the world manifold,
        as for any contact. Each contact is read through proxies made once
        (_contact_view), not made anew each step."""
        toe = heel = 0.0
        foot, sole = self.foot, self._sole_ptr
        edge = self._contacts()
        while edge is not None:
            view = self._contact_views.get(int(edge.this))
            if view is None:
                view = self._contact_view(edge)
            ct, mf, fixture_a, fixture_b, points, local_points = view
            if _TOUCHING(ct):
                incident = fixture_b if _MF_TYPE(mf) == _FACE_A else fixture_a
                world = None if incident == sole else ct.worldManifold.points
                for i in range(_MF_COUNT(mf)):
                    mp = points[i]
                    x_local = _VEC_X(local_points[i]) if world is None else foot.GetLocalPoint(world[i])[0]
                    if x_local > 0.0:
                        toe += _MP_IMPULSE(mp)
                    else:
                        heel += _MP_IMPULSE(mp)
            edge = _EDGE_NEXT(edge)
        return toe, heel

    def _contact_view(self, edge: Any) -> tuple[Any, ...]:
        """pybox2d's proxies into one contact, made once (each costs about
        0.3 us to make): the contact, its manifold, its fixtures' addresses,
        and the manifold's two point slots with their local points. Kept by
        the address of the foot's contact edge, which lies inside its contact
        at the offset of the foot's side (A or B): an edge at that address in
        the foot's list now is that side of a live contact at that address,
        so the proxies read that contact (Box2D's block allocator reuses a
        destroyed contact's block for the next one: the same address is the
        usual case, and its view is the same). A view is not used unless its
        edge is in the list now."""
        if len(self._contact_views) > 16:
            self._contact_views.clear()  # contacts that ended: no need to keep their views
        ct = _EDGE_CONTACT(edge)
        mf = _MANIFOLD(ct)
        points = (_MF_POINT(mf, 0), _MF_POINT(mf, 1))  # b2_maxManifoldPoints slots
        view = (
            ct,
            mf,
            int(_FIXTURE_A(ct).this),
            int(_FIXTURE_B(ct).this),
            points,
            (_MP_LOCAL(points[0]), _MP_LOCAL(points[1])),
        )
        self._contact_views[int(edge.this)] = view
        return view

    def step(self, tau_cmd_nm: float) -> None:
        """Advance one control period with the torque command held (ZOH)."""
        if not math.isfinite(tau_cmd_nm):
            tau_cmd_nm = 0.0  # a driver ignores a non-finite set point
        toe = heel = 0.0
        pa = self.cfg.robot.passive
        for _ in range(self._substeps):
            if self._centred:
                tau = self._centred_motor(tau_cmd_nm)
            else:
                if self._lagged:
                    self.tau_motor += (tau_cmd_nm - self.tau_motor) * self._lag_k
                else:
                    self.tau_motor = tau_cmd_nm
                if self._passive == "muscles":
                    tau = self._muscles(self.tau_motor)  # the lag is the pair's activation dynamics
                else:
                    lim = self._tau_max
                    self.tau_motor = max(-lim, min(lim, self.tau_motor))
                    tau = self.tau_motor
            if self._passive == "spring":
                tau += -pa.stiffness_nm_per_rad * (self.theta - pa.rest_rad) - pa.damping_nms_per_rad * self.theta_dot
            self.tau_ankle = tau
            a, b = self._substep_once(tau)
            toe += a
            heel += b
        self._f_toe = toe / self.dt
        self._f_heel = heel / self.dt
        self._touch = (toe > 0.0, heel > 0.0)
        self.index += 1

    def _centred_motor(self, tau_cmd: float) -> float:
        """physics.centred_torque: this step's torque, the mean of its motor
        torque and the last step's (the motor's exact mean over each step
        through its lag, within the driver's limit)."""
        lim = self._tau_max
        start = self.tau_motor
        if self._lagged:
            mean = tau_cmd + (start - tau_cmd) * self._lag_avg
            self.tau_motor = start + (tau_cmd - start) * self._lag_k
        else:
            mean = self.tau_motor = tau_cmd
        self.tau_motor = max(-lim, min(lim, self.tau_motor))
        mean = max(-lim, min(lim, mean))
        tau = 0.5 * (self._tau_prev + mean)
        self._tau_prev = mean
        return tau

    def _muscles(self, tau_cmd: float) -> float:
        """(32)-(34): the flexor-extensor pair driven by u_f - u_e = tau_cmd / l_m
        (36) around the co-activation u_f + u_e; activities and forces >= 0."""
        pa = self.cfg.robot.passive
        lm = pa.moment_arm_m
        d = tau_cmd / lm
        u_f = max(0.0, 0.5 * (pa.coactivation_n + d))
        u_e = max(0.0, 0.5 * (pa.coactivation_n - d))
        x, xd = lm * (self.theta - pa.rest_rad), lm * self.theta_dot
        f_f = max(0.0, u_f * (1.0 - pa.k_per_m * x - pa.b_per_mps * xd))
        f_e = max(0.0, u_e * (1.0 + pa.k_per_m * x + pa.b_per_mps * xd))
        return lm * (f_f - f_e)  # (35)

    def hold(self, on: bool) -> None:
        """A fixture on the plate holds the body where it is (a weld joint), as a
        technician holds a robot on the bench; the ankle torque then goes into
        the fixture, and the foot's reaction reaches the loadcells. Off: released."""
        if on and self.hold_joint is None:
            self.hold_joint = self.world.CreateWeldJoint(
                bodyA=self.plate, bodyB=self.body, anchor=self.body.worldCenter, collideConnected=False
            )
        elif not on and self.hold_joint is not None:
            self.world.DestroyJoint(self.hold_joint)
            self.hold_joint = None

    # ------------------------------------------------------------------ sensors
    @property
    def theta(self) -> float:
        return -(_ANGLE(self.body) - _ANGLE(self.foot))

    @property
    def theta_dot(self) -> float:
        return -(_OMEGA(self.body) - _OMEGA(self.foot))

    def _noise(self) -> list[float]:
        if self._noise_i >= len(self._noise_block):
            self._noise_block = (self.rng.normal(0.0, 1.0, (1024, 4)) * self.cfg.robot.loadcell.noise_n).tolist()
            self._noise_i = 0
        n: list[float] = self._noise_block[self._noise_i]
        self._noise_i += 1
        return n

    def sample(self) -> Sample:
        """The sensors now: encoder count, four loadcell counts, and the truth.
        (Plain floats, not numpy: this runs once per tick and numpy's per-call
        overhead on 4-element arrays would dominate.)"""
        theta = self.theta
        cal = self.calibration
        enc = self.cfg.robot.encoder
        if enc.backlash_rad > 0:  # the encoder's side of the play follows the ankle only once the play is taken up
            h = enc.backlash_rad / 2
            self._enc_angle = min(max(self._enc_angle, theta - h), theta + h)
        else:
            self._enc_angle = theta
        angle = self._enc_angle + (float(self.rng_enc.normal(0.0, enc.noise_rad)) if enc.noise_rad > 0 else 0.0)
        noise = self._noise()
        toe, heel = self._f_toe, self._f_heel
        split, gain, offset = self._split, self._gain, self._offset
        npc, zero, top = cal.n_per_count, cal.zero_count, cal.max_count
        floor = math.floor
        # cells 1..4: toe, heel, toe, heel; each in the same order of operations as one loop would
        c1 = int(floor((toe * split[0] * gain[0] + offset[0] + noise[0]) / npc + 0.5)) + zero
        c2 = int(floor((heel * split[1] * gain[1] + offset[1] + noise[1]) / npc + 0.5)) + zero
        c3 = int(floor((toe * split[2] * gain[2] + offset[2] + noise[2]) / npc + 0.5)) + zero
        c4 = int(floor((heel * split[3] * gain[3] + offset[3] + noise[3]) / npc + 0.5)) + zero
        touch = self._touch
        return Sample(  # by position, in the field order (keywords cost 0.4 us more a tick)
            self.t,  # t_s
            self.index,
            int(floor(angle / self.enc_res + 0.5)) if enc.fitted else 0,  # encoder_count
            (  # loadcell_counts
                0 if c1 < 0 else top if c1 > top else c1,
                0 if c2 < 0 else top if c2 > top else c2,
                0 if c3 < 0 else top if c3 > top else c3,
                0 if c4 < 0 else top if c4 > top else c4,
            ),
            theta,  # theta_rad
            self.theta_dot,  # theta_dot_radps
            toe,  # f_toe_n
            heel,  # f_heel_n
            _ANGLE(self.plate),  # plate_rad
            touch[0],  # toe_contact
            touch[1],  # heel_contact
            self.tau_ankle,  # tau_applied_nm
        )

    def decode(self, s: Sample) -> tuple[float, float, float]:
        """Sensor values as a controller sees them through the nominal
        calibration: (theta_rad, F_T, F_H) with F_T = cell 1 + 3, F_H = cell 2 + 4."""
        return self.decode_counts(s.encoder_count, s.loadcell_counts)

    def decode_counts(self, encoder_count: int, loadcell_counts: tuple[int, ...]) -> tuple[float, float, float]:
        """decode() for raw counts as they arrive over a link. (to_newton's
        arithmetic in plain floats, the same IEEE operations without numpy's
        per-call cost on four values.)"""
        cal = self.calibration
        zero, npc = float(cal.zero_count), cal.n_per_count
        c1, c2, c3, c4 = loadcell_counts
        f1, f2, f3, f4 = (c1 - zero) * npc, (c2 - zero) * npc, (c3 - zero) * npc, (c4 - zero) * npc
        return encoder_count * self.enc_res, f1 + f3, f2 + f4
