/*
 * Upright: offline analysis helpers (float, uses math.h).
 *
 * For host tools and for firmware parameter checks; not on the control path.
 * Equation numbers follow the paper (docs/theory.md restates them).
 */
#ifndef UPRIGHT_UPR_ANALYSIS_H
#define UPRIGHT_UPR_ANALYSIS_H

#include "upr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The body link and the foot, as the stability analysis needs them. */
typedef struct {
    float body_mass_kg;      /**< M, kg */
    float body_com_m;        /**< L, ankle to body centre of gravity, m */
    float body_inertia_kgm2; /**< I, about the ankle, kg*m^2 */
    float toe_m;             /**< l_T, m */
    float heel_m;            /**< l_H, m; Theorem 2 uses l = (l_T + l_H)/2 */
    float gravity_mps2;      /**< g, m/s^2 */
} upr_robot_t;

/** The paper's robot (Sec. 3) with the mass split of docs/theory.md:
 *  M 0.62 kg, L 0.275 m, I 0.052 kg*m^2, l_T = l_H = 0.06 m. */
upr_robot_t upr_default_robot(void);

/** theta_f from the normalised environment alpha = F_x/(M g) and
 *  beta = 1 - F_y/(M g) (7), (9): sin theta_f = -alpha/r, cos theta_f = beta/r.
 *  Returns NaN when alpha = beta = 0 (no equilibrium direction). */
float upr_theta_f(float alpha, float beta);

/** Equilibrium (theta_bar, tau_f_bar) = (theta_f, K_p/K_f (theta_f - theta_d)) (25).
 *  tau_f_bar in N*s; NaN when kf = 0. */
void upr_equilibrium(float theta_f_rad, float theta_d_rad, float kp, float kf, float *theta_bar_rad,
                     float *tau_f_bar_ns);

/** Characteristic polynomial lambda^3 + p2 lambda^2 + p1 lambda + p0 (27), (28),
 *  at environment magnitude env = sqrt(alpha^2 + beta^2). */
void upr_char_poly(const upr_robot_t *robot, float kp, float kd, float kf, float env, float *p2, float *p1, float *p0);

/** Margins of Theorem 1's conditions, each > 0 when the condition holds. */
typedef struct {
    float m18;       /**< K_p - M L g env_max                          (18), N*m/rad */
    float m19_upper; /**< (l/I) K_d - K_f                          (19), m/s */
    float m19_lower; /**< K_f                                      (19), m/s */
    float m20;       /**< (K_d l - K_f I) K_p - K_d l M L g env_max     (20), N^2*m^3*s/rad^2 */
    float hurwitz;   /**< p1 p2 - p0 at env_max                       (29), s^-3 */
    bool ok;         /**< all margins > 0 and finite */
} upr_gain_margin_t;

/** Evaluate (18)-(20) for a robot, gains, and the largest environment
 *  magnitude env_max >= sqrt(alpha^2 + beta^2) the robot must tolerate
 *  (1 for plain gravity; a slope phi of any size gives 1; a flow field
 *  gives sqrt(alpha^2 + beta^2) > 1). Since each condition is monotone in
 *  env, the check at env_max covers every smaller environment. Returns
 *  UPR_ERR_NULL or UPR_OK; margin->ok tells whether the gains are safe.
 *  Constant time. */
upr_err_t upr_gain_check(const upr_robot_t *robot, float kp, float kd, float kf, float env_max,
                         upr_gain_margin_t *margin);

#ifdef __cplusplus
}
#endif
#endif
