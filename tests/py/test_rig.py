"""Validation of the Box2D rig against the paper's equations (1)-(9)."""

import hashlib
import math
import struct

import numpy as np
import pytest

from upright.rig.config import ConfigError, Push, RigConfig, from_dict
from upright.rig.rig import Rig

G = 9.81


def ideal_cfg(**robot) -> RigConfig:
    """No actuator lag or friction, no sensor errors, level plate."""
    cfg = RigConfig()
    cfg.plate.profile = [[0.0, 0.0]]
    m = cfg.robot.motor
    m.lag_s = m.coulomb_nm = m.viscous_nms = 0.0
    lc = cfg.robot.loadcell
    lc.noise_n = 0.0
    lc.gain_error = [0.0] * 4
    lc.offset_n = [0.0] * 4
    for k, v in robot.items():
        setattr(cfg.robot, k, v)
    return cfg


def hold(rig: Rig, theta_star: float, t_s: float, ff: float = 0.0, kp: float = 20.0, kd: float = 1.0):
    """A stiff PD (on the true angle) around theta_star with feed-forward ff;
    returns the means over the last 0.5 s of theta, tau, F_T, F_H."""
    n = int(t_s / rig.dt)
    acc = []
    for k in range(n):
        s = rig.sample()
        tau = ff - kp * (s.theta_rad - theta_star) - kd * s.theta_dot_radps
        rig.step(tau)
        if k >= n - int(0.5 / rig.dt):
            acc.append((s.theta_rad, s.tau_applied_nm, s.f_toe_n, s.f_heel_n))
    return np.mean(acc, axis=0)


@pytest.mark.parametrize("theta_star", [-0.1, 0.0, 0.15])
@pytest.mark.parametrize("foot", [(0.06, 0.06, 0.0), (0.07, 0.05, 0.01)])
def test_static_forces_match_eq4_to_6(theta_star, foot):
    lt, lh, lg = foot
    cfg = ideal_cfg(toe_m=lt, heel_m=lh, foot_com_m=lg)
    r = cfg.robot
    rig = Rig(cfg, theta0_rad=theta_star)
    mlg = r.body_mass_kg * r.body_com_m * G
    th, tau, ft, fh = hold(rig, theta_star, 3.0, ff=-mlg * math.sin(theta_star))
    span = lt + lh
    m_t = (lh + lg) / span * r.foot_mass_kg  # (6)
    m_h = (lt - lg) / span * r.foot_mass_kg
    f_y = r.body_mass_kg * G  # (3), at rest
    ft_eq = -tau / span + m_t * G + lh / span * f_y  # (4)
    fh_eq = tau / span + m_h * G + lt / span * f_y  # (5)
    assert abs(tau) == pytest.approx(abs(mlg * math.sin(th)), abs=1e-4)
    assert ft == pytest.approx(ft_eq, rel=0.01)
    assert fh == pytest.approx(fh_eq, rel=0.01)


def rk4_eq1(theta0, kp, kd, t_end, dt, r, fx=0.0, fy=0.0):
    """theta(t) of eq. (1) under tau = -kp theta - kd thetadot, held per tick, by RK4."""
    M, L, I = r.body_mass_kg, r.body_com_m, r.body_inertia_kgm2
    th, w = theta0, 0.0
    out = []

    def acc(th_, tau):
        return (M * L * G * math.sin(th_) + fx * L * math.cos(th_) - fy * L * math.sin(th_) + tau) / I

    for _ in range(int(round(t_end / dt))):
        out.append(th)
        tau = -kp * th - kd * w
        h = dt / 4
        for _ in range(4):
            k1 = (w, acc(th, tau))
            k2 = (w + h / 2 * k1[1], acc(th + h / 2 * k1[0], tau))
            k3 = (w + h / 2 * k2[1], acc(th + h / 2 * k2[0], tau))
            k4 = (w + h * k3[1], acc(th + h * k3[0], tau))
            th += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            w += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return np.array(out)


