/* Upright firmware: the control task. See upr_app.h. */
#include "upr_app.h"

#include <string.h>

#include "upr_hal.h"
#include "upright.h"      /* cantools-generated CAN codec */
#include "upr_can_meta.h" /* data IDs and scales, generated from the same DBC */

#define TWO_PI_D            6.283185307179586
#define STATUS_PERIOD_US    (UPR_CAN_STATUS_CYCLE_MS * 1000u)
#define HEARTBEAT_PERIOD_US (UPR_CAN_HEARTBEAT_CYCLE_MS * 1000u)
#define TELEMETRY_PERIOD_US 100000u
#define PROTO_VERSION       1u

enum { RX_SENSOR_A = 0, RX_SENSOR_B = 1, RX_COMMAND = 2, RX_PARAM_SET = 3 };
enum { TX_TORQUE = 0, TX_STATUS = 1, TX_PARAM_VALUE = 2 };

/* Every parameter's index is its entry in the DBC's PARAM_SET and PARAM_VALUE
 * INDEX value tables: checked at compile time, one assertion per parameter. */
#define UPR_PARAM(name, def, min, max, kind, unit, theorem1, text)                                                   \
    typedef char param_##name##_matches_dbc_set[(UPR_P_##name == UPRIGHT_PARAM_SET_INDEX_##name##_CHOICE) ? 1 : -1]; \
    typedef char param_##name##_matches_dbc_value[(UPR_P_##name == UPRIGHT_PARAM_VALUE_INDEX_##name##_CHOICE) ? 1 : -1];
#include "upr_params.def"
#undef UPR_PARAM

typedef struct {
    const char *name;
    float def, min, max;
    bool integer;
} param_info_t;

/* The table itself: firmware/app/upr_params.def (defaults, ranges, kinds). */
#define UPR_KIND_REAL false
#define UPR_KIND_INT  true
static const param_info_t PARAMS[UPR_P_COUNT] = {
#define UPR_PARAM(name, def, min, max, kind, unit, theorem1, text) { #name, def, min, max, UPR_KIND_##kind },
#include "upr_params.def"
#undef UPR_PARAM
};

/* ------------------------------------------------------------------ small helpers */

static uint32_t elapsed(uint32_t now, uint32_t then)
{
    return now - then; /* unsigned: correct across the 2^32 wrap */
}

static float absf(float x)
{
    return x < 0.0f ? -x : x;
}

static int16_t sat16(int32_t v)
{
    if (v > INT16_MAX) {
        return INT16_MAX;
    }
    if (v < INT16_MIN) {
        return INT16_MIN;
    }
    return (int16_t)v;
}

static int16_t torque_raw(float tau_nm)
{
    /* the DBC's TAU scale: UPR_CAN_TORQUE_TAU_PER_UNIT counts per N*m */
    const float r = tau_nm * (float)UPR_CAN_TORQUE_TAU_PER_UNIT;
    if (!(r == r)) {
        return 0;
    }
    if (r >= 32767.0f) {
        return INT16_MAX;
    }
    if (r <= -32768.0f) {
        return INT16_MIN;
    }
    return sat16((int32_t)(r < 0.0f ? r - 0.5f : r + 0.5f));
}

/* Append s to buf (capacity cap incl. NUL), returning the new length. */
static size_t put_str(char *buf, size_t len, size_t cap, const char *s)
{
    while (*s != '\0' && len + 1u < cap) {
        buf[len++] = *s++;
    }
    buf[len] = '\0';
    return len;
}

/* Append a float with 4 decimals (no printf: keeps newlib-nano's float
 * formatting out of the image). */
static size_t put_float(char *buf, size_t len, size_t cap, float v)
{
    char tmp[24];
    size_t n = 0u, i;
    uint32_t ip, fp;
    if (!(v == v)) {
        return put_str(buf, len, cap, "nan");
    }
    if (v < 0.0f) {
        len = put_str(buf, len, cap, "-");
        v = -v;
    }
    if (v > 4.0e9f) {
        return put_str(buf, len, cap, "big");
    }
    ip = (uint32_t)v;
    fp = (uint32_t)((v - (float)ip) * 10000.0f + 0.5f);
    if (fp >= 10000u) {
        ip++;
        fp -= 10000u;
    }
    do {
        tmp[n++] = (char)('0' + ip % 10u);
        ip /= 10u;
    } while (ip != 0u && n < sizeof tmp);
    for (i = 0u; i < n && len + 1u < cap; i++) {
        buf[len++] = tmp[n - 1u - i];
    }
    if (len + 1u < cap) {
        buf[len++] = '.';
    }
    for (i = 1000u; i > 0u && len + 1u < cap; i /= 10u) {
        buf[len++] = (char)('0' + (fp / i) % 10u);
    }
    buf[len] = '\0';
    return len;
}

/* strnlen, which C99 lacks. */
static size_t bounded_len(const char *s, size_t max)
{
    size_t n = 0u;
    while (n < max && s[n] != '\0') {
        n++;
    }
    return n;
}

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

static void statustext(upr_app_t *app, uint8_t severity, const char *text);
static void set_state(upr_app_t *app, upr_state_t s, upr_fault_t cause);
static void send_all_params(upr_app_t *app, upr_link_t link, bool accepted);

void upr_app_port_fault(upr_app_t *app, const char *why)
{
    app->port_fault = (why != NULL) ? why : "port fault";
    app->state = UPR_STATE_IDLE; /* so that set_state reports the change */
    set_state(app, UPR_STATE_FAULT, UPR_FAULT_PORT);
    statustext(app, MAV_SEVERITY_CRITICAL, app->port_fault);
}

void upr_app_can_bus_state(upr_app_t *app, upr_can_bus_t state)
{
    if (state == app->can_bus) {
        return;
    }
    app->can_bus = state;
    if (state == UPR_CAN_ERROR_PASSIVE) {
        app->health.can_error_passive++;
        statustext(app, MAV_SEVERITY_WARNING, "CAN error-passive");
    } else if (state == UPR_CAN_BUS_OFF) {
        app->health.can_bus_off++;
        if (app->state != UPR_STATE_FAULT) {
            set_state(app, UPR_STATE_FAULT, UPR_FAULT_BUS_OFF); /* safe state from IDLE too: no ARM on a dead bus */
        }
    }
}

uint32_t upr_app_now_us(const upr_app_t *app)
{
    return app->cfg.sim_clock ? app->sim_us : upr_hal_time_us();
}

/* The motor command: every change goes through here, so that the command in
 * force is known (sim-clock replies report it). */
static void motor(upr_app_t *app, float tau_nm)
{
    app->motor_nm = tau_nm;
    upr_hal_motor_torque(tau_nm);
}

/* ------------------------------------------------------------------ parameters */

int upr_app_param_index(const char *name)
{
    int i;
    for (i = 0; i < (int)UPR_P_COUNT; i++) {
        if (strncmp(name, PARAMS[i].name, 16) == 0) {
            return i;
        }
    }
    return -1;
}

