/* Upright: PDF control, fixed-point variant. See upr_q.h for the Q formats.
 * Integer arithmetic only; every narrowing goes through upr_sat_i32 or
 * upr_rshift_round_sat, which are free of undefined behaviour for any input.
 * This unit is the step; upr_q_init.c makes its constants from the
 * definition, upr_q_arith.c holds the public helpers. It is longer than the
 * project's 400-line guide on purpose: the step's arithmetic lives here, in
 * the step's unit, so that the compiler inlines it into the step. */
#include "upr_q_internal.h"

#include <stddef.h>

/* upr_controller_q_t's promise (upr_q.h): what the usual step reads lies
 * within one Thumb-1 load of ctl (a word 124 bytes, a halfword 62, a byte 31). */
#define Q_STATIC_ASSERT(c, name) typedef char name[(c) ? 1 : -1] /* NOLINT(bugprone-macro-parentheses): a declarator */
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, rate_scale) <= 124u, q_words_within_one_load);
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, asym_g) + offsetof(upr_qgain_t, short_shift) <= 62u,
                q_shifts_within_one_load);
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, ready) <= 31u, q_flags_within_one_load);

/* a * b as int64. One SMULL on ARMv7-M. ARMv6-M has no long multiply and
 * GCC would call its 64 x 64 helper (__aeabi_lmul); four 16 x 16 products
 * of the magnitudes cost about half of that. Out of line there: only the
 * general form's products take it; the short paths take the high word
 * alone (mul_hi below), inline. */
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
Q_NOINLINE int64_t mul_i64(int32_t a, int32_t b)
{
    const uint32_t ua = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    const uint32_t ub = b < 0 ? 0u - (uint32_t)b : (uint32_t)b;
    const uint32_t al = ua & 0xFFFFu;
    const uint32_t ah = ua >> 16;
    const uint32_t bl = ub & 0xFFFFu;
    const uint32_t bh = ub >> 16;
    uint64_t u = ((uint64_t)(ah * bh) << 32) + (uint64_t)(al * bl); /* ah, bh <= 2^15 */
    u += (uint64_t)(ah * bl) << 16;
    u += (uint64_t)(al * bh) << 16;
    return ((a < 0) != (b < 0)) ? -(int64_t)u : (int64_t)u; /* u <= 2^62 */
}
#else
Q_INLINE int64_t mul_i64(int32_t a, int32_t b)
{
    return (int64_t)a * (int64_t)b;
}
#endif

/* floor(x 2^-s) for 0 <= s < 63, never shifting a negative value (~x >= 0
 * when x < 0); GCC folds it to one arithmetic shift. */
Q_INLINE int64_t asr_i64(int64_t x, unsigned s)
{
    return x < 0 ? ~(~x >> s) : x >> s;
}

/* floor(x 2^-s) for 0 <= s < 32, never shifting a negative value; one ASR. */
Q_INLINE int32_t asr_i32(int32_t x, unsigned s)
{
    return x < 0 ? ~(~x >> s) : x >> s;
}