def test_theta_matches_independent_rk4_of_eq1():
    """Box2D's theta(t) against RK4 of eq. (1), same PD law, same 1 ms hold,
    over 5 s of a lightly damped swing from 0.1 rad: within 2 mrad (1.2 % of
    the 0.17 rad swing). What remains (0.75 mrad measured) is Box2D's
    first-order symplectic Euler against RK4: the same figure a symplectic
    Euler of eq. (1) alone gives at h = 1 ms; it falls as 1/substeps."""
    cfg = ideal_cfg()
    rig = Rig(cfg, theta0_rad=0.1)
    kp, kd = 2.5, 0.05
    ref = rk4_eq1(0.1, kp, kd, 5.0, rig.dt, cfg.robot)
    got = []
    for _ in range(len(ref)):
        s = rig.sample()
        got.append(s.theta_rad)
        rig.step(-kp * s.theta_rad - kd * s.theta_dot_radps)
    err = np.max(np.abs(np.array(got) - ref))
    assert np.ptp(ref) > 0.1  # it really swings
    assert err < 2e-3, f"max |theta_box2d - theta_rk4| = {err:.4g} rad"


def rk4_lagged(theta0, kp, kd, t_end, dt, r, lag):
    """theta(t) of eq. (1) with a first-order motor lag (0: none) under
    tau = -kp theta - kd (backward difference of theta), held per tick, by
    RK4 at 40 steps a tick: the held torque acts over the whole tick."""
    M, L, I = r.body_mass_kg, r.body_com_m, r.body_inertia_kgm2

    def f(s, cmd):
        return (s[1], (M * L * G * math.sin(s[0]) + s[2]) / I, (cmd - s[2]) / lag if lag > 0 else 0.0)

    s, prev, out = (theta0, 0.0, 0.0), theta0, []
    for _ in range(int(round(t_end / dt))):
        out.append(s[0])
        cmd = -kp * s[0] - kd * (s[0] - prev) / dt
        prev = s[0]
        if lag <= 0:
            s = (s[0], s[1], cmd)
        h = dt / 40
        for _ in range(40):
            k1 = f(s, cmd)
            k2 = f(tuple(a + h / 2 * b for a, b in zip(s, k1, strict=True)), cmd)
            k3 = f(tuple(a + h / 2 * b for a, b in zip(s, k2, strict=True)), cmd)
            k4 = f(tuple(a + h * b for a, b in zip(s, k3, strict=True)), cmd)
            s = tuple(
                a + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4, strict=True)
            )
    return np.array(out)


@pytest.mark.parametrize("lag", [0.0, 0.002])
def test_centred_torque_removes_box2ds_lead(lag):
    """Box2D's semi-implicit Euler step gives a torque's impulse at the start
    of each step, half a step before the centre of the held torque, and the
    rig's lag handed each step its end value. With physics.centred_torque each
    step gets the mean of its torque and the last one's, with the lag's exact
    mean. Against RK4 of the held torque (and the lag) over 5 s of a lightly
    damped swing, the centred rig's error is less than 1 / 2.5 of Box2D's
    own at each substep count (measured: 2.7x smaller without the lag, 5.5x
    with it, at one substep). What remains is the step's first-order error in
    gravity, which
    halves with the substeps. The negative control is the default rig."""
    ref = rk4_lagged(0.1, 2.5, 0.05, 5.0, 0.001, ideal_cfg().robot, lag)

    def err(centred, sub):
        cfg = ideal_cfg()
        cfg.physics.substeps, cfg.physics.centred_torque, cfg.robot.motor.lag_s = sub, centred, lag
        rig = Rig(cfg, theta0_rad=0.1)
        got, prev = [], 0.1
        for _ in range(len(ref)):
            th = rig.sample().theta_rad
            got.append(th)
            rig.step(-2.5 * th - 0.05 * (th - prev) / rig.dt)
            prev = th
        return float(np.max(np.abs(np.array(got) - ref)))

    for sub in (1, 2):
        default, centred = err(False, sub), err(True, sub)
        assert centred < default / 2.5, (sub, default, centred)
    assert np.ptp(ref) > 0.1