bool upr_app_param_get(const upr_app_t *app, unsigned index, const char **name, float *value)
{
    if (index >= (unsigned)UPR_P_COUNT) {
        return false;
    }
    *name = PARAMS[index].name;
    *value = app->param[index];
    return true;
}

static upr_controller_def_f32_t def_from(const float *p, uint32_t period_us)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    d.kp = p[UPR_P_KP];
    d.kd = p[UPR_P_KD];
    d.kf = p[UPR_P_KF];
    d.theta_d_rad = p[UPR_P_THETA_D];
    d.dt_s = (float)period_us * 1e-6f;
    d.rate_cutoff_hz = p[UPR_P_RATE_FC];
    d.toe_m = p[UPR_P_TOE_M];
    d.heel_m = p[UPR_P_HEEL_M];
    d.foot_com_m = p[UPR_P_FOOT_COM_M];
    d.foot_mass_kg = p[UPR_P_FOOT_MASS];
    d.compensate_asymmetry = p[UPR_P_COMP_ASYM] > 0.5f;
    d.torque_limit_nm = p[UPR_P_TAU_LIMIT];
    d.theta_limit_rad = p[UPR_P_THETA_LIMIT];
    d.contact_min_n = p[UPR_P_CONTACT_MIN];
    d.contact_loss_ticks = (uint32_t)p[UPR_P_CONTACT_TICKS];
    d.max_age_ticks = (uint32_t)p[UPR_P_MAX_AGE];
    d.ankle_height_m = p[UPR_P_ANKLE_H];
    d.foot_com_height_m = p[UPR_P_FOOT_COM_H];
    d.compensate_slope = p[UPR_P_COMP_SLOPE] > 0.5f;
    return d;
}

#ifndef UPR_APP_F32
static int32_t q_of(float x, int frac)
{
    const float v = x * (float)(1L << frac);
    if (v >= 2147483520.0f) {
        return INT32_MAX;
    }
    if (v <= -2147483520.0f) {
        return -INT32_MAX;
    }
    return (int32_t)(v < 0.0f ? v - 0.5f : v + 0.5f);
}

static upr_controller_def_q_t def_q_from(const upr_controller_def_f32_t *d, uint32_t period_us)
{
    upr_controller_def_q_t q;
    q.kp = q_of(d->kp, UPR_Q16_FRAC);
    q.kd = q_of(d->kd, UPR_Q16_FRAC);
    q.kf = q_of(d->kf, UPR_QKF_FRAC);
    q.theta_d_rad = q_of(d->theta_d_rad, UPR_QANG_FRAC);
    q.dt_us = period_us;
    q.rate_cutoff_hz = q_of(d->rate_cutoff_hz, UPR_Q16_FRAC);
    q.toe_m = q_of(d->toe_m, UPR_Q16_FRAC);
    q.heel_m = q_of(d->heel_m, UPR_Q16_FRAC);
    q.foot_com_m = q_of(d->foot_com_m, UPR_Q16_FRAC);
    q.foot_mass_kg = q_of(d->foot_mass_kg, UPR_Q16_FRAC);
    q.gravity_mps2 = q_of(d->gravity_mps2, UPR_Q16_FRAC);
    q.compensate_asymmetry = d->compensate_asymmetry;
    q.torque_limit_nm = q_of(d->torque_limit_nm, UPR_QTORQUE_FRAC);
    q.theta_limit_rad = q_of(d->theta_limit_rad, UPR_QANG_FRAC);
    q.force_max_n = q_of(d->force_max_n, UPR_QFORCE_FRAC);
    q.contact_min_n = q_of(d->contact_min_n, UPR_QFORCE_FRAC);
    q.contact_loss_ticks = d->contact_loss_ticks;
    q.max_age_ticks = d->max_age_ticks;
    q.ankle_height_m = q_of(d->ankle_height_m, UPR_Q16_FRAC);
    q.foot_com_height_m = q_of(d->foot_com_height_m, UPR_Q16_FRAC);
    q.compensate_slope = d->compensate_slope;
    return q;
}
#endif

/* Validate a full parameter set; on success (re)initialise the controller
 * from it. why names the failing field or condition. */
static bool apply_params(upr_app_t *app, const float *p, char why[51])
{
    const upr_controller_def_f32_t d = def_from(p, app->cfg.period_us);
    upr_robot_t robot = upr_default_robot();
    upr_gain_margin_t m;
    upr_err_t err;
    robot.body_mass_kg = p[UPR_P_BODY_MASS];
    robot.body_com_m = p[UPR_P_BODY_COM];
    robot.body_inertia_kgm2 = p[UPR_P_BODY_INERTIA];
    robot.toe_m = p[UPR_P_TOE_M];
    robot.heel_m = p[UPR_P_HEEL_M];
    (void)upr_gain_check(&robot, d.kp, d.kd, d.kf, p[UPR_P_ENV_MAX], &m);
    if (!m.ok && p[UPR_P_GAIN_CHECK] > 0.5f) {
        size_t n = 0u;
        const char *cond = !(m.m18 > 0.0f)                               ? "(18) Kp>MLg"
                           : !(m.m19_upper > 0.0f && m.m19_lower > 0.0f) ? "(19) l/I Kd>Kf>0"
                           : !(m.m20 > 0.0f)                             ? "(20)"
                                                                         : "(29) Hurwitz";
        const float margin = !(m.m18 > 0.0f)         ? m.m18
                             : !(m.m19_upper > 0.0f) ? m.m19_upper
                             : !(m.m19_lower > 0.0f) ? m.m19_lower
                             : !(m.m20 > 0.0f)       ? m.m20
                                                     : m.hurwitz;
        n = put_str(why, n, 51u, "unsafe gains: ");
        n = put_str(why, n, 51u, cond);
        n = put_str(why, n, 51u, " margin ");
        (void)put_float(why, n, 51u, margin);
        return false;
    }
#ifdef UPR_APP_F32
    {
        upr_controller_f32_t tmp;
        err = upr_controller_init_f32(&tmp, &d);
        if (err == UPR_OK) {
            app->ctl = tmp;
        }
    }
#else
    {
        upr_controller_q_t tmp;
        const upr_controller_def_q_t dq = def_q_from(&d, app->cfg.period_us);
        err = upr_controller_init_q(&tmp, &dq);
        if (err == UPR_OK) {
            app->ctl = tmp;
            app->enc_k = (int64_t)(TWO_PI_D * 281474976710656.0 / (double)p[UPR_P_ENC_CPR] + 0.5); /* 2 pi 2^48 / cpr */
            app->npc_q26 = q_of(p[UPR_P_LC_NPC], 26);
        }
    }
#endif
    if (err != UPR_OK) {
        size_t n = put_str(why, 0u, 51u, "refused by the library: ");
        (void)put_str(why, n, 51u, upr_err_field(err));
        return false;
    }
    /* sensor scaling, once here rather than per sample (the double division
     * would be a soft-float call on an M4) */
    app->enc_cpr = (int32_t)p[UPR_P_ENC_CPR];
    app->lc_zero = (int32_t)p[UPR_P_LC_ZERO];
    app->rad_per_count = (float)(TWO_PI_D / (double)p[UPR_P_ENC_CPR]);
    {
        /* the encoder's largest step per period, and +-pi/2 as its range */
        const float step = p[UPR_P_ENC_RATE_MAX] * ((float)app->cfg.period_us * 1e-6f) / app->rad_per_count + 1.0f;
        unsigned k;
        upr_guard_init(&app->guard, (uint32_t)p[UPR_P_STUCK_N], app->enc_cpr / 4,
                       step >= 2.0e9f ? INT32_MAX : (int32_t)step);
        for (k = 0u; k < 4u; k++) {
            app->e2e_rx[k].max_delta = (uint8_t)p[UPR_P_MAX_DELTA_CTR];
        }
    }
    return true;
}

