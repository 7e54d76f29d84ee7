/*
 * Upright: PDF posture control, fixed-point variant (integer arithmetic only).
 *
 * Same law and same API shape as upr_f32.h; every _f32 name has a _q twin.
 * Built for cores without an FPU (Cortex-M0+): int32 state, int64
 * intermediates, every narrowing saturates through a named helper, no
 * undefined behaviour (no signed overflow, no shift of a negative value).
 *
 * Q formats (Qm.n: m integer bits excluding sign, n fraction bits, int32):
 *
 *   type        quantity                  format   range            resolution
 *   upr_qang_t  angle, rad                Q3.28    +-8 rad          3.7e-9 rad
 *   upr_qrate_t angular rate, rad/s       Q8.23    +-256 rad/s      1.2e-7 rad/s
 *   upr_qforce_t force, N                 Q21.10   +-2.1e6 N        9.8e-4 N
 *   upr_qtorque_t torque, N*m             Q15.16   +-32768 N*m      1.5e-5 N*m
 *   upr_q16_t   kp, kd, lengths, masses,  Q15.16   +-32768          1.5e-5
 *               g, cutoff (Hz), limits
 *   upr_qkf_t   kf, N*m/(N*s)             Q7.24    +-128            6.0e-8
 *
 * Why they fit: |theta| is limited to pi/2 by theta_limit, well inside +-8 rad,
 * and the angle resolution is far below any encoder's count (a 2^20 count
 * encoder resolves 6e-6 rad). A thetadot of 256 rad/s is a falling body at
 * about 40 turns/s: beyond anything an ankle reaches. Forces of a legged
 * device are < 1e4 N; 1 mN is below a loadcell's noise. Torques reach tens
 * of N*m on a human-scale ankle.
 *
 * The integrator is exact: it sums the integrand e in force LSBs (Q21.10)
 * once per tick, an int32 sum of integers, so a constant input summed for
 * 10^6 ticks gives exactly 10^6 times that input. dt and the 2^-10 scale are
 * folded into the force gain at init:  K_f*tau_f = (K_f * dt / 2^10) * sum.
 * Its LSB is dt/1024 N*s (0.98 uN*s at 1 ms); anti-windup clamps it at
 * |K_f tau_f| <= torque_limit, and never beyond 2^30 LSB (1048 N*s at
 * 1 ms), half the int32 range so that sum + e cannot overflow. The paper's
 * equilibrium tau_f = K_p/K_f (theta_f - theta_d) (25) is 2.5/0.01*0.3 =
 * 75 N*s on a 0.3 rad slope: 7 % of that range, 25 % of the default clamp
 * (3 N*m / 0.01 = 300 N*s).
 *
 * Saturation: every result that can exceed its format saturates to
 * [INT32_MIN+1, INT32_MAX] (symmetric, so negation cannot overflow); inputs
 * outside the validated ranges set UPR_FLAG_RANGE and give zero torque.
 *
 * The step's products: init folds each gain into m 2^-shift with |m| in
 * [2^30, 2^31) (K_p, K_d, the filter's alpha, the ratio r of (30), K_f dt,
 * 1/dt), and the step rounds each product half up, floor(v + 1/2), within
 * 1/2 LSB. A gain below 1/4 LSB per LSB (shift > 32) is the 32 x 32 -> 64
 * product's high word and one 32-bit shift, which cannot overflow: on the
 * Cortex-M4, SMULL, ADD and ASR. Each product of (12) and (17), and
 * tau_theta itself, is a "term", within +-(2^30 - 1) LSB (+-16384 N*m), so
 * that a sum of two fits int32 without 64-bit arithmetic; the torque limit
 * is below that. A controller whose gains are all of that kind and that
 * uses none of the options (the default, and any usual one) runs a form of
 * the step compiled without the general path's tests of each gain.
 *
 * Use UPR_Q16(x), UPR_QANG(x), ... only on compile-time constants: they are
 * float expressions that a C compiler folds, and on an FPU-less core a
 * non-constant argument would call a soft-float helper.
 */