/* The high word of a b, floor(a b 2^-32), and the same rounded by the low
 * word's top bit, floor((a b + 2^31) 2^-32): what the step's short paths
 * take of a product. ARMv6-M (or UPR_Q_SPLIT_MUL, which the lib tier builds
 * on the host to test it) forms only that word, from the 16-bit halves
 * a = ah 2^16 + al, b = bh 2^16 + bl (ah, bh signed, al, bl in [0, 2^16)):
 * a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl, where each of the four
 * products fits 32 bits (one MULS each) and the parts below 2^32 add up to
 * the carry, (al bl 2^-16 + the cross terms' low halves + r) 2^-16 < 4.
 * Elsewhere, the 64-bit product (SMULL on ARMv7-M). */
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__) || defined(UPR_Q_SPLIT_MUL)
Q_INLINE int32_t mul_hi_split(int32_t a, int32_t b, uint32_t r)
{
    const int32_t ah = asr_i32(a, 16u);
    const int32_t bh = asr_i32(b, 16u);
    const int32_t al = (int32_t)((uint32_t)a & 0xFFFFu);
    const int32_t bl = (int32_t)((uint32_t)b & 0xFFFFu);
    /* each part added as soon as it is formed (8 low registers on ARMv6-M) */
    const int32_t cross1 = ah * bl; /* within (-2^31, 2^31) */
    int32_t hi = ah * bh + asr_i32(cross1, 16u);
    uint32_t below = ((uint32_t)cross1 & 0xFFFFu) + r;
    const int32_t cross2 = al * bh;
    hi += asr_i32(cross2, 16u);
    below += (uint32_t)cross2 & 0xFFFFu;
    below += ((uint32_t)al * (uint32_t)bl) >> 16;
    return hi + (int32_t)(below >> 16);
}
Q_INLINE int32_t mul_hi(int32_t a, int32_t b)
{
    return mul_hi_split(a, b, 0u);
}
Q_INLINE int32_t mul_hi_round(int32_t a, int32_t b)
{
    return mul_hi_split(a, b, 0x8000u);
}
#else
Q_INLINE int32_t mul_hi(int32_t a, int32_t b)
{
    return (int32_t)asr_i64(mul_i64(a, b), 32u);
}
Q_INLINE int32_t mul_hi_round(int32_t a, int32_t b)
{
    const int64_t p = mul_i64(a, b);
    return (int32_t)asr_i64(p, 32u) + (int32_t)((uint32_t)p >> 31);
}
#endif

/* upr_rshift_round_sat(x, s) for |x| <= 2^62 and 1 <= s <= 62, which every
 * caller below guarantees (a product of two int32, or such a product plus
 * a value below 2^33). Ties away from zero: floor((x + h) 2^-s) for x >= 0
 * and floor((x - 1 + h) 2^-s) for x < 0, h = 2^(s-1); and for any integer
 * y, floor((y + h) 2^-s) = floor((floor(y 2^-(s-1)) + 1) / 2), which needs
 * no 64-bit constant h when s is only known at run time. */
Q_INLINE int32_t rshift_round(int64_t x, unsigned s)
{
    const int64_t q = asr_i64(x - (x < 0 ? 1 : 0), s - 1u) + 1;
    return sat32(asr_i64(q, 1u));
}

/* -lim <= x <= lim, for 0 <= lim < 2^31: one addition and one unsigned
 * comparison (x + lim wraps above 2 lim for x beyond either bound). */
Q_INLINE bool within(int32_t x, int32_t lim)
{
    return (uint32_t)x + (uint32_t)lim <= 2u * (uint32_t)lim;
}

/* |x|, taken in uint32: defined for every x (2^31 for INT32_MIN). */
Q_INLINE uint32_t mag_u32(int32_t x)
{
    return x < 0 ? 0u - (uint32_t)x : (uint32_t)x;
}

/* |x| <= Q_TERM_MAX: the magnitude below 2^30, one comparison with an immediate. */
Q_INLINE bool is_term(int32_t x)
{
    return mag_u32(x) < (uint32_t)Q_TERM_MAX + 1u;
}

Q_INLINE int32_t clamp_term(int32_t x)
{
    return x > Q_TERM_MAX ? Q_TERM_MAX : x < -Q_TERM_MAX ? -Q_TERM_MAX : x;
}

/* A folded gain's shift below 33 (a gain of 1/4 LSB per LSB or more): the
 * 64-bit product shifted, rounded half up. Of the default controller's
 * products only the rate's 1/dt takes it. */
Q_NOINLINE int64_t wide_round(int64_t p, unsigned s)
{
    if (s == 0u) {
        return p;
    }
    /* |p| < 2^62 and 2^(s-1) <= 2^31: the sum cannot overflow */
    return asr_i64(p + ((int64_t)1 << (s - 1u)), s);
}

/* The rate's 1/dt (a gain of 0.31 or more: dt <= 0.1 s), whose result
 * spans the whole Q8.23 range: the 64-bit product shifted, rounded half up,
 * saturated to int32. */
Q_INLINE int32_t gain_apply_rate(upr_qgain_t g, int32_t x)
{
    return sat32(wide_round(mul_i64(g.m, x), g.shift));
}

