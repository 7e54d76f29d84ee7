/*
 * Upright firmware: what the core offers its links, and what the core's
 * units share. Not for ports (they use upr_app.h, the links' headers and
 * upr_hal.h). The links call down into these; the core calls no link, only
 * the tables the links registered (upr_link.h).
 */
#ifndef UPR_APP_INTERNAL_H
#define UPR_APP_INTERNAL_H

#include "upr_app.h"
#include "upr_can_meta.h" /* the DBC's cycle times, which the status and heartbeat periods follow */
#include "upr_fmt.h"
#include "upr_hal.h"

#define STATUS_PERIOD_US    (UPR_CAN_STATUS_CYCLE_MS * 1000u)
#define HEARTBEAT_PERIOD_US (UPR_CAN_HEARTBEAT_CYCLE_MS * 1000u)
#define UPR_WHY_LEN         51u /* a reason: a link's text, 50 characters, and a NUL */

static inline uint32_t upr_elapsed(uint32_t now, uint32_t then)
{
    return now - then; /* unsigned: correct across the 2^32 wrap */
}

/** n / d for the quotients of the tick (ages, gaps in periods), which are
 *  nearly always 0, 1 or 2: by subtraction up to 3, else the division (an
 *  ARMv6-M core has none: __udivsi3 costs about 40 instructions). */
static inline uint32_t upr_div_small(uint32_t n, uint32_t d)
{
    uint32_t q = 0u;
    while (n >= d && q < 3u) {
        n -= d;
        q++;
    }
    return n >= d ? q + n / d : q;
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
/** A text on every link that carries text (upr_link_ops_t.text). */
void upr_app_say(upr_app_t *app, upr_level_t level, const char *text);
uint16_t upr_app_telemetry_flags(const upr_app_t *app);

/* ---- the parameter table (upr_params.c) */
/** Validate a full set; on success (re)initialise the controller and the checks from it. */
bool upr_params_apply(upr_app_t *app, const float *p, char why[UPR_WHY_LEN]);
const char *upr_param_name(unsigned i);
float upr_param_default(unsigned i);

/* ---- the controller variant (upr_variant.c) */
typedef struct {
    int32_t enc_cpr, lc_zero; /* ENC_CPR and LC_ZERO in force */
    uint32_t period_us;
    float rad_per_count, lc_npc; /* the sample in SI units: the float variant's input, and the checks' */
} upr_variant_scale_t;
/** The scaling in force. */
upr_variant_scale_t upr_app_scale(const upr_app_t *app);
/** A sample's theta, F_T and F_H in SI units, by the scaling in force: the
 *  float variant's input, and the commands' checks. The fixed-point variant
 *  steps on the counts and never calls it on the hot path. */
static inline upr_sample_si_t upr_sample_decode(const upr_sample_t *s, const upr_variant_scale_t *sc)
{
    upr_sample_si_t si;
    si.theta_rad = (float)s->enc * sc->rad_per_count;
    si.f_toe_n = (float)(s->sum_toe - 2 * sc->lc_zero) * sc->lc_npc;
    si.f_heel_n = (float)(s->sum_heel - 2 * sc->lc_zero) * sc->lc_npc;
    return si;
}
upr_err_t upr_variant_init(upr_variant_t *v, const upr_controller_def_f32_t *d, uint32_t period_us, float enc_cpr,
                           float lc_npc);
void upr_variant_step(upr_variant_t *v, const upr_sample_t *s, const upr_variant_scale_t *sc, uint32_t age_ticks,
                      upr_app_out_t *o);
void upr_variant_reset(upr_variant_t *v);
/** tau_f of (17) in N s, from a step's output (the fixed variant keeps the raw integral). */
float upr_variant_tau_f_ns(const upr_app_out_t *o, uint32_t period_us);
/** The step's PD part and K_f tau_f, N m. */
void upr_variant_parts(const upr_app_out_t *o, float *tau_theta_nm, float *tau_force_nm);
/* The step's torque in units of 1/k N m, rounded half away from zero and
 * saturated to 16 bits: a CAN frame's counts. The fixed-point variant takes
 * it from the library's Q16.16 by 32-bit operations, the same counts as its
 * float through upr_num_round_scaled (test_fw_num.c holds it). */
int16_t upr_variant_tau_i16(const upr_app_out_t *o, uint32_t k);
/** The rate filter's theta-dot, rad/s. */
float upr_variant_theta_dot(const upr_app_out_t *o);
void upr_variant_skip(upr_variant_t *v, uint32_t n);

#endif