@pytest.mark.parametrize("phi", [-0.2, 0.1, 0.3])
def test_tilted_plate_is_the_environment_of_eq7_to_9(phi):
    """On a plate tilted by phi the torque to hold the body at theta is
    -M L g sin(theta - theta_f) with theta_f = phi (eq. 8, 9 with
    alpha = -sin phi, beta = cos phi): zero at theta = phi."""
    cfg = ideal_cfg()
    cfg.plate.profile = [[0.0, phi]]
    r = cfg.robot
    mlg = r.body_mass_kg * r.body_com_m * G
    for theta_star in (phi - 0.1, phi, phi + 0.05):
        rig = Rig(cfg, theta0_rad=theta_star)
        th, tau, ft, fh = hold(rig, theta_star, 2.0, ff=-mlg * math.sin(theta_star - phi))
        assert tau == pytest.approx(-mlg * math.sin(th - phi), abs=2e-3 + 0.005 * abs(tau))
    rig = Rig(cfg, theta0_rad=phi)
    th, tau, _, _ = hold(rig, phi, 2.0)
    assert abs(tau) < 2e-3 and abs(th - phi) < 1e-3


@pytest.mark.parametrize("tau,lifted", [(1.2, "toe"), (-1.2, "heel")])
def test_foot_lifts_when_torque_exceeds_support(tau, lifted):
    """Support holds |tau| < (l_T + l_H)/2 * (M + m) g ~= 0.65 N m; beyond it
    the far pad lifts and its contact flag drops."""
    rig = Rig(ideal_cfg())
    for _ in range(40):
        rig.step(tau)
    s = rig.sample()
    assert (s.toe_contact, s.heel_contact) == ((False, True) if lifted == "toe" else (True, False))
    # within support both stay down
    rig = Rig(ideal_cfg())
    for _ in range(40):
        rig.step(0.3 * math.copysign(1, tau))
    s = rig.sample()
    assert s.toe_contact and s.heel_contact


def test_loadcells_calibrate_back_to_forces():
    cfg = RigConfig()
    cfg.plate.profile = [[0.0, 0.0]]
    rig = Rig(cfg)
    s = rig.sample()
    th, ft, fh = rig.decode(s)
    # nominal calibration: within the cells' gain (0.5 %) and offset (0.035 N) errors plus noise
    assert ft == pytest.approx(s.f_toe_n, abs=0.006 * s.f_toe_n + 0.035 + 0.05)
    assert fh == pytest.approx(s.f_heel_n, abs=0.006 * s.f_heel_n + 0.035 + 0.05)
    assert all(0 <= c < 65536 for c in s.loadcell_counts)


def test_loadcell_saturates_at_full_scale():
    cfg = ideal_cfg()
    cfg.robot.loadcell.full_scale_n = 2.0  # each cell carries ~2.7 N here
    rig = Rig(cfg)
    s = rig.sample()
    assert s.loadcell_counts == (65535,) * 4


def test_encoder_quantises_theta():
    cfg = ideal_cfg()
    cfg.robot.encoder.counts_per_rev = 1000
    rig = Rig(cfg, theta0_rad=0.1234)
    s = rig.sample()
    res = 2 * math.pi / 1000
    assert s.encoder_count == round(0.1234 / res)
    assert abs(s.encoder_count * res - s.theta_rad) <= res / 2 + 1e-9


def trace_hash(seed: int, n: int = 3000) -> str:
    cfg = RigConfig(seed=seed)
    cfg.plate.profile = [[0.0, 0.0], [1.0, 0.1]]
    cfg.environment.fx_n = 0.3
    rig = Rig(cfg)
    h = hashlib.sha256()
    for _ in range(n):
        s = rig.sample()
        h.update(
            struct.pack("<5i4d", s.encoder_count, *s.loadcell_counts, s.theta_rad, s.f_toe_n, s.f_heel_n, s.plate_rad)
        )
        rig.step(-2.5 * s.theta_rad - 1.5 * s.theta_dot_radps)
    return h.hexdigest()


# Pinned: a change to the model, its defaults or pybox2d shows up here and
# must be accepted deliberately by updating the pin (Box2D test_determinism).
PINNED_HASH = "92fbdcac2fd1c7ac390e7be1d77d380476057e8ccdf383d2d442255b849cef0a"


