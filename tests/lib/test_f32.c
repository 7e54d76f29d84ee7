/* Float variant: init validation, saturation, anti-windup, bad input, fall latch. */
#include <math.h>

#include "suites.h"

static upr_controller_f32_t ctl_default(void)
{
    upr_controller_f32_t c;
    const upr_controller_def_f32_t d = upr_default_controller_def_f32();
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    return c;
}

static upr_input_f32_t sample(float theta, float ft, float fh)
{
    upr_input_f32_t in;
    in.theta_rad = theta;
    in.f_toe_n = ft;
    in.f_heel_n = fh;
    in.age_ticks = 0u;
    return in;
}

static void test_init_names_each_bad_field(void **state)
{
    upr_controller_f32_t c;
    upr_controller_def_f32_t d;
    (void)state;
#define CASE(err, stmt)                                         \
    do {                                                        \
        d = upr_default_controller_def_f32();                   \
        stmt;                                                   \
        assert_int_equal(upr_controller_init_f32(&c, &d), err); \
        assert_false(c.ready);                                  \
    } while (0)
    CASE(UPR_ERR_KP, d.kp = -1.0f);
    CASE(UPR_ERR_KP, d.kp = NAN);
    CASE(UPR_ERR_KD, d.kd = -0.1f);
    CASE(UPR_ERR_KD, d.kd = INFINITY);
    CASE(UPR_ERR_KF, d.kf = NAN);
    CASE(UPR_ERR_KF, d.kf = -INFINITY);
    CASE(UPR_ERR_THETA_D, d.theta_d_rad = NAN);
    CASE(UPR_ERR_THETA_D, d.theta_d_rad = 1.2f);
    CASE(UPR_ERR_DT, d.dt_s = 0.0f);
    CASE(UPR_ERR_DT, d.dt_s = 0.5f);
    CASE(UPR_ERR_RATE_CUTOFF, d.rate_cutoff_hz = 0.0f);
    CASE(UPR_ERR_RATE_CUTOFF, d.rate_cutoff_hz = 600.0f);
    CASE(UPR_ERR_TOE, d.toe_m = 0.0f);
    CASE(UPR_ERR_HEEL, d.heel_m = -0.06f);
    CASE(UPR_ERR_FOOT_COM, d.foot_com_m = 0.06f);
    CASE(UPR_ERR_FOOT_COM, d.foot_com_m = -0.07f);
    CASE(UPR_ERR_FOOT_MASS, d.foot_mass_kg = -1.0f);
    CASE(UPR_ERR_GRAVITY, d.gravity_mps2 = 0.0f);
    CASE(UPR_ERR_TORQUE_LIMIT, d.torque_limit_nm = 0.0f);
    CASE(UPR_ERR_THETA_LIMIT, d.theta_limit_rad = 2.0f);
    CASE(UPR_ERR_FORCE_MAX, d.force_max_n = -5.0f);
    CASE(UPR_ERR_CONTACT_MIN, d.contact_min_n = 500.0f);
    CASE(UPR_ERR_CONTACT_TICKS, d.contact_loss_ticks = 0u);
    CASE(UPR_ERR_MAX_AGE, d.max_age_ticks = 0u);
    CASE(UPR_ERR_ANKLE_HEIGHT, d.ankle_height_m = -0.01f);
    CASE(UPR_ERR_ANKLE_HEIGHT, d.ankle_height_m = NAN);
    CASE(UPR_ERR_FOOT_COM_HEIGHT, d.foot_com_height_m = 2.0f);
#undef CASE
    assert_int_equal(upr_controller_init_f32(NULL, &d), UPR_ERR_NULL);
    assert_int_equal(upr_controller_init_f32(&c, NULL), UPR_ERR_NULL);
}

static void test_step_after_failed_init_is_zero(void **state)
{
    upr_controller_f32_t c;
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    const upr_input_f32_t in = sample(0.3f, 3.0f, 3.0f);
    upr_output_f32_t o;
    (void)state;
    d.kp = -1.0f;
    assert_int_not_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    o = upr_controller_step_f32(&c, &in);
    assert_true(o.tau_nm == 0.0f);
    assert_true(o.flags & UPR_FLAG_NOT_INIT);
    o = upr_controller_step_f32(NULL, &in);
    assert_true(o.flags & UPR_FLAG_NOT_INIT);
}