bool upr_app_param_set(upr_app_t *app, const char *name, float value, char why[51])
{
    float cand[UPR_P_COUNT];
    const int i = upr_app_param_index(name);
    why[0] = '\0';
    if (i < 0) {
        (void)put_str(why, 0u, 51u, "unknown parameter");
        return false;
    }
    if (app->state == UPR_STATE_ACTIVE) {
        (void)put_str(why, 0u, 51u, "disarm before changing parameters");
        return false;
    }
    if (!(value >= PARAMS[i].min && value <= PARAMS[i].max)) {
        size_t n = put_str(why, 0u, 51u, "out of range [");
        n = put_float(why, n, 51u, PARAMS[i].min);
        n = put_str(why, n, 51u, ", ");
        n = put_float(why, n, 51u, PARAMS[i].max);
        (void)put_str(why, n, 51u, "]");
        return false;
    }
    if (PARAMS[i].integer) {
        value = (float)(int32_t)(value + 0.5f);
    }
    if (app->staging) {
        app->staged[i] = value; /* checked whole at the commit */
        return true;
    }
    memcpy(cand, app->param, sizeof cand);
    cand[i] = value;
    if (!apply_params(app, cand, why)) {
        return false;
    }
    memcpy(app->param, cand, sizeof cand);
    if (cand[UPR_P_GAIN_CHECK] < 0.5f) {
        (void)put_str(why, 0u, 51u, "GAIN_CHECK=0: Theorem 1 not enforced");
        statustext(app, MAV_SEVERITY_WARNING, why);
    }
    return true;
}

bool upr_app_params_begin(upr_app_t *app, char why[51])
{
    why[0] = '\0';
    if (app->state == UPR_STATE_ACTIVE) {
        (void)put_str(why, 0u, 51u, "disarm before changing parameters");
        return false;
    }
    memcpy(app->staged, app->param, sizeof app->staged);
    app->staging = true;
    return true;
}

bool upr_app_params_commit(upr_app_t *app, char why[51])
{
    why[0] = '\0';
    if (!app->staging) {
        (void)put_str(why, 0u, 51u, "no parameter push open");
        return false;
    }
    app->staging = false;
    if (!apply_params(app, app->staged, why)) {
        return false; /* the old set stays in force */
    }
    memcpy(app->param, app->staged, sizeof app->param);
    if (app->param[UPR_P_GAIN_CHECK] < 0.5f) {
        (void)put_str(why, 0u, 51u, "GAIN_CHECK=0: Theorem 1 not enforced");
        statustext(app, MAV_SEVERITY_WARNING, why);
    }
    return true;
}

void upr_app_params_abort(upr_app_t *app)
{
    app->staging = false;
}

/* ------------------------------------------------------------------ output */

static uint32_t total_rejects(const upr_app_t *app)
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

static uint16_t telemetry_flags(const upr_app_t *app)
{
    uint32_t f = app->out.flags & 0x03FFu;
    if (app->fault == UPR_FAULT_WATCHDOG) {
        f |= UPR_APP_FLAG_WATCHDOG;
    }
    if (total_rejects(app) != app->rejects_at_status) {
        f |= UPR_APP_FLAG_REJECTS;
    }
    if (app->guard.stuck_mask != 0u) {
        f |= UPR_APP_FLAG_STALE;
    }
    if (app->can_bus != UPR_CAN_ERROR_ACTIVE) {
        f |= UPR_APP_FLAG_CAN_PASSIVE;
    }
#ifdef UPR_APP_F32
    f |= UPR_APP_FLAG_F32;
#endif
    return (uint16_t)f;
}

static void mav_send(upr_app_t *app)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, &app->mav_tx);
    upr_hal_serial_write(buf, n);
}

static void statustext(upr_app_t *app, uint8_t severity, const char *text)
{
    char t[50];
    if (!app->heard[UPR_LINK_MAV]) {
        return;
    }
    /* MAVLink's text is NUL-padded, and unterminated when all 50 are used */
    memset(t, 0, sizeof t);
    memcpy(t, text, bounded_len(text, sizeof t));
    app->statustext_id++;
    (void)mavlink_msg_statustext_pack_status(app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status, &app->mav_tx,
                                             severity, t, 0u, 0u);
    mav_send(app);
}

static void send_torque(upr_app_t *app, upr_link_t link)
{
    const upr_app_out_t *o = &app->out;
    if (link == UPR_LINK_CAN) {
        struct upright_torque_t m;
        uint8_t f[8];
        (void)upright_torque_init(&m);
        m.sample_idx = (uint8_t)(app->sample.idx & 0x0Fu);
        m.tau = torque_raw(o->tau_nm);
        m.tau_theta = torque_raw(o->tau_theta_nm);
        m.tau_force = torque_raw(o->tau_force_nm);
        (void)upright_torque_pack(f, &m, sizeof f);
        upr_e2e_protect(UPR_CAN_TORQUE_DATA_ID, app->tx_counter[TX_TORQUE], f);
        app->tx_counter[TX_TORQUE] = (uint8_t)((app->tx_counter[TX_TORQUE] + 1u) % UPR_E2E_COUNTER_MOD);
        upr_hal_can_send(UPR_CAN_TORQUE_ID, f, 8u);
    } else {
        (void)mavlink_msg_upr_torque_pack_status(app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status,
                                                 &app->mav_tx, app->sample.idx, app->motor_nm, o->tau_theta_nm,
                                                 o->tau_force_nm, telemetry_flags(app), (uint8_t)app->state,
                                                 app->cfg.sim_clock ? app->sim_tick : 0u);
        mav_send(app);
    }
    app->replies++;
}