def test_determinism_trace_hash():
    a, b = trace_hash(7), trace_hash(7)
    assert a == b
    assert trace_hash(8) != a  # the seed reaches the sensor noise
    assert a == PINNED_HASH


@pytest.mark.parametrize(
    "data,key",
    [
        ({"robot": {"body_mass_kg": -1.0}}, "robot.body_mass_kg"),
        ({"robot": {"toe_m": 0.0}}, "robot.toe_m"),
        ({"robot": {"wobble": 1}}, "robot.wobble"),
        ({"robot": {"motor": {"lag_s": "fast"}}}, "robot.motor.lag_s"),
        ({"robot": {"encoder": {"counts_per_rev": 1.5}}}, "robot.encoder.counts_per_rev"),
        ({"robot": {"loadcell": {"gain_error": [0.1]}}}, "robot.loadcell.gain_error"),
        ({"robot": {"body_inertia_kgm2": 0.01}}, "robot.body_inertia_kgm2"),
        ({"plate": {"profile": [[0, 0], [0, 0.1]]}}, "plate.profile[1]"),
        ({"environment": {"pushes": [{"t_s": 1.0, "duration_s": 0.0}]}}, "environment.pushes[0].duration_s"),
        (
            {"physics": {"centred_torque": True}, "robot": {"passive": {"kind": "muscles"}}},
            "physics.centred_torque",
        ),
    ],
)
def test_bad_config_names_the_key(data, key):
    with pytest.raises(ConfigError) as e:
        from_dict(data)
    assert e.value.key == key


def test_render_frames_and_gif(tmp_path):
    from upright.rig import render

    cfg = RigConfig()
    cfg.plate.profile = [[0.0, 0.0], [0.5, 0.2]]
    rig = Rig(cfg)
    rows = {"t_s": [], "theta_rad": [], "plate_rad": [], "f_toe_n": [], "f_heel_n": []}
    for _ in range(600):
        s = rig.sample()
        for k in rows:
            rows[k].append(getattr(s, k))
        rig.step(-2.5 * s.theta_rad - 1.5 * s.theta_dot_radps)
    pngs = render.frames(rows, tmp_path, n=3)
    assert len(pngs) == 3 and all(p.stat().st_size > 2000 for p in pngs)
    g = render.gif(rows, tmp_path / "rig.gif", fps=5, speed=1.0)
    assert g.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    # the plate's tilt shows: the last pose's plate end is raised by L sin(0.2)
    p = render.pose(cfg, rows["theta_rad"][-1], rows["plate_rad"][-1])
    assert p["plate"][1][1] == pytest.approx(cfg.plate.length_m * math.sin(rows["plate_rad"][-1]), rel=1e-6)


def _closed_loop(cfg: RigConfig, seconds: float, kf: float = 0.01):
    """The rig under the library's controller (in-process), with the truth per tick."""
    import numpy as np

    from upright import lib as upright_lib

    r = cfg.robot
    rig = Rig(cfg)
    ctl = upright_lib.Controller(
        "fixed", kf=kf, toe_m=r.toe_m, heel_m=r.heel_m, foot_com_m=r.foot_com_m, foot_mass_kg=r.foot_mass_kg
    )
    n = int(round(seconds / cfg.physics.dt_s))
    out = np.zeros((n, 6))
    for k in range(n):
        s = rig.sample()
        o = ctl.step(*rig.decode(s))
        out[k] = (s.t_s, s.f_toe_n, s.f_heel_n, s.tau_applied_nm, s.toe_contact and s.heel_contact, s.theta_dot_radps)
        rig.step(o.tau_nm)
    return out


