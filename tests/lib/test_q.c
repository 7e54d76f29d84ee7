/* Fixed-point variant: saturating helpers, the exact integrator, and the
 * same safety behaviour as the float variant. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

#include "suites.h"

#define F(x) ((int32_t)((x)*1024)) /* newtons to Q21.10, exact for the values used */

static upr_input_q_t sample(double theta, int32_t ft, int32_t fh)
{
    upr_input_q_t in;
    in.theta_rad = tq(theta, 28);
    in.f_toe_n = ft;
    in.f_heel_n = fh;
    in.age_ticks = 0u;
    return in;
}

static void test_saturating_helpers(void **state)
{
    (void)state;
    assert_int_equal(upr_sat_i32(INT64_MAX), INT32_MAX);
    assert_int_equal(upr_sat_i32(INT64_MIN), -INT32_MAX);
    assert_int_equal(upr_sat_i32(-5), -5);
    assert_int_equal(upr_rshift_round_sat(INT64_MIN, 0), -INT32_MAX);
    assert_int_equal(upr_rshift_round_sat(INT64_MIN, 62), -2);
    assert_int_equal(upr_rshift_round_sat(INT64_MAX, 62), 2);
    assert_int_equal(upr_rshift_round_sat(INT64_MAX, 200), 2); /* shift capped at 62 */
    assert_int_equal(upr_rshift_round_sat(3, 1), 2);           /* 1.5 -> 2 */
    assert_int_equal(upr_rshift_round_sat(-3, 1), -2);         /* -1.5 -> -2: ties away from zero */
    assert_int_equal(upr_rshift_round_sat(5, 2), 1);           /* 1.25 -> 1 */
    assert_int_equal(upr_rshift_round_sat(-5, 2), -1);
    assert_int_equal(upr_mul_shift_sat(INT32_MIN, INT32_MIN, 0), INT32_MAX);
    assert_int_equal(upr_mul_shift_sat(INT32_MIN, INT32_MAX, 0), -INT32_MAX);
    assert_int_equal(upr_mul_shift_sat(1 << 16, 3 << 16, 16), 3 << 16);
    assert_int_equal(upr_add_sat(INT32_MAX, 1), INT32_MAX);
    assert_int_equal(upr_add_sat(INT32_MIN, -1), -INT32_MAX);
    assert_int_equal(upr_sub_sat(INT32_MIN, 1), -INT32_MAX);
    assert_int_equal(upr_sub_sat(0, INT32_MIN), INT32_MAX);
}

static void test_init_names_each_bad_field(void **state)
{
    upr_controller_q_t c;
    upr_controller_def_q_t d;
    (void)state;
#define CASE(err, stmt)                                       \
    do {                                                      \
        d = upr_default_controller_def_q();                   \
        stmt;                                                 \
        assert_int_equal(upr_controller_init_q(&c, &d), err); \
        assert_false(c.ready);                                \
    } while (0)
    CASE(UPR_ERR_KP, d.kp = -1);
    CASE(UPR_ERR_KD, d.kd = INT32_MIN);
    CASE(UPR_ERR_KF, d.kf = INT32_MIN); /* |kf| would not be representable */
    CASE(UPR_ERR_THETA_D, d.theta_d_rad = INT32_MIN);
    CASE(UPR_ERR_DT, d.dt_us = 0u);
    CASE(UPR_ERR_DT, d.dt_us = 200000u);
    CASE(UPR_ERR_RATE_CUTOFF, d.rate_cutoff_hz = 0);
    CASE(UPR_ERR_RATE_CUTOFF, d.rate_cutoff_hz = 500 << 16);
    CASE(UPR_ERR_TOE, d.toe_m = 0);
    CASE(UPR_ERR_HEEL, d.heel_m = INT32_MIN);
    CASE(UPR_ERR_FOOT_COM, d.foot_com_m = d.toe_m);
    CASE(UPR_ERR_FOOT_MASS, d.foot_mass_kg = -1);
    CASE(UPR_ERR_FOOT_MASS, d.foot_mass_kg = INT32_MAX); /* its weight does not fit Q15.16 */
    CASE(UPR_ERR_GRAVITY, d.gravity_mps2 = 0);
    CASE(UPR_ERR_TORQUE_LIMIT, d.torque_limit_nm = -1);
    CASE(UPR_ERR_THETA_LIMIT, d.theta_limit_rad = INT32_MAX);
    CASE(UPR_ERR_FORCE_MAX, d.force_max_n = 0);
    CASE(UPR_ERR_ANKLE_HEIGHT, d.ankle_height_m = -1);
    CASE(UPR_ERR_FOOT_COM_HEIGHT, d.foot_com_height_m = 2 << 16);
    CASE(UPR_ERR_FORCE_MAX, d.force_max_n = INT32_MAX);
    CASE(UPR_ERR_FORCE_MAX, d.force_max_n = 1 << 28);        /* 4 (F_T + F_H) must fit int32 */
    CASE(UPR_ERR_TORQUE_LIMIT, d.torque_limit_nm = 1 << 30); /* the step's terms' range */
    CASE(UPR_ERR_CONTACT_MIN, d.contact_min_n = d.force_max_n);
    CASE(UPR_ERR_CONTACT_TICKS, d.contact_loss_ticks = 0u);
    CASE(UPR_ERR_MAX_AGE, d.max_age_ticks = 0u);
#undef CASE
    assert_int_equal(upr_controller_init_q(NULL, &d), UPR_ERR_NULL);
    assert_int_equal(upr_controller_init_q(&c, NULL), UPR_ERR_NULL);
}

