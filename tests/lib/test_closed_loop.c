/* Closed loop: the real controller (both variants) at 1 kHz against
 *   - the nonlinear body (1) with loadcell forces from (3)-(5), i.e. (21)-(22);
 *   - the linearised plant, compared with the continuous system (26).
 * The plant is integrated by RK4 (4 sub-steps per tick) with the torque held
 * over each tick, as a motor driver holds it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "suites.h"

typedef struct {
    double M, L, I, lt, lh, lg, m, g; /* body and foot */
    double fx, fy;                    /* environment, N (7), reached after ramp_s */
    double ramp_s;                    /* the environment ramps linearly from 0 over ramp_s */
    double scale;                     /* current ramp fraction, set by run() */
    int linear;                       /* 1: I thdd = MLg r (th - th_f) + tau, F_H - F_T = tau / l */
} plant_t;

typedef struct {
    int fixed;
    upr_controller_f32_t f;
    upr_controller_q_t q;
} ctl_t;

static double env_r(const plant_t *p, double *theta_f)
{
    const double alpha = p->scale * p->fx / (p->M * p->g), beta = 1.0 - p->scale * p->fy / (p->M * p->g); /* (7), (8) */
    *theta_f = atan2(-alpha, beta);                                                                       /* (9) */
    return sqrt(alpha * alpha + beta * beta);
}

static double accel(const plant_t *p, double th, double tau)
{
    if (p->linear) {
        double thf;
        const double r = env_r(p, &thf);
        return (p->M * p->L * p->g * r * (th - thf) + tau) / p->I;
    }
    return (p->M * p->L * p->g * sin(th) + p->scale * (p->fx * p->L * cos(th) - p->fy * p->L * sin(th)) + tau) /
           p->I; /* (1) */
}

static void forces(const plant_t *p, double th, double thd, double tau, double *ft, double *fh)
{
    const double span = p->lt + p->lh;
    const double m_t = (p->lh + p->lg) / span * p->m, m_h = (p->lt - p->lg) / span * p->m; /* (6) */
    if (p->linear) {
        const double w = (p->M + p->m) * p->g;
        *ft = 0.5 * w - 0.5 * tau / (0.5 * span);
        *fh = 0.5 * w + 0.5 * tau / (0.5 * span); /* (10) */
        return;
    }
    {
        const double thdd = accel(p, th, tau);
        const double f_y = -p->M * p->L * thdd * sin(th) - p->M * p->L * thd * thd * cos(th) + p->M * p->g -
                           p->scale * p->fy;                 /* (3) */
        *ft = -tau / span + m_t * p->g + p->lh / span * f_y; /* (4) */
        *fh = tau / span + m_h * p->g + p->lt / span * f_y;  /* (5) */
    }
}

static void ctl_init(ctl_t *c, const upr_controller_def_f32_t *d, int fixed)
{
    c->fixed = fixed;
    if (fixed) {
        const upr_controller_def_q_t dq = def_q_from_f32(d);
        assert_int_equal(upr_controller_init_q(&c->q, &dq), UPR_OK);
    } else {
        assert_int_equal(upr_controller_init_f32(&c->f, d), UPR_OK);
    }
}

static double ctl_step(ctl_t *c, double th, double ft, double fh, uint32_t *flags)
{
    if (c->fixed) {
        const upr_input_q_t in = { tq(th, 28), tq(ft, 10), tq(fh, 10), 0u };
        const upr_output_q_t o = upr_controller_step_q(&c->q, &in);
        *flags = o.flags;
        return fq(o.tau_nm, 16);
    } else {
        const upr_input_f32_t in = { (float)th, (float)ft, (float)fh, 0u };
        const upr_output_f32_t o = upr_controller_step_f32(&c->f, &in);
        *flags = o.flags;
        return (double)o.tau_nm;
    }
}

/* Run for t_end seconds from theta0; return the final theta (and the mean
 * over the last second in *mean), or NAN-free divergence reported by *fell. */
