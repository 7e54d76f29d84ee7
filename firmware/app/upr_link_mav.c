/* Upright firmware: the MAVLink link; see upr_link_mav.h.
 *
 * Over 400 lines on purpose: mavgen's packing and CRC helpers are static in
 * its headers, so every unit that encodes a MAVLink message carries its own
 * copy of them. The FTP answer alone in a unit of its own cost 1.3 KB of the
 * micro:bit's flash; one unit for the link keeps one copy. */
#include "upr_link_mav.h"

#include <stddef.h>
#include <string.h>

#include "upr_app_internal.h"

#define TELEMETRY_PERIOD_US 100000u

static void mav_send(upr_link_mav_t *mav)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, &mav->tx);
    upr_hal_serial_write(buf, n);
}

/* The core's levels as STATUSTEXT severities. */
static const uint8_t SEVERITY[] = {
    [UPR_LEVEL_CRITICAL] = MAV_SEVERITY_CRITICAL,
    [UPR_LEVEL_ERROR] = MAV_SEVERITY_ERROR,
    [UPR_LEVEL_WARNING] = MAV_SEVERITY_WARNING,
    [UPR_LEVEL_INFO] = MAV_SEVERITY_INFO,
};

static void statustext(upr_link_mav_t *mav, uint8_t severity, const char *text)
{
    char t[50];
    if (!mav->app->heard[UPR_LINK_MAV]) {
        return;
    }
    /* MAVLink's text is NUL-padded, and unterminated when all 50 are used */
    memset(t, 0, sizeof t);
    memcpy(t, text, upr_fmt_strnlen(text, sizeof t));
    mav->statustext_id++;
    (void)mavlink_msg_statustext_pack_status(mav->sysid, mav->compid, &mav->tx_status, &mav->tx, severity, t, 0u, 0u);
    mav_send(mav);
}

static void mav_text(void *self, upr_level_t level, const char *text)
{
    statustext((upr_link_mav_t *)self, SEVERITY[level], text);
}

/* MAVLink FTP, as a node without files answers it (the payload's header:
 * seq 0-1, session 2, opcode 3, size 4, req_opcode 5, burst_complete 6,
 * offset 8-11, data from 12). */
enum { FTP_TERMINATE = 1, FTP_RESET = 2, FTP_READ = 5, FTP_WRITE = 7, FTP_BURST = 15, FTP_ACK = 128, FTP_NAK = 129 };
enum { FTP_ERR_INVALID_SESSION = 4, FTP_ERR_FILE_NOT_FOUND = 10 };

#if defined(__GNUC__)
#define MAV_COLD static __attribute__((noinline, cold))
#else
#define MAV_COLD static
#endif

/* Not inlined: its frame (the request and the reply, about 500 B) is paid on
 * this path only, not by the dispatch that every sample goes through. */
MAV_COLD void ftp_request(upr_link_mav_t *mav, const mavlink_message_t *msg)
{
    mavlink_file_transfer_protocol_t in;
    uint8_t p[251];
    uint8_t op;
    uint16_t seq;
    mavlink_msg_file_transfer_protocol_decode(msg, &in);
    op = in.payload[3];
    if (!((in.target_system == 0u || in.target_system == mav->sysid) && op != FTP_ACK && op != FTP_NAK)) {
        return; /* another system's, or an answer */
    }
    seq = (uint16_t)(in.payload[0] | (in.payload[1] << 8));
    memset(p, 0, sizeof p);
    p[0] = (uint8_t)((seq + 1u) & 0xFFu);
    p[1] = (uint8_t)((seq + 1u) >> 8);
    p[2] = in.payload[2];
    p[5] = op;
    if (op == FTP_TERMINATE || op == FTP_RESET) {
        p[3] = FTP_ACK; /* no sessions: nothing to end */
    } else {
        p[3] = FTP_NAK;
        p[4] = 1u;
        p[12] =
            (op == FTP_READ || op == FTP_WRITE || op == FTP_BURST) ? FTP_ERR_INVALID_SESSION : FTP_ERR_FILE_NOT_FOUND;
    }
    (void)mavlink_msg_file_transfer_protocol_pack_status(mav->sysid, mav->compid, &mav->tx_status, &mav->tx, 0u,
                                                         msg->sysid, msg->compid, p);
    mav_send(mav);
}

