/*
 * Upright: PDF posture control (docs/theory.md), common definitions.
 *
 * Shared by the float (_f32) and fixed-point (_q) variants: error codes,
 * status flags and the sign conventions.
 *
 * Conventions (docs/theory.md):
 *   theta   ankle angle of the body from the foot's normal, + toward the toe, rad
 *   tau     ankle torque on the body, + toward the toe, N*m
 *   F_T,F_H vertical (foot-normal) ground reaction forces at toe and heel, N
 *
 * No libc beyond stdint/stdbool/stddef. Reentrant: all state is in caller
 * owned structs.
 */
#ifndef UPRIGHT_UPR_COMMON_H
#define UPRIGHT_UPR_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define UPR_VERSION_MAJOR 0
#define UPR_VERSION_MINOR 1
#define UPR_VERSION_PATCH 0

/** Result of a definition check. Each error names the one field that is
 *  wrong; upr_err_field() gives that name as a string. */
typedef enum {
    UPR_OK = 0,
    UPR_ERR_NULL,            /**< a pointer argument is NULL */
    UPR_ERR_KP,              /**< kp: not finite or < 0 */
    UPR_ERR_KD,              /**< kd: not finite or < 0 */
    UPR_ERR_KF,              /**< kf: not finite or < 0 */
    UPR_ERR_THETA_D,         /**< theta_d: not finite or |theta_d| >= theta_limit */
    UPR_ERR_DT,              /**< dt: not finite, <= 0, or > 0.1 s */
    UPR_ERR_RATE_CUTOFF,     /**< rate_cutoff_hz: not finite, <= 0 or >= Nyquist */
    UPR_ERR_TOE,             /**< toe_m: not finite or <= 0 */
    UPR_ERR_HEEL,            /**< heel_m: not finite or <= 0 */
    UPR_ERR_FOOT_COM,        /**< foot_com_m: not finite or outside (-heel, toe) */
    UPR_ERR_FOOT_MASS,       /**< foot_mass_kg: not finite or < 0 */
    UPR_ERR_GRAVITY,         /**< gravity_mps2: not finite or <= 0 */
    UPR_ERR_TORQUE_LIMIT,    /**< torque_limit_nm: not finite or <= 0 */
    UPR_ERR_THETA_LIMIT,     /**< theta_limit_rad: not finite, <= 0 or > pi/2 */
    UPR_ERR_FORCE_MAX,       /**< force_max_n: not finite or <= 0 */
    UPR_ERR_CONTACT_MIN,     /**< contact_min_n: not finite, < 0 or >= force_max_n */
    UPR_ERR_CONTACT_TICKS,   /**< contact_loss_ticks: 0 */
    UPR_ERR_MAX_AGE,         /**< max_age_ticks: 0 */
    UPR_ERR_RANGE,           /**< a fixed-point field whose derived constant does not fit its Q format */
    UPR_ERR_ANKLE_HEIGHT,    /**< ankle_height_m: not finite, < 0 or > 1 m */
    UPR_ERR_FOOT_COM_HEIGHT, /**< foot_com_height_m: not finite, < 0 or > 1 m */
    UPR_ERR_MOTOR_LAG,       /**< motor_lag_s (upr_loop_t): not finite, < 0 or > 1 s */
    UPR_ERR_DELAY,           /**< delay_ticks (upr_loop_t): above UPR_DISCRETE_MAX_DELAY */
    UPR_ERR_ROBOT,           /**< a robot constant or env: not finite or <= 0 */
    UPR_ERR_COUNT_           /**< number of codes; not an error */
} upr_err_t;

/** Status flags returned by every step (bitwise OR). */
enum {
    UPR_FLAG_SATURATED = 1u << 0,    /**< |tau| was clipped to torque_limit */
    UPR_FLAG_INT_FROZEN = 1u << 1,   /**< integrator held this tick (anti-windup) */
    UPR_FLAG_INT_CLAMPED = 1u << 2,  /**< integrator at its clamp |K_f tau_f| <= limit */
    UPR_FLAG_NONFINITE = 1u << 3,    /**< an input was NaN or infinite (f32 only) */
    UPR_FLAG_RANGE = 1u << 4,        /**< an input was outside its physical range */
    UPR_FLAG_STALE = 1u << 5,        /**< the sample was older than max_age_ticks */
    UPR_FLAG_FALL = 1u << 6,         /**< latched: fall or contact loss; zero torque until reset */
    UPR_FLAG_CONTACT_LOSS = 1u << 7, /**< cause of FALL: toe or heel force below contact_min */
    UPR_FLAG_TILT = 1u << 8,         /**< cause of FALL: |theta| beyond theta_limit */
    UPR_FLAG_NOT_INIT = 1u << 9      /**< step called on a controller that failed init */
};

/** Any of these flags means the returned torque is zero. */
/* Largest gap upr_controller_skip_*() accounts for, periods: beyond it the
 * sample is long stale, and the watchdog of any sane application has tripped. */
#define UPR_SKIP_MAX 1000u

#define UPR_FLAGS_ZERO_TORQUE (UPR_FLAG_NONFINITE | UPR_FLAG_RANGE | UPR_FLAG_STALE | UPR_FLAG_FALL | UPR_FLAG_NOT_INIT)

/** Name of the definition field an error code refers to ("kp", "dt", ...),
 *  "ok" for UPR_OK, "unknown" for out-of-range codes. Constant time. */
const char *upr_err_field(upr_err_t err);

/** Name of one UPR_FLAG_* bit ("SATURATED", "FALL", ...), NULL for anything
 *  else (0, several bits, an unused bit). The names are the enum's, without
 *  the UPR_FLAG_ prefix. */
const char *upr_flag_name(uint32_t flag);

#ifdef __cplusplus
}
#endif
#endif
