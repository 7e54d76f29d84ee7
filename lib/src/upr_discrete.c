/* Upright: the exact stability check of the discrete loop. See upr_analysis.h
 * and docs/theory.md ("The loop as it runs") for the model.
 *
 * The closed loop is built as transfer functions rather than as a state
 * matrix: the plant's three states give its numerator and denominator by the
 * Faddeev-LeVerrier adjugate of a 3x3 matrix, the step's filter and integrator
 * are known polynomials, and the delay is a power of z. Everything is in
 * double, and every polynomial is in w = z - 1 (below).
 *
 * Over 400 lines on purpose: one job, the check, whose parts (the sampled
 * plant, the closed loop's polynomial, the test, the rate's search) share
 * its private types and are used nowhere else. */
#include "upright/upr_analysis.h"

#include <math.h>

#define PI_D      3.14159265358979323846
#define MAX_ORDER (5 + UPR_DISCRETE_MAX_DELAY)

/* ---- polynomials in w = z - 1: p[k] is the coefficient of w^k ----
 *
 * The slow modes of a loop sampled fast lie within 1e-3 of z = 1, where the
 * coefficients of a polynomial in z (sums of terms near +-1) lose the digits
 * that tell them apart: in z, double leaves ln(radius) uncertain by 1e-5. In
 * w the same roots are small numbers, carried to full relative precision by
 * every factor, and the test below never goes back to z. */

/* out = a * b; out must not alias a or b. */
static void poly_mul(const double *a, unsigned na, const double *b, unsigned nb, double *out)
{
    unsigned i;
    unsigned j;
    for (i = 0u; i < na + nb - 1u; i++) {
        out[i] = 0.0;
    }
    for (i = 0u; i < na; i++) {
        for (j = 0u; j < nb; j++) {
            out[i + j] += a[i] * b[j];
        }
    }
}

/* Routh-Hurwitz: every root of h[0..n] strictly in the left half plane. The
 * array's rows are kept two at a time; every entry of its first column must
 * be positive (after making h[n] so). h is overwritten. */
static bool hurwitz_stable(double *h, unsigned n)
{
    double r0[MAX_ORDER / 2 + 2];
    double r1[MAX_ORDER / 2 + 2];
    unsigned n0 = 0u;
    unsigned n1 = 0u;
    unsigned i;
    unsigned row;
    double sign;
    if (!(h[n] != 0.0) || !isfinite(h[n])) {
        return false;
    }
    sign = h[n] > 0.0 ? 1.0 : -1.0;
    for (i = 0u; i <= n; i++) {
        h[i] *= sign;
    }
    for (i = 0u; 2u * i <= n; i++) {
        r0[n0++] = h[n - 2u * i];
    }
    for (i = 0u; 2u * i + 1u <= n; i++) {
        r1[n1++] = h[n - 2u * i - 1u];
    }
    for (row = 1u; row <= n; row++) {
        double ratio;
        unsigned m;
        if (n1 == 0u || !(r1[0] > 0.0) || !isfinite(r1[0])) {
            return false;
        }
        ratio = r0[0] / r1[0];
        /* the next row: r0[i+1] - ratio r1[i+1], as long as r0 reaches */
        m = (n0 > 0u) ? n0 - 1u : 0u;
        for (i = 0u; i < m; i++) {
            const double next = (i + 1u < n1) ? r1[i + 1u] : 0.0;
            r0[i] = r0[i + 1u] - ratio * next;
        }
        /* rotate: the new row is in r0[0..m); swap the buffers' roles */
        for (i = 0u; i < n1 || i < m; i++) {
            const double t = (i < n1) ? r1[i] : 0.0;
            r1[i] = (i < m) ? r0[i] : 0.0;
            r0[i] = t;
        }
        n0 = n1;
        n1 = m;
    }
    return true;
}

