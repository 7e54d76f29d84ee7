/*
 * Upright firmware: the control task.
 *
 * One task that links lib/ and talks over CAN (firmware/proto/upright.dbc)
 * and MAVLink (firmware/proto/upright.xml). This is its core, which speaks
 * neither: the links (upr_link_can.h, upr_link_mav.h) decode what comes in
 * and call the core, and the core answers through the table each link
 * registers (upr_link.h). A port owns the links it has (upr_node.h bundles
 * both), feeds them received frames and bytes, and calls upr_app_poll()
 * often (at least every 1 ms); the node answers through upr_hal.h only.
 *
 * State machine:  BOOT -> IDLE (zero torque) -> ACTIVE -> FAULT (latched, zero torque)
 *   IDLE   -> ACTIVE  on ARM, if a sample is fresh and posture and contact are
 *                     acceptable, and no parameter push is open
 *   ACTIVE -> IDLE    on DISARM
 *   ACTIVE -> FAULT   the watchdog (no valid, in-range sample for WDG_MS), a
 *                     stuck loadcell (STALE), a sample channel made invalid
 *                     by its E2E errors, a control-step gap beyond WDG_MS
 *                     (LOOP), or the library's FALL latch (TILT, CONTACT)
 *   FAULT  -> IDLE    on CLEAR_FAULT, only with a fresh sample, |theta| <= CLR_THETA and
 *                     both F_T and F_H >= CONTACT_MIN
 * A node that never hears a sample stays IDLE with zero torque. Causes are
 * the dialect's UPR_FAULT enum.
 *
 * Modes: lockstep, exactly one torque reply per valid sensor sample; or
 * free-running, one control step per period on the latest sample (its age
 * grows until the next one arrives, and the library flags it stale).
 *
 * Frame validation, in this order (openpilot's safety receive path): known
 * id, exact length, good CRC, counter exactly one ahead. Each rejection is
 * counted per cause and link. Then the sample's plausibility (upr_guard.h):
 * range, encoder glitch, stuck loadcell. Only a sample that passes all of
 * it feeds the controller and the watchdog.
 *
 * Parameters are pushed as a set (UPR_CMD_PARAM_BEGIN, PARAM_SETs,
 * UPR_CMD_PARAM_COMMIT): the set is checked whole, so a push that dies half
 * way leaves the old, checked set in force and the gain check as it was.
 *
 * Clock: the port's upr_hal_time_us(), or, in sim-clock mode (a test build
 * option of the host port, for lockstep runs against a simulator), the time
 * of the last UPR_SIM_TICK; each tick then gets one UPR_TORQUE reply with
 * the motor command, and samples get none of their own.
 *
 * Variant: the fixed-point controller by default; -DUPR_APP_F32 selects the
 * float one (upr_variant.h, the one place that knows). Parameters are floats
 * (PARAM_* speak float) and are converted to the variant's formats when
 * applied.
 *
 * Units (firmware/app), in layers that only call downward: upr_fmt.c
 * text without printf, upr_e2e.c and upr_guard.c the receive checks,
 * upr_num.c the torques to their wire formats by integer operations; then
 * the core: upr_state.c the state machine and the control task,
 * upr_command.c the commands and their refusal rules, upr_params.c the
 * parameter table and pushes, upr_variant.c the adapter to
 * the library's variant; then the links, upr_link_can.c, and
 * upr_link_mav.c with upr_mav_frame.c, its frame scanner; then upr_node.c,
 * both links on one core. upr_app_internal.h is what the core offers the
 * links. tests/py/test_fw_layers.py holds the layers, read from each
 * object's symbols and each unit's includes.
 */
#ifndef UPR_APP_H
#define UPR_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "upright/upright.h"
#include "upr_dialect.h" /* the dialect's enums, generated from firmware/proto/upright.xml */
#include "upr_e2e.h"
#include "upr_guard.h"
#include "upr_link.h"
#include "upr_variant.h"

