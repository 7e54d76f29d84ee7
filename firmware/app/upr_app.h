/*
 * Upright firmware: the control task.
 *
 * One task that links lib/ and talks over CAN (firmware/proto/upright.dbc)
 * and MAVLink (firmware/proto/upright.xml). A port feeds it received frames
 * and bytes and calls upr_app_poll() often (at least every 1 ms); the app
 * answers through upr_hal.h only.
 *
 * State machine:  BOOT -> IDLE (zero torque) -> ACTIVE -> FAULT (latched, zero torque)
 *   IDLE   -> ACTIVE  on ARM, if a sample is fresh and posture and contact are acceptable
 *   ACTIVE -> IDLE    on DISARM
 *   ACTIVE -> FAULT   watchdog (no valid sample for WDG_MS), or the library's FALL latch
 *   FAULT  -> IDLE    on CLEAR_FAULT, only with a fresh sample, |theta| <= CLR_THETA and
 *                     both F_T and F_H >= CONTACT_MIN
 * A node that never hears a sample stays IDLE with zero torque.
 *
 * Modes: lockstep, exactly one torque reply per valid sensor sample; or
 * free-running, one control step per period on the latest sample (its age
 * grows until the next one arrives, and the library flags it stale).
 *
 * Frame validation, in this order (openpilot's safety receive path): known
 * id, exact length, good CRC, counter exactly one ahead. Each rejection is
 * counted per cause and link; only an accepted sample feeds the watchdog.
 *
 * Variant: the fixed-point controller by default; -DUPR_APP_F32 selects the
 * float one. Parameters are floats (PARAM_* speak float) and are converted
 * to the variant's formats when applied.
 */
#ifndef UPR_APP_H
#define UPR_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "upright/upright.h"
#include "upr_e2e.h"
#include "upright/mavlink.h"

#ifdef __cplusplus
extern "C" {
#endif

/* States and commands are the dialect's enums (firmware/proto/upright.xml);
 * the DBC's value tables carry the same numbers (tests/py/test_proto.py). */
typedef UPR_STATE upr_state_t;
typedef UPR_CMD upr_cmd_t;
typedef enum { UPR_FAULT_NONE = 0, UPR_FAULT_WATCHDOG = 1, UPR_FAULT_TILT = 2, UPR_FAULT_CONTACT = 3 } upr_fault_t;
typedef enum { UPR_LINK_CAN = 0, UPR_LINK_MAV = 1, UPR_LINK_COUNT = 2 } upr_link_t;
typedef enum { UPR_REJ_UNKNOWN = 0, UPR_REJ_LENGTH, UPR_REJ_CRC, UPR_REJ_SEQ, UPR_REJ_COUNT } upr_reject_t;

/* App flags beside the library's UPR_FLAG_* (bits 0..9) in telemetry: the
 * dialect's UPR_APP_FLAG enum (firmware/proto/upright.xml), UPR_APP_FLAG_*. */

/* Parameters (PARAM_* ids, at most 16 characters): firmware/app/upr_params.def. */
typedef enum {
#define UPR_PARAM(name, def, min, max, kind, unit, theorem1, text) UPR_P_##name,
#include "upr_params.def"
#undef UPR_PARAM
    UPR_P_COUNT
} upr_param_t;

typedef struct {
    bool lockstep;          /* true: one reply per sample; false: free-running */
    uint32_t period_us;     /* control period in free-running mode (the lib's dt too) */
    uint8_t mav_sysid;      /* MAVLink system and component id of this node */
    uint8_t mav_compid;
} upr_app_cfg_t;

typedef struct {
    bool valid;
    uint32_t idx;
    int32_t enc;
    uint16_t lc[4];
    uint16_t age_us;
    uint32_t rx_us;
    upr_link_t link;
    float theta_rad, f_toe_n, f_heel_n; /* decoded for checks and telemetry */
} upr_sample_t;

typedef struct {
    float tau_nm, tau_theta_nm, tau_force_nm, tau_f_ns, theta_dot_radps;
    uint32_t flags;
} upr_app_out_t;

typedef struct {
    upr_app_cfg_t cfg;
    upr_state_t state;
    upr_fault_t fault;
    float param[UPR_P_COUNT];
#ifdef UPR_APP_F32
    upr_controller_f32_t ctl;
#else
    upr_controller_q_t ctl;
    int64_t enc_k;          /* theta_q28 = enc * enc_k >> 20 */
    int32_t npc_q26;        /* cell force Q21.10 = (count - zero) * npc_q26 >> 16 */
#endif
    int32_t enc_cpr;        /* ENC_CPR, LC_ZERO and 2 pi / ENC_CPR of the parameters in force */
    int32_t lc_zero;
    float rad_per_count;
    upr_sample_t sample;    /* latest complete, valid sample */
    struct { bool have_a; uint8_t idx; int16_t enc; uint16_t lc1, lc2; } part; /* CAN: SENSOR_A waiting for B */
    upr_e2e_rx_t e2e_rx[4]; /* SENSOR_A, SENSOR_B, COMMAND, PARAM_SET */
    uint8_t tx_counter[3];  /* TORQUE, STATUS, PARAM_VALUE */
    uint32_t rejects[UPR_LINK_COUNT][UPR_REJ_COUNT];
    uint32_t rejects_at_status;
    uint32_t samples_ok;
    uint32_t replies;
    bool heard[UPR_LINK_COUNT];
    uint32_t boot_us, last_sample_us, last_status_us, last_hb_us, last_tick_us, last_telemetry_us;
    upr_app_out_t out;
    /* MAVLink */
    mavlink_message_t mav_rx, mav_msg, mav_tx; /* parser buffer, last frame, transmit buffer */
    mavlink_status_t mav_rx_status, mav_tx_status;
    bool mav_seq_synced;
    uint8_t mav_last_seq;
    uint16_t statustext_id;
} upr_app_t;

upr_app_cfg_t upr_app_default_cfg(void);

/** BOOT -> IDLE with the default parameters. */
void upr_app_init(upr_app_t *app, const upr_app_cfg_t *cfg);

/** A received classic CAN frame. */
void upr_app_can_rx(upr_app_t *app, uint32_t id, const uint8_t *data, uint8_t dlc);

/** Received serial bytes (any split). */
void upr_app_serial_rx(upr_app_t *app, const uint8_t *data, size_t len);

/** Watchdog, periodic status and heartbeat, and the free-running control step. */
void upr_app_poll(upr_app_t *app);

/** A command from either link (also for ports' local buttons). */
void upr_app_command(upr_app_t *app, upr_cmd_t cmd, upr_link_t link);

/** Set a parameter by name. Refused (false) for an unknown name, a value out
 *  of range, gains that fail the library's check of Theorem 1 (18)-(20), any
 *  definition the library refuses, or while ACTIVE; why gets a one-line
 *  reason (<= 50 characters, the STATUSTEXT size). The old value is kept.
 *  GAIN_CHECK = 0 turns the Theorem 1 check off, for demonstrating on a
 *  bench what unsafe gains do; every later gain change then warns. */
bool upr_app_param_set(upr_app_t *app, const char *name, float value, char why[51]);

/** Parameter by index: name and value; false past the end. */
bool upr_app_param_get(const upr_app_t *app, unsigned index, const char **name, float *value);

int upr_app_param_index(const char *name);

const char *upr_state_name(upr_state_t s);

#ifdef __cplusplus
}
#endif
#endif