static void test_saturation(void **state)
{
    upr_controller_f32_t c = ctl_default();
    upr_input_f32_t in = sample(-0.9f, 3.0f, 3.0f); /* tau_theta = 2.25 */
    upr_output_f32_t o;
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    (void)state;
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.tau_nm, 2.25, 1e-6);
    assert_false(o.flags & UPR_FLAG_SATURATED);
    d.torque_limit_nm = 1.0f;
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.tau_nm, 1.0, 0);
    assert_near(o.tau_theta_nm, 2.25, 1e-6); /* parts are reported unsaturated */
    assert_true(o.flags & UPR_FLAG_SATURATED);
    in.theta_rad = 0.9f;
    upr_controller_reset_f32(&c);
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.tau_nm, -1.0, 0);
}

static void test_anti_windup_freezes_into_saturation_only(void **state)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_f32_t c;
    upr_input_f32_t in = sample(-0.9f, 2.0f, 12.0f); /* tau_theta +2.25, e = +10 N pushes further + */
    upr_output_f32_t o;
    float held;
    int k;
    (void)state;
    d.torque_limit_nm = 1.0f;
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    for (k = 0; k < 100; k++) {
        o = upr_controller_step_f32(&c, &in);
        assert_true(o.flags & UPR_FLAG_SATURATED);
        assert_true(o.flags & UPR_FLAG_INT_FROZEN);
        assert_true(o.tau_f_ns == 0.0f);
    }
    /* e negative while saturated positive: integration unwinds, not frozen */
    in = sample(-0.9f, 12.0f, 2.0f);
    o = upr_controller_step_f32(&c, &in);
    assert_true(o.flags & UPR_FLAG_SATURATED);
    assert_false(o.flags & UPR_FLAG_INT_FROZEN);
    assert_near(o.tau_f_ns, -0.01, 1e-7);
    held = o.tau_f_ns;
    o = upr_controller_step_f32(&c, &in);
    assert_near(o.tau_f_ns, held - 0.01, 1e-7);
}

static void test_integrator_clamp(void **state)
{
    /* kp 10, theta 0.25: tau_theta = -2.5; K_f tau_f may reach the 3 N m limit
     * (tau_f = 300 N s) with the output unsaturated (+0.5 N m). */
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    upr_controller_f32_t c;
    const upr_input_f32_t in = sample(0.25f, 50.0f, 150.0f); /* e = 100 N: 0.1 N s per tick */
    upr_output_f32_t o;
    int k;
    (void)state;
    d.kp = 10.0f;
    assert_int_equal(upr_controller_init_f32(&c, &d), UPR_OK);
    for (k = 0; k < 2900; k++) {
        o = upr_controller_step_f32(&c, &in);
        assert_false(o.flags & (UPR_FLAG_INT_CLAMPED | UPR_FLAG_SATURATED));
    }
    for (k = 0; k < 200; k++) {
        o = upr_controller_step_f32(&c, &in);
    }
    assert_true(o.flags & UPR_FLAG_INT_CLAMPED);
    assert_false(o.flags & UPR_FLAG_SATURATED);
    assert_near(o.tau_f_ns, 300.0, 1e-3);
    assert_near(o.tau_force_nm, 3.0, 1e-5);
}