#ifndef UPRIGHT_UPR_Q_H
#define UPRIGHT_UPR_Q_H

#include "upr_common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef int32_t upr_qang_t;    /* Q3.28  rad */
typedef int32_t upr_qrate_t;   /* Q8.23  rad/s */
typedef int32_t upr_qforce_t;  /* Q21.10 N */
typedef int32_t upr_qtorque_t; /* Q15.16 N*m */
typedef int32_t upr_q16_t;     /* Q15.16 */
typedef int32_t upr_qkf_t;     /* Q7.24  N*m/(N*s) */

#define UPR_QANG_FRAC    28
#define UPR_QRATE_FRAC   23
#define UPR_QFORCE_FRAC  10
#define UPR_QTORQUE_FRAC 16
#define UPR_Q16_FRAC     16
#define UPR_QKF_FRAC     24

/* Constant conversion helpers: compile-time constants only (see above). */
#define UPR_QCONST_(x, frac) ((int32_t)((x) * (double)(1L << (frac)) + ((x) >= 0 ? 0.5 : -0.5)))
#define UPR_QANG(x)          UPR_QCONST_(x, UPR_QANG_FRAC)
#define UPR_QRATE(x)         UPR_QCONST_(x, UPR_QRATE_FRAC)
#define UPR_QFORCE(x)        UPR_QCONST_(x, UPR_QFORCE_FRAC)
#define UPR_QTORQUE(x)       UPR_QCONST_(x, UPR_QTORQUE_FRAC)
#define UPR_Q16(x)           UPR_QCONST_(x, UPR_Q16_FRAC)
#define UPR_QKF(x)           UPR_QCONST_(x, UPR_QKF_FRAC)

/** Controller definition: the fields of upr_controller_def_f32_t in Q formats. */
typedef struct {
    upr_q16_t kp;                  /**< K_p, N*m/rad, Q15.16, >= 0 */
    upr_q16_t kd;                  /**< K_d, N*m*s/rad, Q15.16, >= 0 */
    upr_qkf_t kf;                  /**< K_f, m/s, Q7.24, either sign (Theorem 1 wants > 0; eq. 11 is < 0) */
    upr_qang_t theta_d_rad;        /**< theta_d, rad, Q3.28 */
    uint32_t dt_us;                /**< control period, us, 1..100000 */
    upr_q16_t rate_cutoff_hz;      /**< thetadot filter cutoff, Hz, Q15.16, (0, 1/(2 dt)) */
    upr_q16_t toe_m;               /**< l_T, m, Q15.16, > 0 */
    upr_q16_t heel_m;              /**< l_H, m, Q15.16, > 0 */
    upr_q16_t foot_com_m;          /**< l_G, m, + toward the toe, Q15.16 */
    upr_q16_t foot_mass_kg;        /**< m, kg, Q15.16, >= 0 */
    upr_q16_t gravity_mps2;        /**< g, m/s^2, Q15.16, > 0 */
    bool compensate_asymmetry;     /**< use (30)-(31) instead of (16) */
    upr_qtorque_t torque_limit_nm; /**< N*m, Q15.16, (0, 16384): below 2^30 LSB, the step's terms' range */
    upr_qang_t theta_limit_rad;    /**< rad, Q3.28, (0, pi/2] */
    upr_qforce_t force_max_n;      /**< N, Q21.10, (0, 2^28) LSB: below 262144 N */
    upr_qforce_t contact_min_n;    /**< N, Q21.10, [0, force_max) */
    uint32_t contact_loss_ticks;   /**< >= 1 */
    uint32_t max_age_ticks;        /**< >= 1 */
    /* Options beyond the paper, off by default (see upr_controller_def_f32_t): */
    upr_q16_t ankle_height_m;    /**< the ankle above the sole's contact line, m, Q15.16, [0, 1] */
    upr_q16_t foot_com_height_m; /**< the foot's centre of mass above the contact line, m, Q15.16, [0, 1] */
    bool compensate_slope;       /**< (30)-(31) with the foot's weight m g cos(theta) */
} upr_controller_def_q_t;