static void send_health(upr_app_t *app, uint32_t now)
{
    uint32_t st[UPR_E2E_STATUS_COUNT];
    unsigned k, c;
    uint8_t invalid = 0u;
    const upr_health_t *h = &app->health;
    if (!app->heard[UPR_LINK_MAV]) {
        return;
    }
    for (c = 0u; c < (unsigned)UPR_E2E_STATUS_COUNT; c++) {
        st[c] = 0u;
        for (k = 0u; k < 4u; k++) {
            st[c] += app->e2e_rx[k].count[c];
        }
    }
    for (k = 0u; k < 4u; k++) {
        invalid = (uint8_t)(invalid | (app->e2e_rx[k].invalid ? (1u << k) : 0u));
    }
    (void)mavlink_msg_upr_health_pack_status(
        app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status, &app->mav_tx, elapsed(now, app->boot_us) / 1000u,
        st[UPR_E2E_OK], st[UPR_E2E_OK_SOME_LOST], st[UPR_E2E_REPEATED], st[UPR_E2E_WRONG_SEQUENCE], st[UPR_E2E_ERROR],
        h->rej_range, h->rej_glitch, h->stale_events, h->overruns, h->max_gap_us,
        elapsed(h->last_valid_us, app->boot_us) / 1000u, h->unhandled, h->gaps, h->can_error_passive, h->can_bus_off,
        h->rej_signature, app->mav_lost, (uint8_t)app->fault, (uint8_t)app->state, (uint8_t)app->can_bus, invalid);
    mav_send(app);
}

static void send_status(upr_app_t *app, uint32_t now)
{
    if (app->heard[UPR_LINK_CAN]) {
        struct upright_status_t m;
        uint8_t f[8];
        (void)upright_status_init(&m);
        m.state = (uint8_t)app->state;
        m.flags = telemetry_flags(app);
        m.rej_id = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_UNKNOWN] & 0xFFu);
        m.rej_len = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_LENGTH] & 0xFFu);
        m.rej_crc = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_CRC] & 0xFFu);
        m.rej_seq = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_SEQ] & 0xFFu);
        (void)upright_status_pack(f, &m, sizeof f);
        upr_e2e_protect(UPR_CAN_STATUS_DATA_ID, app->tx_counter[TX_STATUS], f);
        app->tx_counter[TX_STATUS] = (uint8_t)((app->tx_counter[TX_STATUS] + 1u) % UPR_E2E_COUNTER_MOD);
        upr_hal_can_send(UPR_CAN_STATUS_ID, f, 8u);
    }
    if (app->heard[UPR_LINK_MAV] && elapsed(now, app->last_telemetry_us) >= TELEMETRY_PERIOD_US) {
        const uint32_t *r = app->rejects[UPR_LINK_MAV];
        app->last_telemetry_us = now;
        (void)mavlink_msg_upr_telemetry_pack_status(app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status,
                                                    &app->mav_tx, elapsed(now, app->boot_us) / 1000u, app->out.tau_f_ns,
                                                    app->out.theta_dot_radps, app->samples_ok, r[UPR_REJ_UNKNOWN],
                                                    r[UPR_REJ_LENGTH], r[UPR_REJ_CRC], r[UPR_REJ_SEQ],
                                                    telemetry_flags(app), (uint8_t)app->state, (uint8_t)app->fault);
        mav_send(app);
        send_health(app, now);
    }
    app->rejects_at_status = total_rejects(app);
}

/* HEARTBEAT on every link from boot, heard or not (as MAVLink vehicles and
 * DroneCAN/CANopen nodes announce themselves): a ground station that is not
 * ours sees the node without speaking first. It commands nothing. */
static void send_heartbeat(upr_app_t *app, uint32_t now)
{
    {
        struct upright_heartbeat_t m;
        uint8_t f[8];
        (void)upright_heartbeat_init(&m);
        m.uptime_ms = elapsed(now, app->boot_us) / 1000u;
        m.state = (uint8_t)app->state;
        m.fault_cause = (uint8_t)app->fault;
        m.proto_version = PROTO_VERSION;
#ifdef UPR_APP_F32
        m.variant = 1u;
#endif
        (void)upright_heartbeat_pack(f, &m, sizeof f);
        upr_hal_can_send(UPR_CAN_HEARTBEAT_ID, f, 8u);
    }
    {
        const uint8_t st = app->state == UPR_STATE_ACTIVE  ? MAV_STATE_ACTIVE
                           : app->state == UPR_STATE_FAULT ? MAV_STATE_CRITICAL
                                                           : MAV_STATE_STANDBY;
        (void)mavlink_msg_heartbeat_pack_status(app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status,
                                                &app->mav_tx, MAV_TYPE_GENERIC, MAV_AUTOPILOT_INVALID,
                                                app->state == UPR_STATE_ACTIVE ? MAV_MODE_FLAG_SAFETY_ARMED : 0u,
                                                (uint32_t)app->state, st);
        mav_send(app);
    }
}

/* ------------------------------------------------------------------ control */

