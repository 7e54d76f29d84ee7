/* Upright firmware: the state machine and the control task; see upr_app.h.
 * Over 400 lines as one unit on purpose: the tick's path (a sample in, the
 * step, the reply's flags, the clock) stays in one translation unit so that
 * its helpers inline; across units each would be a call, which the
 * Cortex-M0 tick's instruction budget (bench/results.json) has no room for. */
#include "upr_app_internal.h"

#include <string.h>

const char *upr_state_name(upr_state_t s)
{
    switch (s) {
    case UPR_STATE_BOOT: return "BOOT";
    case UPR_STATE_IDLE: return "IDLE";
    case UPR_STATE_ACTIVE: return "ACTIVE";
    case UPR_STATE_FAULT: return "FAULT";
    default: return "?";
    }
}

/* The app's clock, inline where the tick reads it (a call cost a fifth of the work). */
UPR_ALWAYS_INLINE uint32_t now_us(const upr_app_t *app)
{
    return app->cfg.sim_clock ? app->sim_us : upr_hal_time_us();
}

uint32_t upr_app_now_us(const upr_app_t *app)
{
    return now_us(app);
}

/* The motor command: every change goes through here, so that the command in
 * force is known (sim-clock replies report it). */
void upr_app_motor(upr_app_t *app, float tau_nm)
{
    app->motor_nm = tau_nm;
    upr_hal_motor_torque(tau_nm);
}

void upr_app_port_fault(upr_app_t *app, const char *why)
{
    app->port_fault = (why != NULL) ? why : "port fault";
    app->state = UPR_STATE_IDLE; /* so that set_state reports the change */
    upr_app_set_state(app, UPR_STATE_FAULT, UPR_FAULT_PORT);
    upr_app_say(app, UPR_LEVEL_CRITICAL, app->port_fault);
}

void upr_app_can_bus_state(upr_app_t *app, upr_can_bus_t state)
{
    if (state == app->can_bus) {
        return;
    }
    app->can_bus = state;
    if (state == UPR_CAN_ERROR_PASSIVE) {
        app->health.can_error_passive++;
        upr_app_say(app, UPR_LEVEL_WARNING, "CAN error-passive");
    } else if (state == UPR_CAN_BUS_OFF) {
        app->health.can_bus_off++;
        if (app->state != UPR_STATE_FAULT) {
            upr_app_set_state(app, UPR_STATE_FAULT,
                              UPR_FAULT_BUS_OFF); /* safe state from IDLE too: no ARM on a dead bus */
        }
    }
}

/* Every reject counted on every link; inline in the torque reply's flags
 * (every tick), where a call cost a sixth of it. */
UPR_ALWAYS_INLINE uint32_t total_rejects(const upr_app_t *app)
{
    uint32_t total = 0u;
    unsigned l, c;
    for (l = 0u; l < (unsigned)UPR_LINK_COUNT; l++) {
        for (c = 0u; c < (unsigned)UPR_REJ_COUNT; c++) {
            total += app->rejects[l][c];
        }
    }
    return total;
}

uint16_t upr_app_telemetry_flags(const upr_app_t *app)
{
    uint32_t f = app->out.flags & 0x03FFu;
    if (app->fault == UPR_FAULT_WATCHDOG) {
        f |= UPR_APP_FLAG_WATCHDOG;
    }
    if (total_rejects(app) != app->rejects_at_status) {
        f |= UPR_APP_FLAG_REJECTS;
    }
    if ((app->guard.stuck.mask | app->cells.mask) != 0u) {
        f |= UPR_APP_FLAG_STALE;
    }
    if (app->can_bus != UPR_CAN_ERROR_ACTIVE) {
        f |= UPR_APP_FLAG_CAN_PASSIVE;
    }
    if (UPR_VARIANT_F32) {
        f |= UPR_APP_FLAG_F32;
    }
    return (uint16_t)f;
}

void upr_app_sim_tick(upr_app_t *app, uint32_t time_us, uint32_t tick)
{
    app->sim_us = time_us;
    app->sim_tick = tick;
    if (!app->sim_synced) {
        /* the first tick after boot is the boot, on the simulator's clock: uptime
         * counts from it (a reset mid-run shows as uptime going back) */
        app->sim_synced = true;
        app->boot_us = app->last_status_us = app->last_hb_us = app->last_tick_us = app->last_telemetry_us = app->sim_us;
    }
    upr_app_poll(app);
}

