/* Every equation against hand-computed values (numbers worked by hand in the comments). */
#include <math.h>

#include "suites.h"

static void test_defaults_are_paper_gains(void **state)
{
    const upr_controller_def_f32_t d = upr_default_controller_def_f32();
    const upr_controller_def_q_t q = upr_default_controller_def_q();
    (void)state;
    assert_near(d.kp, 2.5, 0);
    assert_near(d.kd, 1.5, 0);
    assert_near(d.kf, 0.01, 1e-9);
    assert_near(d.dt_s, 0.001, 1e-9);
    /* The Q defaults are the f32 defaults rounded to their formats. */
    {
        const upr_controller_def_q_t r = def_q_from_f32(&d);
        assert_int_equal(q.kp, r.kp);
        assert_int_equal(q.kd, r.kd);
        assert_int_equal(q.kf, r.kf);
        assert_int_equal(q.dt_us, r.dt_us);
        assert_int_equal(q.rate_cutoff_hz, r.rate_cutoff_hz);
        assert_int_equal(q.toe_m, r.toe_m);
        assert_int_equal(q.heel_m, r.heel_m);
        assert_int_equal(q.foot_mass_kg, r.foot_mass_kg);
        assert_int_equal(q.gravity_mps2, r.gravity_mps2);
        assert_int_equal(q.torque_limit_nm, r.torque_limit_nm);
        assert_int_equal(q.theta_limit_rad, r.theta_limit_rad);
        assert_int_equal(q.force_max_n, r.force_max_n);
        assert_int_equal(q.contact_min_n, r.contact_min_n);
    }
}

static void test_symmetric_foot_is_eq16(void **state)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    float gh, gt, b;
    (void)state;
    d.foot_mass_kg = 0.7f; /* any mass: a symmetric foot has no bias */
    upr_force_error_coeffs_f32(&d, &gh, &gt, &b);
    assert_near(gh, 1.0, 0);
    assert_near(gt, 1.0, 0);
    assert_near(b, 0.0, 0);
}

static void test_eq30_asymmetric_by_hand(void **state)
{
    /* l_T 0.08, l_H 0.04, l_G 0.01, m 0.5, g 9.81, F_H 5, F_T 3:
     * m_T = 0.05/0.12*0.5 = 0.208333, m_H = 0.07/0.12*0.5 = 0.291667     (6)
     * (m_H - m_T) g = 0.8175; fbar_y = 8 - 0.5*9.81 = 3.095               (31)
     * e = 5 - 3 - 0.8175 - (1/3)*3.095 = 0.1508333                        (30) */
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_f32_t c;
    upr_controller_q_t cq;
    upr_input_f32_t in = { 0.0f, 3.0f, 5.0f, 0u };
    upr_input_q_t inq = { 0, 3 * 1024, 5 * 1024, 0u };
    float gh, gt, b;
    (void)state;
    d.toe_m = 0.08f;
    d.heel_m = 0.04f;
    d.foot_com_m = 0.01f;
    d.foot_mass_kg = 0.5f;
    upr_force_error_coeffs_f32(&d, &gh, &gt, &b);
    assert_near(gh, 2.0 / 3.0, 1e-6);
    assert_near(gt, 4.0 / 3.0, 1e-6);
    assert_near(b, 0.8175, 1e-6);
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    assert_near(upr_controller_step_f32(&c, &in).error_n, 0.1508333, 1e-5);
    {
        const upr_controller_def_q_t dq = def_q_from_f32(&d);
        assert_int_equal(upr_controller_init_q(&cq, &dq), UPR_OK);
        /* Q21.10: 0.1508333 N = 154.45 LSB; parameters rounded to Q15.16 move it < 1 LSB */
        assert_near(upr_controller_step_q(&cq, &inq).error_n, 154.45, 1.5);
    }
    /* Switched off it is eq. (16): e = F_H - F_T = 2. */
    d.compensate_asymmetry = false;
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    assert_near(upr_controller_step_f32(&c, &in).error_n, 2.0, 0);
}

