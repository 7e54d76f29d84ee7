/*
 * Upright: offline analysis helpers (float, uses math.h).
 *
 * For host tools and for firmware parameter checks; not on the control path.
 * Equation numbers follow the paper (docs/theory.md restates them).
 */
#ifndef UPRIGHT_UPR_ANALYSIS_H
#define UPRIGHT_UPR_ANALYSIS_H

#include "upr_common.h"
#include "upr_f32.h"
#include "upr_q.h"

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

/* ---- The discrete loop: stability of the controller as the step runs it ----
 *
 * Theorem 1 is the continuous loop with a perfect rate. The step is sampled at
 * dt with the torque held, differentiates theta backward through a first-order
 * low pass, integrates loads that see the torque held over the last period,
 * and on a bench a motor lags the command and the samples may arrive late.
 * upr_discrete_check() decides the stability of that loop exactly, linearised
 * about theta_f (26) with the plant discretised by zero-order hold (derivation:
 * docs/theory.md, "The loop as it runs"). Not modelled: gear friction, torque
 * saturation, the integrator's clamp, quantisation, sensor noise. */

/** Largest delay_ticks the check takes: the closed loop is then of order
 *  5 + 16 = 21 (its buffers are on the stack, a few of 22 doubles each). */
#define UPR_DISCRETE_MAX_DELAY 16u

/** The loop to check: the gains and timing of the step, and the bench. */
typedef struct {
    float kp;             /**< K_p, N*m/rad */
    float kd;             /**< K_d, N*m*s/rad */
    float kf;             /**< K_f, m/s; 0: no integrator (the PD loop alone) */
    float dt_s;           /**< control period, s, (0, 0.1] */
    float rate_cutoff_hz; /**< the rate filter's cutoff, Hz, (0, 1/(2 dt)); the
                               filter's alpha = w dt/(1 + w dt) as both variants compute it */
    float motor_lag_s;    /**< first-order lag of the torque behind the command, s; 0: none */
    uint32_t delay_ticks; /**< samples reach the step this many periods late, 0..UPR_DISCRETE_MAX_DELAY */
} upr_loop_t;

/** The loop of a float definition, with the bench's motor lag and delay. */
upr_loop_t upr_loop_from_def_f32(const upr_controller_def_f32_t *def, float motor_lag_s, uint32_t delay_ticks);
/** The loop of a fixed-point definition (its Q values read back as reals). */
upr_loop_t upr_loop_from_def_q(const upr_controller_def_q_t *def, float motor_lag_s, uint32_t delay_ticks);

/** The verdict of the discrete check. */
typedef struct {
    float radius;          /**< spectral radius of the closed loop's transition matrix */
    float slow_mode_per_s; /**< ln(radius) / dt: the slowest mode goes as e^(rate t); < 0: it decays */
    uint32_t order;        /**< order of the closed loop: 5 + delay (4 + delay when K_f = 0) */
    bool ok;               /**< every mode strictly inside the unit circle (Schur-Cohn) */
} upr_discrete_margin_t;

/** Decide the stability of the loop for a robot at environment magnitude env
 *  (as upr_gain_check's env_max). Builds the characteristic polynomial of the
 *  closed loop, decides it by Routh-Hurwitz on its bilinear image (equivalent
 *  to Schur-Cohn, no eigenvalue solver), and finds the slowest mode's rate by
 *  bracketing and bisecting the radius of that same test: to 1e-5 of itself
 *  or 1e-4 1/s, whichever is coarser (the verdict is exact; the radius is
 *  e^(rate dt)). Double precision, no allocation, under 2 KB of stack; cost
 *  O(n^2) per test and about 20 tests (n = order; instruction counts on the
 *  Cortex-M4 and M0 in docs/performance.md). Returns UPR_ERR_NULL,
 *  UPR_ERR_ROBOT, or the field of the loop that is out of range (UPR_ERR_KP,
 *  _KD, _KF, _DT, _RATE_CUTOFF, _MOTOR_LAG, _DELAY), else UPR_OK; on an error
 *  margin->ok is false. */
upr_err_t upr_discrete_check(const upr_robot_t *robot, const upr_loop_t *loop, float env,
                             upr_discrete_margin_t *margin);

/** The check for every delay from 0 to loop->delay_ticks: a sample may come
 *  as late as that, or not late at all, and the loop must hold at each. The
 *  verdict of each delay (one test each), then the margin of the first delay
 *  that fails, or of delay_ticks when every one holds; *at_delay says which.
 *  Errors as upr_discrete_check. What the firmware runs at a parameter commit
 *  with delay_ticks = MAX_AGE. */
upr_err_t upr_discrete_check_delays(const upr_robot_t *robot, const upr_loop_t *loop, float env,
                                    upr_discrete_margin_t *margin, uint32_t *at_delay);

/** What each cause costs: the slowest mode's rate (1/s, as slow_mode_per_s)
 *  of the loop as given, and of the same loop with one cause taken away. A
 *  cause's margin is full_per_s minus its entry: how much faster the loop
 *  decays without it. */
typedef struct {
    float full_per_s;       /**< the loop as given */
    float no_delay_per_s;   /**< delay_ticks = 0 */
    float no_motor_per_s;   /**< motor_lag_s = 0 */
    float no_filter_per_s;  /**< the raw backward difference (alpha = 1) */
    float continuous_per_s; /**< Theorem 1's loop (27): the largest real part of its poles */
} upr_discrete_causes_t;

/** The rates of upr_discrete_causes_t; errors as upr_discrete_check. About
 *  four times its cost. */
upr_err_t upr_discrete_causes(const upr_robot_t *robot, const upr_loop_t *loop, float env,
                              upr_discrete_causes_t *causes);

#ifdef __cplusplus
}
#endif
#endif