static void test_exact_integrator_1e6_ticks(void **state)
{
    /* A constant integrand for 10^6 ticks sums to exactly 10^6 times it:
     * the sum is an integer count of force LSBs, with no rounding per tick. */
    upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_controller_q_t c;
    upr_output_q_t o = { 0, 0, 0, 0, 0, 0, 0u };
    const upr_input_q_t in = sample(0.0, F(1), F(1) + 999); /* e = 999 LSB = 0.9756 N */
    long k;
    (void)state;
    d.kf = tq(0.001, 24);
    d.torque_limit_nm = tq(100.0, 16);
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    for (k = 0; k < 1000000L; k++) {
        o = upr_controller_step_q(&c, &in);
    }
    assert_int_equal(o.error_n, 999);
    assert_int_equal(o.tau_f_sum, 999000000);
    assert_int_equal(o.flags & (UPR_FLAG_INT_CLAMPED | UPR_FLAG_INT_FROZEN | UPR_FLAG_SATURATED), 0);
    /* K_f tau_f = 0.001 * 999e6 * 1e-3 / 1024 = 0.975586 N m */
    assert_near(fq(o.tau_force_nm, 16), 0.001 * 999e6 * 1e-3 / 1024.0, 2.0 / 65536.0);

    /* An asymmetric, compensated foot: e has a rounded bias, still constant per tick. */
    d.toe_m = tq(0.08, 16);
    d.heel_m = tq(0.04, 16);
    d.foot_com_m = tq(0.01, 16);
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    for (k = 0; k < 1000000L; k++) {
        o = upr_controller_step_q(&c, &in);
    }
    assert_int_equal((int64_t)o.tau_f_sum, (int64_t)o.error_n * 1000000);
}

static void test_saturation_and_anti_windup(void **state)
{
    upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_controller_q_t c;
    upr_input_q_t in = sample(-0.9, F(2), F(12)); /* tau_theta +2.25, e +10 N */
    upr_output_q_t o;
    int k;
    (void)state;
    d.torque_limit_nm = tq(1.0, 16);
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    for (k = 0; k < 100; k++) {
        o = upr_controller_step_q(&c, &in);
        assert_int_equal(o.tau_nm, tq(1.0, 16));
        assert_true(o.flags & UPR_FLAG_SATURATED);
        assert_true(o.flags & UPR_FLAG_INT_FROZEN);
        assert_int_equal(o.tau_f_sum, 0);
    }
    assert_near(fq(o.tau_theta_nm, 16), 2.25, 1e-4);
    in = sample(-0.9, F(12), F(2));
    o = upr_controller_step_q(&c, &in);
    assert_false(o.flags & UPR_FLAG_INT_FROZEN);
    assert_int_equal(o.tau_f_sum, -F(10));
    in = sample(0.9, F(3), F(3));
    upr_controller_reset_q(&c);
    o = upr_controller_step_q(&c, &in);
    assert_int_equal(o.tau_nm, -tq(1.0, 16));
}

