/* Upright: PDF control, fixed-point variant. See upr_q.h for the Q formats.
 * Integer arithmetic only; every narrowing goes through upr_sat_i32 or
 * upr_rshift_round_sat, which are free of undefined behaviour for any input. */
#include "upright/upr_q.h"

#include <stddef.h>

/* upr_controller_q_t's promise (upr_q.h): what the usual step reads lies
 * within one Thumb-1 load of ctl (a word 124 bytes, a halfword 62, a byte 31). */
#define Q_STATIC_ASSERT(c, name) typedef char name[(c) ? 1 : -1] /* NOLINT(bugprone-macro-parentheses): a declarator */
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, rate_scale) <= 124u, q_words_within_one_load);
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, asym_g) + offsetof(upr_qgain_t, short_shift) <= 62u,
                q_shifts_within_one_load);
Q_STATIC_ASSERT(offsetof(upr_controller_q_t, ready) <= 31u, q_flags_within_one_load);

#define Q_PI_2_QANG       ((int32_t)421657428)     /* pi/2 in Q3.28 */
#define Q_TWO_PI_Q24      ((uint64_t)105414357)    /* 2 pi in Q.24 */
#define Q_FORCE_MAX_LIMIT (((int32_t)1 << 28) - 1) /* keeps every integrand a term, and 4 (F_T + F_H) int32 */

/* ------------------------------------------------------------------------
 * The step's own arithmetic: inline, for the paths a control tick takes.
 * Each gives the same result as the public helper it stands for, on the
 * arguments the step passes; the public helpers below take any input. */
#if defined(__GNUC__)
#define Q_INLINE   static inline __attribute__((always_inline))
#define Q_NOINLINE static __attribute__((noinline))
#define Q_RARE(x)  __builtin_expect(!!(x), 0) /* the rare case, and the usual one: */
#define Q_USUAL(x) __builtin_expect(!!(x), 1) /* the compiler lays the usual case out straight */
#else
#define Q_INLINE   static inline
#define Q_NOINLINE static
#define Q_RARE(x)  (x)
#define Q_USUAL(x) (x)
#endif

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

/* Saturation to [-INT32_MAX, INT32_MAX], for any x (upr_sat_i32 is this):
 * one unsigned comparison decides whether x fits. */
Q_INLINE int32_t sat32(int64_t x)
{
    if ((uint64_t)x + (uint64_t)INT32_MAX <= (uint64_t)2 * (uint64_t)INT32_MAX) {
        return (int32_t)x;
    }
    return x < 0 ? -INT32_MAX : INT32_MAX;
}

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

int32_t upr_sat_i32(int64_t x)
{
    return sat32(x);
}

int32_t upr_rshift_round_sat(int64_t x, unsigned shift)
{
    return upr_rshift_round_sat_inline(x, shift); /* one implementation, in upr_q.h */
}

int32_t upr_mul_shift_sat(int32_t a, int32_t b, unsigned shift)
{
    /* |a*b| <= 2^62: the product always fits int64. */
    return upr_rshift_round_sat((int64_t)a * (int64_t)b, shift);
}

int32_t upr_add_sat(int32_t a, int32_t b)
{
    return sat32((int64_t)a + (int64_t)b);
}

int32_t upr_sub_sat(int32_t a, int32_t b)
{
    return sat32((int64_t)a - (int64_t)b);
}

static int32_t abs_i32(int32_t x)
{
    /* Callers pass saturated values (>= -INT32_MAX), so negation is defined. */
    return (x < 0) ? -x : x;
}

/* round(num * 2^frac / den) by long division, for num, den < 2^62 and den > 0.
 * Fails (returns false) when the result would exceed max (max <= 2^61). */
