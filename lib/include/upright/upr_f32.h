/*
 * Upright: PDF posture control, single-precision float variant.
 *
 *   tau      = tau_theta + K_f * tau_f                                  (17)
 *   tau_theta = -K_d * thetadot + K_p * (theta_d - theta)               (12)
 *   tau_f    = integral of e dt, with
 *     e = F_H - F_T                                                     (16)
 *   or, with compensate_asymmetry,
 *     e = F_H - F_T - (m_H - m_T) g - (l_T - l_H)/(l_T + l_H) * fbar_y  (30)
 *     fbar_y = F_H + F_T - (m_T + m_H) g                                (31)
 *     m_T, m_H from (6).
 *   For a symmetric foot (l_T = l_H, l_G = 0) (30) is exactly (16).
 *
 * thetadot is estimated from the encoder angle by a first-order low-pass
 * filtered backward difference (cutoff rate_cutoff_hz), since the robot has
 * no tachometer.
 *
 * Usage:
 *   upr_controller_def_f32_t def = upr_default_controller_def_f32();
 *   def.kp = 2.5f;   // ... edit what differs
 *   upr_controller_f32_t ctl;
 *   upr_err_t err = upr_controller_init_f32(&ctl, &def);
 *   if (err != UPR_OK) { report(upr_err_field(err)); }
 *   each tick: upr_output_f32_t out = upr_controller_step_f32(&ctl, &in);
 */
#ifndef UPRIGHT_UPR_F32_H
#define UPRIGHT_UPR_F32_H

#include "upr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Controller definition. All fields SI; defaults are the paper's robot and
 *  gains (Sec. 3): K_p 2.5, K_d 1.5, K_f 0.01, 1 ms. */
typedef struct {
    float kp;                    /**< K_p, N*m/rad, >= 0 */
    float kd;                    /**< K_d, N*m*s/rad, >= 0 */
    float kf;                    /**< K_f, N*m/(N*s) = m/s, either sign (Theorem 1 wants > 0; eq. 11 is < 0) */
    float theta_d_rad;           /**< theta_d, desired ankle angle, rad */
    float dt_s;                  /**< control period, s, (0, 0.1] */
    float rate_cutoff_hz;        /**< cutoff of the thetadot filter, Hz, (0, 1/(2 dt)) */
    float toe_m;                 /**< l_T, ankle to toe contact, m, > 0 */
    float heel_m;                /**< l_H, ankle to heel contact, m, > 0 */
    float foot_com_m;            /**< l_G, ankle to foot centre of mass, + toward the toe, m */
    float foot_mass_kg;          /**< m, foot mass (the part the loadcells carry), kg */
    float gravity_mps2;          /**< g, m/s^2 */
    bool compensate_asymmetry;   /**< use (30)-(31) instead of (16) */
    float torque_limit_nm;       /**< |tau| saturation, N*m, > 0 */
    float theta_limit_rad;       /**< |theta| beyond this latches FALL (TILT), rad */
    float force_max_n;           /**< a force input beyond [-force_max, force_max] is out of range, N */
    float contact_min_n;         /**< F_T or F_H below this counts as lost contact, N */
    uint32_t contact_loss_ticks; /**< that many consecutive ticks of lost contact latch FALL */
    uint32_t max_age_ticks;      /**< a sample older than this is stale */
    /* Options beyond the paper, off by default (docs/theory.md, "Compensations"): */
    float ankle_height_m;    /**< the ankle above the sole's contact line, m, [0, 1]; 0: as (4)-(5) */
    float foot_com_height_m; /**< the foot's centre of mass above the contact line, m, [0, 1] */
    bool compensate_slope;   /**< (30)-(31) with the foot's weight m g cos(theta), for a slope */
} upr_controller_def_f32_t;

/** One sensor sample. */
typedef struct {
    float theta_rad;    /**< ankle angle from the encoder, rad */
    float f_toe_n;      /**< F_T = loadcell 1 + 3, N */
    float f_heel_n;     /**< F_H = loadcell 2 + 4, N */
    uint32_t age_ticks; /**< ticks since the sample was taken (0 = fresh) */
} upr_input_f32_t;