void upr_app_attach(upr_app_t *app, upr_link_t link, const upr_link_ops_t *ops, void *self)
{
    if ((unsigned)link < (unsigned)UPR_LINK_COUNT) {
        app->link[link].ops = ops;
        app->link[link].self = self;
    }
}

void upr_app_attach_e2e(upr_app_t *app, upr_e2e_rx_t *rx, uint8_t count)
{
    uint8_t k;
    app->e2e_rx = rx;
    app->e2e_rx_count = count;
    for (k = 0u; k < count; k++) {
        rx[k].max_delta = app->e2e_max_delta;
    }
}

/* What the core has to say goes to the links' tables, in link order; an
 * entry a link leaves NULL is a thing that link does not say. */
static const upr_link_ops_t *ops_of(const upr_app_t *app, unsigned l)
{
    return app->link[l].ops;
}

void upr_app_say(upr_app_t *app, upr_level_t level, const char *text)
{
    unsigned l;
    for (l = 0u; l < (unsigned)UPR_LINK_COUNT; l++) {
        if (ops_of(app, l) != NULL && ops_of(app, l)->text != NULL) {
            ops_of(app, l)->text(app->link[l].self, level, text);
        }
    }
}

void upr_app_send_torque(upr_app_t *app, upr_link_t link)
{
    const upr_link_ops_t *ops = app->link[link].ops;
    if (ops != NULL && ops->torque != NULL) {
        ops->torque(app->link[link].self);
    }
    app->replies++;
}

static void send_status(upr_app_t *app, uint32_t now)
{
    unsigned l;
    for (l = 0u; l < (unsigned)UPR_LINK_COUNT; l++) {
        if (ops_of(app, l) != NULL && ops_of(app, l)->status != NULL) {
            ops_of(app, l)->status(app->link[l].self, now);
        }
    }
    app->rejects_at_status = total_rejects(app);
}

/* HEARTBEAT on every link from boot, heard or not (as MAVLink vehicles and
 * DroneCAN/CANopen nodes announce themselves): a ground station that is not
 * ours sees the node without speaking first. It commands nothing. */
static void send_heartbeat(upr_app_t *app, uint32_t now)
{
    unsigned l;
    for (l = 0u; l < (unsigned)UPR_LINK_COUNT; l++) {
        if (ops_of(app, l) != NULL && ops_of(app, l)->heartbeat != NULL) {
            ops_of(app, l)->heartbeat(app->link[l].self, now);
        }
    }
}

static void send_fault(upr_app_t *app, uint32_t now)
{
    unsigned l;
    for (l = 0u; l < (unsigned)UPR_LINK_COUNT; l++) {
        if (ops_of(app, l) != NULL && ops_of(app, l)->fault != NULL) {
            ops_of(app, l)->fault(app->link[l].self, now);
        }
    }
}

void upr_app_set_state(upr_app_t *app, upr_state_t s, upr_fault_t cause)
{
    if (app->state == s) {
        return;
    }
    const uint32_t now = upr_app_now_us(app);
    app->state = s;
    if (s != UPR_STATE_ACTIVE) {
        /* the reported command is the motor's: zero outside ACTIVE, not the last
         * step's (a DISARM left it, and a TAU_LIMIT lowered while IDLE then saw a
         * reported torque beyond it: found by both fuzz targets) */
        app->out.tau_nm = 0.0f;
    }
    if (s == UPR_STATE_FAULT) {
        app->fault = cause;
        upr_app_motor(app, 0.0f);
        upr_app_say(app, UPR_LEVEL_CRITICAL,
                    cause == UPR_FAULT_WATCHDOG  ? "FAULT: watchdog, no valid sample"
                    : cause == UPR_FAULT_TILT    ? "FAULT: fall, |theta| beyond THETA_LIMIT"
                    : cause == UPR_FAULT_CONTACT ? "FAULT: foot contact lost"
                    : cause == UPR_FAULT_STALE   ? "FAULT: stale, a loadcell value stuck"
                    : cause == UPR_FAULT_E2E     ? "FAULT: E2E, sample channel invalid"
                    : cause == UPR_FAULT_BUS_OFF ? "FAULT: CAN bus-off"
                    : cause == UPR_FAULT_PORT    ? "FAULT: the board's own check failed"
                                                 : "FAULT: control loop overrun");
        send_fault(app, now); /* the cause, before the node may go silent */
    } else if (s != UPR_STATE_ACTIVE) {
        upr_app_motor(app, 0.0f);
    }
    if (s != UPR_STATE_FAULT) {
        app->fault = UPR_FAULT_NONE;
    }
    app->last_status_us = now - STATUS_PERIOD_US; /* report the change at once */
}

