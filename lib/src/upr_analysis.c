/* Upright: analysis helpers (float, math.h). See upr_analysis.h. */
#include "upright/upr_analysis.h"

#include <math.h>

upr_robot_t upr_default_robot(void)
{
    upr_robot_t r;
    r.body_mass_kg = 0.62f;
    r.body_com_m = 0.275f;
    r.body_inertia_kgm2 = 0.052f;
    r.toe_m = 0.06f;
    r.heel_m = 0.06f;
    r.gravity_mps2 = 9.81f;
    return r;
}

float upr_theta_f(float alpha, float beta)
{
    if (alpha == 0.0f && beta == 0.0f) {
        return NAN;
    }
    return atan2f(-alpha, beta); /* (9) */
}

void upr_equilibrium(float theta_f_rad, float theta_d_rad, float kp, float kf, float *theta_bar_rad,
                     float *tau_f_bar_ns)
{
    if (theta_bar_rad != NULL) {
        *theta_bar_rad = theta_f_rad;
    }
    if (tau_f_bar_ns != NULL) {
        *tau_f_bar_ns = (kf != 0.0f) ? kp / kf * (theta_f_rad - theta_d_rad) : NAN; /* (25) */
    }
}

void upr_char_poly(const upr_robot_t *robot, float kp, float kd, float kf, float env, float *p2, float *p1, float *p0)
{
    const float ell = 0.5f * (robot->toe_m + robot->heel_m);
    const float inertia = robot->body_inertia_kgm2;
    const float mlg = robot->body_mass_kg * robot->body_com_m * robot->gravity_mps2 * env;
    /* (28) */
    *p2 = (kd * ell - kf * inertia) / (inertia * ell);
    *p1 = (kp - mlg) / inertia;
    *p0 = kf * mlg / (inertia * ell);
}

static bool positive_finite(float x)
{
    return isfinite(x) && x > 0.0f;
}

upr_err_t upr_gain_check(const upr_robot_t *robot, float kp, float kd, float kf, float env_max,
                         upr_gain_margin_t *margin)
{
    float ell;
    float mlg;
    float p2;
    float p1;
    float p0;
    if (robot == NULL || margin == NULL) {
        return UPR_ERR_NULL;
    }
    ell = 0.5f * (robot->toe_m + robot->heel_m); /* Theorem 2 */
    mlg = robot->body_mass_kg * robot->body_com_m * robot->gravity_mps2 * env_max;
    margin->m18 = kp - mlg;                                                         /* (18) */
    margin->m19_upper = ell / robot->body_inertia_kgm2 * kd - kf;                   /* (19) */
    margin->m19_lower = kf;                                                         /* (19) */
    margin->m20 = (kd * ell - kf * robot->body_inertia_kgm2) * kp - kd * ell * mlg; /* (20) */
    upr_char_poly(robot, kp, kd, kf, env_max, &p2, &p1, &p0);
    margin->hurwitz = p1 * p2 - p0; /* (29) */
    margin->ok = positive_finite(mlg) && positive_finite(margin->m18) && positive_finite(margin->m19_upper) &&
                 positive_finite(margin->m19_lower) && positive_finite(margin->m20) && positive_finite(margin->hurwitz);
    return UPR_OK;
}