#ifdef __cplusplus
extern "C" {
#endif

/* States and commands are the dialect's enums (firmware/proto/upright.xml);
 * the DBC's value tables carry the same numbers (tests/py/test_proto.py). */
typedef UPR_STATE upr_state_t;
typedef UPR_CMD upr_cmd_t;
typedef UPR_FAULT upr_fault_t;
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
    bool lockstep;                           /* true: one reply per sample; false: free-running */
    uint32_t period_us;                      /* control period in free-running mode (the lib's dt too) */
    bool sim_clock;                          /* time from UPR_SIM_TICK (tests against a simulator only) */
    void (*on_unknown_command)(uint8_t cmd); /* a port's test hook for commands the app does not know; NULL: ignored */
} upr_app_cfg_t;

typedef struct {
    bool valid;
    uint32_t idx; /* MAVLink: the sample's index; CAN: its SENSOR frame's E2E counter */
    int32_t enc;
    /* the loadcell channels as the link carries them, for the checks:
     * MAVLink the four cells; CAN the two sums (toe, heel), biased by -32768
     * into 0..65535, so that the rails are 0 and 65535 as a cell's are */
    uint16_t ch[4];
    uint8_t n_ch;
    int32_t sum_toe, sum_heel; /* cells 1 + 3 and 2 + 4, counts (0..131070) */
    uint16_t age_us;
    uint32_t rx_us;
    upr_link_t link;
} upr_sample_t; /* the counts as they came: SI units only where a check needs them (upr_sample_si_t) */

typedef struct {
    float theta_rad, f_toe_n, f_heel_n;
} upr_sample_si_t;

/* A step's output. tau_nm and flags are every variant's; the rest through
 * upr_variant_parts/_theta_dot/_tau_f_ns: the fixed-point variant keeps them
 * in the library's Q formats (the *_q fields) and makes floats of them only
 * when a frame carries them, not every tick (its hot path is integer). */
typedef struct {
    float tau_nm;
    uint32_t flags;
    float tau_theta_nm, tau_force_nm, tau_f_ns, theta_dot_radps; /* the float variant */
    int32_t tau_theta_q, tau_force_q, tau_f_sum, theta_dot_q; /* the fixed-point variant: Q16.16, Q16.16, raw, Q8.23 */
    int32_t tau_q;                                            /* the fixed-point variant: tau_nm in Q16.16 */
} upr_app_out_t;

/* The CAN controller's error state, as the port reads it (bxCAN ESR, SocketCAN error frames). */
typedef enum { UPR_CAN_ERROR_ACTIVE = 0, UPR_CAN_ERROR_PASSIVE = 1, UPR_CAN_BUS_OFF = 2 } upr_can_bus_t;

/* Health counters beyond the per-link rejects (UPR_HEALTH). */
typedef struct {
    uint32_t rej_range, rej_glitch, stale_events, overruns, max_gap_us, unhandled;
    uint32_t gaps;          /* accepted samples that followed lost ones (lockstep) */
    uint32_t rej_signature; /* MAVLink frames refused by signing: unsigned where a signature is due, or bad */
    uint32_t rej_age;       /* samples older than MAX_AGE periods by their age stamp */
    uint32_t can_error_passive, can_bus_off; /* entries into each state */
    uint32_t last_valid_us;                  /* time of the last valid sample */
} upr_health_t;