static void test_integrator_clamp(void **state)
{
    upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_controller_q_t c;
    const upr_input_q_t in = sample(0.25, F(50), F(150));
    upr_output_q_t o;
    int k;
    (void)state;
    d.kp = tq(10.0, 16);
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    for (k = 0; k < 2900; k++) {
        o = upr_controller_step_q(&c, &in);
        assert_false(o.flags & (UPR_FLAG_INT_CLAMPED | UPR_FLAG_SATURATED));
    }
    for (k = 0; k < 200; k++) {
        o = upr_controller_step_q(&c, &in);
    }
    assert_true(o.flags & UPR_FLAG_INT_CLAMPED);
    assert_false(o.flags & UPR_FLAG_SATURATED);
    /* 300 N s = 300 * 1024 / 0.001 LSB (kf rounded to Q7.24 moves it by 1e-6) */
    assert_near(o.tau_f_sum, 300.0 * 1024 / 0.001, 300.0 * 1024 / 0.001 * 2e-6);
    assert_near(fq(o.tau_force_nm, 16), 3.0, 2.0 / 65536.0);
}

static void test_negative_kf_mirrors_the_force_term(void **state)
{
    /* K_f < 0 (eq. 11): the same integral, the force term negated (the
     * rounding of the multiply is symmetric to within 1 LSB), the clamp at
     * limit / |K_f| and anti-windup by the sign of K_f e. */
    upr_controller_def_q_t dp = upr_default_controller_def_q();
    upr_controller_def_q_t dn = dp;
    upr_controller_q_t cp;
    upr_controller_q_t cn;
    const upr_input_q_t in = sample(0.2, F(3), F(5)); /* e = +2 N, tau_theta = -0.5 N m */
    upr_input_q_t back = in;
    upr_output_q_t op;
    upr_output_q_t on;
    int k;
    (void)state;
    dp.kf = tq(0.3, 24);
    dn.kf = -tq(0.3, 24);
    assert_int_equal(upr_controller_init_q(&cp, &dp), UPR_OK);
    assert_int_equal(upr_controller_init_q(&cn, &dn), UPR_OK);
    assert_int_equal(cn.tau_f_max_sum, cp.tau_f_max_sum);
    for (k = 0; k < 1000; k++) {
        op = upr_controller_step_q(&cp, &in);
        on = upr_controller_step_q(&cn, &in);
        assert_int_equal(op.tau_f_sum, on.tau_f_sum);
        assert_true(abs(on.tau_force_nm + op.tau_force_nm) <= 1);
    }
    assert_near(fq(on.tau_force_nm, 16), -0.6, 1e-4);
    for (k = 0; k < 5000; k++) {
        on = upr_controller_step_q(&cn, &in);
    }
    assert_true(on.flags & UPR_FLAG_INT_FROZEN);
    assert_true(abs(on.tau_nm + tq(3.0, 16)) <= tq(0.3 * 2.0 * 0.001, 16) + 1); /* within one step */
    assert_true(on.tau_f_sum <= cn.tau_f_max_sum);
    back.f_toe_n = F(5);
    back.f_heel_n = F(3);
    on = upr_controller_step_q(&cn, &back);
    assert_false(on.flags & UPR_FLAG_INT_FROZEN);
}