/* Whether every root of p (in w, degree n) lies strictly inside |z| < r.
 * z = r zeta maps it to the unit circle: in w' = zeta - 1, w = r w' + (r - 1),
 * a Taylor shift by r - 1 and a scaling by r^k. Then s = w'/(w' + 2) maps the
 * unit circle's inside to the left half plane: h(s) = (1 - s)^n p(2s/(1 - s)),
 * and Routh-Hurwitz decides. Equivalent to Schur-Cohn on p(r zeta) in z. */
static bool inside_radius(const double *p, unsigned n, double r)
{
    double a[MAX_ORDER + 1];
    double h[MAX_ORDER + 1];
    double b[MAX_ORDER + 1]; /* (1 - s)^m */
    const double d = r - 1.0;
    double rk = 1.0;
    double two_k;
    unsigned nb;
    unsigned i;
    unsigned j;
    unsigned k;
    for (i = 0u; i <= n; i++) {
        a[i] = p[i];
        h[i] = 0.0;
    }
    if (d != 0.0) {
        for (i = 0u; i < n; i++) { /* Horner's Taylor shift: a(w) <- a(w + d) */
            for (j = n - 1u;; j--) {
                a[j] += d * a[j + 1u];
                if (j == i) {
                    break;
                }
            }
        }
    }
    for (i = 0u; i <= n; i++) {
        a[i] *= rk;
        rk *= r;
    }
    b[0] = 1.0;
    nb = 1u;
    two_k = ldexp(1.0, (int)n);
    for (k = n;; k--) {
        const double c = a[k] * two_k;
        for (j = 0u; j < nb; j++) {
            h[k + j] += c * b[j];
        }
        if (k == 0u) {
            break;
        }
        /* b <- b (1 - s) */
        b[nb] = 0.0;
        for (j = nb; j > 0u; j--) {
            b[j] -= b[j - 1u];
        }
        nb++;
        two_k *= 0.5;
    }
    return hurwitz_stable(h, n);
}

/* ---- the plant ---- */

/* exp(m) - I of a square matrix (n <= 4) by scaling and squaring a Taylor
 * series: the scaled matrix has 1-norm <= 1/2, and 14 terms leave 5e-18. The
 * identity is kept out throughout ((I + X)^2 - I = 2X + X^2), so that the
 * small entries of exp(m) - I keep their digits. */
static void expm1_4(double m[4][4], unsigned n, double out[4][4])
{
    double norm = 0.0;
    double term[4][4];
    double tmp[4][4];
    unsigned squarings = 0u;
    unsigned i;
    unsigned j;
    unsigned k;
    unsigned t;
    for (j = 0u; j < n; j++) {
        double col = 0.0;
        for (i = 0u; i < n; i++) {
            col += fabs(m[i][j]);
        }
        norm = col > norm ? col : norm;
    }
    while (norm > 0.5 && squarings < 60u) {
        norm *= 0.5;
        squarings++;
    }
    for (i = 0u; i < n; i++) {
        for (j = 0u; j < n; j++) {
            m[i][j] = ldexp(m[i][j], -(int)squarings);
            term[i][j] = (i == j) ? 1.0 : 0.0;
            out[i][j] = 0.0;
        }
    }
    for (t = 1u; t <= 14u; t++) {
        for (i = 0u; i < n; i++) {
            for (j = 0u; j < n; j++) {
                double s = 0.0;
                for (k = 0u; k < n; k++) {
                    s += term[i][k] * m[k][j];
                }
                tmp[i][j] = s / (double)t;
            }
        }
        for (i = 0u; i < n; i++) {
            for (j = 0u; j < n; j++) {
                term[i][j] = tmp[i][j];
                out[i][j] += tmp[i][j];
            }
        }
    }
    for (t = 0u; t < squarings; t++) {
        for (i = 0u; i < n; i++) {
            for (j = 0u; j < n; j++) {
                double s = 0.0;
                for (k = 0u; k < n; k++) {
                    s += out[i][k] * out[k][j];
                }
                tmp[i][j] = 2.0 * out[i][j] + s;
            }
        }
        for (i = 0u; i < n; i++) {
            for (j = 0u; j < n; j++) {
                out[i][j] = tmp[i][j];
            }
        }
    }
}

