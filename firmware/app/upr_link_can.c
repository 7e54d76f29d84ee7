/* Upright firmware: the CAN link; see upr_link_can.h. */
#include "upr_link_can.h"

#include <string.h>

#include "upr_app_internal.h"
#include "upr_num.h"
#include "upright.h" /* cantools-generated CAN codec */

#define PROTO_VERSION 2u /* 2: one SENSOR frame of summed forces (bus load 26.7 %) */
/* TORQUE_PARTS rides with every 10th TORQUE: the DBC's cycle times */
#define PARTS_EVERY (UPR_CAN_TORQUE_PARTS_CYCLE_MS / UPR_CAN_TORQUE_CYCLE_MS)

/* PARAM_SET and PARAM_VALUE carry a parameter by its index: every index is
 * its entry in the DBC's INDEX value tables (the core's table order):
 * checked at compile time, one assertion per parameter. */
#define UPR_PARAM(name, def, min, max, kind, unit, theorem1, text)                                                   \
    typedef char param_##name##_matches_dbc_set[(UPR_P_##name == UPRIGHT_PARAM_SET_INDEX_##name##_CHOICE) ? 1 : -1]; \
    typedef char param_##name##_matches_dbc_value[(UPR_P_##name == UPRIGHT_PARAM_VALUE_INDEX_##name##_CHOICE) ? 1 : -1];
#include "upr_params.def"
#undef UPR_PARAM

enum { RX_SENSOR = 0, RX_COMMAND = 1, RX_PARAM_SET = 2, RX_CELLS_A = 3, RX_CELLS_B = 4, RX_SIM_TICK = 5 };
enum { TX_TORQUE = 0, TX_STATUS = 1, TX_PARAM_VALUE = 2, TX_TORQUE_PARTS = 3 };

/* A torque in the DBC's TAU units (UPR_CAN_TORQUE_TAU_PER_UNIT counts per
 * N m), by integer operations: the fixed-point reply calls no float helper. */
static int16_t torque_raw(float tau_nm)
{
    return (int16_t)upr_num_round_scaled(tau_nm, (uint32_t)UPR_CAN_TORQUE_TAU_PER_UNIT, INT16_MIN, INT16_MAX);
}

/* The node's E2E-protected frames, by their tx_counter index: CAN id,
 * E2E data id, length. */
static const struct {
    uint16_t can_id;
    uint16_t data_id;
    uint8_t dlc;
} TX_FRAMES[] = {
    [TX_TORQUE] = { UPR_CAN_TORQUE_ID, UPR_CAN_TORQUE_DATA_ID, UPR_CAN_TORQUE_DLC },
    [TX_STATUS] = { UPR_CAN_STATUS_ID, UPR_CAN_STATUS_DATA_ID, UPR_CAN_STATUS_DLC },
    [TX_PARAM_VALUE] = { UPR_CAN_PARAM_VALUE_ID, UPR_CAN_PARAM_VALUE_DATA_ID, UPR_CAN_PARAM_VALUE_DLC },
    [TX_TORQUE_PARTS] = { UPR_CAN_TORQUE_PARTS_ID, UPR_CAN_TORQUE_PARTS_DATA_ID, UPR_CAN_TORQUE_PARTS_DLC },
};

/* One protected frame out: E2E profile 1 with the message's own counter
 * (tx_counter[tx]), which then moves on. Inline at each of its four calls,
 * each with a constant tx (out of line it cost 12 instructions a frame). */
UPR_ALWAYS_INLINE void send_protected(upr_link_can_t *can, unsigned tx, uint8_t f[8])
{
    upr_e2e_protect(TX_FRAMES[tx].data_id, can->tx_counter[tx], f, TX_FRAMES[tx].dlc);
    can->tx_counter[tx] = (uint8_t)((can->tx_counter[tx] + 1u) % UPR_E2E_COUNTER_MOD);
    upr_hal_can_send(TX_FRAMES[tx].can_id, f, TX_FRAMES[tx].dlc);
}

/* TORQUE every tick (4 bytes: the command alone), and its parts with every
 * PARTS_EVERY-th: the frame set that keeps the 1 kHz loop under 30 % of a
 * 1 Mbit/s bus. Both echo the counter of the SENSOR frame they answer. */