/* The rate dtheta / dt, as gain_apply_rate gives it, for |dtheta| up to
 * rate_fast_max: dtheta shifted left by k = 32 - shift (up to 62.5 rad/s
 * at 1 ms) takes the high word of the product, rounded by the low word's
 * top bit: floor((m dtheta 2^k + 2^31) 2^-32) = floor((m dtheta + 2^(shift-1)) 2^-shift),
 * below 2^30 in magnitude (a term), so without saturation. */
Q_INLINE int32_t rate_short(const upr_controller_q_t *ctl, int32_t dtheta)
{
    return mul_hi_round(ctl->rate_scale.m, dtheta * ((int32_t)1 << ctl->rate_pre));
}

/* value * x for a folded gain, rounded half up: floor(v + 1/2), within 1/2
 * LSB, as the products' ties-away rounding was. A shift above 32 (a gain
 * below 1/4 LSB per LSB: each of the default controller's but the rate's)
 * is the product's high word and one 32-bit shift: with p = hi 2^32 + lo and t = shift - 32 >= 1,
 * floor((p + 2^(shift-1)) 2^-shift) = floor((hi + 2^(t-1)) 2^-t), since the
 * low word adds less than one to an integer numerator. It cannot overflow
 * (|m x| <= 2^62, so |hi| <= 2^30, and 2^(t-1) <= 2^29), and the result is
 * a term (within [-2^29, 3 2^28]) without saturation. On the Cortex-M4:
 * SMULL, ADD, ASR. */
Q_INLINE int32_t gain_apply_in(upr_qgain_t g, int32_t x, bool fast)
{
    if (fast || g.shift > 32u) {
        return asr_i32(mul_hi(g.m, x) + g.half, g.short_shift);
    }
    {
        const int64_t q = wide_round(mul_i64(g.m, x), g.shift); /* a term: saturated to one */
        return q > Q_TERM_MAX ? Q_TERM_MAX : q < -Q_TERM_MAX ? -Q_TERM_MAX : (int32_t)q;
    }
}

/* alpha * diff for the rate filter, |diff| < 2^31 and alpha <= 1: as
 * gain_apply_in, but never saturated (|alpha diff| < 2^31 fits int32). */
Q_INLINE int32_t filter_step(upr_qgain_t g, int32_t diff, bool fast)
{
    if (fast || g.shift > 32u) {
        return gain_apply_in(g, diff, true);
    }
    return (int32_t)wide_round(mul_i64(g.m, diff), g.shift);
}

#define Q28_ONE ((int64_t)1 << 28)

/* sin and cos of |x| <= 1 rad in Q3.28, the series of upr_f32.c's sin_cos_f
 * evaluated in int64 (each step's truncation costs at most 1 LSB). */
static void sin_cos_q28(int32_t x, int64_t *s, int64_t *c)
{
    const int64_t x2 = ((int64_t)x * x) >> 28;
    int64_t t = Q28_ONE - x2 / 42;
    t = Q28_ONE - ((x2 * t) >> 28) / 20;
    t = Q28_ONE - ((x2 * t) >> 28) / 6;
    *s = x >= 0 ? ((int64_t)x * t) >> 28 : -((-(int64_t)x * t) >> 28); /* no shift of a negative */
    t = Q28_ONE - x2 / 56;
    t = Q28_ONE - ((x2 * t) >> 28) / 30;
    t = Q28_ONE - ((x2 * t) >> 28) / 12;
    *c = Q28_ONE - ((x2 * t) >> 28) / 2;
}

/* Integrand of (16) or (30), with the options (see upr_f32.c's force_error);
 * |e| < 2^30 since |F| <= 2^28 and |r| <= 1, and the options' terms are
 * bounded by the force range times 2 h / span. In int64 throughout, for
 * any int32 input (upr_controller_error_q passes them unchecked). */