/* The sampled plant from the held command to the two samples the step reads,
 * in w: its denominator den[0..3] (monic) and the numerators num_theta,
 * num_e[0..2] over it. States: theta - theta_f, theta', and the torque the
 * loadcells see: the motor's (a continuous state) with a lag, else the
 * command held over the last period (a discrete one). e = tau / l (10).
 * With psi = phi - I, zI - phi = wI - psi. */
static void plant(double k, double inertia, double ell, double dt, double lag, double den[4], double num_theta[3],
                  double num_e[3])
{
    double aug[4][4] = { { 0.0 } };
    double e1[4][4];
    double psi[3][3] = { { 0.0 } };
    double gam[3] = { 0.0, 0.0, 0.0 };
    double m1[3][3];
    double m2[3][3];
    double tr;
    double c2;
    double det;
    unsigned nc = (lag > 0.0) ? 3u : 2u;
    unsigned i;
    unsigned j;
    unsigned q;
    /* x' = A x + B u over one period, u held: exp([[A B] [0 0]] dt) */
    aug[0][1] = dt;
    aug[1][0] = k / inertia * dt;
    aug[1][2] = dt / inertia;
    if (lag > 0.0) {
        aug[2][2] = -dt / lag;
        aug[2][3] = dt / lag;
    }
    expm1_4(aug, nc + 1u, e1);
    for (i = 0u; i < nc; i++) {
        for (j = 0u; j < nc; j++) {
            psi[i][j] = e1[i][j];
        }
        gam[i] = e1[i][nc];
    }
    if (lag <= 0.0) {
        psi[2][2] = -1.0; /* the held command is replaced each period: phi = 0 there */
        gam[2] = 1.0;     /* by the command, which the loadcells report at the next sample */
    }
    tr = psi[0][0] + psi[1][1] + psi[2][2];
    c2 = (psi[0][0] * psi[1][1] - psi[0][1] * psi[1][0]) + (psi[0][0] * psi[2][2] - psi[0][2] * psi[2][0]) +
         (psi[1][1] * psi[2][2] - psi[1][2] * psi[2][1]);
    det = psi[0][0] * (psi[1][1] * psi[2][2] - psi[1][2] * psi[2][1]) -
          psi[0][1] * (psi[1][0] * psi[2][2] - psi[1][2] * psi[2][0]) +
          psi[0][2] * (psi[1][0] * psi[2][1] - psi[1][1] * psi[2][0]);
    den[3] = 1.0;
    den[2] = -tr;
    den[1] = c2;
    den[0] = -det;
    /* adj(wI - psi) = w^2 I + w (psi - tr I) + (psi^2 - tr psi + c2 I) (Faddeev-LeVerrier) */
    for (i = 0u; i < 3u; i++) {
        for (j = 0u; j < 3u; j++) {
            double sq = 0.0;
            for (q = 0u; q < 3u; q++) {
                sq += psi[i][q] * psi[q][j];
            }
            m1[i][j] = psi[i][j] - ((i == j) ? tr : 0.0);
            m2[i][j] = sq - tr * psi[i][j] + ((i == j) ? c2 : 0.0);
        }
    }
    /* theta is state 0; e is state 2 over l */
    num_theta[2] = gam[0];
    num_theta[1] = m1[0][0] * gam[0] + m1[0][1] * gam[1] + m1[0][2] * gam[2];
    num_theta[0] = m2[0][0] * gam[0] + m2[0][1] * gam[1] + m2[0][2] * gam[2];
    num_e[2] = gam[2] / ell;
    num_e[1] = (m1[2][0] * gam[0] + m1[2][1] * gam[1] + m1[2][2] * gam[2]) / ell;
    num_e[0] = (m2[2][0] * gam[0] + m2[2][1] * gam[1] + m2[2][2] * gam[2]) / ell;
}

/* ---- the closed loop ---- */