static void test_eq12_eq17_first_step(void **state)
{
    /* theta = 0.1, theta_d = 0, first step (rate 0): tau_theta = -2.5*0.1 = -0.25  (12)
     * F_H - F_T = 1 N: tau_f = 1 * 0.001 = 0.001 N s, K_f tau_f = 1e-5          (16), (17) */
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_f32_t c;
    upr_input_f32_t in = { 0.1f, 2.0f, 3.0f, 0u };
    upr_output_f32_t o;
    (void)state;
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.tau_theta_nm, -0.25, 1e-7);
    assert_near(o.tau_f_ns, 0.001, 1e-9);
    assert_near(o.tau_force_nm, 1e-5, 1e-10);
    assert_near(o.tau_nm, -0.25 + 1e-5, 1e-7);
    assert_int_equal(o.flags, 0);
    /* Second step at theta = 0.1 + 1e-3: raw rate 1 rad/s, filtered by
     * alpha = w/(1+w), w = 2 pi 30 0.001 = 0.188496 -> alpha = 0.158600   */
    in.theta_rad = 0.101f;
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.theta_dot_radps, 0.158600, 1e-4);
    assert_near(o.tau_theta_nm, -1.5 * 0.158600 - 2.5 * 0.101, 2e-4);
}

static void test_eq9_theta_f(void **state)
{
    (void)state;
    assert_near(upr_theta_f(0.0f, 1.0f), 0.0, 0);
    /* slope phi raises the toe: alpha = -sin phi, beta = cos phi -> theta_f = phi */
    assert_near(upr_theta_f(-sinf(0.3f), cosf(0.3f)), 0.3, 1e-6);
    /* a flow toward the toe (alpha 0.5) leans the body toward the heel: atan(-0.5) */
    assert_near(upr_theta_f(0.5f, 1.0f), -0.4636476, 1e-6);
    assert_true(isnan(upr_theta_f(0.0f, 0.0f)));
}

static void test_eq25_equilibrium(void **state)
{
    float th, tf;
    (void)state;
    /* 2.5/0.01 * 0.3 = 75 N s, the figure the Q-format analysis is sized for */
    upr_equilibrium(0.3f, 0.0f, 2.5f, 0.01f, &th, &tf);
    assert_near(th, 0.3, 1e-7);
    assert_near(tf, 75.0, 1e-3);
    upr_equilibrium(0.3f, 0.1f, 2.5f, 0.0f, &th, &tf);
    assert_true(isnan(tf));
}

static void test_eq28_char_poly(void **state)
{
    /* M L g = 0.62*0.275*9.81 = 1.6726050, l = 0.06, I = 0.052:
     * p2 = (1.5*0.06 - 0.01*0.052)/(0.052*0.06) = 28.679487
     * p1 = (2.5 - 1.672605)/0.052 = 15.911442
     * p0 = 0.01*1.672605/0.00312 = 5.3609135 */
    const upr_robot_t r = upr_default_robot();
    float p2, p1, p0;
    (void)state;
    upr_char_poly(&r, 2.5f, 1.5f, 0.01f, 1.0f, &p2, &p1, &p0);
    assert_near(p2, 28.679487, 1e-4);
    assert_near(p1, 15.911442, 1e-4);
    assert_near(p0, 5.3609135, 1e-5);
}