/** Result of one step. tau_nm is the command; the parts are reported
 *  before saturation (tau_theta_nm + tau_force_nm may exceed the limit). */
typedef struct {
    float tau_nm;          /**< torque command after saturation, N*m */
    float tau_theta_nm;    /**< tau_theta (12), N*m */
    float tau_force_nm;    /**< K_f * tau_f (17), N*m */
    float tau_f_ns;        /**< tau_f, the integrator, N*s */
    float error_n;         /**< integrand e of (16) or (30) this tick, N */
    float theta_dot_radps; /**< filtered thetadot, rad/s */
    uint32_t flags;        /**< UPR_FLAG_* */
} upr_output_f32_t;

/** Controller state; caller owned, treat as opaque. */
typedef struct {
    upr_controller_def_f32_t def;
    float tau_f_ns;     /* integrator, N*s */
    float tau_f_max_ns; /* clamp: torque_limit / kf (or 0 when kf = 0) */
    float theta_prev_rad;
    float theta_dot_radps;
    float rate_alpha;    /* filter coefficient in (0, 1] */
    float asym_ratio;    /* (l_T - l_H)/(l_T + l_H), 0 without compensation */
    float mass_diff_g_n; /* (m_H - m_T) g, 0 without compensation, N */
    float mass_sum_g_n;  /* (m_T + m_H) g, N */
    uint32_t contact_low_ticks;
    uint32_t latched;       /* FALL cause flags, 0 when not latched */
    uint32_t skipped_ticks; /* periods without a sample before the next step */
    bool primed;            /* theta_prev is valid */
    bool ready;             /* init succeeded */
} upr_controller_f32_t;

/** Defaults: the paper's robot and gains. Constant time. */
upr_controller_def_f32_t upr_default_controller_def_f32(void);

/** Check every field of def (first failing field wins, in declaration order)
 *  and, if all are valid, initialise ctl. On error ctl is left unusable
 *  (every step returns zero torque with UPR_FLAG_NOT_INIT). Constant time,
 *  no allocation. */
upr_err_t upr_controller_init_f32(upr_controller_f32_t *ctl, const upr_controller_def_f32_t *def);

/** One control tick. Constant time (about 40 float operations), no
 *  allocation, reentrant on distinct ctl. A NULL argument gives zero torque
 *  with UPR_FLAG_NOT_INIT. */
upr_output_f32_t upr_controller_step_f32(upr_controller_f32_t *ctl, const upr_input_f32_t *in);

/** Clear the integrator, the rate filter and a latched FALL. The explicit
 *  reset the fall latch waits for. Constant time. */
void upr_controller_reset_f32(upr_controller_f32_t *ctl);

/** n control periods passed without a sample (frames lost on the way): the
 *  next step differentiates theta over n + 1 periods instead of one, so that
 *  a gap does not kick the rate estimate, and with it the D term of (12).
 *  The integrator of (17) is not extrapolated over the gap. Accumulates
 *  until the next step (at most UPR_SKIP_MAX). Constant time. */
void upr_controller_skip_f32(upr_controller_f32_t *ctl, uint32_t n);

/** The integrand the controller integrates for this angle and these loads:
 *  (16), or (30) with (31) when compensating, with the options of the
 *  definition; what step reports as error_n. It touches no state; 0 for a
 *  controller that failed init. For logs and analysis. */
float upr_controller_error_f32(const upr_controller_f32_t *ctl, float theta_rad, float f_toe_n, float f_heel_n);

/** Integrand constants: e = gain_heel*F_H - gain_toe*F_T + bias_n.
 *  Exposed for analysis and tests. Constant time. */
void upr_force_error_coeffs_f32(const upr_controller_def_f32_t *def, float *gain_heel, float *gain_toe, float *bias_n);

#ifdef __cplusplus
}
#endif
#endif
