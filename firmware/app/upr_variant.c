/* Upright firmware: the controller variant's adapter; see upr_variant.h.
 * The one place where the app's code differs between the variants. */
#include "upr_app_internal.h"
#include "upr_num.h"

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
    const upr_sample_si_t si = upr_sample_decode(s, sc);
    in.theta_rad = si.theta_rad;
    in.f_toe_n = si.f_toe_n;
    in.f_heel_n = si.f_heel_n;
    in.age_ticks = age_ticks;
    r = upr_controller_step_f32(&v->ctl, &in);
    o->tau_nm = r.tau_nm;
    o->tau_theta_nm = r.tau_theta_nm;
    o->tau_force_nm = r.tau_force_nm;
    o->tau_f_ns = r.tau_f_ns;
    o->theta_dot_radps = r.theta_dot_radps;
    o->flags = r.flags;
}

float upr_variant_tau_f_ns(const upr_app_out_t *o, uint32_t period_us)
{
    (void)period_us;
    return o->tau_f_ns;
}

void upr_variant_parts(const upr_app_out_t *o, float *tau_theta_nm, float *tau_force_nm)
{
    *tau_theta_nm = o->tau_theta_nm;
    *tau_force_nm = o->tau_force_nm;
}

int16_t upr_variant_tau_i16(const upr_app_out_t *o, uint32_t k)
{
    return (int16_t)upr_num_round_scaled(o->tau_nm, k, INT16_MIN, INT16_MAX);
}

float upr_variant_theta_dot(const upr_app_out_t *o)
{
    return o->theta_dot_radps;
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

/* LC_NPC in Q(26), by the library's rounding, saturated: its range reaches
 * 1000 N a count, and LC_NPC > 0 */
static int32_t npc_q26(float lc_npc)
{
    int32_t q;
    return upr_q_from_f32(lc_npc, 26u, &q) ? q : INT32_MAX;
}

upr_err_t upr_variant_init(upr_variant_t *v, const upr_controller_def_f32_t *d, uint32_t period_us, float enc_cpr,
                           float lc_npc)
{
    upr_controller_q_t tmp;
    upr_controller_def_q_t dq;
    upr_err_t err = upr_controller_def_q_from_f32(&dq, d); /* the library's scaling, as the binding's */
    if (err != UPR_OK) {
        return err;
    }
    dq.dt_us = period_us;
    err = upr_controller_init_q(&tmp, &dq);
    if (err == UPR_OK) {
        v->ctl = tmp;
        v->enc_k = (int64_t)(TWO_PI_D * 281474976710656.0 / (double)enc_cpr + 0.5); /* 2 pi 2^48 / cpr */
        v->npc_q26 = npc_q26(lc_npc);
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
#ifdef UPR_NEGATIVE_FLOAT_IN_HOT_PATH
    /* the cross tier's negative control: a float operation put back into the hot path */
    o->tau_nm = (float)r.tau_nm / 65536.0f;
#else
    o->tau_nm = upr_num_f32_from_q(r.tau_nm, 16u); /* the library's Q16.16 N m */
#endif
    o->tau_q = r.tau_nm;
    o->tau_theta_q = r.tau_theta_nm; /* kept in Q: floats only when a frame carries them */
    o->tau_force_q = r.tau_force_nm;
    o->tau_f_sum = r.tau_f_sum;
    o->theta_dot_q = r.theta_dot_radps;
    o->flags = r.flags;
}

void upr_variant_parts(const upr_app_out_t *o, float *tau_theta_nm, float *tau_force_nm)
{
    *tau_theta_nm = upr_num_f32_from_q(o->tau_theta_q, 16u); /* the library's Q16.16 N m */
    *tau_force_nm = upr_num_f32_from_q(o->tau_force_q, 16u);
}

int16_t upr_variant_tau_i16(const upr_app_out_t *o, uint32_t k)
{
    return (int16_t)upr_num_q_scaled(o->tau_q, 16u, k, INT16_MIN, INT16_MAX); /* the library's Q16.16 N m */
}

float upr_variant_theta_dot(const upr_app_out_t *o)
{
    return upr_num_f32_from_q(o->theta_dot_q, 23u); /* Q8.23 rad/s */
}

float upr_variant_tau_f_ns(const upr_app_out_t *o, uint32_t period_us)
{
    /* the integral's units: one count is period / 1024 N s (the cold path: telemetry) */
    return (float)o->tau_f_sum * ((float)period_us * 1e-6f / 1024.0f);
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