static void test_negative_kf_mirrors_the_force_term(void **state)
{
    /* Eq. (11) is (17) with K_f = -l K_I < 0. The force term then has the
     * opposite sign for the same integral, the clamp is limit / |K_f|, and
     * the integrator freezes when K_f e pushes into saturation. */
    upr_controller_def_f32_t dp = upr_default_controller_def_f32();
    upr_controller_def_f32_t dn = dp;
    upr_controller_f32_t cp;
    upr_controller_f32_t cn;
    const upr_input_f32_t in = sample(0.2f, 3.0f, 5.0f); /* e = +2 N, tau_theta = -0.5 N m */
    upr_output_f32_t op;
    upr_output_f32_t on;
    int k;
    (void)state;
    dp.kf = 0.3f;
    dn.kf = -0.3f;
    assert_int_equal(upr_controller_init_f32(&cp, &dp), UPR_OK);
    assert_int_equal(upr_controller_init_f32(&cn, &dn), UPR_OK);
    for (k = 0; k < 1000; k++) {
        op = upr_controller_step_f32(&cp, &in);
        on = upr_controller_step_f32(&cn, &in);
        assert_true(op.tau_f_ns == on.tau_f_ns);
        assert_true(on.tau_force_nm == -op.tau_force_nm);
    }
    assert_near(on.tau_force_nm, -0.3 * 2.0, 1e-4); /* 1 s of 2 N */
    /* into saturation (-3 N m) the integrator freezes for K_f < 0, e > 0 ... */
    for (k = 0; k < 5000; k++) {
        on = upr_controller_step_f32(&cn, &in);
    }
    assert_true(on.flags & UPR_FLAG_INT_FROZEN);
    assert_near(on.tau_nm, -3.0, 0.3 * 2.0 * 0.001 + 1e-6); /* held within one step of the limit */
    assert_true(on.tau_f_ns <= 3.0f / 0.3f + 1e-3f);
    /* ... and unwinds for e < 0 */
    on = upr_controller_step_f32(&cn, &(upr_input_f32_t){ 0.2f, 5.0f, 3.0f, 0u });
    assert_false(on.flags & UPR_FLAG_INT_FROZEN);
}

static void test_bad_input_zero_torque_state_kept(void **state)
{
    upr_controller_f32_t c = ctl_default();
    upr_input_f32_t good = sample(0.1f, 2.0f, 4.0f);
    upr_input_f32_t bad;
    upr_output_f32_t o;
    float tau_f;
    int i;
    (void)state;
    for (i = 0; i < 10; i++) {
        o = upr_controller_step_f32(&c, &good);
    }
    tau_f = o.tau_f_ns;
    for (i = 0; i < 6; i++) {
        bad = good;
        switch (i) {
        case 0: bad.theta_rad = NAN; break;
        case 1: bad.f_toe_n = INFINITY; break;
        case 2: bad.f_heel_n = -INFINITY; break;
        case 3: bad.theta_rad = 1.6f; break;
        case 4: bad.f_heel_n = 250.0f; break;
        default: bad.age_ticks = 6u; break;
        }
        o = upr_controller_step_f32(&c, &bad);
        assert_true(o.tau_nm == 0.0f);
        assert_true(o.flags & UPR_FLAGS_ZERO_TORQUE);
        assert_true(o.flags & (i < 3 ? UPR_FLAG_NONFINITE : i < 5 ? UPR_FLAG_RANGE : UPR_FLAG_STALE));
        assert_near(o.tau_f_ns, tau_f, 0);     /* integrator untouched */
        assert_false(o.flags & UPR_FLAG_FALL); /* a bad sample is not a fall */
    }
    /* The next good sample re-primes the rate filter instead of
     * differentiating across the gap. */
    good.theta_rad = 0.2f;
    o = upr_controller_step_f32(&c, &good);
    assert_true(o.theta_dot_radps == 0.0f);
    assert_int_equal(o.flags, 0);
    /* age at the limit is still fresh */
    good.age_ticks = 5u;
    o = upr_controller_step_f32(&c, &good);
    assert_int_equal(o.flags, 0);
}

static void test_fall_latch_tilt(void **state)
{
    upr_controller_f32_t c = ctl_default();
    upr_input_f32_t in = sample(1.05f, 3.0f, 3.0f);
    upr_output_f32_t o;
    (void)state;
    o = upr_controller_step_f32(&c, &in);
    assert_true(o.tau_nm == 0.0f);
    assert_true(o.flags & UPR_FLAG_FALL);
    assert_true(o.flags & UPR_FLAG_TILT);
    in.theta_rad = 0.0f; /* back upright: still latched until an explicit reset */
    o = upr_controller_step_f32(&c, &in);
    assert_true(o.tau_nm == 0.0f);
    assert_true(o.flags & UPR_FLAG_FALL);
    upr_controller_reset_f32(&c);
    in.theta_rad = 0.1f;
    o = upr_controller_step_f32(&c, &in);
    assert_false(o.flags & UPR_FLAG_FALL);
    assert_true(o.tau_nm != 0.0f);
}