/* Little-endian stores into a frame's payload (MAVLink's byte order): on
 * ARMv6-M, which has no unaligned access, byte by byte (a memcpy there is a
 * call of newlib's byte loop); elsewhere one unaligned store (the cores this
 * runs on are little-endian: upr_mav_tx_frame frames only then). */
static void put_u32(uint8_t *p, uint32_t v)
{
#if defined(__ARM_ARCH_6M__)
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
#else
    memcpy(p, &v, sizeof v);
#endif
}

static void put_f32(uint8_t *p, float v)
{
    uint32_t b;
    memcpy(&b, &v, sizeof b); /* constant size, aligned: a register move, not a call */
    put_u32(p, b);
}

/* where UPR_SENSOR_SAMPLE carries its four cells (its struct is the payload, in wire order) */
#define LOADCELL_OFFSET offsetof(mavlink_upr_sensor_sample_t, loadcell_count)

/* Every sample's reply, so framed here, not by mavgen's pack (a copy into
 * its message, a CRC call a byte, another copy out): the generated struct is
 * the payload, in wire order, and upr_mav_tx_frame frames it. mavgen still
 * frames it when the link signs (or on a big-endian core). */
static void mav_torque(void *self)
{
    upr_link_mav_t *mav = (upr_link_mav_t *)self;
    const upr_app_t *app = mav->app;
    const upr_app_out_t *o = &app->out;
    const uint32_t tick = app->cfg.sim_clock ? app->sim_tick : 0u;
    float tau_theta, tau_force;
    upr_variant_parts(o, &tau_theta, &tau_force);
#if !MAVLINK_NEED_BYTE_SWAP
    uint8_t buf[MAVLINK_NUM_NON_PAYLOAD_BYTES + MAVLINK_MSG_ID_UPR_TORQUE_LEN];
    uint8_t *const p = &buf[MAVLINK_NUM_HEADER_BYTES];
    uint16_t n;
    /* the payload in wire order (mavlink_upr_torque_t's, little-endian), each
     * field stored where it goes: a struct copy on a Cortex-M0 is a call of
     * newlib's memcpy, a byte loop */
    put_u32(&p[offsetof(mavlink_upr_torque_t, sample_idx)], app->sample.idx);
    put_f32(&p[offsetof(mavlink_upr_torque_t, tau_nm)], app->motor_nm);
    put_f32(&p[offsetof(mavlink_upr_torque_t, tau_theta_nm)], tau_theta);
    put_f32(&p[offsetof(mavlink_upr_torque_t, tau_force_nm)], tau_force);
    {
        const uint16_t flags = upr_app_telemetry_flags(app);
        p[offsetof(mavlink_upr_torque_t, flags)] = (uint8_t)flags;
        p[offsetof(mavlink_upr_torque_t, flags) + 1u] = (uint8_t)(flags >> 8);
    }
    p[offsetof(mavlink_upr_torque_t, state)] = (uint8_t)app->state;
    put_u32(&p[offsetof(mavlink_upr_torque_t, tick)], tick);
    n = upr_mav_tx_frame(buf, &mav->tx_status, mav->sysid, mav->compid, MAVLINK_MSG_ID_UPR_TORQUE,
                         MAVLINK_MSG_ID_UPR_TORQUE_LEN, MAVLINK_MSG_ID_UPR_TORQUE_CRC);
    if (n != 0u) {
        upr_hal_serial_write(buf, n);
        return;
    }
#endif
    (void)mavlink_msg_upr_torque_pack_status(mav->sysid, mav->compid, &mav->tx_status, &mav->tx, app->sample.idx,
                                             app->motor_nm, tau_theta, tau_force, upr_app_telemetry_flags(app),
                                             (uint8_t)app->state, tick);
    mav_send(mav);
}