static double run(plant_t *p, const upr_controller_def_f32_t *d, int fixed, double theta0, double t_end,
                  double *mean_last_s, int *fell, double *trace, int trace_every)
{
    ctl_t c;
    double th = theta0, thd = 0.0, tau = 0.0, sum = 0.0;
    const double dt = (double)d->dt_s;
    const long n = (long)(t_end / dt + 0.5), last = (long)(1.0 / dt + 0.5);
    long k;
    int s;
    ctl_init(&c, d, fixed);
    *fell = 0;
    for (k = 0; k < n; k++) {
        double ft, fh;
        uint32_t flags;
        p->scale = (p->ramp_s > 0.0) ? fmin(1.0, (double)k * dt / p->ramp_s) : 1.0;
        forces(p, th, thd, tau, &ft, &fh);
        tau = ctl_step(&c, th, ft, fh, &flags);
        if (flags & UPR_FLAG_FALL) {
            if (getenv("UPR_TEST_VERBOSE") != NULL) {
                printf("fell at t=%.3f s: theta %.4f, F_T %.3f, F_H %.3f, flags 0x%x\n", (double)k * dt, th, ft, fh,
                       (unsigned)flags);
            }
            *fell = 1;
            break;
        }
        for (s = 0; s < 4; s++) { /* RK4 of (th, thd) with tau held */
            const double h = dt / 4.0;
            const double k1a = thd, k1b = accel(p, th, tau);
            const double k2a = thd + 0.5 * h * k1b, k2b = accel(p, th + 0.5 * h * k1a, tau);
            const double k3a = thd + 0.5 * h * k2b, k3b = accel(p, th + 0.5 * h * k2a, tau);
            const double k4a = thd + h * k3b, k4b = accel(p, th + h * k3a, tau);
            th += h / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
            thd += h / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
        }
        if (trace != NULL && k % trace_every == 0) {
            trace[k / trace_every] = th;
        }
        if (k >= n - last) {
            sum += th;
        }
    }
    *mean_last_s = sum / (double)last;
    return th;
}

static plant_t paper_plant(void)
{
    plant_t p = { 0.62, 0.275, 0.052, 0.06, 0.06, 0.0, 0.49, 9.81, 0.0, 0.0, 0.0, 1.0, 0 };
    return p;
}

static void slope(plant_t *p, double phi)
{
    /* a slope phi raising the toe, in the body's frame: alpha = -sin phi, beta' = 1 - cos phi */
    p->fx = -sin(phi) * p->M * p->g;
    p->fy = (1.0 - cos(phi)) * p->M * p->g;
}

/* The environment ramps in over 10 s: with the paper's gains the integrator
 * must supply K_p theta_f / K_f = 75 N s on a 0.3 rad slope, at a rate
 * e = tau / l that the foot's support caps (|tau| < l (M + m) g = 0.65 N m
 * before a contact lifts), so a faster tilt lifts the toe or heel: a
 * property of the law and this foot, not of the code (README). */
static void test_converges_to_theta_f(void **state)
{
    const upr_controller_def_f32_t d = upr_default_controller_def_f32();
    int fixed, i, fell;
    (void)state;
    for (fixed = 0; fixed <= 1; fixed++) {
        for (i = 0; i < 3; i++) {
            plant_t p = paper_plant();
            double thf, mean;
            if (i == 0)
                slope(&p, 0.3);
            if (i == 1)
                slope(&p, -0.2);
            if (i == 2)
                p.fx = 0.3 * p.M * p.g; /* a flow toward the toe, alpha 0.3 */
            p.ramp_s = 10.0;
            run(&p, &d, fixed, 0.0, 60.0, &mean, &fell, NULL, 1);
            (void)env_r(&p, &thf);
            assert_false(fell);
            printf("closed loop (%s) case %d: theta_f %.4f, mean of last s %.5f\n", fixed ? "q" : "f32", i, thf, mean);
            assert_near(mean, thf, 2e-3);
        }
    }
}

static void test_force_only_and_violating_gains_fall(void **state)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    plant_t p = paper_plant();
    int fixed, fell;
    double mean;
    (void)state;
    for (fixed = 0; fixed <= 1; fixed++) {
        d = upr_default_controller_def_f32();
        d.kp = 0.0f;
        d.kd = 0.0f; /* force-only (11): K_p = K_d = 0 */
        run(&p, &d, fixed, 0.01, 20.0, &mean, &fell, NULL, 1);
        assert_true(fell);
        d = upr_default_controller_def_f32();
        /* violates (18): K_p < M L g = 1.67. (26) then has a complex pair
         * with real part ~ +0.22 /s: an oscillation growing from 0.01 rad
         * past the 1 rad limit within about 25 s. */
        d.kp = 1.0f;
        run(&p, &d, fixed, 0.01, 60.0, &mean, &fell, NULL, 1);
        assert_true(fell);
    }
}

