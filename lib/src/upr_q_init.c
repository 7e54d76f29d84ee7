/* Upright: the fixed-point variant's definition, its checks, and init,
 * which turns it into the step's constants; see upr_q.h. */
#include "upr_q_internal.h"

#define Q_TWO_PI_Q24      ((uint64_t)105414357)    /* 2 pi in Q.24 */
#define Q_FORCE_MAX_LIMIT (((int32_t)1 << 28) - 1) /* keeps every integrand a term, and 4 (F_T + F_H) int32 */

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