static bool udiv_frac(uint64_t num, uint64_t den, unsigned frac, uint64_t max, uint64_t *out)
{
    uint64_t q = num / den;
    uint64_t r = num % den;
    unsigned i;
    if (q > max) {
        return false;
    }
    for (i = 0u; i < frac; i++) {
        q <<= 1;
        r <<= 1;
        if (r >= den) {
            q |= 1u;
            r -= den;
        }
        if (q > max) {
            return false;
        }
    }
    if ((r << 1) >= den) {
        q++;
    }
    if (q > max) {
        return false;
    }
    *out = q;
    return true;
}

/* Normalised gain num/den = m * 2^-shift with m in [2^30, 2^31). */
static bool make_gain(uint64_t num, uint64_t den, upr_qgain_t *g)
{
    uint64_t q = 0u;
    unsigned s;
    g->m = 0;
    g->half = 1;
    g->shift = 33u; /* a zero gain: gain_apply's short path gives 0 */
    g->short_shift = 1u;
    if (num == 0u) {
        return true;
    }
    if (num / den >= ((uint64_t)1 << 31)) {
        return false;
    }
    for (s = 0u; s <= 62u; s++) {
        if (!udiv_frac(num, den, s, (uint64_t)1 << 40, &q)) {
            return false;
        }
        if (q >= ((uint64_t)1 << 30)) {
            break;
        }
    }
    if (q >= ((uint64_t)1 << 31)) { /* rounding carried into bit 31 */
        q >>= 1;
        s--;
    }
    if (s > 62u || q < ((uint64_t)1 << 30)) {
        return false;
    }
    g->m = (int32_t)q;
    g->shift = (uint8_t)s;
    g->half = s > 32u ? (int32_t)1 << (s - 33u) : 0;
    g->short_shift = (uint8_t)(s > 32u ? s - 32u : 0u);
    return true;
}

/* A signed gain num/den (|num| < 2^62, den > 0): make_gain on the magnitude,
 * the sign on m. */
static bool make_gain_signed(int64_t num, uint64_t den, upr_qgain_t *g)
{
    const bool neg = num < 0;
    const uint64_t un = neg ? (uint64_t)0 - (uint64_t)num : (uint64_t)num;
    if (!make_gain(un, den, g)) {
        return false;
    }
    if (neg) {
        g->m = -g->m;
    }
    return true;
}

/* The step's terms: every product, the rate estimate and tau_theta stay
 * within +-Q_TERM_MAX, so that a sum or difference of two fits int32. */
#define Q_TERM_MAX ((int32_t)0x3FFFFFFF)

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

upr_controller_def_q_t upr_default_controller_def_q(void)
{
    /* The f32 defaults rounded to their Q formats (integer literals, so that
     * no float constant reaches an FPU-less build). */
    upr_controller_def_q_t d;
    d.kp = 163840; /* 2.5  N*m/rad   Q15.16 */
    d.kd = 98304;  /* 1.5  N*m*s/rad Q15.16 */
    d.kf = 167772; /* 0.01 m/s       Q7.24  */
    d.theta_d_rad = 0;
    d.dt_us = 1000u;
    d.rate_cutoff_hz = 1966080; /* 30 Hz          Q15.16 */
    d.toe_m = 3932;             /* 0.06 m         Q15.16 */
    d.heel_m = 3932;            /* 0.06 m         Q15.16 */
    d.foot_com_m = 0;
    d.foot_mass_kg = 32113;  /* 0.49 kg        Q15.16 */
    d.gravity_mps2 = 642908; /* 9.81 m/s^2     Q15.16 */
    d.compensate_asymmetry = true;
    d.torque_limit_nm = 196608;    /* 3.0  N*m       Q15.16 */
    d.theta_limit_rad = 268435456; /* 1.0 rad      Q3.28  */
    d.force_max_n = 204800;        /* 200 N          Q21.10 */
    d.contact_min_n = 205;         /* 0.2 N          Q21.10 */
    d.contact_loss_ticks = 50u;
    d.max_age_ticks = 5u;
    d.ankle_height_m = 0;
    d.foot_com_height_m = 0;
    d.compensate_slope = false;
    return d;
}