static void set_state(upr_app_t *app, upr_state_t s, upr_fault_t cause)
{
    if (app->state == s) {
        return;
    }
    const uint32_t now = upr_app_now_us(app);
    app->state = s;
    if (s == UPR_STATE_FAULT) {
        app->fault = cause;
        motor(app, 0.0f);
        statustext(app, MAV_SEVERITY_CRITICAL,
                   cause == UPR_FAULT_WATCHDOG  ? "FAULT: watchdog, no valid sample"
                   : cause == UPR_FAULT_TILT    ? "FAULT: fall, |theta| beyond THETA_LIMIT"
                   : cause == UPR_FAULT_CONTACT ? "FAULT: foot contact lost"
                   : cause == UPR_FAULT_STALE   ? "FAULT: stale, a loadcell value stuck"
                   : cause == UPR_FAULT_E2E     ? "FAULT: E2E, sample channel invalid"
                   : cause == UPR_FAULT_BUS_OFF ? "FAULT: CAN bus-off"
                   : cause == UPR_FAULT_PORT    ? "FAULT: the board's own check failed"
                                                : "FAULT: control loop overrun");
        send_health(app, now); /* the cause, before the node may go silent */
    } else if (s != UPR_STATE_ACTIVE) {
        motor(app, 0.0f);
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
    const uint32_t age_us = elapsed(now, s->rx_us) + s->age_us;
    const uint32_t age_ticks =
        app->cfg.lockstep ? (uint32_t)s->age_us / app->cfg.period_us : age_us / app->cfg.period_us;
    if (app->stepped) {
        /* the dt guard: the library integrates with a fixed period; count the
         * steps that came late, and fault on a gap the watchdog would */
        const uint32_t gap = elapsed(now, app->last_step_us);
        if (gap > app->health.max_gap_us) {
            app->health.max_gap_us = gap;
        }
        if (gap > app->cfg.period_us + app->cfg.period_us / 2u) {
            app->health.overruns++;
        }
        if (app->state == UPR_STATE_ACTIVE && gap > (uint32_t)app->param[UPR_P_WDG_MS] * 1000u) {
            set_state(app, UPR_STATE_FAULT, UPR_FAULT_LOOP);
        }
    }
    app->stepped = true;
    app->last_step_us = now;
    memset(o, 0, sizeof *o);
    if (app->state == UPR_STATE_ACTIVE) {
#ifdef UPR_APP_F32
        upr_input_f32_t in;
        upr_output_f32_t r;
        in.theta_rad = s->theta_rad;
        in.f_toe_n = s->f_toe_n;
        in.f_heel_n = s->f_heel_n;
        in.age_ticks = age_ticks;
        r = upr_controller_step_f32(&app->ctl, &in);
        o->tau_nm = r.tau_nm;
        o->tau_theta_nm = r.tau_theta_nm;
        o->tau_force_nm = r.tau_force_nm;
        o->tau_f_ns = r.tau_f_ns;
        o->theta_dot_radps = r.theta_dot_radps;
        o->flags = r.flags;
#else
        upr_input_q_t in;
        upr_output_q_t r;
        int32_t cell[4];
        unsigned i;
        const int32_t cpr = app->enc_cpr;
        const int32_t zero = app->lc_zero;
        /* |enc| <= cpr keeps enc * enc_k below 2 pi 2^48 < 2^51 */
        in.theta_rad =
            (s->enc > cpr || s->enc < -cpr) ? INT32_MAX : upr_rshift_round_sat((int64_t)s->enc * app->enc_k, 20u);
        for (i = 0u; i < 4u; i++) {
            cell[i] = upr_rshift_round_sat((int64_t)((int32_t)s->lc[i] - zero) * app->npc_q26, 16u);
        }
        in.f_toe_n = upr_add_sat(cell[0], cell[2]);
        in.f_heel_n = upr_add_sat(cell[1], cell[3]);
        in.age_ticks = age_ticks;
        r = upr_controller_step_q(&app->ctl, &in);
        o->tau_nm = (float)r.tau_nm / 65536.0f;
        o->tau_theta_nm = (float)r.tau_theta_nm / 65536.0f;
        o->tau_force_nm = (float)r.tau_force_nm / 65536.0f;
        o->tau_f_ns = (float)r.tau_f_sum * ((float)app->cfg.period_us * 1e-6f / 1024.0f);
        o->theta_dot_radps = (float)r.theta_dot_radps / 8388608.0f;
        o->flags = r.flags;
#endif
        if (o->flags & UPR_FLAG_FALL) {
            set_state(app, UPR_STATE_FAULT, (o->flags & UPR_FLAG_TILT) ? UPR_FAULT_TILT : UPR_FAULT_CONTACT);
            o->tau_nm = 0.0f;
        }
    }
    motor(app, app->state == UPR_STATE_ACTIVE ? o->tau_nm : 0.0f);
    if (app->state != UPR_STATE_ACTIVE) {
        o->tau_nm = 0.0f;
    }
}

static void decode_sample(upr_app_t *app, upr_sample_t *s)
{
    const float npc = app->param[UPR_P_LC_NPC];
    const int32_t zero = app->lc_zero;
    s->theta_rad = (float)s->enc * app->rad_per_count;
    s->f_toe_n = (float)((int32_t)s->lc[0] - zero + (int32_t)s->lc[2] - zero) * npc;
    s->f_heel_n = (float)((int32_t)s->lc[1] - zero + (int32_t)s->lc[3] - zero) * npc;
}

/* Samples lost before this one (by index: deterministic on any clock; CAN's
 * index has 4 bits): the controller differentiates over the gap, so that a
 * burst of lost frames does not kick its D term. */
static void note_gap(upr_app_t *app, const upr_sample_t *s)
{
    uint32_t gap;
    if (!app->sample.valid || !app->cfg.lockstep) {
        return;
    }
    gap = s->idx - app->sample.idx - 1u;
    if (s->link == UPR_LINK_CAN) {
        gap &= 0x0Fu;
    }
    if (gap == 0u || gap >= UPR_SKIP_MAX) {
        return; /* in order, or a repeat */
    }
    app->health.gaps++;
#ifdef UPR_APP_F32
    upr_controller_skip_f32(&app->ctl, gap);
#else
    upr_controller_skip_q(&app->ctl, gap);
#endif
}

static void on_sample(upr_app_t *app, const upr_sample_t *s)
{
    const uint32_t now = upr_app_now_us(app);
    const uint32_t periods = app->sample.valid ? elapsed(now, app->last_sample_us) / app->cfg.period_us : 1u;
    const uint8_t was_stuck = app->guard.stuck_mask;
    app->heard[s->link] = true;
    switch (upr_guard_check(&app->guard, s->enc, s->lc, periods)) {
    case UPR_GUARD_OK: break;
    case UPR_GUARD_RANGE: app->health.rej_range++; return;
    case UPR_GUARD_GLITCH: app->health.rej_glitch++; return;
    default: /* a loadcell stuck: the sample is stale, and feeds nothing */
        if (was_stuck == 0u) {
            app->health.stale_events++;
        }
        if (app->state == UPR_STATE_ACTIVE) {
            set_state(app, UPR_STATE_FAULT, UPR_FAULT_STALE);
        }
        return;
    }
    note_gap(app, s);
    app->sample = *s;
    app->sample.valid = true;
    app->sample.rx_us = now;
    decode_sample(app, &app->sample);
    app->samples_ok++;
    app->last_sample_us = now;
    app->health.last_valid_us = now;
    if (app->cfg.lockstep) {
        control_step(app, now);
        if (!app->cfg.sim_clock) {
            send_torque(app, s->link); /* in sim-clock mode the tick's reply carries it */
        }
    }
}

static bool posture_ok(const upr_app_t *app, uint32_t now, char why[51])
{
    const upr_sample_t *s = &app->sample;
    if (!s->valid || elapsed(now, app->last_sample_us) > (uint32_t)app->param[UPR_P_WDG_MS] * 1000u) {
        (void)put_str(why, 0u, 51u, "no fresh sensor sample");
        return false;
    }
    if (absf(s->theta_rad) > app->param[UPR_P_CLR_THETA]) {
        size_t n = put_str(why, 0u, 51u, "|theta| ");
        n = put_float(why, n, 51u, absf(s->theta_rad));
        n = put_str(why, n, 51u, " > CLR_THETA ");
        (void)put_float(why, n, 51u, app->param[UPR_P_CLR_THETA]);
        return false;
    }
    if (s->f_toe_n < app->param[UPR_P_CONTACT_MIN] || s->f_heel_n < app->param[UPR_P_CONTACT_MIN]) {
        (void)put_str(why, 0u, 51u, "foot contact: F_T or F_H below CONTACT_MIN");
        return false;
    }
    return true;
}

static void reset_ctl(upr_app_t *app)
{
#ifdef UPR_APP_F32
    upr_controller_reset_f32(&app->ctl);
#else
    upr_controller_reset_q(&app->ctl);
#endif
}

void upr_app_command(upr_app_t *app, upr_cmd_t cmd, upr_link_t link)
{
    const uint32_t now = upr_app_now_us(app);
    char why[51];
    char msg[51];
    switch (cmd) {
    case UPR_CMD_ARM:
        if (app->state != UPR_STATE_IDLE) {
            statustext(app, MAV_SEVERITY_WARNING, "ARM refused: not IDLE");
        } else if (app->staging) {
            statustext(app, MAV_SEVERITY_WARNING, "ARM refused: a parameter push is open");
        } else if (!posture_ok(app, now, why)) {
            const size_t n = put_str(msg, 0u, sizeof msg, "ARM refused: ");
            (void)put_str(msg, n, sizeof msg, why);
            statustext(app, MAV_SEVERITY_WARNING, msg);
        } else {
            reset_ctl(app);
            set_state(app, UPR_STATE_ACTIVE, UPR_FAULT_NONE);
            statustext(app, MAV_SEVERITY_INFO, "ACTIVE");
        }
        break;
    case UPR_CMD_DISARM:
        if (app->state == UPR_STATE_ACTIVE) {
            set_state(app, UPR_STATE_IDLE, UPR_FAULT_NONE);
        }
        break;
    case UPR_CMD_CLEAR_FAULT:
        if (app->state != UPR_STATE_FAULT) {
            break;
        }
        if (app->port_fault != NULL) {
            const size_t n = put_str(msg, 0u, sizeof msg, "CLEAR refused: ");
            (void)put_str(msg, n, sizeof msg, app->port_fault);
            statustext(app, MAV_SEVERITY_WARNING, msg);
        } else if (app->can_bus == UPR_CAN_BUS_OFF) {
            statustext(app, MAV_SEVERITY_WARNING, "CLEAR refused: CAN bus-off");
        } else if (!posture_ok(app, now, why)) {
            const size_t n = put_str(msg, 0u, sizeof msg, "CLEAR refused: ");
            (void)put_str(msg, n, sizeof msg, why);
            statustext(app, MAV_SEVERITY_WARNING, msg);
        } else {
            reset_ctl(app);
            set_state(app, UPR_STATE_IDLE, UPR_FAULT_NONE);
        }
        break;
    case UPR_CMD_PARAM_BEGIN:
        if (!upr_app_params_begin(app, why)) {
            const size_t n = put_str(msg, 0u, sizeof msg, "PARAM_BEGIN refused: ");
            (void)put_str(msg, n, sizeof msg, why);
            statustext(app, MAV_SEVERITY_WARNING, msg);
        }
        break;
    case UPR_CMD_PARAM_COMMIT: {
        const bool ok = upr_app_params_commit(app, why);
        if (!ok) {
            const size_t n = put_str(msg, 0u, sizeof msg, "params refused: ");
            (void)put_str(msg, n, sizeof msg, why);
            statustext(app, MAV_SEVERITY_ERROR, msg);
        } else {
            statustext(app, MAV_SEVERITY_INFO, "params committed");
        }
        send_all_params(app, link, ok); /* the values in force, whichever set that is */
        break;
    }
    case UPR_CMD_PARAM_ABORT: upr_app_params_abort(app); break;
    default:
        if (app->cfg.on_unknown_command != NULL) {
            app->cfg.on_unknown_command((uint8_t)cmd); /* a test build's hook, say, to hang the loop */
        }
        break;
    }
}

/* ------------------------------------------------------------------ CAN receive */

/* PARAM_SET over CAN: set by index, answer PARAM_VALUE with the value in
 * force (IEEE-754 bits) and whether it was accepted. An index past the table
 * is answered with ACCEPTED 0 and value 0. */
static void can_param_value(upr_app_t *app, uint8_t index, float value, bool accepted)
{
    struct upright_param_value_t out;
    uint8_t f[8];
    (void)upright_param_value_init(&out);
    out.index = index;
    memcpy(&out.value_bits, &value, sizeof out.value_bits);
    out.accepted = accepted ? 1u : 0u;
    (void)upright_param_value_pack(f, &out, sizeof f);
    upr_e2e_protect(UPR_CAN_PARAM_VALUE_DATA_ID, app->tx_counter[TX_PARAM_VALUE], f);
    app->tx_counter[TX_PARAM_VALUE] = (uint8_t)((app->tx_counter[TX_PARAM_VALUE] + 1u) % UPR_E2E_COUNTER_MOD);
    upr_hal_can_send(UPR_CAN_PARAM_VALUE_ID, f, 8u);
}

static void can_param_set(upr_app_t *app, const uint8_t data[8])
{
    struct upright_param_set_t in;
    float v, now_v = 0.0f;
    bool ok = false;
    (void)upright_param_set_unpack(&in, data, 8u);
    memcpy(&v, &in.value_bits, sizeof v);
    if (in.index < (uint8_t)UPR_P_COUNT) {
        char why[51]; /* CAN has no room for the reason; MAVLink's STATUSTEXT carries it */
        ok = upr_app_param_set(app, PARAMS[in.index].name, v, why);
        now_v = app->staging ? app->staged[in.index] : app->param[in.index];
    }
    can_param_value(app, in.index, now_v, ok);
}

void upr_app_can_rx(upr_app_t *app, uint32_t id, const uint8_t *data, uint8_t dlc)
{
    int rx;
    uint16_t data_id;
    uint8_t expect;
    uint32_t *rej = app->rejects[UPR_LINK_CAN];
    switch (id) {
    case UPR_CAN_SENSOR_A_ID:
        rx = RX_SENSOR_A;
        data_id = UPR_CAN_SENSOR_A_DATA_ID;
        expect = UPR_CAN_SENSOR_A_DLC;
        break;
    case UPR_CAN_SENSOR_B_ID:
        rx = RX_SENSOR_B;
        data_id = UPR_CAN_SENSOR_B_DATA_ID;
        expect = UPR_CAN_SENSOR_B_DLC;
        break;
    case UPR_CAN_COMMAND_ID:
        rx = RX_COMMAND;
        data_id = UPR_CAN_COMMAND_DATA_ID;
        expect = UPR_CAN_COMMAND_DLC;
        break;
    case UPR_CAN_PARAM_SET_ID:
        rx = RX_PARAM_SET;
        data_id = UPR_CAN_PARAM_SET_DATA_ID;
        expect = UPR_CAN_PARAM_SET_DLC;
        break;
    default: rej[UPR_REJ_UNKNOWN]++; return;
    }
    if (dlc != expect || data == NULL) {
        rej[UPR_REJ_LENGTH]++;
        return;
    }
    {
        upr_e2e_rx_t *e = &app->e2e_rx[rx];
        const upr_e2e_status_t st = upr_e2e_check(e, data_id, data);
        if (!upr_e2e_usable(e, st)) {
            rej[st == UPR_E2E_ERROR ? UPR_REJ_CRC : UPR_REJ_SEQ]++;
            if (e->invalid && (rx == RX_SENSOR_A || rx == RX_SENSOR_B) && app->state == UPR_STATE_ACTIVE) {
                set_state(app, UPR_STATE_FAULT, UPR_FAULT_E2E);
            }
            return;
        }
    }
    app->heard[UPR_LINK_CAN] = true;
    if (rx == RX_SENSOR_A) {
        struct upright_sensor_a_t a;
        (void)upright_sensor_a_unpack(&a, data, 8u);
        app->part.have_a = true;
        app->part.idx = a.sample_idx;
        app->part.enc = a.enc_count;
        app->part.lc1 = a.lc1_count;
        app->part.lc2 = a.lc2_count;
    } else if (rx == RX_SENSOR_B) {
        struct upright_sensor_b_t b;
        (void)upright_sensor_b_unpack(&b, data, 8u);
        if (app->part.have_a && app->part.idx == b.sample_idx) {
            upr_sample_t s;
            memset(&s, 0, sizeof s);
            s.idx = b.sample_idx;
            s.enc = app->part.enc;
            s.lc[0] = app->part.lc1;
            s.lc[1] = app->part.lc2;
            s.lc[2] = b.lc3_count;
            s.lc[3] = b.lc4_count;
            s.age_us = b.age_us;
            s.link = UPR_LINK_CAN;
            app->part.have_a = false;
            on_sample(app, &s);
        }
        /* a B without its A is dropped: both passed E2E, so nothing is counted */
    } else if (rx == RX_COMMAND) {
        struct upright_command_t c;
        (void)upright_command_unpack(&c, data, 8u);
        upr_app_command(app, (upr_cmd_t)c.cmd, UPR_LINK_CAN);
    } else {
        can_param_set(app, data);
    }
}

/* ------------------------------------------------------------------ MAVLink receive */

static void param_value_of(upr_app_t *app, unsigned i, float value)
{
    char id[16];
    size_t k;
    memset(id, 0, sizeof id);
    for (k = 0u; k < sizeof id && PARAMS[i].name[k] != '\0'; k++) {
        id[k] = PARAMS[i].name[k];
    }
    (void)mavlink_msg_param_value_pack_status(app->cfg.mav_sysid, app->cfg.mav_compid, &app->mav_tx_status,
                                              &app->mav_tx, id, value, MAV_PARAM_TYPE_REAL32, (uint16_t)UPR_P_COUNT,
                                              (uint16_t)i);
    mav_send(app);
}

static void param_value(upr_app_t *app, unsigned i)
{
    param_value_of(app, i, app->param[i]);
}

/* After a commit: every value in force, on the link the commit came from. */
static void send_all_params(upr_app_t *app, upr_link_t link, bool accepted)
{
    unsigned i;
    for (i = 0u; i < (unsigned)UPR_P_COUNT; i++) {
        if (link == UPR_LINK_CAN) {
            can_param_value(app, (uint8_t)i, app->param[i], accepted);
        } else {
            param_value(app, i);
        }
    }
}

static void on_mav_message(upr_app_t *app, const mavlink_message_t *msg)
{
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE: {
        mavlink_upr_sensor_sample_t m;
        upr_sample_t s;
        unsigned i;
        mavlink_msg_upr_sensor_sample_decode(msg, &m);
        memset(&s, 0, sizeof s);
        s.idx = m.sample_idx;
        s.enc = m.encoder_count;
        for (i = 0u; i < 4u; i++) {
            s.lc[i] = m.loadcell_count[i];
        }
        s.age_us = m.age_us;
        s.link = UPR_LINK_MAV;
        on_sample(app, &s);
        break;
    }
    case MAVLINK_MSG_ID_UPR_COMMAND: {
        mavlink_upr_command_t m;
        mavlink_msg_upr_command_decode(msg, &m);
        upr_app_command(app, (upr_cmd_t)m.command, UPR_LINK_MAV);
        break;
    }
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST: {
        unsigned i;
        for (i = 0u; i < (unsigned)UPR_P_COUNT; i++) {
            param_value(app, i);
        }
        break;
    }
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ: {
        mavlink_param_request_read_t m;
        char id[17];
        int i;
        mavlink_msg_param_request_read_decode(msg, &m);
        memcpy(id, m.param_id, 16);
        id[16] = '\0';
        i = (m.param_index >= 0) ? (int)m.param_index : upr_app_param_index(id);
        if (i >= 0 && i < (int)UPR_P_COUNT) {
            param_value(app, (unsigned)i);
        } else {
            statustext(app, MAV_SEVERITY_WARNING, "PARAM_REQUEST_READ: unknown parameter");
        }
        break;
    }
    case MAVLINK_MSG_ID_PARAM_SET: {
        mavlink_param_set_t m;
        char id[17];
        char why[51];
        int i;
        mavlink_msg_param_set_decode(msg, &m);
        memcpy(id, m.param_id, 16);
        id[16] = '\0';
        i = upr_app_param_index(id);
        if (!upr_app_param_set(app, id, m.param_value, why)) {
            char t[51];
            size_t n = put_str(t, 0u, sizeof t, id);
            n = put_str(t, n, sizeof t, " refused: ");
            (void)put_str(t, n, sizeof t, why);
            statustext(app, MAV_SEVERITY_ERROR, t);
        }
        if (i >= 0) {
            /* the value in force, old or new (staged, during a push) */
            param_value_of(app, (unsigned)i, app->staging ? app->staged[i] : app->param[i]);
        }
        break;
    }
    case MAVLINK_MSG_ID_UPR_SIM_TICK: {
        mavlink_upr_sim_tick_t m;
        if (!app->cfg.sim_clock) {
            app->health.unhandled++; /* a robot's clock is its own */
            break;
        }
        mavlink_msg_upr_sim_tick_decode(msg, &m);
        app->sim_us = (uint32_t)m.time_us;
        app->sim_tick = m.tick;
        if (!app->sim_synced) {
            /* the first tick after boot is the boot, on the simulator's clock: uptime
             * counts from it (a reset mid-run shows as uptime going back) */
            app->sim_synced = true;
            app->boot_us = app->last_status_us = app->last_hb_us = app->last_tick_us = app->last_telemetry_us =
                app->sim_us;
        }
        upr_app_poll(app);
        send_torque(app, UPR_LINK_MAV); /* the motor command in force at this tick */
        break;
    }
    default:
        app->health.unhandled++; /* HEARTBEAT and others: valid, not for this node; not an error */
        break;
    }
}

