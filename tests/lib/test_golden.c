/* Both variants against golden vectors from the independent numpy reference
 * (tests/lib/gen_golden.py), and against each other: 20 episodes x 500 steps
 * = 10,000 samples with random gains, periods, feet and inputs.
 *
 * Stated tolerances, from the error budget of the fixed-point path:
 *   fixed vs reference: tau, tau_theta and K_f tau_f within 4 LSB of Q15.16
 *     (6.1e-5 N m): 0.5 LSB rounding in each of the three products, < 1 LSB
 *     from the rate filter's recursive rounding (its Q8.23 error stays below
 *     0.5/alpha LSB), < 1 LSB drift of the integrator from the Q21.10
 *     rounding of the asymmetric bias over 500 ticks.
 *   e within 1 LSB of Q21.10; thetadot within 64 LSB of Q8.23 (7.6e-6 rad/s).
 *   f32 vs reference: within 2e-5 N m (float32 rounding, 2^-24 relative, of
 *     an integrator summed over 500 ticks and of the rate difference).
 *   f32 vs fixed: the sum of the two.
 */
#include <math.h>
#include <stdio.h>

#include "suites.h"
#include "golden.h"

#define TAU_TOL_Q  (4.0 / 65536.0)
#define E_TOL_Q    (1.0 / 1024.0)
#define RATE_TOL_Q (64.0 / 8388608.0)
#define TAU_TOL_F  2e-5

static void defs_for(const golden_def_t *g, upr_controller_def_q_t *dq, upr_controller_def_f32_t *df)
{
    *dq = upr_default_controller_def_q();
    dq->kp = g->kp;
    dq->kd = g->kd;
    dq->kf = g->kf;
    dq->theta_d_rad = g->theta_d;
    dq->dt_us = g->dt_us;
    dq->rate_cutoff_hz = g->cutoff;
    dq->toe_m = g->toe;
    dq->heel_m = g->heel;
    dq->foot_com_m = g->com;
    dq->foot_mass_kg = g->mass;
    dq->gravity_mps2 = g->g;
    dq->compensate_asymmetry = g->comp != 0;
    dq->torque_limit_nm = tq(1000.0, 16); /* the vectors test the law, not saturation */
    dq->theta_limit_rad = tq(1.5, 28);
    dq->contact_min_n = 0;
    *df = upr_default_controller_def_f32();
    df->kp = (float)fq(g->kp, 16);
    df->kd = (float)fq(g->kd, 16);
    df->kf = (float)fq(g->kf, 24);
    df->theta_d_rad = (float)fq(g->theta_d, 28);
    df->dt_s = (float)(g->dt_us * 1e-6);
    df->rate_cutoff_hz = (float)fq(g->cutoff, 16);
    df->toe_m = (float)fq(g->toe, 16);
    df->heel_m = (float)fq(g->heel, 16);
    df->foot_com_m = (float)fq(g->com, 16);
    df->foot_mass_kg = (float)fq(g->mass, 16);
    df->gravity_mps2 = (float)fq(g->g, 16);
    df->compensate_asymmetry = g->comp != 0;
    df->torque_limit_nm = 1000.0f;
    df->theta_limit_rad = 1.5f;
    df->contact_min_n = 0.0f;
}

static upr_input_f32_t f32_input(const golden_row_t *r)
{
    upr_input_f32_t in;
    in.theta_rad = (float)fq(r->theta_q28, 28);
    in.f_toe_n = (float)fq(r->ft_q10, 10);
    in.f_heel_n = (float)fq(r->fh_q10, 10);
    in.age_ticks = 0u;
    return in;
}

static void test_golden_vectors(void **state)
{
    double worst_q = 0.0, worst_f = 0.0, worst_fq = 0.0;
    int ep, k, n = 0;
    (void)state;
    for (ep = 0; ep < GOLDEN_EPISODES; ep++) {
        upr_controller_def_q_t dq;
        upr_controller_def_f32_t df;
        upr_controller_q_t cq;
        upr_controller_f32_t cf;
        defs_for(&golden_defs[ep], &dq, &df);
        assert_int_equal(upr_controller_init_q(&cq, &dq), UPR_OK);
        assert_int_equal(upr_controller_init_f32(&cf, &df), UPR_OK);
        for (k = 0; k < GOLDEN_STEPS; k++) {
            const golden_row_t *r = &golden_rows[ep * GOLDEN_STEPS + k];
            const upr_input_q_t iq = { r->theta_q28, r->ft_q10, r->fh_q10, 0u };
            const upr_input_f32_t inf = f32_input(r);
            upr_output_q_t oq;
            upr_output_f32_t of;
            double tq_, tf_;
            oq = upr_controller_step_q(&cq, &iq);
            of = upr_controller_step_f32(&cf, &inf);
            assert_int_equal(oq.flags, 0);
            assert_int_equal(of.flags, 0);
            tq_ = fq(oq.tau_nm, 16);
            tf_ = (double)of.tau_nm;
            assert_near(tq_, r->tau, TAU_TOL_Q);
            assert_near(fq(oq.tau_theta_nm, 16), r->tau_theta, TAU_TOL_Q);
            assert_near(fq(oq.tau_force_nm, 16), r->tau_force, TAU_TOL_Q);
            assert_near(fq(oq.error_n, 10), r->e, E_TOL_Q);
            assert_near(fq(oq.theta_dot_radps, 23), r->rate, RATE_TOL_Q);
            assert_near(tf_, r->tau, TAU_TOL_F);
            assert_near(of.tau_force_nm, r->tau_force, TAU_TOL_F);
            assert_near(tf_, tq_, TAU_TOL_F + TAU_TOL_Q);
            worst_q = fmax(worst_q, fabs(tq_ - r->tau));
            worst_f = fmax(worst_f, fabs(tf_ - r->tau));
            worst_fq = fmax(worst_fq, fabs(tf_ - tq_));
            n++;
        }
    }
    assert_true(n >= 10000);
    printf("golden: %d samples; max |tau| error: fixed %.3g N m (%.2f LSB), f32 %.3g N m, f32-fixed %.3g N m\n", n,
           worst_q, worst_q * 65536.0, worst_f, worst_fq);
}

