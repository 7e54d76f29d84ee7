/* Upright: error and flag names. */
#include "upright/upr_common.h"

const char *upr_err_field(upr_err_t err)
{
    static const char *const names[UPR_ERR_COUNT_] = {
        "ok",
        "null",
        "kp",
        "kd",
        "kf",
        "theta_d_rad",
        "dt",
        "rate_cutoff_hz",
        "toe_m",
        "heel_m",
        "foot_com_m",
        "foot_mass_kg",
        "gravity_mps2",
        "torque_limit_nm",
        "theta_limit_rad",
        "force_max_n",
        "contact_min_n",
        "contact_loss_ticks",
        "max_age_ticks",
        "range",
        "ankle_height_m",
        "foot_com_height_m",
        "motor_lag_s",
        "delay_ticks",
        "robot",
    };
    if ((unsigned)err >= (unsigned)UPR_ERR_COUNT_) {
        return "unknown";
    }
    return names[err];
}

const char *upr_flag_name(uint32_t flag)
{
    static const char *const names[] = {
        "SATURATED", "INT_FROZEN", "INT_CLAMPED",  "NONFINITE", "RANGE",
        "STALE",     "FALL",       "CONTACT_LOSS", "TILT",      "NOT_INIT",
    };
    unsigned i;
    for (i = 0u; i < sizeof names / sizeof names[0]; i++) {
        if (flag == (1u << i)) {
            return names[i];
        }
    }
    return NULL;
}