UPR_ALWAYS_INLINE void send_torque(upr_link_can_t *can, uint8_t ctr, int16_t tau)
{
    struct upright_torque_t m;
    uint8_t f[8];
    m.crc = 0u; /* every field set, as upright_torque_init would (its memset is a byte loop) */
    m.counter = 0u;
    m.sample_ctr = ctr;
    m.tau = tau;
    (void)upright_torque_pack(f, &m, sizeof f);
    send_protected(can, TX_TORQUE, f);
}

/* TORQUE (tau, the DBC's counts) echoing ctr, with TORQUE_PARTS every PARTS_EVERY-th reply. */
UPR_ALWAYS_INLINE void torque_reply(upr_link_can_t *can, uint8_t ctr, int16_t tau)
{
    const upr_app_out_t *o = &can->app->out;
    send_torque(can, ctr, tau);
    if (can->app->replies % PARTS_EVERY == 0u) {
        struct upright_torque_parts_t m;
        uint8_t f[8];
        float tau_theta, tau_force;
        (void)upright_torque_parts_init(&m);
        m.sample_ctr = ctr;
        upr_variant_parts(o, &tau_theta, &tau_force); /* every 10th reply: made here, not every tick */
        m.tau_theta = torque_raw(tau_theta);
        m.tau_force = torque_raw(tau_force);
        (void)upright_torque_parts_pack(f, &m, sizeof f);
        send_protected(can, TX_TORQUE_PARTS, f);
    }
}

static void can_torque(void *self)
{
    upr_link_can_t *can = (upr_link_can_t *)self;
    /* the step's torque from the variant's own format: no float on the fixed-point hot path */
    torque_reply(can, (uint8_t)(can->app->sample.idx % UPR_E2E_COUNTER_MOD),
                 upr_variant_tau_i16(&can->app->out, (uint32_t)UPR_CAN_TORQUE_TAU_PER_UNIT));
}

static void can_status(void *self, uint32_t now)
{
    upr_link_can_t *can = (upr_link_can_t *)self;
    const upr_app_t *app = can->app;
    struct upright_status_t m;
    uint8_t f[8];
    (void)now;
    if (!app->heard[UPR_LINK_CAN]) {
        return;
    }
    (void)upright_status_init(&m);
    m.state = (uint8_t)app->state;
    m.flags = upr_app_telemetry_flags(app);
    m.rej_id = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_UNKNOWN] & 0xFFu);
    m.rej_len = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_LENGTH] & 0xFFu);
    m.rej_crc = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_CRC] & 0xFFu);
    m.rej_seq = (uint8_t)(app->rejects[UPR_LINK_CAN][UPR_REJ_SEQ] & 0xFFu);
    (void)upright_status_pack(f, &m, sizeof f);
    send_protected(can, TX_STATUS, f);
}

/* Sent from boot, and at once at a FAULT: it carries the cause. */
static void can_heartbeat(void *self, uint32_t now)
{
    const upr_app_t *app = ((upr_link_can_t *)self)->app;
    struct upright_heartbeat_t m;
    uint8_t f[8];
    (void)upright_heartbeat_init(&m);
    m.uptime_ms = upr_elapsed(now, app->boot_us) / 1000u;
    m.state = (uint8_t)app->state;
    m.fault_cause = (uint8_t)app->fault;
    m.proto_version = PROTO_VERSION;
    m.variant = UPR_VARIANT_F32 ? 1u : 0u;
    (void)upright_heartbeat_pack(f, &m, sizeof f);
    upr_hal_can_send(UPR_CAN_HEARTBEAT_ID, f, UPR_CAN_HEARTBEAT_DLC);
}

/* PARAM_SET over CAN: set by index, answer PARAM_VALUE with the value in
 * force (IEEE-754 bits) and whether it was accepted. An index past the table
 * is answered with ACCEPTED 0 and value 0. */
static void param_value(upr_link_can_t *can, uint8_t index, float value, bool accepted)
{
    struct upright_param_value_t out;
    uint8_t f[8];
    (void)upright_param_value_init(&out);
    out.index = index;
    memcpy(&out.value_bits, &value, sizeof out.value_bits);
    out.accepted = accepted ? 1u : 0u;
    (void)upright_param_value_pack(f, &out, sizeof f);
    send_protected(can, TX_PARAM_VALUE, f);
}