static void control_step(upr_app_t *app, uint32_t now)
{
    upr_app_out_t *o = &app->out;
    const upr_sample_t *s = &app->sample;
    const uint32_t age_us = upr_elapsed(now, s->rx_us) + s->age_us;
    const uint32_t age_ticks = upr_div_small(app->cfg.lockstep ? (uint32_t)s->age_us : age_us, app->cfg.period_us);
    if (app->stepped) {
        /* the dt guard: the library integrates with a fixed period; count the
         * steps that came late, and fault on a gap the watchdog would */
        const uint32_t gap = upr_elapsed(now, app->last_step_us);
        if (gap > app->health.max_gap_us) {
            app->health.max_gap_us = gap;
        }
        if (gap > app->cfg.period_us + app->cfg.period_us / 2u) {
            app->health.overruns++;
        }
        if (app->state == UPR_STATE_ACTIVE && gap > app->wdg_us) {
            upr_app_set_state(app, UPR_STATE_FAULT, UPR_FAULT_LOOP);
        }
    }
    app->stepped = true;
    app->last_step_us = now;
    o->tau_nm = 0.0f; /* not memset: newlib's is a byte loop, 60 instructions here */
    o->tau_theta_nm = 0.0f;
    o->tau_force_nm = 0.0f;
    o->tau_f_ns = 0.0f;
    o->theta_dot_radps = 0.0f;
    o->flags = 0u;
    o->tau_q = 0;
    o->tau_theta_q = 0;
    o->tau_force_q = 0;
    o->tau_f_sum = 0;
    o->theta_dot_q = 0;
    if (app->state == UPR_STATE_ACTIVE) {
        {
            const upr_variant_scale_t sc = upr_app_scale(app);
            upr_variant_step(&app->var, s, &sc, age_ticks, o);
        }
        if (o->flags & UPR_FLAG_FALL) {
            upr_app_set_state(app, UPR_STATE_FAULT, (o->flags & UPR_FLAG_TILT) ? UPR_FAULT_TILT : UPR_FAULT_CONTACT);
            o->tau_nm = 0.0f;
            o->tau_q = 0;
        }
    }
    upr_app_motor(app, app->state == UPR_STATE_ACTIVE ? o->tau_nm : 0.0f);
    if (app->state != UPR_STATE_ACTIVE) {
        o->tau_nm = 0.0f;
        o->tau_q = 0;
    }
}

upr_variant_scale_t upr_app_scale(const upr_app_t *app)
{
    const upr_variant_scale_t sc = { app->enc_cpr, app->lc_zero, app->cfg.period_us, app->rad_per_count,
                                     app->param[UPR_P_LC_NPC] };
    return sc;
}

/* Samples lost before this one (by index: deterministic on any clock; CAN's
 * E2E counter counts mod 15): the controller differentiates over the gap, so that a
 * burst of lost frames does not kick its D term. */
static void note_gap(upr_app_t *app, const upr_sample_t *s)
{
    uint32_t gap;
    if (!app->sample.valid || !app->cfg.lockstep) {
        return;
    }
    gap = s->link == UPR_LINK_CAN ? (s->idx + 2u * UPR_E2E_COUNTER_MOD - app->sample.idx - 1u) % UPR_E2E_COUNTER_MOD
                                  : s->idx - app->sample.idx - 1u;
    if (gap == 0u || gap >= UPR_SKIP_MAX) {
        return; /* in order, or a repeat */
    }
    app->health.gaps++;
    upr_variant_skip(&app->var, gap);
}

