/* The discrete stability check (upr_discrete_check): pinned values from the
 * independent reference of tests/py/test_discrete.py (the closed loop's state
 * matrix and numpy's eigenvalues), the errors, and both definitions' loops. */
#include <math.h>

#include "suites.h"

static upr_loop_t loop(float kp, float kd, float kf, float lag, uint32_t delay)
{
    upr_loop_t l;
    l.kp = kp;
    l.kd = kd;
    l.kf = kf;
    l.dt_s = 0.001f;
    l.rate_cutoff_hz = 30.0f;
    l.motor_lag_s = lag;
    l.delay_ticks = delay;
    return l;
}

static void test_discrete_pinned_by_the_reference(void **state)
{
    /* radius and ln(radius)/dt by the reference; the rate to the check's
     * resolution, 1e-4 1/s or 1e-5 of itself (upr_analysis.h) */
    static const struct {
        float kp, kd, kf, lag;
        uint32_t delay;
        double radius, rate;
        bool ok;
        uint32_t order;
    } cases[] = {
        { 2.5f, 1.5f, 0.01f, 0.0f, 0u, 0.999720709746, -0.279329263, true, 5u },
        { 2.5f, 1.5f, 0.01f, 0.002f, 5u, 0.999718399841, -0.281639816, true, 10u },
        { 8.0f, 10.0f, 0.01f, 0.002f, 2u, 0.999952364119, -0.047637015, true, 7u },
        { 8.0f, 10.0f, 0.01f, 0.002f, 5u, 1.008678809141, 8.641364770, false, 10u },
        { 2.5f, 1.5f, 0.0f, 0.0f, 0u, 0.999439174211, -0.560983111, true, 4u },
    };
    const upr_robot_t r = upr_default_robot();
    unsigned i;
    (void)state;
    for (i = 0u; i < sizeof cases / sizeof cases[0]; i++) {
        const upr_loop_t l = loop(cases[i].kp, cases[i].kd, cases[i].kf, cases[i].lag, cases[i].delay);
        upr_discrete_margin_t m;
        assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_OK);
        assert_true(m.ok == cases[i].ok);
        assert_int_equal(m.order, cases[i].order);
        assert_near(m.radius, cases[i].radius, 2e-7); /* e^(rate dt): 1e-7, and a float's 6e-8 at 1 */
        assert_near(m.slow_mode_per_s, cases[i].rate, fmax(1e-4, 1e-5 * fabs(cases[i].rate)));
    }
}

static void test_discrete_causes_of_the_delay_example(void **state)
{
    /* gains with margin in (18)-(20) that the bench loses to the delay: each
     * cause taken away alone restores a decaying slow mode */
    const upr_robot_t r = upr_default_robot();
    const upr_loop_t l = loop(8.0f, 10.0f, 0.01f, 0.002f, 5u);
    upr_discrete_causes_t c;
    upr_gain_margin_t g;
    (void)state;
    assert_int_equal(upr_gain_check(&r, l.kp, l.kd, l.kf, 1.0f, &g), UPR_OK);
    assert_true(g.ok);
    assert_int_equal(upr_discrete_causes(&r, &l, 1.0f, &c), UPR_OK);
    assert_near(c.full_per_s, 8.641364770, 1e-4);
    assert_true(c.no_delay_per_s < 0.0f && c.no_motor_per_s < 0.0f && c.no_filter_per_s < 0.0f);
    assert_true(c.continuous_per_s < 0.0f);
    {
        /* every delay up to 5: 4 ticks late is the first that fails */
        upr_discrete_margin_t m;
        uint32_t at = 99u;
        assert_int_equal(upr_discrete_check_delays(&r, &l, 1.0f, &m, &at), UPR_OK);
        assert_int_equal(at, 4u);
        assert_false(m.ok);
        assert_near(m.slow_mode_per_s, 2.4698, 1e-3);
        assert_int_equal(upr_discrete_check_delays(&r, &l, 1.0f, &m, NULL), UPR_ERR_NULL);
    }
}

