"""The library's discrete stability check (upr_discrete_check) against an
independent reference: the closed loop written out as one state matrix, the
plant discretised by scipy's matrix exponential, the samples delayed on their
way in (the library delays the loop's polynomial instead), and the spectral
radius taken from numpy's eigenvalues, which the library never computes.

The verdict is exact: it may differ from the reference's only where the
reference's ln(radius) is within BAND of 0 (too close to the unit circle to
call in double); every verdict farther out must agree. The slowest mode's
rate ln(radius)/dt is found to the resolution the library states: RATE_ABS
1/s or RATE_REL of itself, whichever is coarser. (A polynomial in z, as a first cut built
it, was off by up to 1.2e-5 in ln(radius) on these loops; see upr_discrete.c
on why the check works in w = z - 1.)"""

import math

import numpy as np
import pytest
import scipy.linalg

from upright import lib as U

ROBOT = {"body_mass_kg": 0.62, "body_com_m": 0.275, "body_inertia_kgm2": 0.052, "toe_m": 0.06, "heel_m": 0.06}
BAND = 1e-10  # |ln radius| within this of 0: too close to the unit circle to call
RATE_ABS, RATE_REL = 1e-4, 1e-5  # upr_discrete_check's resolution of the rate (upr_analysis.h)


def reference_matrix(kp, kd, kf, dt, fc, lag, delay, env=1.0, robot=ROBOT, g=9.81, rate_filter=True):
    """The closed loop's transition matrix, state by state:
    plant (theta, theta', and the motor's torque when it lags), the command
    held over the last period (the loadcells' torque without a lag), the
    delay lines of the two samples, the step's previous angle, rate and
    integrator."""
    # the robot as the library holds it: in float
    m, L, inertia = (f32(robot[k]) for k in ("body_mass_kg", "body_com_m", "body_inertia_kgm2"))
    ell = 0.5 * (f32(robot["toe_m"]) + f32(robot["heel_m"]))
    g = f32(g)
    k = m * L * g * env
    wc = 2 * math.pi * fc * dt
    alpha = wc / (1 + wc) if rate_filter else 1.0
    if lag > 0:
        a = np.array([[0, 1, 0], [k / inertia, 0, 1 / inertia], [0, 0, -1 / lag]])
        b = np.array([0, 0, 1 / lag])
    else:
        a = np.array([[0, 1], [k / inertia, 0]])
        b = np.array([0, 1 / inertia])
    nc = len(b)
    aug = np.zeros((nc + 1, nc + 1))
    aug[:nc, :nc], aug[:nc, nc] = a, b
    e = scipy.linalg.expm(aug * dt)
    phi, gam = e[:nc, :nc], e[:nc, nc]
    names = [f"x{i}" for i in range(nc)] + ([] if lag > 0 else ["held"])
    names += [f"th{j}" for j in range(delay)] + [f"e{j}" for j in range(delay)] + ["prev", "rate", "integ"]
    ix = {s: i for i, s in enumerate(names)}
    n = len(names)
    unit = np.eye(n)

    def measured_now():
        """The samples taken this tick: theta, and e = tau / l (10)."""
        th = unit[ix["x0"]]
        ee = unit[ix["x2"]] / ell if lag > 0 else unit[ix["held"]] / ell
        return th, ee

    th_now, e_now = measured_now()
    # what the step reads: the samples of `delay` ticks ago
    u = unit[ix[f"th{delay - 1}"]] if delay else th_now
    v = unit[ix[f"e{delay - 1}"]] if delay else e_now
    rate = (1 - alpha) * unit[ix["rate"]] + alpha / dt * (u - unit[ix["prev"]])
    integ = unit[ix["integ"]] + dt * v if kf != 0 else 0 * unit[0]
    tau = -kp * u - kd * rate + kf * integ
    out = np.zeros((n, n))
    out[:nc, :nc] = phi
    out[:nc, :] += np.outer(gam, tau)
    if lag <= 0:
        out[ix["held"]] = tau
    for j in range(delay):
        out[ix[f"th{j}"]] = th_now if j == 0 else unit[ix[f"th{j - 1}"]]
        out[ix[f"e{j}"]] = e_now if j == 0 else unit[ix[f"e{j - 1}"]]
    out[ix["prev"]], out[ix["rate"]], out[ix["integ"]] = u, rate, integ
    return out


