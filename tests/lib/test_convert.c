/* The float definition in fixed point (upr_convert.h): against an independent
 * double-precision scaling (tq, llround: halves away from zero), the torque
 * limit toward zero, and every field that does not fit named. */
#include <math.h>
#include <string.h>

#include "suites.h"
#include "../support/xorshift.h"

static uint32_t rng_state = 12345u;
static uint32_t rng(void)
{
    return upr_test_xorshift32(&rng_state);
}

/* a float of about 2^-8..2^e, either sign */
static float any_float(int e)
{
    const double m = (double)(rng() & 0xFFFFFFu) / 16777216.0; /* 24 random bits */
    const int k = (int)(rng() % (unsigned)(e + 9)) - 8;
    return (float)((rng() & 1u) ? -m : m) * (float)ldexp(1.0, k);
}

static void test_convert_agrees_with_double_scaling(void **s)
{
    int i;
    (void)s;
    for (i = 0; i < 20000; i++) {
        upr_controller_def_f32_t d = upr_default_controller_def_f32();
        upr_controller_def_q_t got, ref;
        d.kp = any_float(14); /* up to 2^14: Q15.16 holds it */
        d.kd = any_float(14);
        d.kf = any_float(6);           /* Q7.24 */
        d.theta_d_rad = any_float(2);  /* Q3.28 */
        d.force_max_n = any_float(20); /* Q21.10 */
        d.toe_m = any_float(4);
        d.torque_limit_nm = (float)fabs((double)any_float(14));
        assert_int_equal(upr_controller_def_q_from_f32(&got, &d), UPR_OK);
        ref = def_q_from_f32(&d);
        assert_int_equal(got.kp, ref.kp);
        assert_int_equal(got.kd, ref.kd);
        assert_int_equal(got.kf, ref.kf);
        assert_int_equal(got.theta_d_rad, ref.theta_d_rad);
        assert_int_equal(got.force_max_n, ref.force_max_n);
        assert_int_equal(got.toe_m, ref.toe_m);
        assert_int_equal(got.dt_us, ref.dt_us);
        /* the bound: toward zero, never above the float limit */
        assert_int_equal(got.torque_limit_nm, (int32_t)trunc((double)d.torque_limit_nm * 65536.0));
    }
}

static void test_convert_rounds_halves_away_and_the_limit_down(void **s)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_def_q_t q;
    (void)s;
    d.theta_d_rad = (float)(-3.5 / 268435456.0); /* -3.5 LSB of Q3.28: to -4 */
    d.kp = (float)(2.5 / 65536.0);               /* +2.5 LSB: to 3 */
    d.kf = (float)(8388609.0 / 16777216.0);      /* odd, from 2^23 up: itself */
    d.kd = nextafterf(2.5f, 0.0f) / 65536.0f;    /* just below a half: down to 2, not 3 */
    d.torque_limit_nm = 0.50001f;                /* 32768.66 LSB: 32768, not 32769 */
    assert_int_equal(upr_controller_def_q_from_f32(&q, &d), UPR_OK);
    assert_int_equal(q.theta_d_rad, -4);
    assert_int_equal(q.kp, 3);
    assert_int_equal(q.kf, 8388609);
    assert_int_equal(q.kd, 2);
    assert_int_equal(q.torque_limit_nm, 32768);
    assert_int_equal(q.dt_us, 1000u);
}

static void test_convert_names_what_does_not_fit(void **s)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_def_q_t q, before;
    (void)s;
    memset(&q, 0x5A, sizeof q);
    before = q;
    d.kd = NAN;
    assert_int_equal(upr_controller_def_q_from_f32(&q, &d), UPR_ERR_KD);
    assert_memory_equal(&q, &before, sizeof q); /* out left as it was */
    d = upr_default_controller_def_f32();
    d.kp = 40000.0f; /* 2.6e9 LSB of Q15.16 */
    assert_int_equal(upr_controller_def_q_from_f32(&q, &d), UPR_ERR_KP);
    d = upr_default_controller_def_f32();
    d.torque_limit_nm = INFINITY;
    assert_int_equal(upr_controller_def_q_from_f32(&q, &d), UPR_ERR_TORQUE_LIMIT);
    d = upr_default_controller_def_f32();
    d.dt_s = -1.0f;
    assert_int_equal(upr_controller_def_q_from_f32(&q, &d), UPR_ERR_DT);
    assert_int_equal(upr_controller_def_q_from_f32(NULL, &d), UPR_ERR_NULL);
    assert_int_equal(upr_controller_def_q_from_f32(&q, NULL), UPR_ERR_NULL);
}

/* The one rounding rule on its own, as the firmware scales LC_NPC with it. */
static void test_q_from_f32_rounds_and_refuses(void **s)
{
    int32_t v = 7;
    (void)s;
    assert_true(upr_q_from_f32((float)(-3.5 / 268435456.0), 28u, &v));
    assert_int_equal(v, -4);
    assert_true(upr_q_from_f32(nextafterf(2.5f, 0.0f) / 65536.0f, 16u, &v));
    assert_int_equal(v, 2);
    assert_true(upr_q_from_f32(0.00061035156f, 26u, &v)); /* the default LC_NPC */
    assert_int_equal(v, tq(0.00061035156f, 26));
    v = 7;
    assert_false(upr_q_from_f32(NAN, 16u, &v));
    assert_false(upr_q_from_f32(40000.0f, 16u, &v));
    assert_false(upr_q_from_f32(1.0f, 31u, &v));
    assert_int_equal(v, 7); /* left as it was */
    assert_false(upr_q_from_f32(1.0f, 16u, NULL));
}

int suite_convert(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_convert_agrees_with_double_scaling),
        cmocka_unit_test(test_convert_rounds_halves_away_and_the_limit_down),
        cmocka_unit_test(test_convert_names_what_does_not_fit),
        cmocka_unit_test(test_q_from_f32_rounds_and_refuses),
    };
    return cmocka_run_group_tests_name("convert", tests, NULL, NULL);
}