static void can_param_value(void *self, unsigned index, float value, bool accepted)
{
    param_value((upr_link_can_t *)self, (uint8_t)index, value, accepted);
}

static void can_param_set(upr_link_can_t *can, const uint8_t data[8])
{
    upr_app_t *app = can->app;
    struct upright_param_set_t in;
    float v, now_v = 0.0f;
    bool ok = false;
    (void)upright_param_set_unpack(&in, data, 8u);
    memcpy(&v, &in.value_bits, sizeof v);
    if (in.index < (uint8_t)UPR_P_COUNT) {
        char why[UPR_WHY_LEN]; /* CAN has no room for the reason; MAVLink's STATUSTEXT carries it */
        ok = upr_app_param_set(app, upr_param_name(in.index), v, why);
        now_v = app->staging ? app->staged[in.index] : app->param[in.index];
    }
    param_value(can, in.index, now_v, ok);
}

/* SENSOR: one sample. Its two channels are the sums, biased into 0..65535
 * (raw -32768 and 32767, the DBC's rails, land on 0 and 65535). */
static void can_sensor(upr_link_can_t *can, const uint8_t *data)
{
    upr_app_t *app = can->app;
    struct upright_sensor_t m;
    upr_sample_t s;
    (void)upright_sensor_unpack(&m, data, UPR_CAN_SENSOR_DLC);
    /* every field set (not memset: newlib's is a byte loop) */
    s.valid = false;
    s.rx_us = 0u;
    s.ch[2] = 0u;
    s.ch[3] = 0u;
    s.idx = (uint32_t)m.counter; /* the E2E counter names the sample */
    s.enc = m.enc_count;
    s.ch[0] = (uint16_t)((int32_t)m.ft_sum + 32768);
    s.ch[1] = (uint16_t)((int32_t)m.fh_sum + 32768);
    s.n_ch = 2u;
    s.sum_toe = (int32_t)m.ft_sum + 65536;
    s.sum_heel = (int32_t)m.fh_sum + 65536;
    s.age_us = (uint16_t)(m.age_ms * 1000u);
    s.link = UPR_LINK_CAN;
    {
        const uint32_t replies = app->replies;
        upr_app_on_sample(app, &s);
        if (app->cfg.lockstep && !app->cfg.sim_clock && app->replies == replies) {
            /* lockstep: every SENSOR that passed E2E is answered; one the checks
             * rejected (range, glitch, age, a stuck channel) with the motor
             * command in force, which such a sample does not change */
            send_torque(can, (uint8_t)s.idx, torque_raw(app->motor_nm));
            app->replies++;
        }
    }
}

/* SENSOR_CELLS_A/B: the raw cells, at a twentieth of the rate, for what
 * the sums hide: one cell stuck while the other moves. A cell at its rail
 * is the sample's business (its sum carries the rail); here each cell's
 * value is counted like a sample channel's, STUCK_N frames bit-identical
 * being a stuck cell: STALE, as on MAVLink. */
static void can_cells(upr_app_t *app, unsigned first, const uint8_t *data)
{
    uint16_t v[2];
    const uint8_t was = app->cells.mask;
    if (first == 0u) {
        struct upright_sensor_cells_a_t m;
        (void)upright_sensor_cells_a_unpack(&m, data, UPR_CAN_SENSOR_CELLS_A_DLC);
        v[0] = m.lc1_count;
        v[1] = m.lc2_count;
    } else {
        struct upright_sensor_cells_b_t m;
        (void)upright_sensor_cells_b_unpack(&m, data, UPR_CAN_SENSOR_CELLS_B_DLC);
        v[0] = m.lc3_count;
        v[1] = m.lc4_count;
    }
    if (upr_stuck_update(&app->cells, first, v, 2u) != 0u) {
        upr_app_stale(app, was);
    }
}

/* SIM_TICK (test only): the simulator's clock, honoured in sim-clock mode
 * only; the answer is the motor command in force, named by the tick's counter. */
static void can_sim_tick(upr_link_can_t *can, const uint8_t *data)
{
    upr_app_t *app = can->app;
    struct upright_sim_tick_t m;
    if (!app->cfg.sim_clock) {
        app->health.unhandled++; /* a robot's clock is its own */
        return;
    }
    (void)upright_sim_tick_unpack(&m, data, UPR_CAN_SIM_TICK_DLC);
    upr_app_sim_tick(app, m.time_us, app->sim_tick + 1u);
    torque_reply(can, m.counter, torque_raw(app->motor_nm));
    app->replies++;
}