static void test_discrete_bad_loops_name_their_field(void **state)
{
    const upr_robot_t r = upr_default_robot();
    upr_robot_t bad_robot = r;
    upr_discrete_margin_t m;
    upr_loop_t l = loop(2.5f, 1.5f, 0.01f, 0.0f, 0u);
    (void)state;
    assert_int_equal(upr_discrete_check(NULL, &l, 1.0f, &m), UPR_ERR_NULL);
    assert_int_equal(upr_discrete_check(&r, NULL, 1.0f, &m), UPR_ERR_NULL);
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, NULL), UPR_ERR_NULL);
    l.kp = -1.0f;
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_KP);
    assert_false(m.ok); /* a refused loop is never called stable */
    l = loop(2.5f, 1.5f, 0.01f, 0.0f, 0u);
    l.kd = NAN;
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_KD);
    l = loop(2.5f, 1.5f, INFINITY, 0.0f, 0u);
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_KF);
    l = loop(2.5f, 1.5f, 0.01f, 0.0f, 0u);
    l.dt_s = 0.0f;
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_DT);
    l = loop(2.5f, 1.5f, 0.01f, 0.0f, 0u);
    l.rate_cutoff_hz = 500.0f; /* Nyquist at 1 ms */
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_RATE_CUTOFF);
    l = loop(2.5f, 1.5f, 0.01f, -0.001f, 0u);
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_MOTOR_LAG);
    l = loop(2.5f, 1.5f, 0.01f, 0.0f, UPR_DISCRETE_MAX_DELAY + 1u);
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_ERR_DELAY);
    l = loop(2.5f, 1.5f, 0.01f, 0.0f, UPR_DISCRETE_MAX_DELAY);
    assert_int_equal(upr_discrete_check(&r, &l, 1.0f, &m), UPR_OK);
    assert_int_equal(m.order, 5u + UPR_DISCRETE_MAX_DELAY);
    assert_int_equal(upr_discrete_check(&r, &l, 0.0f, &m), UPR_ERR_ROBOT);
    bad_robot.body_inertia_kgm2 = 0.0f;
    assert_int_equal(upr_discrete_check(&bad_robot, &l, 1.0f, &m), UPR_ERR_ROBOT);
    assert_string_equal(upr_err_field(UPR_ERR_DELAY), "delay_ticks");
    assert_string_equal(upr_err_field(UPR_ERR_MOTOR_LAG), "motor_lag_s");
    assert_string_equal(upr_err_field(UPR_ERR_ROBOT), "robot");
}

static void test_discrete_loops_of_both_definitions(void **state)
{
    const upr_controller_def_f32_t f = upr_default_controller_def_f32();
    const upr_controller_def_q_t q = def_q_from_f32(&f);
    const upr_loop_t lf = upr_loop_from_def_f32(&f, 0.002f, 5u);
    const upr_loop_t lq = upr_loop_from_def_q(&q, 0.002f, 5u);
    (void)state;
    assert_near(lq.kp, lf.kp, 1e-4);
    assert_near(lq.kd, lf.kd, 1e-4);
    assert_near(lq.kf, lf.kf, 1e-7);
    assert_near(lq.dt_s, lf.dt_s, 1e-9);
    assert_near(lq.rate_cutoff_hz, lf.rate_cutoff_hz, 1e-4);
    assert_true(lq.motor_lag_s == 0.002f && lq.delay_ticks == 5u);
}

int suite_discrete(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_discrete_pinned_by_the_reference),
        cmocka_unit_test(test_discrete_causes_of_the_delay_example),
        cmocka_unit_test(test_discrete_bad_loops_name_their_field),
        cmocka_unit_test(test_discrete_loops_of_both_definitions),
    };
    return cmocka_run_group_tests_name("discrete", tests, NULL, NULL);
}