void upr_app_on_sample(upr_app_t *app, const upr_sample_t *s)
{
    const uint32_t now = now_us(app);
    const uint32_t periods =
        app->sample.valid ? upr_div_small(upr_elapsed(now, app->last_sample_us), app->cfg.period_us) : 1u;
    const uint8_t was_stuck = app->guard.stuck.mask | app->cells.mask;
    app->heard[s->link] = true;
    /* stale by its own age stamp (the sensor's latency before the frame was
     * sent): rejected and counted, and it feeds nothing, the watchdog least.
     * The library's test, floor(age / period) > MAX_AGE, without a division. */
    if (s->age_us >= app->age_limit_us) {
        app->health.rej_age++;
        return;
    }
    switch (upr_guard_check(&app->guard, s->enc, s->ch, s->n_ch, periods)) {
    case UPR_GUARD_OK:
        if (s->link == UPR_LINK_CAN && app->cells.mask != 0u) {
            upr_app_stale(app, was_stuck); /* a cell its diagnostic frames found stuck */
            return;
        }
        break;
    case UPR_GUARD_RANGE: app->health.rej_range++; return;
    case UPR_GUARD_GLITCH: app->health.rej_glitch++; return;
    default: upr_app_stale(app, was_stuck); return;
    }
    note_gap(app, s);
    app->sample = *s;
    app->sample.valid = true;
    app->sample.rx_us = now;
    app->samples_ok++;
    app->last_sample_us = now;
    app->health.last_valid_us = now;
    if (app->cfg.lockstep) {
        control_step(app, now);
        if (!app->cfg.sim_clock) {
            upr_app_send_torque(app, s->link); /* in sim-clock mode the tick's reply carries it */
        }
    }
}

void upr_app_stale(upr_app_t *app, uint8_t was_stuck)
{
    /* a loadcell stuck: the sample is stale, and feeds nothing */
    if (was_stuck == 0u) {
        app->health.stale_events++;
    }
    if (app->state == UPR_STATE_ACTIVE) {
        upr_app_set_state(app, UPR_STATE_FAULT, UPR_FAULT_STALE);
    }
}

upr_app_cfg_t upr_app_default_cfg(void)
{
    upr_app_cfg_t c;
    c.lockstep = true;
    c.period_us = 1000u;
    c.sim_clock = false;
    c.on_unknown_command = NULL;
    return c;
}

void upr_app_init(upr_app_t *app, const upr_app_cfg_t *cfg)
{
    char why[UPR_WHY_LEN];
    unsigned i;
    memset(app, 0, sizeof *app);
    app->cfg = *cfg;
    if (app->cfg.period_us == 0u) {
        app->cfg.period_us = 1000u;
    }
    app->state = UPR_STATE_BOOT;
    for (i = 0u; i < (unsigned)UPR_P_COUNT; i++) {
        app->param[i] = upr_param_default(i);
    }
    app->boot_us = upr_app_now_us(app);
    app->last_status_us = app->last_tick_us = app->last_telemetry_us = app->boot_us;
    app->last_hb_us = app->boot_us - HEARTBEAT_PERIOD_US; /* the first HEARTBEAT at the first poll: "here I am" */
    if (upr_params_apply(app, app->param, why)) {
        app->state = UPR_STATE_IDLE;
    } else {
        app->state = UPR_STATE_FAULT; /* defaults refused: cannot happen unless the table is broken */
    }
    upr_app_motor(app, 0.0f);
}

void upr_app_poll(upr_app_t *app)
{
    const uint32_t now = upr_app_now_us(app);
    if (app->state == UPR_STATE_ACTIVE && upr_elapsed(now, app->last_sample_us) > app->wdg_us) {
        upr_app_set_state(app, UPR_STATE_FAULT, UPR_FAULT_WATCHDOG);
        memset(&app->out, 0, sizeof app->out);
    }
    if (!app->cfg.lockstep && upr_elapsed(now, app->last_tick_us) >= app->cfg.period_us) {
        app->last_tick_us += app->cfg.period_us;
        if (upr_elapsed(now, app->last_tick_us) >= app->cfg.period_us) {
            app->last_tick_us = now; /* fell behind: do not burst to catch up */
        }
        if (app->sample.valid) {
            control_step(app, now);
            upr_app_send_torque(app, app->sample.link);
        } else {
            upr_app_motor(app, 0.0f);
        }
    }
    if (upr_elapsed(now, app->last_status_us) >= STATUS_PERIOD_US) {
        app->last_status_us = now;
        send_status(app, now);
    }
    if (upr_elapsed(now, app->last_hb_us) >= HEARTBEAT_PERIOD_US) {
        app->last_hb_us = now;
        send_heartbeat(app, now);
    }
}
