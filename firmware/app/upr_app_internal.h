/*
 * Upright firmware: what the app's units share. Not for ports (they use
 * upr_app.h and upr_hal.h); the links reach the state machine only through
 * the functions below.
 */
#ifndef UPR_APP_INTERNAL_H
#define UPR_APP_INTERNAL_H

#include "upr_app.h"
#include "upr_can_meta.h" /* data IDs and scales, generated from the DBC */
#include "upr_fmt.h"
#include "upr_hal.h"
#include "upright.h" /* cantools-generated CAN codec */

#define STATUS_PERIOD_US    (UPR_CAN_STATUS_CYCLE_MS * 1000u)
#define HEARTBEAT_PERIOD_US (UPR_CAN_HEARTBEAT_CYCLE_MS * 1000u)
#define TELEMETRY_PERIOD_US 100000u
#define PROTO_VERSION       2u /* 2: one SENSOR frame of summed forces (bus load 26.7 %) */
/* TORQUE_PARTS rides with every 10th TORQUE: the DBC's cycle times */
#define PARTS_EVERY (UPR_CAN_TORQUE_PARTS_CYCLE_MS / UPR_CAN_TORQUE_CYCLE_MS)
#define UPR_WHY_LEN 51u /* a reason: MAVLink STATUSTEXT's 50 characters and a NUL */

enum { RX_SENSOR = 0, RX_COMMAND = 1, RX_PARAM_SET = 2, RX_CELLS_A = 3, RX_CELLS_B = 4, RX_SIM_TICK = 5 };
enum { TX_TORQUE = 0, TX_STATUS = 1, TX_PARAM_VALUE = 2, TX_TORQUE_PARTS = 3 };

static inline uint32_t upr_elapsed(uint32_t now, uint32_t then)
{
    return now - then; /* unsigned: correct across the 2^32 wrap */
}

/* ---- the state machine (upr_state.c) */
void upr_app_set_state(upr_app_t *app, upr_state_t s, upr_fault_t cause);
/** The motor command: every change goes through here, so that the command in force is known. */
void upr_app_motor(upr_app_t *app, float tau_nm);
/** A complete, decoded-from-the-wire sample from either link: checks, then the control step. */
void upr_app_on_sample(upr_app_t *app, const upr_sample_t *s);
/** A loadcell found stuck (was_stuck: the stuck masks before): STALE, counted once per event. */
void upr_app_stale(upr_app_t *app, uint8_t was_stuck);
/** The torque reply for the sample just stepped, on its link. */
void upr_app_send_torque(upr_app_t *app, upr_link_t link);
/* Sim-clock mode: the simulator's tick at time_us (either link's tick frame):
 * the clock is set (the first tick after boot is the boot) and the periodic
 * work runs; the link then answers with the motor command in force. */
void upr_app_sim_tick(upr_app_t *app, uint32_t time_us, uint32_t tick);
/** After a commit: every value in force, on the link the commit came from. */
void upr_app_send_all_params(upr_app_t *app, upr_link_t link, bool accepted);
uint16_t upr_app_telemetry_flags(const upr_app_t *app);
uint32_t upr_app_total_rejects(const upr_app_t *app);

/* ---- the parameter table (upr_params.c) */
/** Validate a full set; on success (re)initialise the controller and the checks from it. */
bool upr_params_apply(upr_app_t *app, const float *p, char why[UPR_WHY_LEN]);
const char *upr_param_name(unsigned i);
float upr_param_default(unsigned i);

/* ---- the links (upr_link_can.c, upr_link_mav.c) */
void upr_link_can_torque(upr_app_t *app);
void upr_link_can_status(upr_app_t *app);
void upr_link_can_heartbeat(upr_app_t *app, uint32_t now);
void upr_link_can_param_value(upr_app_t *app, uint8_t index, float value, bool accepted);
/** A STATUSTEXT, once the MAVLink side has been heard. */
void upr_link_mav_statustext(upr_app_t *app, uint8_t severity, const char *text);
void upr_link_mav_torque(upr_app_t *app);
/** UPR_TELEMETRY and UPR_HEALTH at their period, once heard. */
void upr_link_mav_telemetry(upr_app_t *app, uint32_t now);
/** UPR_HEALTH now (at every FAULT: the cause, before the node may go silent). */
void upr_link_mav_health(upr_app_t *app, uint32_t now);
void upr_link_mav_heartbeat(upr_app_t *app);
void upr_link_mav_param_value(upr_app_t *app, unsigned i, float value);

/* ---- the controller variant (upr_variant.c) */
typedef struct {
    int32_t enc_cpr, lc_zero; /* ENC_CPR and LC_ZERO in force */
    uint32_t period_us;
} upr_variant_scale_t;
upr_err_t upr_variant_init(upr_variant_t *v, const upr_controller_def_f32_t *d, uint32_t period_us, float enc_cpr,
                           float lc_npc);
void upr_variant_step(upr_variant_t *v, const upr_sample_t *s, const upr_variant_scale_t *sc, uint32_t age_ticks,
                      upr_app_out_t *o);
void upr_variant_reset(upr_variant_t *v);
void upr_variant_skip(upr_variant_t *v, uint32_t n);

#endif