static upr_err_t validate(const upr_controller_def_q_t *d)
{
    if (d->kp < 0) {
        return UPR_ERR_KP;
    }
    if (d->kd < 0) {
        return UPR_ERR_KD;
    }
    if (d->kf == INT32_MIN) {
        return UPR_ERR_KF; /* |kf| must be representable */
    }
    if (d->dt_us == 0u || d->dt_us > 100000u) {
        return UPR_ERR_DT;
    }
    /* fc > 0 and fc * dt < 1/2:  fc_q16 * dt_us < 2^15 * 1e6 */
    if (d->rate_cutoff_hz <= 0 || (uint64_t)d->rate_cutoff_hz * d->dt_us >= (uint64_t)32768u * 1000000u) {
        return UPR_ERR_RATE_CUTOFF;
    }
    if (d->toe_m <= 0) {
        return UPR_ERR_TOE;
    }
    if (d->heel_m <= 0) {
        return UPR_ERR_HEEL;
    }
    if (d->foot_com_m <= -d->heel_m || d->foot_com_m >= d->toe_m) {
        return UPR_ERR_FOOT_COM;
    }
    if (d->foot_mass_kg < 0) {
        return UPR_ERR_FOOT_MASS;
    }
    if (d->gravity_mps2 <= 0) {
        return UPR_ERR_GRAVITY;
    }
    if (d->torque_limit_nm <= 0 || d->torque_limit_nm > Q_TERM_MAX) {
        return UPR_ERR_TORQUE_LIMIT;
    }
    if (d->theta_limit_rad <= 0 || d->theta_limit_rad > Q_PI_2_QANG) {
        return UPR_ERR_THETA_LIMIT;
    }
    if (abs_i32(upr_sat_i32(d->theta_d_rad)) >= d->theta_limit_rad) {
        return UPR_ERR_THETA_D;
    }
    if (d->force_max_n <= 0 || d->force_max_n > Q_FORCE_MAX_LIMIT) {
        return UPR_ERR_FORCE_MAX;
    }
    if (d->contact_min_n < 0 || d->contact_min_n >= d->force_max_n) {
        return UPR_ERR_CONTACT_MIN;
    }
    if (d->contact_loss_ticks == 0u) {
        return UPR_ERR_CONTACT_TICKS;
    }
    if (d->max_age_ticks == 0u) {
        return UPR_ERR_MAX_AGE;
    }
    if (d->ankle_height_m < 0 || d->ankle_height_m > (1 << 16)) {
        return UPR_ERR_ANKLE_HEIGHT;
    }
    if (d->foot_com_height_m < 0 || d->foot_com_height_m > (1 << 16)) {
        return UPR_ERR_FOOT_COM_HEIGHT;
    }
    return UPR_OK;
}

/* Signed ratio a/b in Q1.30 for |a| < b, b > 0. */
static int32_t ratio_q30(int32_t a, int32_t b)
{
    uint64_t q = 0u;
    const bool neg = a < 0;
    const uint64_t ua = neg ? (uint64_t)0 - (uint64_t)(int64_t)a : (uint64_t)a;
    (void)udiv_frac(ua, (uint64_t)b, 30u, (uint64_t)1 << 30, &q); /* |a| < b: cannot fail */
    return neg ? -(int32_t)q : (int32_t)q;
}