/* The same with the limits on: saturation, conditional integration, the
 * integrator clamp, and the fall latch (tilt, contact loss). The generator
 * keeps every freeze decision at least 1e-4 N m from the limit and the
 * integrand 0.02 N from 0, so that neither variant's rounding can take the
 * other branch; where the output sits within rounding of the limit the
 * SATURATED flag is not compared (the clipped torque agrees either way). */
#define AMBIGUOUS_SAT (1u << 31)
#define LIMIT_FLAGS                                                                                            \
    (UPR_FLAG_SATURATED | UPR_FLAG_INT_FROZEN | UPR_FLAG_INT_CLAMPED | UPR_FLAG_FALL | UPR_FLAG_CONTACT_LOSS | \
     UPR_FLAG_TILT)

static void test_golden_vectors_with_limits(void **state)
{
    double worst_q = 0.0, worst_f = 0.0;
    int ep, k, n_sat = 0, n_frozen = 0, n_fall = 0;
    (void)state;
    for (ep = 0; ep < GOLDEN_LIMIT_EPISODES; ep++) {
        const golden_limit_def_t *g = &golden_limit_defs[ep];
        upr_controller_def_q_t dq;
        upr_controller_def_f32_t df;
        upr_controller_q_t cq;
        upr_controller_f32_t cf;
        defs_for(&g->d, &dq, &df);
        dq.torque_limit_nm = g->torque_limit;
        dq.theta_limit_rad = g->theta_limit;
        dq.contact_min_n = g->contact_min;
        dq.contact_loss_ticks = g->contact_ticks;
        df.torque_limit_nm = (float)fq(g->torque_limit, 16);
        df.theta_limit_rad = (float)fq(g->theta_limit, 28);
        df.contact_min_n = (float)fq(g->contact_min, 10);
        df.contact_loss_ticks = g->contact_ticks;
        assert_int_equal(upr_controller_init_q(&cq, &dq), UPR_OK);
        assert_int_equal(upr_controller_init_f32(&cf, &df), UPR_OK);
        for (k = 0; k < GOLDEN_STEPS; k++) {
            const golden_limit_row_t *row = &golden_limit_rows[ep * GOLDEN_STEPS + k];
            const golden_row_t *r = &row->r;
            const upr_input_q_t iq = { r->theta_q28, r->ft_q10, r->fh_q10, 0u };
            const uint32_t mask = LIMIT_FLAGS & ~((row->flags & AMBIGUOUS_SAT) ? UPR_FLAG_SATURATED : 0u);
            const uint32_t want = row->flags & mask;
            const upr_input_f32_t inf = f32_input(r);
            upr_output_q_t oq;
            upr_output_f32_t of;
            oq = upr_controller_step_q(&cq, &iq);
            of = upr_controller_step_f32(&cf, &inf);
            assert_int_equal(oq.flags & mask, want);
            assert_int_equal(of.flags & mask, want);
            assert_near(fq(oq.tau_nm, 16), r->tau, TAU_TOL_Q);
            assert_near(fq(oq.tau_theta_nm, 16), r->tau_theta, TAU_TOL_Q);
            assert_near(fq(oq.tau_force_nm, 16), r->tau_force, TAU_TOL_Q);
            assert_near(fq(oq.error_n, 10), r->e, E_TOL_Q);
            assert_near((double)of.tau_nm, r->tau, TAU_TOL_F);
            assert_near((double)of.tau_force_nm, r->tau_force, TAU_TOL_F);
            worst_q = fmax(worst_q, fabs(fq(oq.tau_nm, 16) - r->tau));
            worst_f = fmax(worst_f, fabs((double)of.tau_nm - r->tau));
            n_sat += (want & UPR_FLAG_SATURATED) != 0u;
            n_frozen += (want & UPR_FLAG_INT_FROZEN) != 0u;
            n_fall += (want & UPR_FLAG_FALL) != 0u;
        }
    }
    /* the episodes do reach the limits (else this test would prove nothing) */
    assert_true(n_sat > 500 && n_frozen > 500 && n_fall > 500);
    printf("golden with limits: %d samples (%d saturated, %d frozen, %d latched); max |tau| error: fixed %.3g N m, "
           "f32 %.3g N m\n",
           GOLDEN_LIMIT_EPISODES * GOLDEN_STEPS, n_sat, n_frozen, n_fall, worst_q, worst_f);
}

int suite_golden(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_golden_vectors),
        cmocka_unit_test(test_golden_vectors_with_limits),
    };
    return cmocka_run_group_tests_name("golden", tests, NULL, NULL);
}