static void test_bad_input_and_fall_latch(void **state)
{
    upr_controller_q_t c;
    const upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_input_q_t in = sample(0.1, F(2), F(4));
    upr_output_q_t o;
    int32_t sum;
    int i;
    (void)state;
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    for (i = 0; i < 10; i++) {
        o = upr_controller_step_q(&c, &in);
    }
    sum = o.tau_f_sum;
    for (i = 0; i < 5; i++) {
        upr_input_q_t bad = in;
        switch (i) {
        case 0: bad.theta_rad = INT32_MIN; break;
        case 1: bad.theta_rad = tq(1.6, 28); break;
        case 2: bad.f_toe_n = INT32_MAX; break;
        case 3: bad.f_heel_n = -F(201); break;
        default: bad.age_ticks = 100u; break;
        }
        o = upr_controller_step_q(&c, &bad);
        assert_int_equal(o.tau_nm, 0);
        assert_true(o.flags & (i < 4 ? UPR_FLAG_RANGE : UPR_FLAG_STALE));
        assert_int_equal(o.tau_f_sum, sum);
    }
    in.theta_rad = tq(0.2, 28);
    o = upr_controller_step_q(&c, &in);
    assert_int_equal(o.theta_dot_radps, 0);
    /* tilt */
    in.theta_rad = tq(1.01, 28);
    o = upr_controller_step_q(&c, &in);
    assert_true((o.flags & (UPR_FLAG_FALL | UPR_FLAG_TILT)) == (UPR_FLAG_FALL | UPR_FLAG_TILT));
    assert_int_equal(o.tau_nm, 0);
    in.theta_rad = 0;
    o = upr_controller_step_q(&c, &in);
    assert_true(o.flags & UPR_FLAG_FALL);
    upr_controller_reset_q(&c);
    /* contact loss after exactly contact_loss_ticks */
    in.f_heel_n = F(0);
    for (i = 0; i < 49; i++) {
        o = upr_controller_step_q(&c, &in);
        assert_false(o.flags & UPR_FLAG_FALL);
    }
    o = upr_controller_step_q(&c, &in);
    assert_true(o.flags & UPR_FLAG_CONTACT_LOSS);
    assert_int_equal(o.tau_nm, 0);
    o = upr_controller_step_q(NULL, &in);
    assert_true(o.flags & UPR_FLAG_NOT_INIT);
}

static void test_small_kf_uses_integrator_range(void **state)
{
    /* kf 1e-4 with a 3 N m limit asks for |tau_f| <= 30000 N s: beyond int32
     * at 1 ms, so the clamp is the integrator's own 2^30 LSB. */
    upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_controller_q_t c;
    (void)state;
    d.kf = tq(1e-4, 24);
    assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
    assert_int_equal(c.tau_f_max_sum, 1 << 30);
}

static void test_skip_differentiates_over_the_gap(void **state)
{
    upr_controller_q_t a, b;
    const upr_controller_def_q_t d = upr_default_controller_def_q();
    upr_output_q_t oa, ob;
    upr_input_q_t in;
    int i;
    (void)state;
    assert_int_equal(upr_controller_init_q(&a, &d), UPR_OK);
    assert_int_equal(upr_controller_init_q(&b, &d), UPR_OK);
    for (i = 0; i < 200; i++) {
        in = sample(1e-3 * i, F(2.75), F(2.75));
        oa = upr_controller_step_q(&a, &in);
        ob = upr_controller_step_q(&b, &in);
    }
    /* Q8.23 rate: 1 rad/s is 2^23 */
    assert_true(labs((long)oa.theta_dot_radps - (1L << 23)) < (1L << 23) / 500);
    in = sample(1e-3 * 209, F(2.75), F(2.75));
    upr_controller_skip_q(&a, 9u);
    oa = upr_controller_step_q(&a, &in);
    ob = upr_controller_step_q(&b, &in);
    assert_true(labs((long)oa.theta_dot_radps - (1L << 23)) < (1L << 23) / 500);
    assert_true(ob.theta_dot_radps > 2 * (1 << 23));
    assert_int_equal(a.skipped_ticks, 0u);
    upr_controller_skip_q(&a, 0xFFFFFFFFu);
    assert_int_equal(a.skipped_ticks, UPR_SKIP_MAX);
    upr_controller_skip_q(NULL, 1u);
}

/* ------------------------------------------------------------------------
 * The step's products against plain int64 arithmetic: each folded gain
 * (value m 2^-shift) applied as floor((m x + 2^(shift-1)) 2^-shift), a
 * product saturated to +-(2^30 - 1), the rate saturated to int32. Checked
 * bit for bit, every step, on random controllers that take the step's short
 * form (ctl.fast) and the general one, through falls, jumps of theta that
 * leave the rate's short path, and gaps. */