static int32_t force_error_full(const upr_controller_q_t *ctl, upr_qang_t theta, upr_qforce_t f_toe_n,
                                upr_qforce_t f_heel_n)
{
    const upr_controller_def_q_t *d = &ctl->def;
    const bool along = d->ankle_height_m > 0 || d->foot_com_height_m > 0;
    int64_t sn = 0;
    int64_t cs = Q28_ONE;
    int64_t acc = (int64_t)f_heel_n - (int64_t)f_toe_n;
    if (along || d->compensate_slope) {
        const int32_t lim = (int32_t)Q28_ONE;
        sin_cos_q28(theta > lim ? lim : theta < -lim ? -lim : theta, &sn, &cs);
    }
    if (d->compensate_asymmetry) {
        const int64_t fsum = (int64_t)f_heel_n + (int64_t)f_toe_n; /* any int32 inputs: |fsum| <= 2^32 */
        acc -= (int64_t)upr_rshift_round_sat((int64_t)ctl->asym_ratio_q30 * fsum, 30u);
        acc += d->compensate_slope ? (int64_t)upr_rshift_round_sat((int64_t)ctl->e_bias_n * cs, 28u) : ctl->e_bias_n;
    }
    if (along) {
        const int64_t w = d->compensate_slope ? (int64_t)upr_rshift_round_sat((int64_t)ctl->weight_n * cs, 28u)
                                              : (int64_t)ctl->weight_n;
        const int64_t fbar_y = (int64_t)f_heel_n + (int64_t)f_toe_n - w;
        const int64_t tan_q28 = (sn * Q28_ONE) / cs;                               /* cos(1 rad) > 0.54: no overflow */
        const int64_t push = (int64_t)upr_rshift_round_sat(fbar_y * tan_q28, 28u); /* Q10 */
        acc -= (int64_t)upr_rshift_round_sat(push * ctl->along_k_q16, 16u);
        acc -= (int64_t)upr_rshift_round_sat((int64_t)ctl->foot_w_n * sn, 28u);
    }
    return sat32(acc);
}

/* The step's integrand: force_error_full's result, for inputs the step has
 * validated (|F| <= force_max <= 2^28), as a term (|e| <= Q_TERM_MAX, so
 * that the integrator's sum fits int32). Without the options (a slope,
 * heights) it is one without saturation: (1 - r) F_H - (1 + r) F_T is at
 * most 2 force_max <= 2^29 for |r| < 1, the product's rounding and r's
 * adds at most 1, and |bias| <= 2^28: 3 2^28 + 1 in all. */
Q_INLINE int32_t force_error(const upr_controller_q_t *ctl, upr_qang_t theta, upr_qforce_t f_toe_n,
                             upr_qforce_t f_heel_n, bool fast)
{
    const upr_controller_def_q_t *d = &ctl->def;
    if (!fast && (d->compensate_slope || d->ankle_height_m > 0 || d->foot_com_height_m > 0)) {
        return clamp_term(force_error_full(ctl, theta, f_toe_n, f_heel_n));
    }
    /* (16) is (30) with r = 0 and no bias: init leaves both 0 without the compensation */
    /* |F| < 2^28 (force_max): 4 (F_H + F_T) fits int32 */
    {
        int32_t e = f_heel_n - f_toe_n + ctl->e_bias_n;
        if (ctl->asym_g.m != 0) { /* r = 0 (a symmetric foot): the product is 0 */
            e -= gain_apply_in(ctl->asym_g, 4 * (f_heel_n + f_toe_n), fast);
        }
        return e;
    }
}

upr_qforce_t upr_controller_error_q(const upr_controller_q_t *ctl, upr_qang_t theta_rad, upr_qforce_t f_toe_n,
                                    upr_qforce_t f_heel_n)
{
    if (ctl == NULL || !ctl->ready) {
        return 0;
    }
    return force_error_full(ctl, theta_rad, f_toe_n, f_heel_n);
}

/* tau limited to +-lim (0 < lim <= 2^30), with the flag when it is. */
Q_INLINE int32_t saturate(int32_t tau, int32_t lim, uint32_t *flags)
{
    if (within(tau, lim)) {
        return tau;
    }
    *flags |= UPR_FLAG_SATURATED;
    return tau > 0 ? lim : -lim;
}

/* raw / (1 + gap), rounding toward zero. On ARMv6-M out of line, so that
 * the compiler does not divide by 1 in the usual case (there a library
 * call); ARMv7-M divides in one SDIV. */
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
Q_NOINLINE int32_t div_gap(int32_t raw, uint32_t gap)
#else
Q_INLINE int32_t div_gap(int32_t raw, uint32_t gap)
#endif
{
    return raw / (int32_t)(1u + gap);
}

/* The step's output, built where the step returns (so that no field is
 * held in a register or on the stack across the step). */