@pytest.mark.parametrize("case", ["asym_slopes", "push"])
def test_loads_are_continuous_between_ticks(case):
    """No force jump between ticks beyond what the scenario's physics implies.
    By (4)-(5) a tick changes F_H - F_T by 2 dtau / (l_T + l_H) plus the
    change of the body's push f_y, and F_H + F_T by the change of f_y alone,
    which a smooth motion keeps small: bounds of 0.05 N over the torque term
    and 0.05 N on the sum. The gear's Coulomb friction is part of the torque
    on the foot and flips by 2 c where the ankle stops or turns. A push is a
    force step: its edges are left out.
    (Before the sole became one polygon resting inside the plate's skin, and
    before the plate's corners were blended, a 75 s asymmetric run had 15
    jumps above 2 N: contacts lost for a tick, velocity kicks at corners.)"""
    cfg = RigConfig()
    edges: list = []
    if case == "asym_slopes":
        r = cfg.robot
        r.toe_m, r.heel_m, r.foot_com_m = 0.08, 0.04, 0.01
        cfg.plate.profile = [[0, 0], [5, 0], [20, 0.2], [35, 0.2], [45, -0.15], [60, -0.15], [70, 0]]
        seconds = 75.0
    else:
        cfg.plate.profile = [[0.0, 0.0]]
        cfg.environment.pushes = [Push(3.0, 0.5, fx_n=1.0), Push(8.0, 0.2, fx_n=-1.5, fy_n=-1.0)]
        edges = [3.0, 3.5, 8.0, 8.2]
        seconds = 12.0
    tr = _closed_loop(cfg, seconds)
    t, ft, fh, tau, both, rate = tr.T
    span = cfg.robot.toe_m + cfg.robot.heel_m
    keep = np.ones(len(t) - 1, dtype=bool)
    for e in edges:
        keep &= np.abs(t[1:] - e) > 0.0025
    d_diff = np.abs(np.diff(fh - ft))[keep]
    d_sum = np.abs(np.diff(fh + ft))[keep]
    # the gear's Coulomb friction flips when the ankle stops or turns: 2 c more torque on the foot
    c = cfg.robot.motor.coulomb_nm
    turns = (np.sign(rate[1:]) != np.sign(rate[:-1])) | (np.minimum(np.abs(rate[1:]), np.abs(rate[:-1])) < 1e-3)
    turns = np.convolve(turns, np.ones(5), mode="same") > 0  # Box2D's joint solver spreads the flip over ~2 ticks
    bound = 2 * (np.abs(np.diff(tau)) + 2 * c * turns)[keep] / span + 0.05
    assert both.all(), "a contact was lost"
    assert (d_diff <= bound).all(), (
        f"F_H - F_T jumps {d_diff.max():.3f} N at t = {t[1:][keep][np.argmax(d_diff - bound)]:.3f} s"
    )
    assert d_sum.max() <= 0.05, f"F_H + F_T jumps {d_sum.max():.3f} N"


@pytest.mark.parametrize("kind", ["spring", "muscles"])
def test_passive_ankle_is_the_spring_of_35(kind):
    """A spring-damper, or the bilinear muscle pair (32)-(34) driven by
    u_f - u_e = tau_cmd / l_m (36), acts across the ankle as
    tau_cmd - K (theta - rest) - B theta' with (35)'s K = l_m^2 U k,
    B = l_m^2 U b while both activities stay positive."""
    cfg = RigConfig()
    cfg.plate.profile = [[0.0, 0.0]]
    cfg.robot.motor.lag_s = 0.0
    p = cfg.robot.passive
    p.kind, p.rest_rad = kind, 0.1
    k, b = p.equivalent()
    assert k == pytest.approx(2.5, rel=1e-3) and b == pytest.approx(1.5, rel=1e-3)
    rig = Rig(cfg, theta0_rad=0.02)
    worst = 0.0
    for i in range(400):
        cmd = 0.2 * math.sin(i * 0.01)
        s = rig.sample()  # the state the step starts from, at which the passive torque is taken
        rig.step(cmd)
        want = cmd - k * (s.theta_rad - 0.1) - b * s.theta_dot_radps
        worst = max(worst, abs(rig.sample().tau_applied_nm - want))
    assert worst < 1e-9, worst


def test_no_encoder_reads_zero():
    cfg = RigConfig()
    cfg.robot.encoder.fitted = False
    rig = Rig(cfg, theta0_rad=0.1)
    assert rig.sample().encoder_count == 0