/* The last sequence number of the current frame's sender, which becomes this
 * frame's; fresh: a sender not seen before (it takes the oldest slot when
 * all are used). */
static uint8_t mav_peer_last(upr_app_t *app, bool *fresh)
{
    const uint8_t sys = app->mav_msg.sysid, comp = app->mav_msg.compid;
    unsigned i;
    uint8_t last;
    for (i = 0u; i < (unsigned)UPR_MAV_PEERS; i++) {
        if (app->mav_peer[i].used && app->mav_peer[i].sysid == sys && app->mav_peer[i].compid == comp) {
            break;
        }
    }
    if (i == (unsigned)UPR_MAV_PEERS) {
        i = app->mav_peer_next;
        app->mav_peer_next = (uint8_t)((app->mav_peer_next + 1u) % (unsigned)UPR_MAV_PEERS);
        app->mav_peer[i].used = true;
        app->mav_peer[i].sysid = sys;
        app->mav_peer[i].compid = comp;
        *fresh = true;
    }
    last = app->mav_peer[i].last_seq;
    app->mav_peer[i].last_seq = app->mav_msg.seq;
    return last;
}

/* With signing on, what may still come unsigned: nothing that changes the node. */
static bool accept_unsigned(const mavlink_status_t *status, uint32_t msgid)
{
    (void)status;
    return msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE || msgid == MAVLINK_MSG_ID_UPR_SIM_TICK ||
           msgid == MAVLINK_MSG_ID_HEARTBEAT || msgid == MAVLINK_MSG_ID_PARAM_REQUEST_LIST ||
           msgid == MAVLINK_MSG_ID_PARAM_REQUEST_READ;
}