typedef struct {
    double k; /* M L g env, N*m/rad */
    double inertia;
    double ell; /* (l_T + l_H) / 2 */
    /* the sampled plant for one motor lag, kept: it is most of a check's
     * cost on a core without a double FPU, and does not depend on the delay */
    double lag;
    bool have;
    double den[4];
    double nth[3];
    double ne[3];
} plant_consts_t;

static upr_err_t validate(const upr_robot_t *robot, const upr_loop_t *l, float env, plant_consts_t *pc)
{
    const double dt = (double)l->dt_s;
    if (!(isfinite(robot->body_mass_kg) && robot->body_mass_kg > 0.0f && isfinite(robot->body_com_m) &&
          robot->body_com_m > 0.0f && isfinite(robot->body_inertia_kgm2) && robot->body_inertia_kgm2 > 0.0f &&
          isfinite(robot->toe_m) && robot->toe_m > 0.0f && isfinite(robot->heel_m) && robot->heel_m > 0.0f &&
          isfinite(robot->gravity_mps2) && robot->gravity_mps2 > 0.0f && isfinite(env) && env > 0.0f)) {
        return UPR_ERR_ROBOT;
    }
    if (!(isfinite(l->kp) && l->kp >= 0.0f)) {
        return UPR_ERR_KP;
    }
    if (!(isfinite(l->kd) && l->kd >= 0.0f)) {
        return UPR_ERR_KD;
    }
    if (!isfinite(l->kf)) {
        return UPR_ERR_KF;
    }
    if (!(isfinite(l->dt_s) && l->dt_s > 0.0f && l->dt_s <= 0.1f)) {
        return UPR_ERR_DT;
    }
    if (!(isfinite(l->rate_cutoff_hz) && l->rate_cutoff_hz > 0.0f && 2.0 * (double)l->rate_cutoff_hz * dt < 1.0)) {
        return UPR_ERR_RATE_CUTOFF;
    }
    if (!(isfinite(l->motor_lag_s) && l->motor_lag_s >= 0.0f && l->motor_lag_s <= 1.0f)) {
        return UPR_ERR_MOTOR_LAG;
    }
    if (l->delay_ticks > UPR_DISCRETE_MAX_DELAY) {
        return UPR_ERR_DELAY;
    }
    pc->k = (double)robot->body_mass_kg * (double)robot->body_com_m * (double)robot->gravity_mps2 * (double)env;
    pc->inertia = (double)robot->body_inertia_kgm2;
    pc->ell = 0.5 * ((double)robot->toe_m + (double)robot->heel_m); /* Theorem 2 */
    pc->have = false;
    pc->lag = 0.0;
    return UPR_OK;
}

/* The characteristic polynomial of the closed loop in w = z - 1, p[0..n]
 * with p[n] = 1; alpha is the rate filter's coefficient (1: no filter).
 * Returns n.
 *
 * The step, in deviations, with u = theta and v = e as it reads them:
 *   r_j = (1 - alpha) r_(j-1) + (alpha/dt)(u_j - u_(j-1))     the rate
 *   s_j = s_(j-1) + dt v_j                                   the integrator (16)
 *   tau_j = -K_p u_j - K_d r_j + K_f s_j                      (12), (17)
 * so over D_c = (z - c)(z - 1) = (w + alpha) w, c = 1 - alpha:
 *   tau = N_u/D_c u + N_v/D_c v,  N_u = -(K_p (w + alpha) w + K_d alpha/dt w^2),
 *   N_v = K_f dt (w + 1)(w + alpha);
 * with the plant u = N_th/D tau, v = N_e/D tau, and the samples d periods
 * late (z^d = (1 + w)^d),
 *   p = (1 + w)^d D D_c - (N_th N_u + N_e N_v).
 * With K_f = 0 the step integrates nothing: D_c = w + alpha, N_v = 0. */