static void test_fall_latch_contact_loss(void **state)
{
    upr_controller_f32_t c = ctl_default(); /* 50 ticks below 0.2 N */
    upr_input_f32_t lift = sample(0.0f, 6.0f, 0.1f);
    const upr_input_f32_t ok = sample(0.0f, 3.0f, 3.0f);
    upr_output_f32_t o;
    int k;
    (void)state;
    for (k = 0; k < 49; k++) {
        o = upr_controller_step_f32(&c, &lift);
        assert_false(o.flags & UPR_FLAG_FALL);
    }
    o = upr_controller_step_f32(&c, &ok); /* contact back: the count restarts */
    for (k = 0; k < 49; k++) {
        o = upr_controller_step_f32(&c, &lift);
        assert_false(o.flags & UPR_FLAG_FALL);
    }
    lift.f_toe_n = 0.0f;
    lift.f_heel_n = 6.0f; /* the toe side counts too */
    o = upr_controller_step_f32(&c, &lift);
    assert_true(o.flags & UPR_FLAG_FALL);
    assert_true(o.flags & UPR_FLAG_CONTACT_LOSS);
    assert_true(o.tau_nm == 0.0f);
    o = upr_controller_step_f32(&c, &ok);
    assert_true(o.flags & UPR_FLAG_FALL);
    upr_controller_reset_f32(&c);
    o = upr_controller_step_f32(&c, &ok);
    assert_false(o.flags & UPR_FLAG_FALL);
}

static void test_skip_differentiates_over_the_gap(void **state)
{
    /* theta moves 1e-3 rad per period; 9 samples are lost. With skip(9) the
     * next step's raw rate is the true 1 rad/s; without it, 10 rad/s. */
    upr_controller_f32_t a = ctl_default(), b = ctl_default();
    upr_output_f32_t oa, ob;
    upr_input_f32_t in;
    int i;
    (void)state;
    for (i = 0; i < 200; i++) {
        in = sample(1e-3f * (float)i, 2.7f, 2.7f);
        oa = upr_controller_step_f32(&a, &in);
        ob = upr_controller_step_f32(&b, &in);
    }
    assert_float_equal(oa.theta_dot_radps, 1.0f, 1e-3f); /* the filter has settled on 1 rad/s */
    in = sample(1e-3f * 209.0f, 2.7f, 2.7f);
    upr_controller_skip_f32(&a, 9u);
    oa = upr_controller_step_f32(&a, &in);
    ob = upr_controller_step_f32(&b, &in);
    assert_float_equal(oa.theta_dot_radps, 1.0f, 1e-3f);
    assert_true(ob.theta_dot_radps > 2.0f);           /* the kick skip prevents */
    assert_true(fabsf(oa.tau_nm - ob.tau_nm) > 0.5f); /* K_d (10 - 1) alpha, up to the torque limit */
    assert_int_equal(a.skipped_ticks, 0u);            /* used once */
    upr_controller_skip_f32(&a, 0xFFFFFFFFu);
    assert_int_equal(a.skipped_ticks, UPR_SKIP_MAX); /* saturates */
    upr_controller_skip_f32(NULL, 1u);
}

int suite_f32(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_names_each_bad_field),
        cmocka_unit_test(test_step_after_failed_init_is_zero),
        cmocka_unit_test(test_saturation),
        cmocka_unit_test(test_anti_windup_freezes_into_saturation_only),
        cmocka_unit_test(test_integrator_clamp),
        cmocka_unit_test(test_negative_kf_mirrors_the_force_term),
        cmocka_unit_test(test_bad_input_zero_torque_state_kept),
        cmocka_unit_test(test_fall_latch_tilt),
        cmocka_unit_test(test_fall_latch_contact_loss),
        cmocka_unit_test(test_skip_differentiates_over_the_gap),
    };
    return cmocka_run_group_tests_name("f32", tests, NULL, NULL);
}