typedef struct {
    upr_qang_t theta_rad;  /**< ankle angle, Q3.28 */
    upr_qforce_t f_toe_n;  /**< F_T, Q21.10 */
    upr_qforce_t f_heel_n; /**< F_H, Q21.10 */
    uint32_t age_ticks;    /**< ticks since the sample was taken */
} upr_input_q_t;

typedef struct {
    upr_qtorque_t tau_nm;        /**< command after saturation, Q15.16 */
    upr_qtorque_t tau_theta_nm;  /**< tau_theta (12), Q15.16, saturated to +-16384 N*m (2^30 LSB) */
    upr_qtorque_t tau_force_nm;  /**< K_f tau_f, Q15.16 */
    int32_t tau_f_sum;           /**< the integrator: sum of e in force LSB ticks; tau_f = sum*dt/1024 N*s */
    upr_qforce_t error_n;        /**< the integrand e this tick, Q21.10 */
    upr_qrate_t theta_dot_radps; /**< filtered thetadot, Q8.23 */
    uint32_t flags;              /**< UPR_FLAG_* */
} upr_output_q_t;

/** Folded gain: value = m * 2^-shift, |m| in [2^30, 2^31) unless the value
 *  is 0; half = 2^(shift-33) when shift > 32 (the step's rounding), else 0;
 *  short_shift = shift - 32 when shift > 32 (the short path's one shift), else 0.
 *  The shifts are 16-bit so that ARMv6-M reaches each of the step's five
 *  in one halfword load (offsets up to 62; a byte load reaches 31). */
typedef struct {
    int32_t m;
    int32_t half;
    uint16_t shift;
    uint16_t short_shift;
} upr_qgain_t;

/** The limits the step checks every tick, as init copied them from the
 *  definition (so that they lie within one load's reach, below). */
typedef struct {
    upr_qang_t theta_d_rad;
    upr_qtorque_t torque_limit_nm;
    upr_qang_t theta_limit_rad;
    upr_qforce_t force_max_n;
    upr_qforce_t contact_min_n;
    uint32_t max_age_ticks;
} upr_qlimits_t;

/* A controller. Its fields are init's: change a controller by init, not by
 * writing them. What the usual step reads comes first, so that ARMv6-M
 * (Thumb-1: a word load reaches 124 bytes from its base, a halfword 62, a
 * byte 31) loads each in one instruction from ctl: the flags, the five
 * gains of the products, the state, the limits, 1/dt's mantissa. The
 * definition as given, and what only the options use, follow. */
typedef struct {
    bool fast; /* every gain below 1/4 LSB per LSB, K_f != 0, no options: the short form (implies ready) */
    bool primed;
    uint8_t rate_pre; /* the rate's short path pre-shifts dtheta by this, 32 - rate_scale.shift */
    bool ready;
    upr_qgain_t kp_g;    /* K_p, torque LSB per angle LSB */
    upr_qgain_t kd_g;    /* K_d, torque LSB per rate LSB */
    upr_qgain_t kf_dt;   /* K_f dt 2^-10 in torque LSB per sum LSB */
    upr_qgain_t alpha_g; /* the rate filter's alpha */
    upr_qgain_t asym_g;  /* r/4, r = (l_T - l_H)/(l_T + l_H), applied to 4 (F_H + F_T) */
    upr_qang_t theta_prev_rad;
    upr_qrate_t theta_dot_radps;
    int32_t tau_f_sum; /* integrator, force LSB * ticks */
    uint32_t latched;
    uint32_t skipped_ticks; /* periods without a sample before the next step */
    uint32_t contact_low_ticks;
    int32_t rate_fast_max; /* |dtheta| up to this takes the rate's short path */
    upr_qforce_t e_bias_n; /* e = (1 - r) F_H - (1 + r) F_T + bias */
    int32_t tau_f_max_sum; /* clamp on |sum| */
    upr_qlimits_t lim;
    upr_qgain_t rate_scale; /* 1/dt, Q8.23 rate LSB per Q3.28 angle LSB */
    upr_controller_def_q_t def;
    int32_t rate_alpha_q30; /* filter coefficient, Q1.30 in (0, 2^30] */
    int32_t asym_ratio_q30; /* (l_T - l_H)/(l_T + l_H), Q1.30 */
    upr_qforce_t weight_n;  /* m g, Q21.10 (the options) */
    int32_t along_k_q16;    /* 2 h_ankle / (l_T + l_H), Q15.16 */
    upr_qforce_t foot_w_n;  /* 2 h_foot m g / (l_T + l_H), Q21.10 */
} upr_controller_q_t;