Q_INLINE upr_output_q_t step_output(int32_t tau, int32_t tau_theta, int32_t tau_force, int32_t sum, int32_t e,
                                    int32_t rate, uint32_t flags)
{
    upr_output_q_t out;
    out.tau_nm = tau;
    out.tau_theta_nm = tau_theta;
    out.tau_force_nm = tau_force;
    out.tau_f_sum = sum;
    out.error_n = e;
    out.theta_dot_radps = rate;
    out.flags = flags;
    return out;
}

/* The step, for a ready ctl. `fast` is a constant at each of the two calls
 * below: one source, compiled twice, once for a controller whose products
 * all take gain_apply's short path and that has no options (ctl->fast,
 * which init decides), where every test of a gain's shift folds away.
 * Each range test is written as its usual case first (within: one
 * addition, one comparison), the rare case's detail inside it. */
Q_INLINE upr_output_q_t step_body(upr_controller_q_t *ctl, const upr_input_q_t *in, bool fast)
{
    const upr_controller_def_q_t *d = &ctl->def;
    const upr_qlimits_t *lim = &ctl->lim;
    const int32_t theta = in->theta_rad;
    const int32_t f_toe = in->f_toe_n;
    const int32_t f_heel = in->f_heel_n;
    uint32_t latched = ctl->latched;
    uint32_t flags = 0u;
    int32_t rate;
    int32_t e;
    int32_t sum;
    int32_t tau_theta;
    int32_t tau_force;
    int32_t tau;

    /* 1. Input validation. */
    if (Q_RARE(!within(theta, Q_PI_2_QANG) || !within(f_toe, lim->force_max_n) || !within(f_heel, lim->force_max_n))) {
        flags = UPR_FLAG_RANGE;
    }
    if (Q_RARE(in->age_ticks > lim->max_age_ticks)) {
        flags |= UPR_FLAG_STALE;
    }
    if (Q_RARE(flags != 0u)) {
        ctl->primed = false;
        return step_output(0, 0, 0, ctl->tau_f_sum, 0, ctl->theta_dot_radps, flags | latched);
    }

    /* 2. Fall and contact-loss detection (inputs are now bounded). */
    if (Q_USUAL(latched == 0u)) {
        if (Q_RARE(!within(theta, lim->theta_limit_rad))) {
            latched = UPR_FLAG_FALL | UPR_FLAG_TILT;
            ctl->latched = latched;
        } else if (Q_RARE(f_toe < lim->contact_min_n || f_heel < lim->contact_min_n)) {
            ctl->contact_low_ticks++;
            if (ctl->contact_low_ticks >= d->contact_loss_ticks) {
                latched = UPR_FLAG_FALL | UPR_FLAG_CONTACT_LOSS;
                ctl->latched = latched;
            }
        } else {
            ctl->contact_low_ticks = 0u;
        }
    }

    /* 3. Integrand of (16) or (30) (here, so that the forces are done with). */
    e = force_error(ctl, theta, f_toe, f_heel, fast);

    /* 4. thetadot: filtered backward difference; |dtheta| <= pi < 2^30 LSB. */
    rate = ctl->theta_dot_radps;
    if (Q_USUAL(ctl->primed)) {
        const int32_t dtheta = theta - ctl->theta_prev_rad;
        const uint32_t gap = ctl->skipped_ticks;
        int32_t raw;
        bool raw_is_term;
        if (Q_USUAL(within(dtheta, ctl->rate_fast_max))) {
            raw = rate_short(ctl, dtheta);
            raw_is_term = true; /* and stays one when divided below */
        } else {
            raw = gain_apply_rate(ctl->rate_scale, dtheta);
            raw_is_term = false; /* tested below, after any division */
        }
        /* over a gap, the difference spans 1 + skipped periods (an integer
         * division, rounding toward zero; none in the usual case) */
        if (Q_RARE(gap != 0u)) {
            raw = div_gap(raw, gap);
        }
        if (Q_USUAL((raw_is_term || is_term(raw)) && is_term(rate))) {
            /* both terms: the difference fits int32, and the update, a convex
             * combination of the two (alpha <= 1), moves past neither but by
             * its rounding, so it fits too */
            rate += filter_step(ctl->alpha_g, raw - rate, fast);
        } else {
            /* |diff| < 2^32 and alpha <= 1 */
            const int64_t diff = (int64_t)raw - (int64_t)rate;
            const int32_t step = (diff >= -INT32_MAX && diff <= INT32_MAX)
                                     ? filter_step(ctl->alpha_g, (int32_t)diff, false)
                                     : rshift_round((int64_t)ctl->rate_alpha_q30 * diff, 30u);
            rate = sat32((int64_t)rate + step);
        }
    } else {
        rate = 0;
        ctl->primed = true;
    }
    ctl->theta_dot_radps = rate;
    ctl->theta_prev_rad = theta;
    ctl->skipped_ticks = 0u;

    if (Q_RARE(latched != 0u)) {
        return step_output(0, 0, 0, ctl->tau_f_sum, e, rate, latched);
    }

    /* 5. PD (12), integrator with anti-windup, PDF (17). Every product is a
     * term (|x| <= Q_TERM_MAX = 2^30 - 1), and so is tau_theta, so that
     * tau_theta + K_f tau_f fits int32. torque_limit is at most 2^30 LSB. */
    tau_theta = gain_apply_in(ctl->kp_g, lim->theta_d_rad - theta, fast) - gain_apply_in(ctl->kd_g, rate, fast);
    if (Q_RARE(!is_term(tau_theta))) {
        tau_theta = clamp_term(tau_theta);
    }
    if (!fast && Q_RARE(d->kf == 0)) { /* the short form has K_f != 0 */
        sum = 0;
        tau_force = 0;
        tau = saturate(tau_theta, lim->torque_limit_nm, &flags);
    } else {
        const int32_t held = ctl->tau_f_sum;
        const int32_t summed = held + e; /* |held| <= 2^30 and e is a term: int32 */
        const int32_t unsat = tau_theta + gain_apply_in(ctl->kf_dt, summed, fast);
        const bool beyond = !within(unsat, lim->torque_limit_nm);
        sum = summed;
        tau_force = unsat - tau_theta;
        tau = unsat;
        /* The usual case ends here: the torque within its limit (so neither
         * the anti-windup nor the saturation acts) and the sum inside the clamp. */
        if (Q_RARE(beyond || mag_u32(summed) >= (uint32_t)ctl->tau_f_max_sum)) {
            if (beyond) {
                /* the integrand pushes the torque up when K_f e > 0 */
                const int32_t push = (d->kf > 0) ? e : -e;
                if ((unsat > lim->torque_limit_nm && push > 0) || (unsat < -lim->torque_limit_nm && push < 0)) {
                    sum = held; /* conditional integration */
                    flags = UPR_FLAG_INT_FROZEN;
                }
            }
            /* the clamp: a sum at +-tau_f_max_sum (<= 2^30) or beyond is held there */
            if (mag_u32(sum) >= (uint32_t)ctl->tau_f_max_sum) {
                sum = sum > 0 ? ctl->tau_f_max_sum : -ctl->tau_f_max_sum;
                flags |= UPR_FLAG_INT_CLAMPED;
            }
            if (sum != summed) {
                tau_force = gain_apply_in(ctl->kf_dt, sum, fast);
            }
            tau = saturate(tau_theta + tau_force, lim->torque_limit_nm, &flags);
        }
    }
    ctl->tau_f_sum = sum;
    return step_output(tau, tau_theta, tau_force, sum, e, rate, flags);
}

/* The general form, and a step that is refused (no controller, no input,
 * or one that init did not accept). */
Q_NOINLINE upr_output_q_t step_general(upr_controller_q_t *ctl, const upr_input_q_t *in)
{
    if (ctl == NULL || in == NULL || !ctl->ready) {
        upr_output_q_t out = { 0, 0, 0, 0, 0, 0, 0u };
        out.flags = UPR_FLAG_NOT_INIT;
        return out;
    }
    return step_body(ctl, in, false);
}

/* The short form is the entry itself, compiled apart from the general
 * form, so that neither shares the other's registers or branches. */
upr_output_q_t upr_controller_step_q(upr_controller_q_t *ctl, const upr_input_q_t *in)
{
    if (ctl != NULL && in != NULL && ctl->fast) {
        return step_body(ctl, in, true);
    }
    return step_general(ctl, in);
}