static unsigned char_poly(plant_consts_t *pc, const upr_loop_t *l, double alpha, double lag, uint32_t delay,
                          double p[MAX_ORDER + 1])
{
    const double dt = (double)l->dt_s;
    const double kp = (double)l->kp;
    const double kdr = (double)l->kd * alpha / dt;
    const double kf = (double)l->kf;
    const double *den = pc->den;
    const double *nth = pc->nth;
    const double *ne = pc->ne;
    double dc[3];
    double nu[3];
    double nv[3];
    double ddc[6];
    double prod[5];
    double binom[UPR_DISCRETE_MAX_DELAY + 1];
    unsigned nd; /* terms of D_c */
    unsigned n;
    unsigned i;
    if (!pc->have || pc->lag != lag) {
        plant(pc->k, pc->inertia, pc->ell, dt, lag, pc->den, pc->nth, pc->ne);
        pc->lag = lag;
        pc->have = true;
    }
    if (kf != 0.0) {
        nd = 3u;
        dc[0] = 0.0;
        dc[1] = alpha;
        dc[2] = 1.0;
        nu[0] = 0.0;
        nu[1] = -kp * alpha;
        nu[2] = -(kp + kdr);
        nv[0] = kf * dt * alpha;
        nv[1] = kf * dt * (1.0 + alpha);
        nv[2] = kf * dt;
    } else {
        nd = 2u;
        dc[0] = alpha;
        dc[1] = 1.0;
        nu[0] = -kp * alpha;
        nu[1] = -(kp + kdr);
        nv[0] = 0.0;
        nv[1] = 0.0;
    }
    n = 3u + (nd - 1u) + delay;
    poly_mul(den, 4u, dc, nd, ddc);
    binom[0] = 1.0; /* (1 + w)^d, exact in double for d <= 16 */
    for (i = 1u; i <= delay; i++) {
        unsigned j;
        binom[i] = 1.0;
        for (j = i - 1u; j > 0u; j--) {
            binom[j] += binom[j - 1u];
        }
    }
    poly_mul(binom, delay + 1u, ddc, 4u + nd - 1u, p);
    poly_mul(nth, 3u, nu, nd, prod);
    for (i = 0u; i < 3u + nd - 1u; i++) {
        p[i] -= prod[i];
    }
    poly_mul(ne, 3u, nv, nd, prod);
    for (i = 0u; i < 3u + nd - 1u; i++) {
        p[i] -= prod[i];
    }
    return n;
}

/* The slowest mode's rate sigma = ln(radius)/dt, to RATE_REL of itself or
 * RATE_ABS 1/s, whichever is coarser: the least sigma with every root inside
 * |z| < e^(sigma dt). The verdict at sigma = 0 gives its sign; doubling
 * |sigma| from RATE_ABS brackets it; bisection narrows the bracket. About
 * 2 + log2(|sigma|/RATE_ABS) + log2(1/RATE_REL) tests (some 20 for the
 * paper's loop), at most 2 RATE_STEPS. */
#define RATE_ABS   1e-4
#define RATE_REL   1e-5
#define RATE_STEPS 64u
static double slow_rate(const double *p, unsigned n, double dt, bool stable)
{
    const double dir = stable ? -1.0 : 1.0; /* toward the bracket's far end */
    double near = 0.0;                      /* inside(near) == !stable */
    double far = RATE_ABS;
    unsigned i;
    /* stable: every root inside at e^0 = 1; find far < 0 with some root outside */
    for (i = 0u; i < RATE_STEPS && inside_radius(p, n, exp(dir * far * dt)) == stable; i++) {
        near = far;
        far *= 2.0;
        if (dir * far * dt > 700.0) {
            return stable ? -INFINITY : INFINITY; /* a radius of 0 or beyond double */
        }
    }
    /* the least rate with every root inside lies between dir near and dir far */
    for (i = 0u; i < RATE_STEPS && far - near > RATE_ABS && far - near > RATE_REL * near; i++) {
        const double mid = 0.5 * (near + far);
        if (inside_radius(p, n, exp(dir * mid * dt)) == stable) {
            near = mid;
        } else {
            far = mid;
        }
    }
    /* sigma lies in [-far, -near) when stable, [near, far) when not: the middle */
    return dir * 0.5 * (near + far);
}