typedef struct {
    upr_app_cfg_t cfg;
    upr_state_t state;
    upr_fault_t fault;
    float param[UPR_P_COUNT];
    upr_variant_t var; /* the controller, of the variant upr_variant.h selects */
    int32_t enc_cpr;   /* ENC_CPR, LC_ZERO and 2 pi / ENC_CPR of the parameters in force */
    int32_t lc_zero;
    float rad_per_count;
    upr_sample_t sample; /* latest complete, valid sample */
    upr_guard_t guard;
    upr_stuck_t cells;     /* CAN: the stuck check of each cell, on the per-cell diagnostic frames */
    uint8_t e2e_max_delta; /* MAX_DELTA_CTR in force: the largest counter step an E2E check accepts */
    upr_e2e_rx_t *e2e_rx;  /* the E2E receive channels of the link that has them (upr_app_attach_e2e) */
    uint8_t e2e_rx_count;
    upr_health_t health;
    bool staging; /* a parameter push is open */
    float staged[UPR_P_COUNT];
    float motor_nm;         /* the motor command in force */
    uint32_t sim_us;        /* sim-clock mode: the time of the last UPR_SIM_TICK */
    bool stepped;           /* a control step has run: last_step_us is meaningful */
    upr_can_bus_t can_bus;  /* the CAN controller's state, from the port */
    const char *port_fault; /* the port's failed check, or NULL */
    uint32_t last_step_us;
    uint32_t rejects[UPR_LINK_COUNT][UPR_REJ_COUNT];
    uint32_t wdg_us;       /* WDG_MS in force, in us: the hot path reads no float parameter */
    uint32_t age_limit_us; /* (MAX_AGE + 1) periods: a sample this old by its stamp is refused */
    uint32_t rejects_at_status;
    uint32_t samples_ok;
    uint32_t replies;
    bool heard[UPR_LINK_COUNT];
    uint32_t boot_us, last_sample_us, last_status_us, last_hb_us, last_tick_us, last_telemetry_us;
    upr_app_out_t out;
    uint32_t sim_tick; /* sim-clock mode: the tick of the last UPR_SIM_TICK */
    bool sim_synced;   /* sim-clock mode: a tick has set the clock since boot */
    struct {
        const upr_link_ops_t *ops; /* NULL: no such link on this port */
        void *self;
    } link[UPR_LINK_COUNT];
} upr_app_t;

upr_app_cfg_t upr_app_default_cfg(void);

/** BOOT -> IDLE with the default parameters. */
void upr_app_init(upr_app_t *app, const upr_app_cfg_t *cfg);

/** A link registers what it does when the core has something to say (upr_link.h). */
void upr_app_attach(upr_app_t *app, upr_link_t link, const upr_link_ops_t *ops, void *self);

/** A link's E2E receive channels: the core keeps their MAX_DELTA_CTR, and
 *  every link may report their statuses in its health message. */
void upr_app_attach_e2e(upr_app_t *app, upr_e2e_rx_t *rx, uint8_t count);

/** Watchdog, periodic status and heartbeat, and the free-running control step. */
void upr_app_poll(upr_app_t *app);

/** A command from either link (also for ports' local buttons). */
void upr_app_command(upr_app_t *app, upr_cmd_t cmd, upr_link_t link);

/** The port reports its CAN controller's error state. Error-passive is
 *  counted and flagged (UPR_APP_FLAG_CAN_PASSIVE); bus-off is a FAULT
 *  (UPR_FAULT_BUS_OFF), whatever the state, and never resumes on its own:
 *  CLEAR_FAULT is refused until the controller is error-active again. */
void upr_app_can_bus_state(upr_app_t *app, upr_can_bus_t state);

/** The port's own check failed (why: a short reason, kept): FAULT with
 *  UPR_FAULT_PORT, zero torque, for good: CLEAR_FAULT is refused. */
void upr_app_port_fault(upr_app_t *app, const char *why);

/** Now, on the app's clock (the HAL's, or the simulator's in sim-clock mode). */
uint32_t upr_app_now_us(const upr_app_t *app);

/** A parameter push: begin (refused while ACTIVE), set by name as often as
 *  needed (range-checked, staged), then commit: the staged set is checked
 *  whole and put in force, or refused with the old set kept. abort drops it.
 *  why gets the reason of a refusal. */
bool upr_app_params_begin(upr_app_t *app, char why[51]);
bool upr_app_params_commit(upr_app_t *app, char why[51]);
void upr_app_params_abort(upr_app_t *app);

/** Set a parameter by name. Refused (false) for an unknown name, a value out
 *  of range, gains that fail the library's check of Theorem 1 (18)-(20), any
 *  definition the library refuses, or while ACTIVE; why gets a one-line
 *  reason (<= 50 characters, the STATUSTEXT size). The old value is kept.
 *  GAIN_CHECK = 0 turns the Theorem 1 check off, for demonstrating on a
 *  bench what unsafe gains do; every later gain change then warns. During a
 *  push the value is only range-checked and staged. */
bool upr_app_param_set(upr_app_t *app, const char *name, float value, char why[51]);

/** Parameter by index: name and value; false past the end. */
bool upr_app_param_get(const upr_app_t *app, unsigned index, const char **name, float *value);

int upr_app_param_index(const char *name);

const char *upr_state_name(upr_state_t s);

#ifdef __cplusplus
}
#endif
#endif