void upr_app_set_signing_key(upr_app_t *app, const uint8_t key[32])
{
    if (key == NULL) {
        app->mav_rx_status.signing = NULL;
        app->mav_rx_status.signing_streams = NULL;
        app->mav_tx_status.signing = NULL;
        return;
    }
    memset(&app->mav_signing, 0, sizeof app->mav_signing);
    memset(&app->mav_streams, 0, sizeof app->mav_streams);
    memcpy(app->mav_signing.secret_key, key, sizeof app->mav_signing.secret_key);
    app->mav_signing.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
    app->mav_signing.accept_unsigned_callback = accept_unsigned;
    /* no clock of the wall: the timestamp starts at 0 and follows the newest signed frame heard */
    app->mav_rx_status.signing = &app->mav_signing;
    app->mav_rx_status.signing_streams = &app->mav_streams;
    app->mav_tx_status.signing = &app->mav_signing;
}

void upr_app_serial_rx(upr_app_t *app, const uint8_t *data, size_t len)
{
    size_t k;
    uint32_t *rej = app->rejects[UPR_LINK_MAV];
    for (k = 0u; k < len; k++) {
        mavlink_status_t st;
        const uint8_t c = data[k];
        const uint8_t r = mavlink_frame_char_buffer(&app->mav_rx, &app->mav_rx_status, c, &app->mav_msg, &st);
        if (r == MAVLINK_FRAMING_INCOMPLETE) {
            continue;
        }
        {
            const mavlink_msg_entry_t *e = mavlink_get_msg_entry(app->mav_msg.msgid);
            if (e == NULL) {
                rej[UPR_REJ_UNKNOWN]++;
            } else if (app->mav_msg.len > e->max_msg_len) {
                rej[UPR_REJ_LENGTH]++;
            } else if (r == MAVLINK_FRAMING_BAD_SIGNATURE) {
                app->health.rej_signature++;
            } else if (r != MAVLINK_FRAMING_OK) {
                rej[UPR_REJ_CRC]++;
            } else {
                /* Sequence numbers belong to each sender. The sample stream is strict: a
                 * sample after a gap or a repeat is rejected (and the sender's sequence
                 * resynchronised: one loss costs one rejection). For other messages a gap
                 * is loss to report, not a reason to drop a ground station's PARAM_SET. */
                const uint8_t seq = app->mav_msg.seq;
                bool fresh = false;
                const uint8_t gap = (uint8_t)(seq - (uint8_t)(mav_peer_last(app, &fresh) + 1u));
                const bool sample = app->mav_msg.msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE;
                if (!fresh && gap != 0u && sample) {
                    rej[UPR_REJ_SEQ]++;
                } else {
                    if (!fresh && gap != 0u && gap < 128u) {
                        app->mav_lost += gap;
                    }
                    app->heard[UPR_LINK_MAV] = true;
                    on_mav_message(app, &app->mav_msg);
                }
            }
        }
        /* A bad frame leaves the parser IDLE after its last byte. (Unlike
         * mavlink_parse_char, do not re-read that byte as a new STX: the frame
         * was complete, and a CRC byte of 0xFD would swallow the next frame.) */
    }
}