static double filter_alpha(const upr_loop_t *l)
{
    const double wc_dt = 2.0 * PI_D * (double)l->rate_cutoff_hz * (double)l->dt_s;
    return wc_dt / (1.0 + wc_dt);
}

/* ln(radius)/dt of the loop with the given filter, lag and delay. */
static double loop_rate(plant_consts_t *pc, const upr_loop_t *l, double alpha, double lag, uint32_t delay, bool *ok,
                        double *radius, uint32_t *order)
{
    double p[MAX_ORDER + 1];
    const unsigned n = char_poly(pc, l, alpha, lag, delay, p);
    const bool stable = inside_radius(p, n, 1.0);
    const double rate = slow_rate(p, n, (double)l->dt_s, stable);
    if (ok != NULL) {
        *ok = stable;
    }
    if (radius != NULL) {
        *radius = exp(rate * (double)l->dt_s);
    }
    if (order != NULL) {
        *order = (uint32_t)n;
    }
    return rate;
}

/* The margin of a validated loop at delay d. */
static void check_at(plant_consts_t *pc, const upr_loop_t *loop, uint32_t d, upr_discrete_margin_t *margin)
{
    double radius;
    bool ok;
    const double rate =
        loop_rate(pc, loop, filter_alpha(loop), (double)loop->motor_lag_s, d, &ok, &radius, &margin->order);
    margin->radius = (float)radius;
    margin->slow_mode_per_s = (float)rate;
    margin->ok = ok && isfinite(radius);
}

/* Validate, or leave a margin that says nothing is known. */
static upr_err_t begin(const upr_robot_t *robot, const upr_loop_t *loop, float env, upr_discrete_margin_t *margin,
                       plant_consts_t *pc)
{
    margin->ok = false;
    margin->radius = NAN;
    margin->slow_mode_per_s = NAN;
    margin->order = 0u;
    return validate(robot, loop, env, pc);
}

upr_err_t upr_discrete_check(const upr_robot_t *robot, const upr_loop_t *loop, float env, upr_discrete_margin_t *margin)
{
    plant_consts_t pc;
    upr_err_t err;
    if (robot == NULL || loop == NULL || margin == NULL) {
        return UPR_ERR_NULL;
    }
    err = begin(robot, loop, env, margin, &pc);
    if (err == UPR_OK) {
        check_at(&pc, loop, loop->delay_ticks, margin);
    }
    return err;
}

upr_err_t upr_discrete_check_delays(const upr_robot_t *robot, const upr_loop_t *loop, float env,
                                    upr_discrete_margin_t *margin, uint32_t *at_delay)
{
    plant_consts_t pc;
    upr_err_t err;
    uint32_t d;
    if (robot == NULL || loop == NULL || margin == NULL || at_delay == NULL) {
        return UPR_ERR_NULL;
    }
    *at_delay = loop->delay_ticks;
    err = begin(robot, loop, env, margin, &pc);
    if (err != UPR_OK) {
        return err;
    }
    for (d = 0u; d < loop->delay_ticks; d++) { /* the verdicts alone, on the one sampled plant */
        double p[MAX_ORDER + 1];
        const unsigned n = char_poly(&pc, loop, filter_alpha(loop), (double)loop->motor_lag_s, d, p);
        if (!inside_radius(p, n, 1.0)) {
            *at_delay = d;
            break;
        }
    }
    check_at(&pc, loop, *at_delay, margin);
    return UPR_OK;
}

/* Theorem 1's loop: the largest real part of the roots of (27), by bisection
 * on the shift s of Routh-Hurwitz (29) applied to p(lambda + s). */