/* UPR_HEALTH now (at every FAULT: the cause, before the node may go silent). */
static void mav_health(void *self, uint32_t now)
{
    upr_link_mav_t *mav = (upr_link_mav_t *)self;
    const upr_app_t *app = mav->app;
    const upr_health_t *h = &app->health;
    uint32_t st[UPR_E2E_STATUS_COUNT];
    unsigned k, c;
    uint8_t invalid = 0u;
    if (!app->heard[UPR_LINK_MAV]) {
        return;
    }
    for (c = 0u; c < (unsigned)UPR_E2E_STATUS_COUNT; c++) {
        st[c] = 0u;
        for (k = 0u; k < app->e2e_rx_count; k++) {
            st[c] += app->e2e_rx[k].count[c];
        }
    }
    for (k = 0u; k < app->e2e_rx_count; k++) {
        invalid = (uint8_t)(invalid | (app->e2e_rx[k].invalid ? (1u << k) : 0u));
    }
    (void)mavlink_msg_upr_health_pack_status(
        mav->sysid, mav->compid, &mav->tx_status, &mav->tx, upr_elapsed(now, app->boot_us) / 1000u, st[UPR_E2E_OK],
        st[UPR_E2E_OK_SOME_LOST], st[UPR_E2E_REPEATED], st[UPR_E2E_WRONG_SEQUENCE], st[UPR_E2E_ERROR], h->rej_range,
        h->rej_glitch, h->stale_events, h->overruns, h->max_gap_us, upr_elapsed(h->last_valid_us, app->boot_us) / 1000u,
        h->unhandled, h->gaps, h->can_error_passive, h->can_bus_off, h->rej_signature, h->rej_age, mav->lost,
        (uint8_t)app->fault, (uint8_t)app->state, (uint8_t)app->can_bus, invalid);
    mav_send(mav);
}

/* UPR_TELEMETRY and UPR_HEALTH at their period, once heard. */
static void mav_telemetry(void *self, uint32_t now)
{
    upr_link_mav_t *mav = (upr_link_mav_t *)self;
    upr_app_t *app = mav->app;
    if (app->heard[UPR_LINK_MAV] && upr_elapsed(now, app->last_telemetry_us) >= TELEMETRY_PERIOD_US) {
        const uint32_t *r = app->rejects[UPR_LINK_MAV];
        app->last_telemetry_us = now;
        (void)mavlink_msg_upr_telemetry_pack_status(
            mav->sysid, mav->compid, &mav->tx_status, &mav->tx, upr_elapsed(now, app->boot_us) / 1000u,
            upr_variant_tau_f_ns(&app->out, app->cfg.period_us), upr_variant_theta_dot(&app->out), app->samples_ok,
            r[UPR_REJ_UNKNOWN], r[UPR_REJ_LENGTH], r[UPR_REJ_CRC], r[UPR_REJ_SEQ], upr_app_telemetry_flags(app),
            (uint8_t)app->state, (uint8_t)app->fault);
        mav_send(mav);
        mav_health(mav, now);
    }
}

/* MAV_AUTOPILOT_GENERIC: the node is the device's controller, the component a
 * ground station targets for its parameters. MAVProxy and QGroundControl take a
 * MAV_AUTOPILOT_INVALID heartbeat for a peripheral (a camera, a gimbal) and
 * never make it their target, so a plain `param show` found nothing. */
static void mav_heartbeat(void *self, uint32_t now)
{
    upr_link_mav_t *mav = (upr_link_mav_t *)self;
    const upr_app_t *app = mav->app;
    const uint8_t st = app->state == UPR_STATE_ACTIVE  ? MAV_STATE_ACTIVE
                       : app->state == UPR_STATE_FAULT ? MAV_STATE_CRITICAL
                                                       : MAV_STATE_STANDBY;
    (void)mavlink_msg_heartbeat_pack_status(
        mav->sysid, mav->compid, &mav->tx_status, &mav->tx, MAV_TYPE_GENERIC, MAV_AUTOPILOT_GENERIC,
        app->state == UPR_STATE_ACTIVE ? MAV_MODE_FLAG_SAFETY_ARMED : 0u, (uint32_t)app->state, st);
    mav_send(mav);
    (void)now;
}

static void param_value(upr_link_mav_t *mav, unsigned i, float value)
{
    char id[16];
    size_t k;
    const char *name = upr_param_name(i);
    memset(id, 0, sizeof id);
    for (k = 0u; k < sizeof id && name[k] != '\0'; k++) {
        id[k] = name[k];
    }
    (void)mavlink_msg_param_value_pack_status(mav->sysid, mav->compid, &mav->tx_status, &mav->tx, id, value,
                                              MAV_PARAM_TYPE_REAL32, (uint16_t)UPR_P_COUNT, (uint16_t)i);
    mav_send(mav);
}