static void test_asymmetric_foot_bias(void **state)
{
    /* l_T 0.08, l_H 0.04: without compensation the integrator drives F_H = F_T,
     * which needs tau = -(l_T + l_H)/2 ((m_H - m_T) g + r M g) = -0.2178 N m and
     * leans the body to asin(0.2178 / 1.6726) = 0.1306 rad. With (30) the
     * integrand is tau / l and the body stands at theta_f = 0. */
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    plant_t p = paper_plant();
    int fixed, fell;
    double mean;
    const double span = 0.12, m_t = 0.04 / span * 0.49, m_h = 0.08 / span * 0.49;
    const double tau_bar = -0.5 * span * ((m_h - m_t) * 9.81 + (0.04 / span) * 0.62 * 9.81);
    const double th_bias = asin(-tau_bar / (0.62 * 0.275 * 9.81));
    (void)state;
    p.lt = 0.08;
    p.lh = 0.04;
    d.toe_m = 0.08f;
    d.heel_m = 0.04f;
    assert_near(th_bias, 0.1306, 1e-3);
    for (fixed = 0; fixed <= 1; fixed++) {
        d.compensate_asymmetry = false;
        run(&p, &d, fixed, 0.0, 60.0, &mean, &fell, NULL, 1);
        assert_false(fell);
        assert_near(mean, th_bias, 0.02 * th_bias);
        d.compensate_asymmetry = true;
        run(&p, &d, fixed, 0.0, 60.0, &mean, &fell, NULL, 1);
        assert_false(fell);
        assert_near(mean, 0.0, 2e-3);
        /* a foot centre of mass off the ankle too */
        p.lg = 0.015;
        d.foot_com_m = 0.015f;
        run(&p, &d, fixed, 0.0, 60.0, &mean, &fell, NULL, 1);
        assert_near(mean, 0.0, 2e-3);
        p.lg = 0.0;
        d.foot_com_m = 0.0f;
    }
}

/* The continuous linear system (26) from (theta0, 0, 0), by RK4. */
static void linear26(const plant_t *p, const upr_controller_def_f32_t *d, double theta0, double t_end, double *trace,
                     int trace_every)
{
    double thf;
    const double r = env_r(p, &thf), mlg = p->M * p->L * p->g * r, ell = 0.5 * (p->lt + p->lh);
    const double kp = d->kp, kd = d->kd, kf = d->kf, thd_ = d->theta_d_rad;
    const double A[3][3] = { { 0, 1, 0 },
                             { (mlg - kp) / p->I, -kd / p->I, kf / p->I },
                             { -kp / ell, -kd / ell, kf / ell } };
    /* deviation from the equilibrium (25) */
    double x[3] = { theta0 - thf, 0.0, -kp / kf * (thf - thd_) };
    const double h = (double)d->dt_s;
    const long n = (long)(t_end / h + 0.5);
    long k;
    int i, j, st;
    for (k = 0; k < n; k++) {
        double ks[4][3], tmp[3];
        for (st = 0; st < 4; st++) {
            const double c = (st == 0) ? 0.0 : (st == 3 ? 1.0 : 0.5);
            for (i = 0; i < 3; i++)
                tmp[i] = x[i] + (st ? c * h * ks[st - 1][i] : 0.0);
            for (i = 0; i < 3; i++) {
                ks[st][i] = 0.0;
                for (j = 0; j < 3; j++)
                    ks[st][i] += A[i][j] * tmp[j];
            }
        }
        for (i = 0; i < 3; i++)
            x[i] += h / 6.0 * (ks[0][i] + 2 * ks[1][i] + 2 * ks[2][i] + ks[3][i]);
        if (k % trace_every == 0)
            trace[k / trace_every] = x[0] + thf;
    }
}

static void test_linear_plant_matches_eq26(void **state)
{
    /* From rest at theta0 = 0.05 on level ground, the sampled loop (1 kHz,
     * filtered rate) tracks (26) within 1 % of the initial deviation (0.3 %
     * measured): the filter's 5.3 ms lag and the 1 ms hold are small against
     * the closed-loop time constants of >= 36 ms. */
    const upr_controller_def_f32_t d = upr_default_controller_def_f32();
    plant_t p = paper_plant();
    static double a[1000], b[1000];
    double mean, thf, worst = 0.0;
    int fixed, fell, i;
    (void)state;
    p.linear = 1;
    (void)env_r(&p, &thf);
    linear26(&p, &d, 0.05, 20.0, b, 20);
    for (fixed = 0; fixed <= 1; fixed++) {
        run(&p, &d, fixed, 0.05, 20.0, &mean, &fell, a, 20);
        assert_false(fell);
        for (i = 0; i < 1000; i++) {
            worst = fmax(worst, fabs(a[i] - b[i]));
        }
        printf("closed loop vs (26) (%s): max |dtheta| %.5f rad over 20 s (initial deviation %.3f)\n",
               fixed ? "q" : "f32", worst, fabs(0.05 - thf));
        assert_true(worst < 0.01 * fabs(0.05 - thf));
        assert_near(mean, thf, 1e-3);
    }
}

int suite_closed_loop(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_converges_to_theta_f),
        cmocka_unit_test(test_force_only_and_violating_gains_fall),
        cmocka_unit_test(test_asymmetric_foot_bias),
        cmocka_unit_test(test_linear_plant_matches_eq26),
    };
    return cmocka_run_group_tests_name("closed_loop", tests, NULL, NULL);
}