static double continuous_rate(const plant_consts_t *pc, const upr_loop_t *l)
{
    const double p2 = ((double)l->kd * pc->ell - (double)l->kf * pc->inertia) / (pc->inertia * pc->ell); /* (28) */
    const double p1 = ((double)l->kp - pc->k) / pc->inertia;
    const double p0 = (double)l->kf * pc->k / (pc->inertia * pc->ell);
    double bound = fabs(p2) > fabs(p1) ? fabs(p2) : fabs(p1);
    double lo;
    double hi;
    unsigned i;
    bound = 1.0 + (fabs(p0) > bound ? fabs(p0) : bound);
    lo = -bound;
    hi = bound;
    for (i = 0u; i < 200u && hi - lo > 1e-9 * (1.0 + fabs(hi)); i++) {
        const double s = 0.5 * (lo + hi);
        /* q(lambda) = p(lambda + s) = lambda^3 + a2 lambda^2 + a1 lambda + a0 */
        const double a2 = p2 + 3.0 * s;
        const double a1 = p1 + 2.0 * p2 * s + 3.0 * s * s;
        const double a0 = p0 + p1 * s + p2 * s * s + s * s * s;
        if (a2 > 0.0 && a1 > 0.0 && a0 > 0.0 && a2 * a1 - a0 > 0.0) {
            hi = s; /* every root left of s */
        } else {
            lo = s;
        }
    }
    if (l->kf == 0.0f) {
        /* (14): the PD loop alone, lambda^2 + (K_d/I) lambda + (K_p - k)/I */
        const double b1 = (double)l->kd / pc->inertia;
        const double b0 = ((double)l->kp - pc->k) / pc->inertia;
        const double disc = b1 * b1 - 4.0 * b0;
        return disc >= 0.0 ? 0.5 * (-b1 + sqrt(disc)) : -0.5 * b1;
    }
    return hi;
}

upr_err_t upr_discrete_causes(const upr_robot_t *robot, const upr_loop_t *loop, float env,
                              upr_discrete_causes_t *causes)
{
    plant_consts_t pc;
    upr_err_t err;
    double alpha;
    double lag;
    if (robot == NULL || loop == NULL || causes == NULL) {
        return UPR_ERR_NULL;
    }
    err = validate(robot, loop, env, &pc);
    if (err != UPR_OK) {
        causes->full_per_s = NAN;
        causes->no_delay_per_s = NAN;
        causes->no_motor_per_s = NAN;
        causes->no_filter_per_s = NAN;
        causes->continuous_per_s = NAN;
        return err;
    }
    alpha = filter_alpha(loop);
    lag = (double)loop->motor_lag_s;
    causes->full_per_s = (float)loop_rate(&pc, loop, alpha, lag, loop->delay_ticks, NULL, NULL, NULL);
    causes->no_delay_per_s = (float)loop_rate(&pc, loop, alpha, lag, 0u, NULL, NULL, NULL);
    causes->no_motor_per_s = (float)loop_rate(&pc, loop, alpha, 0.0, loop->delay_ticks, NULL, NULL, NULL);
    causes->no_filter_per_s = (float)loop_rate(&pc, loop, 1.0, lag, loop->delay_ticks, NULL, NULL, NULL);
    causes->continuous_per_s = (float)continuous_rate(&pc, loop);
    return UPR_OK;
}

upr_loop_t upr_loop_from_def_f32(const upr_controller_def_f32_t *def, float motor_lag_s, uint32_t delay_ticks)
{
    upr_loop_t l;
    l.kp = def->kp;
    l.kd = def->kd;
    l.kf = def->kf;
    l.dt_s = def->dt_s;
    l.rate_cutoff_hz = def->rate_cutoff_hz;
    l.motor_lag_s = motor_lag_s;
    l.delay_ticks = delay_ticks;
    return l;
}

upr_loop_t upr_loop_from_def_q(const upr_controller_def_q_t *def, float motor_lag_s, uint32_t delay_ticks)
{
    upr_loop_t l;
    l.kp = (float)ldexp((double)def->kp, -16);
    l.kd = (float)ldexp((double)def->kd, -16);
    l.kf = (float)ldexp((double)def->kf, -24);
    l.dt_s = (float)((double)def->dt_us * 1e-6);
    l.rate_cutoff_hz = (float)ldexp((double)def->rate_cutoff_hz, -16);
    l.motor_lag_s = motor_lag_s;
    l.delay_ticks = delay_ticks;
    return l;
}