static void mav_param_value(void *self, unsigned index, float value, bool accepted)
{
    (void)accepted; /* PARAM_VALUE has no such field: a refusal is a STATUSTEXT */
    param_value((upr_link_mav_t *)self, index, value);
}

/* One case per message the node handles; long because the dispatch stays
 * in one switch, each case short. */
static void on_mav_message(upr_link_mav_t *mav, const mavlink_message_t *msg)
{
    upr_app_t *app = mav->app;
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE: {
        /* read in place by mavgen's getters (the payload is zero-filled past
         * a trimmed frame's end); every field named, so no memset */
        uint16_t ch[4];
#if defined(__ARM_ARCH_6M__)
        {
            /* the cells byte by byte: mavgen's array getter is a memcpy, on ARMv6-M a call */
            const uint8_t *pl = (const uint8_t *)_MAV_PAYLOAD(msg) + LOADCELL_OFFSET;
            unsigned c;
            for (c = 0u; c < 4u; c++) {
                ch[c] = (uint16_t)(pl[2u * c] | (pl[2u * c + 1u] << 8));
            }
        }
#else
        (void)mavlink_msg_upr_sensor_sample_get_loadcell_count(msg, ch);
#endif
        {
            const upr_sample_t s = {
                .valid = false,
                .idx = mavlink_msg_upr_sensor_sample_get_sample_idx(msg),
                .enc = mavlink_msg_upr_sensor_sample_get_encoder_count(msg),
                .ch = { ch[0], ch[1], ch[2], ch[3] },
                .n_ch = 4u,
                .sum_toe = (int32_t)ch[0] + (int32_t)ch[2],
                .sum_heel = (int32_t)ch[1] + (int32_t)ch[3],
                .age_us = mavlink_msg_upr_sensor_sample_get_age_us(msg),
                .rx_us = 0u,
                .link = UPR_LINK_MAV,
            };
            upr_app_on_sample(app, &s);
        }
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
            param_value(mav, i, app->param[i]);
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
            param_value(mav, (unsigned)i, app->param[i]);
        } else {
            statustext(mav, MAV_SEVERITY_WARNING, "PARAM_REQUEST_READ: unknown parameter");
        }
        break;
    }
    case MAVLINK_MSG_ID_PARAM_SET: {
        mavlink_param_set_t m;
        char id[17];
        char why[UPR_WHY_LEN];
        int i;
        mavlink_msg_param_set_decode(msg, &m);
        memcpy(id, m.param_id, 16);
        id[16] = '\0';
        i = upr_app_param_index(id);
        if (!upr_app_param_set(app, id, m.param_value, why)) {
            char t[51];
            size_t n = upr_fmt_str(t, 0u, sizeof t, id);
            n = upr_fmt_str(t, n, sizeof t, " refused: ");
            (void)upr_fmt_str(t, n, sizeof t, why);
            statustext(mav, MAV_SEVERITY_ERROR, t);
        }
        if (i >= 0) {
            /* the value in force, old or new (staged, during a push) */
            param_value(mav, (unsigned)i, app->staging ? app->staged[i] : app->param[i]);
        }
        break;
    }
    case MAVLINK_MSG_ID_FILE_TRANSFER_PROTOCOL: {
        ftp_request(mav, msg);
        break;
    }
    case MAVLINK_MSG_ID_UPR_SIM_TICK: {
        mavlink_upr_sim_tick_t m;
        if (!app->cfg.sim_clock) {
            app->health.unhandled++; /* a robot's clock is its own */
            break;
        }
        mavlink_msg_upr_sim_tick_decode(msg, &m);
        upr_app_sim_tick(app, (uint32_t)m.time_us, m.tick);
        upr_app_send_torque(app, UPR_LINK_MAV); /* the motor command in force at this tick */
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
static uint8_t mav_peer_last(upr_link_mav_t *mav, bool *fresh)
{
    const uint8_t sys = mav->msg.sysid, comp = mav->msg.compid;
    unsigned i;
    uint8_t last;
    for (i = 0u; i < (unsigned)UPR_MAV_PEERS; i++) {
        if (mav->peer[i].used && mav->peer[i].sysid == sys && mav->peer[i].compid == comp) {
            break;
        }
    }
    if (i == (unsigned)UPR_MAV_PEERS) {
        i = mav->peer_next;
        mav->peer_next = (uint8_t)((mav->peer_next + 1u) % (unsigned)UPR_MAV_PEERS);
        mav->peer[i].used = true;
        mav->peer[i].sysid = sys;
        mav->peer[i].compid = comp;
        *fresh = true;
    }
    last = mav->peer[i].last_seq;
    mav->peer[i].last_seq = mav->msg.seq;
    return last;
}

/* With signing on, what may still come unsigned: nothing that changes the node. */
bool upr_link_mav_accepts_unsigned(const mavlink_status_t *status, uint32_t msgid)
{
    (void)status;
    return msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE || msgid == MAVLINK_MSG_ID_UPR_SIM_TICK ||
           msgid == MAVLINK_MSG_ID_HEARTBEAT || msgid == MAVLINK_MSG_ID_PARAM_REQUEST_LIST ||
           msgid == MAVLINK_MSG_ID_PARAM_REQUEST_READ;
}

void upr_link_mav_set_signing_key(upr_link_mav_t *mav, const uint8_t key[32])
{
    if (key == NULL) {
        mav->rx_status.signing = NULL;
        mav->rx_status.signing_streams = NULL;
        mav->tx_status.signing = NULL;
        return;
    }
    memset(&mav->signing, 0, sizeof mav->signing);
    memset(&mav->streams, 0, sizeof mav->streams);
    memcpy(mav->signing.secret_key, key, sizeof mav->signing.secret_key);
    mav->signing.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
    mav->signing.accept_unsigned_callback = upr_link_mav_accepts_unsigned;
    /* no clock of the wall: the timestamp starts at 0 and follows the newest signed frame heard */
    mav->rx_status.signing = &mav->signing;
    mav->rx_status.signing_streams = &mav->streams;
    mav->tx_status.signing = &mav->signing;
}

/* One complete frame from the scanner: reject it with its cause, or take it. */
static void mav_frame(upr_link_mav_t *mav, uint8_t r, const mavlink_msg_entry_t *e)
{
    upr_app_t *app = mav->app;
    uint32_t *rej = app->rejects[UPR_LINK_MAV];
    if (e == NULL) {
        rej[UPR_REJ_UNKNOWN]++;
    } else if (mav->msg.len > e->max_msg_len) {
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
        const uint8_t seq = mav->msg.seq;
        bool fresh = false;
        const uint8_t gap = (uint8_t)(seq - (uint8_t)(mav_peer_last(mav, &fresh) + 1u));
        const bool sample = mav->msg.msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE;
        if (!fresh && gap != 0u && sample) {
            rej[UPR_REJ_SEQ]++;
        } else {
            if (!fresh && gap != 0u && gap < 128u) {
                mav->lost += gap;
            }
            app->heard[UPR_LINK_MAV] = true;
            on_mav_message(mav, &mav->msg);
        }
    }
}

void upr_link_mav_rx(upr_link_mav_t *mav, const uint8_t *data, size_t len)
{
    size_t k = 0u;
    while (k < len) {
        uint8_t r;
        const mavlink_msg_entry_t *e;
        k += upr_mav_rx_feed(&mav->rx, &mav->rx_status, &data[k], len - k, &mav->msg, &r, &e);
        /* A bad frame is consumed whole: hunting resumes after its last byte
         * (as mavgen's mavlink_frame_char_buffer, not mavlink_parse_char, which
         * re-reads that byte as a start byte: a CRC byte of 0xFD would swallow
         * the next frame). */
        if (r != MAVLINK_FRAMING_INCOMPLETE) {
            mav_frame(mav, r, e);
        }
    }
}

static const upr_link_ops_t MAV_OPS = {
    .torque = mav_torque,
    .status = mav_telemetry,
    .heartbeat = mav_heartbeat,
    .fault = mav_health,
    .text = mav_text,
    .param_value = mav_param_value,
};

void upr_link_mav_init(upr_link_mav_t *mav, upr_app_t *app, uint8_t sysid, uint8_t compid)
{
    memset(mav, 0, sizeof *mav);
    mav->app = app;
    mav->sysid = sysid;
    mav->compid = compid;
    upr_app_attach(app, UPR_LINK_MAV, &MAV_OPS, mav);
}