static void test_gain_check_theorem1(void **state)
{
    /* (18) 2.5 - 1.672605 = 0.827395
     * (19) 0.06/0.052*1.5 - 0.01 = 1.7207692
     * (20) (0.09 - 0.00052)*2.5 - 0.09*1.672605 = 0.0731656
     * (29) p1 p2 - p0 = 15.9114423*28.6794872 - 5.3609135 = 450.97109 */
    const upr_robot_t r = upr_default_robot();
    upr_gain_margin_t m;
    (void)state;
    assert_int_equal(upr_gain_check(&r, 2.5f, 1.5f, 0.01f, 1.0f, &m), UPR_OK);
    assert_true(m.ok);
    assert_near(m.m18, 0.827395, 1e-5);
    assert_near(m.m19_upper, 1.7207692, 1e-5);
    assert_near(m.m19_lower, 0.01, 1e-9);
    assert_near(m.m20, 0.0731656, 1e-5);
    assert_near(m.hurwitz, 450.97109, 1e-3); /* float32: p1 p2 to a few 1e-6 relative */
    /* force-only gains (11): K_p = K_d = 0 */
    assert_int_equal(upr_gain_check(&r, 0.0f, 0.0f, 0.01f, 1.0f, &m), UPR_OK);
    assert_false(m.ok);
    assert_true(m.m18 < 0.0f);
    /* K_p below M L g violates (18) */
    assert_int_equal(upr_gain_check(&r, 1.5f, 1.5f, 0.01f, 1.0f, &m), UPR_OK);
    assert_false(m.ok);
    /* K_f above (l/I) K_d violates (19) */
    assert_int_equal(upr_gain_check(&r, 2.5f, 1.5f, 2.0f, 1.0f, &m), UPR_OK);
    assert_false(m.ok);
    assert_true(m.m19_upper < 0.0f);
    /* (20) alone: K_d small enough that (K_d l - K_f I) K_p < K_d l M L g, with (18), (19) holding:
     * K_p 1.7, K_d 0.01, K_f 0.005: (0.0006 - 0.00026)*1.7 = 0.000578 < 0.0006*1.6726 = 0.0010036 */
    assert_int_equal(upr_gain_check(&r, 1.7f, 0.01f, 0.005f, 1.0f, &m), UPR_OK);
    assert_true(m.m18 > 0.0f && m.m19_upper > 0.0f);
    assert_true(m.m20 < 0.0f);
    assert_false(m.ok);
    /* K_f <= 0 violates (19)'s lower bound alone: (20) and (29) only grow with -K_f */
    assert_int_equal(upr_gain_check(&r, 2.5f, 1.5f, -0.01f, 1.0f, &m), UPR_OK);
    assert_true(m.m18 > 0.0f && m.m19_upper > 0.0f && m.m20 > 0.0f && m.hurwitz > 0.0f);
    assert_true(m.m19_lower < 0.0f);
    assert_false(m.ok);
    assert_int_equal(upr_gain_check(&r, 2.5f, 1.5f, 0.0f, 1.0f, &m), UPR_OK);
    assert_false(m.ok); /* 0 < K_f is strict */
    /* a flow field with sqrt(a^2+b^2) = 1.5 needs K_p > 2.509: the paper's gains fail */
    assert_int_equal(upr_gain_check(&r, 2.5f, 1.5f, 0.01f, 1.5f, &m), UPR_OK);
    assert_false(m.ok);
    assert_int_equal(upr_gain_check(NULL, 2.5f, 1.5f, 0.01f, 1.0f, &m), UPR_ERR_NULL);
}

static void test_flag_names(void **state)
{
    (void)state;
    assert_string_equal(upr_flag_name(UPR_FLAG_SATURATED), "SATURATED");
    assert_string_equal(upr_flag_name(UPR_FLAG_INT_FROZEN), "INT_FROZEN");
    assert_string_equal(upr_flag_name(UPR_FLAG_INT_CLAMPED), "INT_CLAMPED");
    assert_string_equal(upr_flag_name(UPR_FLAG_NONFINITE), "NONFINITE");
    assert_string_equal(upr_flag_name(UPR_FLAG_RANGE), "RANGE");
    assert_string_equal(upr_flag_name(UPR_FLAG_STALE), "STALE");
    assert_string_equal(upr_flag_name(UPR_FLAG_FALL), "FALL");
    assert_string_equal(upr_flag_name(UPR_FLAG_CONTACT_LOSS), "CONTACT_LOSS");
    assert_string_equal(upr_flag_name(UPR_FLAG_TILT), "TILT");
    assert_string_equal(upr_flag_name(UPR_FLAG_NOT_INIT), "NOT_INIT");
    assert_null(upr_flag_name(0u));
    assert_null(upr_flag_name(UPR_FLAG_FALL | UPR_FLAG_TILT));
    assert_null(upr_flag_name(UPR_FLAG_NOT_INIT << 1));
}

static void test_err_field_names(void **state)
{
    (void)state;
    assert_string_equal(upr_err_field(UPR_OK), "ok");
    assert_string_equal(upr_err_field(UPR_ERR_KP), "kp");
    assert_string_equal(upr_err_field(UPR_ERR_CONTACT_MIN), "contact_min_n");
    assert_string_equal(upr_err_field(UPR_ERR_RANGE), "range");
    assert_string_equal(upr_err_field((upr_err_t)999), "unknown");
}

int suite_equations(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_are_paper_gains),
        cmocka_unit_test(test_symmetric_foot_is_eq16),
        cmocka_unit_test(test_eq30_asymmetric_by_hand),
        cmocka_unit_test(test_eq12_eq17_first_step),
        cmocka_unit_test(test_eq9_theta_f),
        cmocka_unit_test(test_eq25_equilibrium),
        cmocka_unit_test(test_eq28_char_poly),
        cmocka_unit_test(test_gain_check_theorem1),
        cmocka_unit_test(test_err_field_names),
        cmocka_unit_test(test_flag_names),
    };
    return cmocka_run_group_tests_name("equations", tests, NULL, NULL);
}