/* Longer than the rest, on purpose: the id switch, then the checks in the
 * order the README states them (length, E2E), then the dispatch, read top
 * to bottom in one place. */
void upr_link_can_rx(upr_link_can_t *can, uint32_t id, const uint8_t *data, uint8_t dlc)
{
    upr_app_t *app = can->app;
    int rx;
    uint16_t data_id;
    uint8_t expect;
    uint32_t *rej = app->rejects[UPR_LINK_CAN];
    switch (id) {
    case UPR_CAN_SENSOR_ID:
        rx = RX_SENSOR;
        data_id = UPR_CAN_SENSOR_DATA_ID;
        expect = UPR_CAN_SENSOR_DLC;
        break;
    case UPR_CAN_SENSOR_CELLS_A_ID:
        rx = RX_CELLS_A;
        data_id = UPR_CAN_SENSOR_CELLS_A_DATA_ID;
        expect = UPR_CAN_SENSOR_CELLS_A_DLC;
        break;
    case UPR_CAN_SENSOR_CELLS_B_ID:
        rx = RX_CELLS_B;
        data_id = UPR_CAN_SENSOR_CELLS_B_DATA_ID;
        expect = UPR_CAN_SENSOR_CELLS_B_DLC;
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
    case UPR_CAN_SIM_TICK_ID:
        rx = RX_SIM_TICK;
        data_id = UPR_CAN_SIM_TICK_DATA_ID;
        expect = UPR_CAN_SIM_TICK_DLC;
        break;
    default: rej[UPR_REJ_UNKNOWN]++; return;
    }
    if (dlc != expect || data == NULL) {
        rej[UPR_REJ_LENGTH]++;
        return;
    }
    {
        upr_e2e_rx_t *e = &can->e2e_rx[rx];
        const upr_e2e_status_t st = upr_e2e_check(e, data_id, data, dlc);
        if (!upr_e2e_usable(e, st)) {
            rej[st == UPR_E2E_ERROR ? UPR_REJ_CRC : UPR_REJ_SEQ]++;
            if (e->invalid && (rx == RX_SENSOR || rx == RX_CELLS_A || rx == RX_CELLS_B) &&
                app->state == UPR_STATE_ACTIVE) {
                upr_app_set_state(app, UPR_STATE_FAULT, UPR_FAULT_E2E);
            }
            return;
        }
    }
    app->heard[UPR_LINK_CAN] = true;
    if (rx == RX_SENSOR) {
        can_sensor(can, data);
    } else if (rx == RX_CELLS_A || rx == RX_CELLS_B) {
        can_cells(app, rx == RX_CELLS_A ? 0u : 2u, data);
    } else if (rx == RX_SIM_TICK) {
        can_sim_tick(can, data);
    } else if (rx == RX_COMMAND) {
        struct upright_command_t c;
        (void)upright_command_unpack(&c, data, 8u);
        upr_app_command(app, (upr_cmd_t)c.cmd, UPR_LINK_CAN);
    } else {
        can_param_set(can, data);
    }
}

static const upr_link_ops_t CAN_OPS = {
    .torque = can_torque,
    .status = can_status,
    .heartbeat = can_heartbeat,
    .fault = can_heartbeat, /* the HEARTBEAT carries the cause */
    .text = NULL,           /* no room for text on the bus: MAVLink's STATUSTEXT carries it */
    .param_value = can_param_value,
};

void upr_link_can_init(upr_link_can_t *can, upr_app_t *app)
{
    unsigned i;
    memset(can, 0, sizeof *can);
    can->app = app;
    for (i = 0u; i < (unsigned)UPR_CAN_RX_COUNT; i++) {
        upr_e2e_rx_init(&can->e2e_rx[i], (uint8_t)UPR_E2E_MAX_DELTA_DEFAULT);
    }
    upr_app_attach(app, UPR_LINK_CAN, &CAN_OPS, can);
    upr_app_attach_e2e(app, can->e2e_rx, (uint8_t)UPR_CAN_RX_COUNT); /* MAX_DELTA_CTR, and the health report */
}