#define TERM ((int64_t)0x3FFFFFFF)

static uint64_t rng_state = 20261215u;
static int32_t rnd_in(int32_t lo, int32_t hi)
{
    rng_state = rng_state * 6364136223846793005u + 1442695040888963407u;
    return lo + (int32_t)((rng_state >> 33) % (uint64_t)((int64_t)hi - lo + 1));
}

static int64_t floor_shift(int64_t p, unsigned s)
{
    const int64_t d = (int64_t)1 << s;
    int64_t q = p / d;
    if (p % d != 0 && p < 0) {
        q--;
    }
    return q;
}

static int64_t ref_round(int64_t p, unsigned s)
{
    return s == 0u ? p : floor_shift(p + ((int64_t)1 << (s - 1u)), s);
}

static int64_t ref_gain(upr_qgain_t g, int64_t x)
{
    const int64_t v = ref_round((int64_t)g.m * x, g.shift);
    return v > TERM ? TERM : v < -TERM ? -TERM : v;
}

static int64_t clamp64(int64_t v, int64_t lim)
{
    return v > lim ? lim : v < -lim ? -lim : v;
}

static void test_step_matches_plain_int64(void **state)
{
    int ep;
    int fast = 0;
    int general = 0;
    int wide_rate = 0;
    int frozen = 0;
    int clamped = 0;
    int saturated = 0;
    int kf_zero = 0;
    (void)state;
    for (ep = 0; ep < 240; ep++) {
        upr_controller_def_q_t d = upr_default_controller_def_q();
        upr_controller_q_t c;
        upr_input_q_t in = sample(0.0, F(5), F(5));
        int32_t rate = 0;
        int primed = 0;
        int k;
        const int big = ep % 3 == 0; /* gains of 1/4 LSB per LSB or more: the general form */
        d.kp = rnd_in(0, big ? tq(1000.0, 16) : tq(60.0, 16));
        d.kd = rnd_in(0, big ? tq(1000.0, 16) : tq(10.0, 16));
        d.kf = big ? rnd_in(-tq(0.5, 24), tq(0.5, 24)) : rnd_in(-tq(0.05, 24), tq(0.05, 24));
        if (ep % 12 == 7) {
            d.kf = 0; /* PD alone: the integrator stays 0 (the general form) */
        }
        d.dt_us = (uint32_t)rnd_in(100, big ? 50000 : 10000);
        /* alpha below 1/4 takes fc dt below 0.053 */
        d.rate_cutoff_hz =
            rnd_in(tq(0.5, 16), (int32_t)((int64_t)tq(big ? 0.45 : 0.05, 16) * 1000000 / (int64_t)d.dt_us));
        d.toe_m = rnd_in(tq(0.03, 16), tq(0.12, 16));
        d.heel_m = rnd_in(tq(0.03, 16), tq(0.12, 16));
        d.foot_com_m = rnd_in(-d.heel_m + 1, d.toe_m - 1);
        d.compensate_asymmetry = ep % 4 != 1;
        d.torque_limit_nm = rnd_in(tq(0.5, 16), tq(80.0, 16));
        d.theta_limit_rad = tq(1.5, 28);
        d.contact_min_n = 0;
        assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
        if (c.fast) {
            fast++;
        } else {
            general++;
        }
        for (k = 0; k < 400; k++) {
            const int32_t prev = in.theta_rad;
            upr_output_q_t o;
            int64_t want;
            in.theta_rad += rnd_in(-tq(0.002, 28), tq(0.002, 28));
            if (rnd_in(0, 60) == 0) {
                in.theta_rad = rnd_in(-tq(1.45, 28), tq(1.45, 28)); /* a jump: the rate's general path */
            }
            if (in.theta_rad > tq(1.45, 28) || in.theta_rad < -tq(1.45, 28)) {
                in.theta_rad /= 2;
            }
            in.f_toe_n = rnd_in(0, F(100));
            in.f_heel_n = rnd_in(0, F(100));
            o = upr_controller_step_q(&c, &in);
            /* the rate filter */
            if (primed) {
                const int64_t dtheta = (int64_t)in.theta_rad - prev;
                const int64_t raw = clamp64(ref_round((int64_t)c.rate_scale.m * dtheta, c.rate_scale.shift), INT32_MAX);
                const int64_t diff = raw - rate;
                if (dtheta > c.rate_fast_max || dtheta < -c.rate_fast_max) {
                    wide_rate++;
                }
                if (diff >= -INT32_MAX && diff <= INT32_MAX) {
                    rate = (int32_t)clamp64(rate + ref_round((int64_t)c.alpha_g.m * diff, c.alpha_g.shift), INT32_MAX);
                } else {
                    rate =
                        (int32_t)clamp64(rate + upr_rshift_round_sat((int64_t)c.rate_alpha_q30 * diff, 30u), INT32_MAX);
                }
            }
            primed = 1;
            assert_int_equal(o.theta_dot_radps, rate);
            /* the integrand, (16) or (30) */
            want = (int64_t)in.f_heel_n - in.f_toe_n - ref_gain(c.asym_g, 4 * ((int64_t)in.f_heel_n + in.f_toe_n)) +
                   c.e_bias_n;
            assert_int_equal(o.error_n, want);
            if (o.flags & UPR_FLAG_FALL) {
                continue;
            }
            /* PD (12), and K_f tau_f from the integrator's reported sum */
            want = clamp64(ref_gain(c.kp_g, (int64_t)d.theta_d_rad - in.theta_rad) - ref_gain(c.kd_g, rate), TERM);
            assert_int_equal(o.tau_theta_nm, want);
            if (d.kf != 0) {
                assert_int_equal(o.tau_force_nm, ref_gain(c.kf_dt, o.tau_f_sum));
            } else {
                assert_int_equal(o.tau_force_nm, 0);
                assert_int_equal(o.tau_f_sum, 0);
                assert_int_equal(o.flags & (UPR_FLAG_INT_FROZEN | UPR_FLAG_INT_CLAMPED),
                                 0u); /* no integrator to hold */
                kf_zero++;
            }
            frozen += (o.flags & UPR_FLAG_INT_FROZEN) != 0u;
            clamped += (o.flags & UPR_FLAG_INT_CLAMPED) != 0u;
            saturated += (o.flags & UPR_FLAG_SATURATED) != 0u;
        }
    }
    printf("plain int64: %d controllers of the short form, %d of the general one, %d rate steps on its general path; "
           "steps frozen %d, clamped %d, saturated %d, with K_f = 0 %d\n",
           fast, general, wide_rate, frozen, clamped, saturated, kf_zero);
    assert_true(fast > 40 && general > 40 && wide_rate > 100);
    assert_true(frozen > 100 && clamped > 100 && saturated > 100 && kf_zero > 1000);
}