def test_loads_by_the_manifold_frame_equal_the_world_manifolds():
    """_loads places a point by the manifold's own frame when the sole is the
    incident polygon (always so in the shipped scenarios), and through the
    world manifold otherwise. Forced onto the second way on the same steps,
    it must give the same impulses bit for bit; the first way must have
    been the one taken."""
    cfg = RigConfig()
    cfg.environment.pushes = [Push(t_s=0.5, duration_s=0.1, fx_n=6.0)]  # a heel lift and back
    rig = Rig(cfg)
    sole, sole_ptr = rig.sole_fx, rig._sole_ptr
    incident = 0
    for k in range(1500):
        s = rig.sample()
        rig.step(-2.5 * s.theta_rad - 1.5 * s.theta_dot_radps + (0.6 if 300 <= k < 400 else 0.0))
        fast = rig._loads()
        rig._sole_ptr = 0  # no fixture is the sole: every point through the world manifold
        slow = rig._loads()
        rig._sole_ptr = sole_ptr
        assert fast == slow, k
        e = rig._contacts()
        while e is not None:
            incident += e.contact.touching and e.contact.fixtureB == sole
            e = e.next
    assert incident > 1000


def _loads_by_the_properties(rig: Rig) -> tuple[float, float]:
    """The toe's and heel's impulses through pybox2d's public properties
    alone (new proxies every call): what _loads must give with its views."""
    toe = heel = 0.0
    for edge in rig.foot.contacts:
        ct = edge.contact
        if ct.touching:
            for mp, wp in zip(ct.manifold.points, ct.worldManifold.points, strict=False):
                if rig.foot.GetLocalPoint(wp)[0] > 0.0:
                    toe += mp.normalImpulse
                else:
                    heel += mp.normalImpulse
    return toe, heel


def test_loads_through_kept_contact_views_follow_contacts_that_end_and_begin():
    """_loads keeps pybox2d's proxies into a contact by the address of the
    foot's contact edge. The foot is lifted clear of the plate until its
    contact is destroyed, and set down again, three times; the second time a
    box dropped on the plate meanwhile takes the freed contact's memory, so
    that the foot's next contact is made elsewhere. A new contact, at a
    reused address or a new one, must read as the public properties read
    it, step by step."""
    rig = Rig(RigConfig())
    ended = begun = 0
    had = True
    addresses = [int(rig._contacts().this)]
    box = None
    for k in range(1800):
        if k % 600 == 200:  # lift the robot 0.5 m, well beyond the broadphase's margin
            for b in (rig.foot, rig.body):
                b.position = (b.position[0], b.position[1] + 0.5)
                b.linearVelocity = (0.0, 0.0)
        if k == 800:  # the second lift: a box on the plate's far end makes a contact of its own
            box = rig.world.CreateDynamicBody(position=(rig.cfg.plate.pivot_x_m + 0.2, 0.03))
            box.CreatePolygonFixture(box=(0.01, 0.01), density=1.0)
        if k % 600 == 260:  # and put it back, just above where it stood
            for b in (rig.foot, rig.body):
                b.position = (b.position[0], b.position[1] - 0.5 + 0.002)
                b.linearVelocity = (0.0, 0.0)
        s = rig.sample()
        rig.step(-2.5 * s.theta_rad - 1.5 * s.theta_dot_radps)
        assert rig._loads() == _loads_by_the_properties(rig), k
        has = rig.foot.contacts != []
        ended += had and not has
        begun += has and not had
        if has and not had:
            addresses.append(int(rig._contacts().this))
        had = has
    assert box is not None and box.contacts != []  # the box took a contact while the foot was up
    assert ended == 3 and begun == 3, (ended, begun)
    assert len(set(addresses)) > 1 and len(set(addresses)) < len(addresses), addresses  # both kinds
    assert rig.sample().toe_contact and rig.sample().heel_contact  # standing again at the end


def test_decode_counts_equals_the_calibrations_arrays():
    """decode_counts does to_newton's arithmetic in plain floats: the same
    values bit for bit, over the whole ADC range."""
    rig = Rig(RigConfig())
    cal = rig.calibration
    rng = np.random.default_rng(5)
    for _ in range(20000):
        c = tuple(int(x) for x in rng.integers(0, cal.max_count + 1, 4))
        f = cal.to_newton(c)
        assert rig.decode_counts(-17, c) == (-17 * rig.enc_res, float(f[0] + f[2]), float(f[1] + f[3]))