upr_err_t upr_controller_init_q(upr_controller_q_t *ctl, const upr_controller_def_q_t *def)
{
    upr_err_t err;
    uint64_t tmp = 0u;
    uint64_t kf_abs;
    if (ctl == NULL) {
        return UPR_ERR_NULL;
    }
    ctl->ready = false;
    ctl->fast = false;
    if (def == NULL) {
        return UPR_ERR_NULL;
    }
    err = validate(def);
    if (err != UPR_OK) {
        return err;
    }
    ctl->def = *def;
    ctl->lim.theta_d_rad = def->theta_d_rad;
    ctl->lim.torque_limit_nm = def->torque_limit_nm;
    ctl->lim.theta_limit_rad = def->theta_limit_rad;
    ctl->lim.force_max_n = def->force_max_n;
    ctl->lim.contact_min_n = def->contact_min_n;
    ctl->lim.max_age_ticks = def->max_age_ticks;

    /* K_f*tau_f [Q15.16] = kf * dt * 2^-10 * sum:
     * kf_q24 * 2^-24 * dt_us * 1e-6 * 2^-10 * 2^16 = kf_q24 * dt_us / (1e6 * 2^18). */
    /* K_f may take either sign: (17) with K_f > 0 is what Theorem 1 covers;
     * the force-only law (11) is K_f = -l K_I < 0. The magnitude is scaled,
     * the sign goes on the multiplier. */
    kf_abs = (uint64_t)(def->kf < 0 ? -(int64_t)def->kf : (int64_t)def->kf);
    if (!make_gain(kf_abs * def->dt_us, (uint64_t)1000000u << 18, &ctl->kf_dt)) {
        return UPR_ERR_KF;
    }
    if (def->kf < 0) {
        ctl->kf_dt.m = -ctl->kf_dt.m;
    }
    /* Clamp |sum| <= limit / (kf dt 2^-10) = limit_q16 * 1e6 * 2^18 / (kf_q24 * dt_us). */
    if (def->kf == 0) {
        ctl->tau_f_max_sum = 0;
    } else {
        /* A tiny kf asks for more than int32 holds: the clamp is then the
         * integrator's own range, 2^30 LSB (1048 N*s at 1 ms), and
         * UPR_FLAG_INT_CLAMPED reports when it is reached. */
        const uint64_t cap = (uint64_t)1 << 30;
        if (!udiv_frac((uint64_t)def->torque_limit_nm * 1000000u, kf_abs * def->dt_us, 18u, cap, &tmp)) {
            tmp = cap;
        }
        ctl->tau_f_max_sum = (int32_t)tmp;
    }
    /* rate [Q8.23] = dtheta [Q3.28] / dt = dtheta * 1e6 / (dt_us * 2^5). */
    if (!make_gain(1000000u, (uint64_t)def->dt_us << 5, &ctl->rate_scale) || ctl->rate_scale.shift == 0u ||
        ctl->rate_scale.shift > 32u) {
        return UPR_ERR_DT; /* 1/dt in [10, 10^6] /s: a shift in [16, 32] */
    }
    {
        const unsigned k = 32u - (unsigned)ctl->rate_scale.shift; /* 0..31 */
        ctl->rate_pre = (uint8_t)k;
        ctl->rate_fast_max = (int32_t)((1u << (31u - k)) - 1u);
    }
    /* alpha = x / (1 + x), x = 2 pi fc dt = 2pi_q24 * fc_q16 * dt_us / (2^40 * 1e6). */
    {
        const uint64_t a = Q_TWO_PI_Q24 * ((uint64_t)def->rate_cutoff_hz * def->dt_us);
        const uint64_t b = ((uint64_t)1 << 40) * 1000000u;
        if (!udiv_frac(a, a + b, 30u, (uint64_t)1 << 30, &tmp)) {
            return UPR_ERR_RATE_CUTOFF;
        }
        if (tmp == 0u) {
            return UPR_ERR_RATE_CUTOFF;
        }
        ctl->rate_alpha_q30 = (int32_t)tmp;
    }
    /* The step's products as folded gains (gain_apply): K_p Q15.16 x angle
     * Q3.28 -> torque Q15.16, K_d Q15.16 x rate Q8.23 -> Q15.16, alpha Q1.30. */
    if (!make_gain((uint64_t)def->kp, (uint64_t)1 << 28, &ctl->kp_g) ||
        !make_gain((uint64_t)def->kd, (uint64_t)1 << 23, &ctl->kd_g) ||
        !make_gain((uint64_t)ctl->rate_alpha_q30, (uint64_t)1 << 30, &ctl->alpha_g)) {
        return UPR_ERR_RANGE; /* cannot happen for validated fields: each ratio is below 2^8 */
    }
    /* Integrand (30), (31) with (6) folded:
     * e = F_H - F_T - r (F_H + F_T) + 2 l_G m g / (l_T + l_H),  r = (l_T - l_H)/(l_T + l_H). */
    if (def->compensate_asymmetry) {
        const int32_t span = upr_add_sat(def->toe_m, def->heel_m);
        const int32_t weight_q16 = upr_mul_shift_sat(def->foot_mass_kg, def->gravity_mps2, 16u);
        int32_t bias;
        if (weight_q16 == INT32_MAX) {
            return UPR_ERR_FOOT_MASS;
        }
        ctl->asym_ratio_q30 = ratio_q30(def->toe_m - def->heel_m, span);
        /* r/4 applied to 4 (F_H + F_T): the same value and rounding as r to
         * the sum, but a gain below 1/4, the product's short path, for any foot */
        if (!make_gain_signed(ctl->asym_ratio_q30, (uint64_t)1 << 32, &ctl->asym_g)) {
            return UPR_ERR_RANGE; /* |r| < 1: cannot fail */
        }
        /* 2 * (l_G/span)[Q30] * weight[Q16] -> Q10: shift 30 + 6 - 1 */
        bias = upr_mul_shift_sat(ratio_q30(def->foot_com_m, span), weight_q16, 35u);
        if (abs_i32(bias) > Q_FORCE_MAX_LIMIT) {
            return UPR_ERR_RANGE;
        }
        ctl->e_bias_n = bias;
    } else {
        ctl->asym_ratio_q30 = 0;
        (void)make_gain(0u, 1u, &ctl->asym_g);
        ctl->e_bias_n = 0;
    }
    /* The options: m g; 2 h_ankle / span; 2 h_foot m g / span (Q16 products, then Q10). */
    {
        const int64_t span = (int64_t)def->toe_m + (int64_t)def->heel_m;
        const int64_t mg_q16 = ((int64_t)def->foot_mass_kg * def->gravity_mps2) >> 16;
        const int64_t w = ((int64_t)def->foot_com_height_m * mg_q16 * 2) / span; /* Q16 */
        ctl->weight_n = upr_rshift_round_sat(mg_q16, 6u);
        ctl->along_k_q16 = upr_sat_i32(((int64_t)def->ankle_height_m * 2 << 16) / span);
        ctl->foot_w_n = upr_rshift_round_sat(w, 6u);
        if (mg_q16 > INT32_MAX || w > INT32_MAX) {
            return UPR_ERR_RANGE;
        }
    }
    ctl->fast = ctl->kp_g.shift > 32u && ctl->kd_g.shift > 32u && ctl->alpha_g.shift > 32u && ctl->asym_g.shift > 32u &&
                ctl->kf_dt.shift > 32u && def->kf != 0 && !def->compensate_slope && def->ankle_height_m == 0 &&
                def->foot_com_height_m == 0;
    ctl->ready = true;
    upr_controller_reset_q(ctl);
    return UPR_OK;
}

void upr_controller_reset_q(upr_controller_q_t *ctl)
{
    if (ctl == NULL) {
        return;
    }
    ctl->tau_f_sum = 0;
    ctl->theta_prev_rad = 0;
    ctl->theta_dot_radps = 0;
    ctl->contact_low_ticks = 0u;
    ctl->latched = 0u;
    ctl->skipped_ticks = 0u;
    ctl->primed = false;
}

void upr_controller_skip_q(upr_controller_q_t *ctl, uint32_t n)
{
    if (ctl == NULL) {
        return;
    }
    ctl->skipped_ticks = (n >= UPR_SKIP_MAX - ctl->skipped_ticks) ? UPR_SKIP_MAX : ctl->skipped_ticks + n;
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