/** Defaults: the paper's robot and gains, as upr_default_controller_def_f32()
 *  rounded to the Q formats. Constant time. */
upr_controller_def_q_t upr_default_controller_def_q(void);

/** Validate def and initialise ctl; integer arithmetic only. Bounded time
 *  (a few int64 divisions), no allocation. */
upr_err_t upr_controller_init_q(upr_controller_q_t *ctl, const upr_controller_def_q_t *def);

/** One control tick. Constant time (six 32 x 32 -> 64 multiplies in the
 *  usual case, five for a symmetric foot), no allocation, reentrant on
 *  distinct ctl. */
upr_output_q_t upr_controller_step_q(upr_controller_q_t *ctl, const upr_input_q_t *in);

/** Clear integrator, rate filter and a latched FALL. Constant time. */
void upr_controller_reset_q(upr_controller_q_t *ctl);

/** n control periods passed without a sample (frames lost on the way): the
 *  next step differentiates theta over n + 1 periods instead of one, so that
 *  a gap does not kick the rate estimate, and with it the D term of (12).
 *  The integrator of (17) is not extrapolated over the gap. Accumulates
 *  until the next step (at most UPR_SKIP_MAX). Constant time. */
void upr_controller_skip_q(upr_controller_q_t *ctl, uint32_t n);

/** The integrand for this angle and these loads, Q21.10 (see upr_controller_error_f32). */
upr_qforce_t upr_controller_error_q(const upr_controller_q_t *ctl, upr_qang_t theta_rad, upr_qforce_t f_toe_n,
                                    upr_qforce_t f_heel_n);

/* Saturating helpers (part of the API: ports use them to scale sensor data).
 * Results saturate to [-INT32_MAX, INT32_MAX]. */
int32_t upr_sat_i32(int64_t x);
/** round(x * 2^-shift) with ties away from zero, saturating; shift 0..62. */
int32_t upr_rshift_round_sat(int64_t x, unsigned shift);

/* Inline even at -Os, where GCC would otherwise keep one out-of-line copy
 * with a variable shift (about 30 instructions a call on a Cortex-M4). */
#if defined(__GNUC__)
#define UPR_ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#define UPR_ALWAYS_INLINE static inline
#endif

/** upr_rshift_round_sat, inline: the same code (the library's function is this
 *  one), for a port's per-sample scaling, where a constant shift folds into a
 *  few instructions instead of a call. */
UPR_ALWAYS_INLINE int32_t upr_rshift_round_sat_inline(int64_t x, unsigned shift)
{
    /* Work on the magnitude in unsigned arithmetic: no signed overflow and
     * no right shift of a negative value. Ties round away from zero. */
    const bool neg = x < 0;
    uint64_t u = neg ? (uint64_t)0 - (uint64_t)x : (uint64_t)x;
    if (shift > 62u) {
        shift = 62u;
    }
    if (shift > 0u) {
        u = (u >> shift) + ((u >> (shift - 1u)) & 1u);
    }
    if (u > (uint64_t)INT32_MAX) {
        return neg ? -INT32_MAX : INT32_MAX;
    }
    return neg ? -(int32_t)u : (int32_t)u;
}
/** round(a * b * 2^-shift), saturating. */
int32_t upr_mul_shift_sat(int32_t a, int32_t b, unsigned shift);
/** Saturating a + b and a - b. */
int32_t upr_add_sat(int32_t a, int32_t b);
int32_t upr_sub_sat(int32_t a, int32_t b);

#ifdef __cplusplus
}
#endif
#endif