/* Each limit of the definition as the step checks it, at its boundary and
 * one LSB beyond, on random definitions of both forms: theta_d (no PD
 * torque there), the tilt limit, the force range, the contact threshold
 * over contact_loss_ticks, the sample's age, and the torque limit. */
static void test_limits_at_their_boundaries(void **state)
{
    int ep;
    int fast = 0;
    int saturated = 0;
    (void)state;
    for (ep = 0; ep < 60; ep++) {
        upr_controller_def_q_t d = upr_default_controller_def_q();
        upr_controller_q_t c;
        upr_input_q_t in;
        upr_output_q_t o;
        uint32_t k;
        if (ep % 2 == 1) {
            d.kd = rnd_in(tq(40.0, 16), tq(200.0, 16)); /* 1/4 LSB per LSB or more: the general form */
        }
        d.theta_limit_rad = rnd_in(tq(0.2, 28), tq(1.5, 28));
        d.theta_d_rad = rnd_in(-d.theta_limit_rad / 2, d.theta_limit_rad / 2);
        d.force_max_n = rnd_in(F(50), F(2000));
        d.contact_min_n = rnd_in(1, F(10));
        d.contact_loss_ticks = (uint32_t)rnd_in(1, 30);
        d.max_age_ticks = (uint32_t)rnd_in(1, 20);
        d.torque_limit_nm = rnd_in(tq(0.1, 16), tq(5.0, 16));
        assert_int_equal(upr_controller_init_q(&c, &d), UPR_OK);
        fast += c.fast;
        in.theta_rad = d.theta_d_rad; /* the first step: no rate yet, so tau_theta = K_p (theta_d - theta) = 0 */
        in.f_toe_n = d.force_max_n;
        in.f_heel_n = d.contact_min_n;
        in.age_ticks = d.max_age_ticks;
        o = upr_controller_step_q(&c, &in);
        assert_int_equal(o.flags & UPR_FLAGS_ZERO_TORQUE, 0u); /* every value at its limit is accepted */
        assert_int_equal(o.tau_theta_nm, 0);
        in.age_ticks = d.max_age_ticks + 1u;
        assert_int_equal(upr_controller_step_q(&c, &in).flags, UPR_FLAG_STALE);
        in.age_ticks = 0u;
        in.f_toe_n = d.force_max_n + 1;
        assert_int_equal(upr_controller_step_q(&c, &in).flags, UPR_FLAG_RANGE);
        in.f_toe_n = d.force_max_n;
        in.f_heel_n = -d.force_max_n - 1;
        assert_int_equal(upr_controller_step_q(&c, &in).flags, UPR_FLAG_RANGE);
        /* the torque at its limit: theta_d far off */
        in.f_heel_n = d.contact_min_n;
        in.theta_rad = d.theta_d_rad > 0 ? -d.theta_limit_rad : d.theta_limit_rad;
        o = upr_controller_step_q(&c, &in);
        if (o.flags & UPR_FLAG_SATURATED) {
            assert_int_equal(o.tau_nm < 0 ? -o.tau_nm : o.tau_nm, d.torque_limit_nm);
            saturated++;
        } else {
            assert_true((o.tau_nm < 0 ? -o.tau_nm : o.tau_nm) <= d.torque_limit_nm);
        }
        /* one LSB below the contact threshold, contact_loss_ticks times in a row: the latch at the last */
        in.theta_rad = d.theta_d_rad;
        in.f_heel_n = d.contact_min_n - 1;
        for (k = 1u; k <= d.contact_loss_ticks; k++) {
            o = upr_controller_step_q(&c, &in);
            assert_int_equal(o.flags & UPR_FLAG_FALL, k == d.contact_loss_ticks ? UPR_FLAG_FALL : 0u);
        }
        assert_true(o.flags & UPR_FLAG_CONTACT_LOSS);
        /* the tilt limit: at it, standing; one LSB beyond, the latch */
        upr_controller_reset_q(&c);
        in.f_heel_n = d.contact_min_n;
        in.theta_rad = ep % 4 < 2 ? d.theta_limit_rad : -d.theta_limit_rad;
        assert_int_equal(upr_controller_step_q(&c, &in).flags & UPR_FLAG_FALL, 0u);
        in.theta_rad += ep % 4 < 2 ? 1 : -1;
        o = upr_controller_step_q(&c, &in);
        assert_int_equal(o.flags & (UPR_FLAG_FALL | UPR_FLAG_TILT), UPR_FLAG_FALL | UPR_FLAG_TILT);
    }
    assert_true(fast > 10 && fast < 50); /* both forms met */
    assert_true(saturated > 30);
}

int suite_q(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_saturating_helpers),
        cmocka_unit_test(test_init_names_each_bad_field),
        cmocka_unit_test(test_exact_integrator_1e6_ticks),
        cmocka_unit_test(test_saturation_and_anti_windup),
        cmocka_unit_test(test_integrator_clamp),
        cmocka_unit_test(test_negative_kf_mirrors_the_force_term),
        cmocka_unit_test(test_bad_input_and_fall_latch),
        cmocka_unit_test(test_small_kf_uses_integrator_range),
        cmocka_unit_test(test_skip_differentiates_over_the_gap),
        cmocka_unit_test(test_step_matches_plain_int64),
        cmocka_unit_test(test_limits_at_their_boundaries),
    };
    return cmocka_run_group_tests_name("q", tests, NULL, NULL);
}