def reference_radius(*args, **kw):
    return float(np.max(np.abs(np.linalg.eigvals(reference_matrix(*args, **kw)))))


def f32(x):
    return float(np.float32(x))  # the library's loop is in float; the reference gets the same values


def random_loops(n, seed):
    """Gains across stable and unstable, periods 0.3 to 30 ms, cutoffs up to
    Nyquist, motor lags 0 to 10 ms, delays 0 to the most the check takes."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        dt = f32(10 ** rng.uniform(-3.5, -1.5))
        yield dict(
            kp=f32(rng.uniform(0, 20)),
            kd=f32(rng.uniform(0, 5)),
            kf=f32(rng.uniform(0, 0.05)) if rng.random() < 0.9 else 0.0,
            dt=dt,
            fc=f32(rng.uniform(0.5, 0.49 / dt)),
            lag=f32(rng.uniform(0, 0.01)) if rng.random() < 0.7 else 0.0,
            delay=int(rng.integers(0, U.DISCRETE_MAX_DELAY + 1)),
        )


def lib_check(p, **kw):
    return U.discrete_check(p["kp"], p["kd"], p["kf"], p["dt"], p["fc"], p["lag"], p["delay"], robot=ROBOT, **kw)


def test_ten_thousand_random_loops_agree_with_the_reference():
    stable = unstable = near = 0
    for p in random_loops(10_000, seed=26):
        ref = math.log(reference_radius(p["kp"], p["kd"], p["kf"], p["dt"], p["fc"], p["lag"], p["delay"]))
        m = lib_check(p)
        rate = ref / p["dt"]
        assert abs(m.slow_mode_per_s - rate) <= max(RATE_ABS, RATE_REL * abs(rate)), (p, m, rate)
        if abs(ref) < BAND:
            near += 1
            continue
        assert m.ok == (ref < 0), (p, m, ref)
        stable += ref < 0
        unstable += ref > 0
    # the sample crosses the boundary often enough to mean something
    assert stable > 2000 and unstable > 2000, (stable, unstable)
    assert near < 10


def test_a_reference_without_the_filter_disagrees():
    """The negative control: the same comparison against a reference that
    leaves the rate filter out (the raw backward difference) fails on many
    loops, so the agreement above is not a tautology. The filter's lag only
    takes margin away: every loop it flips is one the library calls unstable."""
    wrong = {True: 0, False: 0}
    for p in random_loops(2000, seed=27):
        ref = reference_radius(p["kp"], p["kd"], p["kf"], p["dt"], p["fc"], p["lag"], p["delay"], rate_filter=False)
        ok = lib_check(p).ok
        if abs(math.log(ref)) > BAND and ok != (ref < 1):
            wrong[ok] += 1
    assert wrong[False] > 20 and wrong[True] == 0, wrong


def test_near_the_boundary_too():
    """Loops placed at their boundary on purpose (K_d bisected until the
    reference's radius crosses 1), then moved 0.1 % and 1 % either side of
    it: every verdict the reference can call (outside the band) agrees."""
    checked = 0
    for p in random_loops(200, seed=12):
        if p["kf"] == 0:
            continue
        p["kp"] = max(p["kp"], 3.0)  # above (18), so that some K_d holds the body

        def radius(kd, p=p):
            return reference_radius(p["kp"], kd, p["kf"], p["dt"], p["fc"], p["lag"], p["delay"])

        lo, hi = 1.0, 200.0
        if not (radius(lo) < 1 < radius(hi)):
            continue
        for _ in range(50):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if radius(mid) < 1 else (lo, mid)
        for kd in (lo * 0.99, lo * 0.999, hi * 1.001, hi * 1.01):
            q = dict(p, kd=f32(kd))
            ref = radius(q["kd"])
            if abs(math.log(ref)) > BAND:
                assert lib_check(q).ok == (ref < 1), (q, ref)
                checked += 1
    assert checked >= 60, checked


@pytest.mark.parametrize(
    "kp,kd,kf",
    [(2.5, 1.5, 0.01), (8.0, 2.0, 0.02), (3.0, 0.5, 0.005), (20.0, 4.0, 0.04), (5.53, 1.5, 1.25), (1.5, 1.5, 0.01)],
)
def test_the_limit_is_theorem_1(kp, kd, kf):
    """As the period goes to 0 and the cutoff to infinity, with no motor and
    no delay, the slowest mode's rate tends to the largest real part of the
    roots of (27), and the verdict to (18)-(20)'s."""
    p2, p1, p0 = U.char_poly(kp, kd, kf, robot=ROBOT)
    cont = max(np.roots([1.0, p2, p1, p0]).real)
    theorem1 = U.gain_check(kp, kd, kf, robot=ROBOT).ok
    errors = []
    for dt in (1e-3, 1e-4, 1e-5):
        m = U.discrete_check(kp, kd, kf, dt, 0.1 / dt, robot=ROBOT)  # the filter 10 periods wide... then narrower
        errors.append(abs(m.slow_mode_per_s - cont))
    # first order in the period: a hundredth of it takes at least 25x off the
    # error, down to the check's resolution of the rate
    res = max(RATE_ABS, RATE_REL * abs(cont))
    assert errors[2] < 0.02 * (1 + abs(cont)), errors
    assert errors[2] <= max(errors[0] / 25, 2 * res), errors
    assert U.discrete_check(kp, kd, kf, 1e-5, 1e4, robot=ROBOT).ok == theorem1
    c = U.discrete_causes(kp, kd, kf, 1e-3, 30.0, robot=ROBOT)
    assert c.continuous_per_s == pytest.approx(cont, abs=1e-4 * (1 + abs(cont)))


def test_the_issue_example_delay_breaks_a_theorem_1_loop():
    """Gains with margin in (18)-(20) and a large K_d behind the 30 Hz filter,
    on the default bench (2 ms motor lag, 1 ms period): stable with samples 0
    and 2 ms late, unstable 5 ms late; and each cause alone is not enough."""
    assert U.gain_check(8.0, 10.0, 0.01, robot=ROBOT).ok
    for delay, ok in ((0, True), (2, True), (5, False)):
        assert U.discrete_check(8.0, 10.0, 0.01, 0.001, 30.0, 0.002, delay, robot=ROBOT).ok is ok
    c = U.discrete_causes(8.0, 10.0, 0.01, 0.001, 30.0, 0.002, 5, robot=ROBOT)
    assert c.full_per_s > 0
    assert c.no_delay_per_s < 0 and c.no_motor_per_s < 0 and c.no_filter_per_s < 0 and c.continuous_per_s < 0


def test_both_definitions_give_the_same_loop():
    f = U.default_def()
    lf = U.loop_from_def("float", f, 0.002, 5)
    lq = U.loop_from_def("fixed", f, 0.002, 5)
    for k in ("kp", "kd", "kf", "dt_s", "rate_cutoff_hz", "motor_lag_s", "delay_ticks"):
        assert lq[k] == pytest.approx(lf[k], rel=1e-6), k


@pytest.mark.parametrize(
    "field,kw",
    [
        ("kp", {"kp": -1.0}),
        ("kd", {"kd": float("nan")}),
        ("kf", {"kf": float("inf")}),
        ("dt", {"dt_s": 0.0}),
        ("rate_cutoff_hz", {"rate_cutoff_hz": 600.0}),
        ("motor_lag_s", {"motor_lag_s": -0.001}),
        ("delay_ticks", {"delay_ticks": 17}),
        ("robot", {"env": 0.0}),
    ],
)
def test_a_bad_loop_names_its_field(field, kw):
    args = dict(kp=2.5, kd=1.5, kf=0.01, dt_s=0.001, rate_cutoff_hz=30.0, motor_lag_s=0.0, delay_ticks=0, env=1.0)
    args.update(kw)
    with pytest.raises(ValueError, match=f"refuses {field}$"):
        U.discrete_check(**args)