/* ------------------------------------------------------------------ init and poll */

upr_app_cfg_t upr_app_default_cfg(void)
{
    upr_app_cfg_t c;
    c.lockstep = true;
    c.period_us = 1000u;
    c.mav_sysid = 1u;
    c.mav_compid = 1u;
    c.sim_clock = false;
    c.on_unknown_command = NULL;
    return c;
}

void upr_app_init(upr_app_t *app, const upr_app_cfg_t *cfg)
{
    char why[51];
    unsigned i;
    memset(app, 0, sizeof *app);
    app->cfg = *cfg;
    if (app->cfg.period_us == 0u) {
        app->cfg.period_us = 1000u;
    }
    app->state = UPR_STATE_BOOT;
    for (i = 0u; i < (unsigned)UPR_P_COUNT; i++) {
        app->param[i] = PARAMS[i].def;
    }
    for (i = 0u; i < 4u; i++) {
        upr_e2e_rx_init(&app->e2e_rx[i], (uint8_t)UPR_E2E_MAX_DELTA_DEFAULT);
    }
    app->boot_us = upr_app_now_us(app);
    app->last_status_us = app->last_tick_us = app->last_telemetry_us = app->boot_us;
    app->last_hb_us = app->boot_us - HEARTBEAT_PERIOD_US; /* the first HEARTBEAT at the first poll: "here I am" */
    if (apply_params(app, app->param, why)) {
        app->state = UPR_STATE_IDLE;
    } else {
        app->state = UPR_STATE_FAULT; /* defaults refused: cannot happen unless the table is broken */
    }
    motor(app, 0.0f);
}

void upr_app_poll(upr_app_t *app)
{
    const uint32_t now = upr_app_now_us(app);
    const uint32_t wdg_us = (uint32_t)app->param[UPR_P_WDG_MS] * 1000u;
    if (app->state == UPR_STATE_ACTIVE && elapsed(now, app->last_sample_us) > wdg_us) {
        set_state(app, UPR_STATE_FAULT, UPR_FAULT_WATCHDOG);
        memset(&app->out, 0, sizeof app->out);
    }
    if (!app->cfg.lockstep && elapsed(now, app->last_tick_us) >= app->cfg.period_us) {
        app->last_tick_us += app->cfg.period_us;
        if (elapsed(now, app->last_tick_us) >= app->cfg.period_us) {
            app->last_tick_us = now; /* fell behind: do not burst to catch up */
        }
        if (app->sample.valid) {
            control_step(app, now);
            send_torque(app, app->sample.link);
        } else {
            motor(app, 0.0f);
        }
    }
    if (elapsed(now, app->last_status_us) >= STATUS_PERIOD_US) {
        app->last_status_us = now;
        send_status(app, now);
    }
    if (elapsed(now, app->last_hb_us) >= HEARTBEAT_PERIOD_US) {
        app->last_hb_us = now;
        send_heartbeat(app, now);
    }
}
