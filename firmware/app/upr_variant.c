/* Upright firmware: the controller variant's adapter; see upr_variant.h.
 * The one place where the app's code differs between the variants. */
#include "upr_app_internal.h"

#define TWO_PI_D 6.283185307179586

#ifdef UPR_APP_F32

upr_err_t upr_variant_init(upr_variant_t *v, const upr_controller_def_f32_t *d, uint32_t period_us, float enc_cpr,
                           float lc_npc)
{
    upr_controller_f32_t tmp;
    const upr_err_t err = upr_controller_init_f32(&tmp, d);
    (void)period_us;
    (void)enc_cpr;
    (void)lc_npc;
    if (err == UPR_OK) {
        v->ctl = tmp;
    }
    return err;
}

void upr_variant_step(upr_variant_t *v, const upr_sample_t *s, const upr_variant_scale_t *sc, uint32_t age_ticks,
                      upr_app_out_t *o)
{
    upr_input_f32_t in;
    upr_output_f32_t r;
    (void)sc;
    in.theta_rad = s->theta_rad;
    in.f_toe_n = s->f_toe_n;
    in.f_heel_n = s->f_heel_n;
    in.age_ticks = age_ticks;
    r = upr_controller_step_f32(&v->ctl, &in);
    o->tau_nm = r.tau_nm;
    o->tau_theta_nm = r.tau_theta_nm;
    o->tau_force_nm = r.tau_force_nm;
    o->tau_f_ns = r.tau_f_ns;
    o->theta_dot_radps = r.theta_dot_radps;
    o->flags = r.flags;
}

void upr_variant_reset(upr_variant_t *v)
{
    upr_controller_reset_f32(&v->ctl);
}

void upr_variant_skip(upr_variant_t *v, uint32_t n)
{
    upr_controller_skip_f32(&v->ctl, n);
}

#else

/* x in Q(frac), saturated to +-INT32_MAX: rounded to nearest (half away from
 * zero), or toward zero for a bound the output must never pass (the torque
 * limit: rounded to nearest, a TAU_LIMIT of 0.50001 N m became 0.5000153 in
 * Q15.16, and the node commanded 0.500015 N m; found by the CAN fuzz target). */
static int32_t q_conv(float x, int frac, bool nearest)
{
    const float v = x * (float)(1L << frac);
    if (v >= 2147483520.0f) {
        return INT32_MAX;
    }
    if (v <= -2147483520.0f) {
        return -INT32_MAX;
    }
    if (!nearest) {
        return (int32_t)v; /* C's conversion truncates toward zero */
    }
    return (int32_t)(v < 0.0f ? v - 0.5f : v + 0.5f);
}

static int32_t q_of(float x, int frac)
{
    return q_conv(x, frac, true);
}

static int32_t q_bound_of(float x, int frac)
{
    return q_conv(x, frac, false);
}

static upr_controller_def_q_t def_q_from(const upr_controller_def_f32_t *d, uint32_t period_us)
{
    upr_controller_def_q_t q;
    q.kp = q_of(d->kp, UPR_Q16_FRAC);
    q.kd = q_of(d->kd, UPR_Q16_FRAC);
    q.kf = q_of(d->kf, UPR_QKF_FRAC);
    q.theta_d_rad = q_of(d->theta_d_rad, UPR_QANG_FRAC);
    q.dt_us = period_us;
    q.rate_cutoff_hz = q_of(d->rate_cutoff_hz, UPR_Q16_FRAC);
    q.toe_m = q_of(d->toe_m, UPR_Q16_FRAC);
    q.heel_m = q_of(d->heel_m, UPR_Q16_FRAC);
    q.foot_com_m = q_of(d->foot_com_m, UPR_Q16_FRAC);
    q.foot_mass_kg = q_of(d->foot_mass_kg, UPR_Q16_FRAC);
    q.gravity_mps2 = q_of(d->gravity_mps2, UPR_Q16_FRAC);
    q.compensate_asymmetry = d->compensate_asymmetry;
    q.torque_limit_nm = q_bound_of(d->torque_limit_nm, UPR_QTORQUE_FRAC);
    q.theta_limit_rad = q_of(d->theta_limit_rad, UPR_QANG_FRAC);
    q.force_max_n = q_of(d->force_max_n, UPR_QFORCE_FRAC);
    q.contact_min_n = q_of(d->contact_min_n, UPR_QFORCE_FRAC);
    q.contact_loss_ticks = d->contact_loss_ticks;
    q.max_age_ticks = d->max_age_ticks;
    q.ankle_height_m = q_of(d->ankle_height_m, UPR_Q16_FRAC);
    q.foot_com_height_m = q_of(d->foot_com_height_m, UPR_Q16_FRAC);
    q.compensate_slope = d->compensate_slope;
    return q;
}

upr_err_t upr_variant_init(upr_variant_t *v, const upr_controller_def_f32_t *d, uint32_t period_us, float enc_cpr,
                           float lc_npc)
{
    upr_controller_q_t tmp;
    const upr_controller_def_q_t dq = def_q_from(d, period_us);
    const upr_err_t err = upr_controller_init_q(&tmp, &dq);
    if (err == UPR_OK) {
        v->ctl = tmp;
        v->enc_k = (int64_t)(TWO_PI_D * 281474976710656.0 / (double)enc_cpr + 0.5); /* 2 pi 2^48 / cpr */
        v->npc_q26 = q_of(lc_npc, 26);
    }
    return err;
}

void upr_variant_step(upr_variant_t *v, const upr_sample_t *s, const upr_variant_scale_t *sc, uint32_t age_ticks,
                      upr_app_out_t *o)
{
    upr_input_q_t in;
    upr_output_q_t r;
    const int32_t cpr = sc->enc_cpr;
    const int32_t zero = sc->lc_zero;
    /* |enc| <= cpr keeps enc * enc_k below 2 pi 2^48 < 2^51 */
    /* the library's rounding, inline: each sample pays shifts, not five calls */
    in.theta_rad =
        (s->enc > cpr || s->enc < -cpr) ? INT32_MAX : upr_rshift_round_sat_inline((int64_t)s->enc * v->enc_k, 20u);
    /* the summed forces, as both links deliver them: |sum - 2 zero| < 2^18
     * and npc_q26 < 2^31 keep the product within 2^49 */
    in.f_toe_n = upr_rshift_round_sat_inline((int64_t)(s->sum_toe - 2 * zero) * v->npc_q26, 16u);
    in.f_heel_n = upr_rshift_round_sat_inline((int64_t)(s->sum_heel - 2 * zero) * v->npc_q26, 16u);
    in.age_ticks = age_ticks;
    r = upr_controller_step_q(&v->ctl, &in);
    o->tau_nm = (float)r.tau_nm / 65536.0f;
    o->tau_theta_nm = (float)r.tau_theta_nm / 65536.0f;
    o->tau_force_nm = (float)r.tau_force_nm / 65536.0f;
    o->tau_f_ns = (float)r.tau_f_sum * ((float)sc->period_us * 1e-6f / 1024.0f);
    o->theta_dot_radps = (float)r.theta_dot_radps / 8388608.0f;
    o->flags = r.flags;
}

void upr_variant_reset(upr_variant_t *v)
{
    upr_controller_reset_q(&v->ctl);
}

void upr_variant_skip(upr_variant_t *v, uint32_t n)
{
    upr_controller_skip_q(&v->ctl, n);
}

#endif
