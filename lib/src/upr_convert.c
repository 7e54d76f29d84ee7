/* Upright: a float definition in fixed point; see upr_convert.h. */
#include "upright/upr_convert.h"

/* x in Q(frac) into *out: to nearest (halves away from zero), or toward zero
 * for a bound. False when x is not finite or x 2^frac does not fit int32
 * (2147483520 is the largest float below 2^31; NaN fails both tests).
 * Scaling by 2^frac is exact, and so is the remainder after truncation:
 * rounding by v + 0.5 is not (2.4999999 + 0.5 rounds to 3.0 in float, and
 * from 2^23 up an odd 8388609 + 0.5 rounds to 8388610). */
static bool q_of(float x, unsigned frac, bool nearest, int32_t *out)
{
    const float v = x * (float)(1UL << frac);
    int32_t i;
    if (!(v >= -2147483520.0f && v <= 2147483520.0f)) {
        return false;
    }
    i = (int32_t)v;                                     /* toward zero */
    if (nearest && v < 8388608.0f && v > -8388608.0f) { /* beyond, v is whole */
        const float rest = v - (float)i;
        if (rest >= 0.5f) {
            i++;
        } else if (rest <= -0.5f) {
            i--;
        }
    }
    *out = i;
    return true;
}

bool upr_q_from_f32(float x, unsigned frac, int32_t *out)
{
    return out != NULL && frac <= 30u && q_of(x, frac, true, out);
}

upr_err_t upr_controller_def_q_from_f32(upr_controller_def_q_t *out, const upr_controller_def_f32_t *def)
{
    upr_controller_def_q_t q;
    float dt_us;
    if (out == NULL || def == NULL) {
        return UPR_ERR_NULL;
    }
    /* in the order of the definition: the first field that does not fit is named */
    if (!q_of(def->kp, UPR_Q16_FRAC, true, &q.kp)) {
        return UPR_ERR_KP;
    }
    if (!q_of(def->kd, UPR_Q16_FRAC, true, &q.kd)) {
        return UPR_ERR_KD;
    }
    if (!q_of(def->kf, UPR_QKF_FRAC, true, &q.kf)) {
        return UPR_ERR_KF;
    }
    if (!q_of(def->theta_d_rad, UPR_QANG_FRAC, true, &q.theta_d_rad)) {
        return UPR_ERR_THETA_D;
    }
    dt_us = def->dt_s * 1e6f;
    if (!(dt_us >= 0.0f && dt_us <= 4.0e9f)) {
        return UPR_ERR_DT;
    }
    q.dt_us = (uint32_t)(dt_us + 0.5f);
    if (!q_of(def->rate_cutoff_hz, UPR_Q16_FRAC, true, &q.rate_cutoff_hz)) {
        return UPR_ERR_RATE_CUTOFF;
    }
    if (!q_of(def->toe_m, UPR_Q16_FRAC, true, &q.toe_m)) {
        return UPR_ERR_TOE;
    }
    if (!q_of(def->heel_m, UPR_Q16_FRAC, true, &q.heel_m)) {
        return UPR_ERR_HEEL;
    }
    if (!q_of(def->foot_com_m, UPR_Q16_FRAC, true, &q.foot_com_m)) {
        return UPR_ERR_FOOT_COM;
    }
    if (!q_of(def->foot_mass_kg, UPR_Q16_FRAC, true, &q.foot_mass_kg)) {
        return UPR_ERR_FOOT_MASS;
    }
    if (!q_of(def->gravity_mps2, UPR_Q16_FRAC, true, &q.gravity_mps2)) {
        return UPR_ERR_GRAVITY;
    }
    q.compensate_asymmetry = def->compensate_asymmetry;
    if (!q_of(def->torque_limit_nm, UPR_QTORQUE_FRAC, false, &q.torque_limit_nm)) {
        return UPR_ERR_TORQUE_LIMIT;
    }
    if (!q_of(def->theta_limit_rad, UPR_QANG_FRAC, true, &q.theta_limit_rad)) {
        return UPR_ERR_THETA_LIMIT;
    }
    if (!q_of(def->force_max_n, UPR_QFORCE_FRAC, true, &q.force_max_n)) {
        return UPR_ERR_FORCE_MAX;
    }
    if (!q_of(def->contact_min_n, UPR_QFORCE_FRAC, true, &q.contact_min_n)) {
        return UPR_ERR_CONTACT_MIN;
    }
    q.contact_loss_ticks = def->contact_loss_ticks;
    q.max_age_ticks = def->max_age_ticks;
    if (!q_of(def->ankle_height_m, UPR_Q16_FRAC, true, &q.ankle_height_m)) {
        return UPR_ERR_ANKLE_HEIGHT;
    }
    if (!q_of(def->foot_com_height_m, UPR_Q16_FRAC, true, &q.foot_com_height_m)) {
        return UPR_ERR_FOOT_COM_HEIGHT;
    }
    q.compensate_slope = def->compensate_slope;
    *out = q;
    return UPR_OK;
}
