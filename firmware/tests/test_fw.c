/* Firmware tests (cmocka): codecs, E2E, the state machine, the watchdog,
 * the fault latch and its clearing rule, refusal of unsafe gains, and the
 * reject counters. Built twice: fixed-point (default) and -DUPR_APP_F32. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fake_hal.h"
#include "mav_frame_diff.h"
#include "upr_node.h"
#include "upr_can_meta.h"
#include "upright.h"

static upr_node_t node;
static uint8_t cnt_a, cnt_b, cnt_c, cnt_d, cnt_t, mav_seq;

#define CPR  102400
#define PI_D 3.14159265358979323846
#define ZERO 32768
#define NPC  (20.0 / 32768.0)

static int32_t enc_of(double theta)
{
    return (int32_t)lround(theta / (2 * PI_D / CPR));
}

/* A cell's count, clamped to the ADC's range (20 N and more: the high rail). */
static uint16_t lc_of(double f_n)
{
    const long c = lround(f_n / NPC + ZERO);
    return (uint16_t)(c < 0 ? 0 : c > 65535 ? 65535 : c);
}

/* Two cells as SENSOR sums them: the DBC's rails for a cell at its rail. */
static int16_t sum_raw(uint16_t c0, uint16_t c1)
{
    const int32_t v = (int32_t)c0 + (int32_t)c1 - 65536;
    if (c0 == 0u || c1 == 0u || v < -32768) {
        return INT16_MIN;
    }
    if (c0 == 65535u || c1 == 65535u || v > 32767) {
        return INT16_MAX;
    }
    return (int16_t)v;
}

static void setup_app(int lockstep)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    cfg.lockstep = lockstep != 0;
    fake_hal_reset();
    upr_node_init(&node, &cfg);
    cnt_a = cnt_b = cnt_c = cnt_d = cnt_t = 0;
    mav_seq = 0;
}

/* A SENSOR frame: the forces as sums of two equal cells, the next counter. */
static void sensor_frame(double theta, double ft, double fh, uint8_t f[8])
{
    struct upright_sensor_t m;
    upright_sensor_init(&m);
    m.enc_count = (int16_t)enc_of(theta);
    m.ft_sum = sum_raw(lc_of(ft / 2), lc_of(ft / 2));
    m.fh_sum = sum_raw(lc_of(fh / 2), lc_of(fh / 2));
    upright_sensor_pack(f, &m, 8);
    upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, cnt_a, f, UPR_CAN_SENSOR_DLC);
    cnt_a = (uint8_t)((cnt_a + 1) % 15);
}

/* The per-cell diagnostic frames: cells 1, 2 (pair 0) or 3, 4 (pair 1). */
static void cells_frame(int pair, uint16_t c0, uint16_t c1, uint8_t f[8])
{
    memset(f, 0, 8);
    if (pair == 0) {
        struct upright_sensor_cells_a_t m;
        upright_sensor_cells_a_init(&m);
        m.lc1_count = c0;
        m.lc2_count = c1;
        upright_sensor_cells_a_pack(f, &m, 8);
        upr_e2e_protect(UPR_CAN_SENSOR_CELLS_A_DATA_ID, cnt_b, f, UPR_CAN_SENSOR_CELLS_A_DLC);
        cnt_b = (uint8_t)((cnt_b + 1) % 15);
    } else {
        struct upright_sensor_cells_b_t m;
        upright_sensor_cells_b_init(&m);
        m.lc3_count = c0;
        m.lc4_count = c1;
        upright_sensor_cells_b_pack(f, &m, 8);
        upr_e2e_protect(UPR_CAN_SENSOR_CELLS_B_DATA_ID, cnt_d, f, UPR_CAN_SENSOR_CELLS_B_DLC);
        cnt_d = (uint8_t)((cnt_d + 1) % 15);
    }
}

static void can_cells(int pair, uint16_t c0, uint16_t c1)
{
    uint8_t f[8];
    cells_frame(pair, c0, c1, f);
    upr_link_can_rx(&node.can, pair == 0 ? UPR_CAN_SENSOR_CELLS_A_ID : UPR_CAN_SENSOR_CELLS_B_ID, f,
                    pair == 0 ? UPR_CAN_SENSOR_CELLS_A_DLC : UPR_CAN_SENSOR_CELLS_B_DLC);
}

/* One sample over CAN, then 1 ms passes. */
static void can_sample(double theta, double ft, double fh)
{
    uint8_t f[8];
    sensor_frame(theta, ft, fh, f);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, f, 8);
    upr_app_poll(&node.app);
    g_hal.now_us += 1000u;
}

static void can_command(uint8_t cmd)
{
    struct upright_command_t m;
    uint8_t f[8];
    upright_command_init(&m);
    m.cmd = cmd;
    upright_command_pack(f, &m, 8);
    upr_e2e_protect(UPR_CAN_COMMAND_DATA_ID, cnt_c, f, 8);
    cnt_c = (uint8_t)((cnt_c + 1) % 15);
    upr_link_can_rx(&node.can, UPR_CAN_COMMAND_ID, f, 8);
}

/* A lockstep node that has heard one sample over CAN and is ACTIVE. */
static void setup_armed(void)
{
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
}

static size_t count_id(uint16_t id)
{
    size_t i, n = 0;
    for (i = 0; i < g_hal.nframes; i++) {
        n += g_hal.frames[i].id == id;
    }
    return n;
}

static const fake_frame_t *last_id(uint16_t id)
{
    size_t i;
    for (i = g_hal.nframes; i-- > 0;) {
        if (g_hal.frames[i].id == id) {
            return &g_hal.frames[i];
        }
    }
    return NULL;
}

static uint32_t total_rejects(void)
{
    uint32_t t = 0;
    int i;
    for (i = 0; i < UPR_REJ_COUNT; i++) {
        t += node.app.rejects[UPR_LINK_CAN][i];
    }
    return t;
}

/* ------------------------------------------------------------ codecs and E2E */

/* The table-driven CRC against the bitwise definition, for every CRC state
 * and every byte. */
static void test_crc8_table_matches_the_polynomial(void **s)
{
    unsigned crc, byte, b;
    (void)s;
    for (crc = 0u; crc < 256u; crc++) {
        for (byte = 0u; byte < 256u; byte++) {
            const uint8_t data = (uint8_t)byte;
            uint8_t want = (uint8_t)(crc ^ byte);
            for (b = 0u; b < 8u; b++) {
                want = (uint8_t)((want & 0x80u) ? (uint8_t)((want << 1) ^ 0x1Du) : (uint8_t)(want << 1));
            }
            assert_int_equal(upr_crc8_j1850_update((uint8_t)crc, &data, 1u), want);
        }
    }
}

static void test_crc8_check_value(void **s)
{
    (void)s;
    assert_int_equal(upr_crc8_j1850((const uint8_t *)"123456789", 9), 0x4B); /* CRC-8/SAE-J1850 check */
}

/* ------------------------------------------------------------ MAVLink framing */

/* The CRC-16/MCRF4XX tables against mavgen's bitwise crc_accumulate: every
 * entry, and buffers of every length to 300 from random states. */
static void test_crc16_matches_mavgens(void **s)
{
    uint8_t buf[300];
    unsigned i, n;
    uint32_t x = 12345u;
    (void)s;
    for (i = 0u; i < 256u; i++) {
        uint16_t want = (uint16_t)i;
        crc_accumulate(0u, &want);
        assert_int_equal(upr_crc16_table[i], want);
    }
    for (i = 0u; i < sizeof buf; i++) {
        x = x * 1664525u + 1013904223u;
        buf[i] = (uint8_t)(x >> 24);
    }
    for (n = 0u; n <= sizeof buf; n++) {
        uint16_t want;
        const uint16_t init = (uint16_t)(n * 2654435761u >> 16);
        want = init;
        crc_accumulate_buffer(&want, (const char *)buf, (uint16_t)n);
        assert_int_equal(upr_crc16_mcrf4xx(init, buf, n), want);
    }
    assert_int_equal(upr_crc16_mcrf4xx(X25_INIT_CRC, (const uint8_t *)"123456789", 9u), 0x6F91); /* check value */
}

static uint32_t rng_state;
static uint32_t rng(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return rng_state >> 8;
}

/* A stream such as a link delivers: frames of the node's messages, of an
 * unknown one, MAVLink 1 and 2, signed with key or not, short (trimmed) or
 * full, between noise that holds start bytes; then damaged: bits flipped,
 * bytes dropped or inserted, a frame's incompatibility flags set to one
 * the node does not know. */
static size_t mav_stream(uint8_t *out, size_t cap, const uint8_t *key)
{
    static const uint32_t ids[] = {
        MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE,  MAVLINK_MSG_ID_UPR_COMMAND,
        MAVLINK_MSG_ID_PARAM_SET,          MAVLINK_MSG_ID_PARAM_REQUEST_READ,
        MAVLINK_MSG_ID_PARAM_REQUEST_LIST, MAVLINK_MSG_ID_HEARTBEAT,
        MAVLINK_MSG_ID_UPR_TORQUE,         MAVLINK_MSG_ID_STATUSTEXT,
        MAVLINK_MSG_ID_UPR_SIM_TICK,       MAVLINK_MSG_ID_FILE_TRANSFER_PROTOCOL,
    };
    mavlink_status_t tx;
    mavlink_signing_t sg;
    size_t n = 0u, f;
    const size_t frames = 1u + rng() % 6u;
    memset(&tx, 0, sizeof tx);
    memset(&sg, 0, sizeof sg);
    sg.timestamp = 1000u + rng() % 3u;
    if (key != NULL) {
        memcpy(sg.secret_key, key, sizeof sg.secret_key);
        if (rng() % 4u == 0u) {
            sg.secret_key[rng() % 32u] ^= 0x10u; /* a sender with another key */
        }
        sg.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
    }
    for (f = 0u; f < frames; f++) {
        const unsigned kind = rng() % 8u;
        if (kind == 0u) { /* noise, start bytes likely */
            const size_t k = rng() % 24u;
            size_t i;
            for (i = 0u; i < k && n < cap; i++) {
                const uint32_t r = rng();
                out[n++] = (r & 3u) == 0u ? MAVLINK_STX : (r & 3u) == 1u ? MAVLINK_STX_MAVLINK1 : (uint8_t)(r >> 8);
            }
        } else {
            uint8_t buf[MAVLINK_MAX_PACKET_LEN];
            mavlink_message_t m;
            const uint32_t id = ids[rng() % (sizeof ids / sizeof ids[0])];
            const mavlink_msg_entry_t *e = mavlink_get_msg_entry(id);
            size_t i, len;
            uint16_t k;
            memset(&m, 0, sizeof m);
            len = e->max_msg_len;
            for (i = 0u; i < len; i++) {
                _MAV_PAYLOAD_NON_CONST(&m)[i] = (char)(rng() % 3u == 0u ? 0u : rng());
            }
            if (rng() % 2u == 0u) { /* trailing zeros: a trimmed frame */
                const size_t z = rng() % (len + 1u);
                memset(&_MAV_PAYLOAD_NON_CONST(&m)[len - z], 0, z);
            }
            m.msgid = kind == 1u ? 40000u + rng() % 8u : id; /* 40000..: no such message */
            tx.flags = kind == 2u ? MAVLINK_STATUS_FLAG_OUT_MAVLINK1 : 0u;
            tx.signing = (key != NULL && rng() % 2u == 0u) ? &sg : NULL; /* unknown ids signed too */
            if (kind == 2u && m.msgid > 255u) {
                m.msgid = MAVLINK_MSG_ID_HEARTBEAT; /* MAVLink 1 carries 8-bit ids */
                e = mavlink_get_msg_entry(m.msgid);
            }
            (void)mavlink_finalize_message_buffer(&m, (uint8_t)(1u + rng() % 3u), 0, &tx, e->min_msg_len,
                                                  e->max_msg_len, e->crc_extra);
            if (rng() % 8u == 0u) {
                tx.current_tx_seq = (uint8_t)rng();
            }
            k = mavlink_msg_to_send_buffer(buf, &m);
            if (kind == 3u && rng() % 3u == 0u && buf[0] == MAVLINK_STX) {
                buf[2] = (uint8_t)(buf[2] | 0x02u); /* an unknown incompatibility flag */
            }
            for (i = 0u; i < k && n < cap; i++) {
                out[n++] = buf[i];
            }
        }
    }
    /* damage */
    if (n > 0u) {
        const unsigned d = rng() % 6u;
        if (d == 0u) {
            out[rng() % n] ^= (uint8_t)(1u << (rng() % 8u));
        } else if (d == 1u) {
            const size_t at = rng() % n;
            memmove(&out[at], &out[at + 1u], n - at - 1u);
            n--;
        } else if (d == 2u && n < cap) {
            const size_t at = rng() % n;
            memmove(&out[at + 1u], &out[at], n - at);
            out[at] = rng() % 2u ? MAVLINK_STX : (uint8_t)rng();
            n++;
        } else if (d == 3u) {
            n -= rng() % (n < 12u ? n : 12u); /* cut short */
        }
    }
    return n;
}

/* The scanner against mavgen's parser on 20,000 streams, each read whole,
 * a byte at a time and in random cuts, with and without signing. It must
 * also meet every outcome: frames good, bad by CRC, unknown, refused for
 * their signature, MAVLink 1, and signed. */
static void test_mav_scanner_matches_mavgens_parser(void **s)
{
    static uint8_t data[4096];
    static mav_diff_frame_t frames[4096 / 8 + 8];
    uint8_t key[32];
    uint16_t cuts[16];
    unsigned trial, i;
    unsigned long seen[4] = { 0u, 0u, 0u, 0u }, v1 = 0u, signed_ok = 0u, total = 0u;
    char why[200];
    (void)s;
    rng_state = 7u;
    for (i = 0u; i < sizeof key; i++) {
        key[i] = (uint8_t)(i * 7u + 1u);
    }
    for (trial = 0u; trial < 20000u; trial++) {
        const uint8_t *k = trial % 2u == 0u ? NULL : key;
        const size_t n = mav_stream(data, sizeof data, k);
        const uint16_t one = 1u;
        size_t f;
        long got;
        for (i = 0u; i < sizeof cuts / sizeof cuts[0]; i++) {
            cuts[i] = (uint16_t)(1u + rng() % 70u);
        }
        got = mav_frame_diff(data, n, NULL, 0u, k, frames, sizeof frames / sizeof frames[0], why, sizeof why);
        if (got < 0) {
            fail_msg("trial %u, one read: %s", trial, why);
        }
        for (f = 0u; f < (size_t)got; f++) {
            seen[frames[f].result & 3u]++;
            v1 += frames[f].msg.magic == MAVLINK_STX_MAVLINK1;
            signed_ok += frames[f].result == MAVLINK_FRAMING_OK && (frames[f].msg.incompat_flags & 1u) != 0u;
        }
        total += (unsigned long)got;
        if (mav_frame_diff(data, n, &one, 1u, k, frames, sizeof frames / sizeof frames[0], why, sizeof why) != got) {
            fail_msg("trial %u, a byte a read: %s", trial, why);
        }
        if (mav_frame_diff(data, n, cuts, sizeof cuts / sizeof cuts[0], k, frames, sizeof frames / sizeof frames[0],
                           why, sizeof why) != got) {
            fail_msg("trial %u, random cuts: %s", trial, why);
        }
    }
    print_message("scanner vs mavgen: %lu frames: %lu good, %lu bad CRC, %lu bad signature; %lu MAVLink 1, %lu "
                  "signed and good\n",
                  total, seen[MAVLINK_FRAMING_OK], seen[MAVLINK_FRAMING_BAD_CRC], seen[MAVLINK_FRAMING_BAD_SIGNATURE],
                  v1, signed_ok);
    assert_true(seen[MAVLINK_FRAMING_OK] > 1000u);
    assert_true(seen[MAVLINK_FRAMING_BAD_CRC] > 1000u);
    assert_true(seen[MAVLINK_FRAMING_BAD_SIGNATURE] > 100u);
    assert_true(v1 > 100u && signed_ok > 100u);
}

/* The transmit framer gives mavgen's bytes for UPR_TORQUE payloads of any
 * content (trailing zeros trimmed as mavgen trims them), and steps aside
 * when the link signs or speaks MAVLink 1. */
static void test_mav_tx_frame_matches_mavgens(void **s)
{
    unsigned trial, i;
    (void)s;
    rng_state = 99u;
    for (trial = 0u; trial < 2000u; trial++) {
        uint8_t mine[MAVLINK_NUM_NON_PAYLOAD_BYTES + MAVLINK_MSG_ID_UPR_TORQUE_LEN];
        uint8_t want[MAVLINK_MAX_PACKET_LEN];
        mavlink_status_t a, b;
        mavlink_message_t m;
        uint16_t n, wn;
        const size_t zeros = rng() % (MAVLINK_MSG_ID_UPR_TORQUE_LEN + 1u);
        memset(&a, 0, sizeof a);
        a.current_tx_seq = (uint8_t)rng();
        b = a;
        memset(&m, 0, sizeof m);
        for (i = 0u; i < MAVLINK_MSG_ID_UPR_TORQUE_LEN; i++) {
            mine[MAVLINK_NUM_HEADER_BYTES + i] =
                i + zeros >= MAVLINK_MSG_ID_UPR_TORQUE_LEN ? 0u : (uint8_t)(rng() % 4u == 0u ? 0u : rng());
        }
        memcpy(_MAV_PAYLOAD_NON_CONST(&m), &mine[MAVLINK_NUM_HEADER_BYTES], MAVLINK_MSG_ID_UPR_TORQUE_LEN);
        m.msgid = MAVLINK_MSG_ID_UPR_TORQUE;
        n = upr_mav_tx_frame(mine, &a, 7u, 3u, MAVLINK_MSG_ID_UPR_TORQUE, MAVLINK_MSG_ID_UPR_TORQUE_LEN,
                             MAVLINK_MSG_ID_UPR_TORQUE_CRC);
        (void)mavlink_finalize_message_buffer(&m, 7u, 3u, &b, MAVLINK_MSG_ID_UPR_TORQUE_MIN_LEN,
                                              MAVLINK_MSG_ID_UPR_TORQUE_LEN, MAVLINK_MSG_ID_UPR_TORQUE_CRC);
        wn = mavlink_msg_to_send_buffer(want, &m);
        assert_int_equal(n, wn);
        assert_memory_equal(mine, want, wn);
        assert_int_equal(a.current_tx_seq, b.current_tx_seq);
    }
    {
        uint8_t frame[MAVLINK_MAX_PACKET_LEN];
        mavlink_status_t st;
        mavlink_signing_t sg;
        memset(&st, 0, sizeof st);
        memset(&sg, 0, sizeof sg);
        memset(frame, 0x55, sizeof frame);
        sg.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
        st.signing = &sg;
        st.current_tx_seq = 9u;
        assert_int_equal(upr_mav_tx_frame(frame, &st, 1u, 1u, MAVLINK_MSG_ID_UPR_TORQUE, 23u, 0u), 0);
        st.signing = NULL;
        st.flags = MAVLINK_STATUS_FLAG_OUT_MAVLINK1;
        assert_int_equal(upr_mav_tx_frame(frame, &st, 1u, 1u, MAVLINK_MSG_ID_UPR_TORQUE, 23u, 0u), 0);
        assert_int_equal(st.current_tx_seq, 9u);
        assert_int_equal(frame[0], 0x55u);
    }
}

static void test_can_codec_round_trip(void **s)
{
    struct upright_sensor_t a, a2;
    struct upright_torque_t t, t2;
    struct upright_torque_parts_t p, p2;
    uint8_t f[8];
    upr_e2e_rx_t rx;
    upr_e2e_rx_init(&rx, UPR_E2E_MAX_DELTA_DEFAULT);
    (void)s;
    upright_sensor_init(&a);
    a.age_ms = 9;
    a.enc_count = -12345;
    a.ft_sum = -32768;
    a.fh_sum = 32767;
    assert_int_equal(upright_sensor_pack(f, &a, 8), 8);
    upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, 3, f, 8);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK);
    assert_int_equal(upright_sensor_unpack(&a2, f, 8), 0);
    assert_int_equal(a2.age_ms, 9);
    assert_int_equal(a2.enc_count, -12345);
    assert_int_equal(a2.ft_sum, -32768);
    assert_int_equal(a2.fh_sum, 32767);
    assert_int_equal(a2.counter, 3);
    /* the same bytes under another frame's data ID fail: IDs are not interchangeable */
    rx.synced = false;
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_CELLS_A_DATA_ID, f, 8), UPR_E2E_ERROR);
    /* and under the same ID, a frame's length is part of what the CRC covers */
    rx.synced = false;
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 7), UPR_E2E_ERROR);
    assert_int_equal(UPR_CAN_TORQUE_DLC, 4);
    assert_int_equal(UPR_CAN_TORQUE_PARTS_DLC, 6);
    upright_torque_init(&t);
    t.tau = -32768;
    t.sample_ctr = 14;
    assert_int_equal(upright_torque_pack(f, &t, 8), UPR_CAN_TORQUE_DLC);
    upright_torque_unpack(&t2, f, UPR_CAN_TORQUE_DLC);
    assert_int_equal(t2.tau, -32768);
    assert_int_equal(t2.sample_ctr, 14);
    upright_torque_parts_init(&p);
    p.tau_theta = 32767;
    p.tau_force = 1;
    assert_int_equal(upright_torque_parts_pack(f, &p, 8), UPR_CAN_TORQUE_PARTS_DLC);
    upright_torque_parts_unpack(&p2, f, UPR_CAN_TORQUE_PARTS_DLC);
    assert_int_equal(p2.tau_theta, 32767);
    assert_int_equal(p2.tau_force, 1);
}

static void test_param_defaults_equal_library_defaults(void **s)
{
    const upr_controller_def_f32_t d = upr_default_controller_def_f32();
    const upr_robot_t r = upr_default_robot();
    const char *name;
    float v;
    (void)s;
    setup_app(1);
#define P(n, want)                                                                              \
    do {                                                                                        \
        assert_true(upr_app_param_get(&node.app, (unsigned)upr_app_param_index(n), &name, &v)); \
        assert_true(v == (float)(want));                                                        \
    } while (0)
    P("KP", d.kp);
    P("KD", d.kd);
    P("KF", d.kf);
    P("TAU_LIMIT", d.torque_limit_nm);
    P("RATE_FC", d.rate_cutoff_hz);
    P("THETA_LIMIT", d.theta_limit_rad);
    P("CONTACT_MIN", d.contact_min_n);
    P("CONTACT_TICKS", d.contact_loss_ticks);
    P("MAX_AGE", d.max_age_ticks);
    P("TOE_M", d.toe_m);
    P("HEEL_M", d.heel_m);
    P("FOOT_MASS", d.foot_mass_kg);
    P("BODY_MASS", r.body_mass_kg);
    P("BODY_COM", r.body_com_m);
    P("BODY_INERTIA", r.body_inertia_kgm2);
#undef P
}

/* ------------------------------------------------------------ state machine */

static void test_never_hearing_a_sample_stays_idle(void **s)
{
    int k;
    (void)s;
    setup_app(1);
    for (k = 0; k < 200; k++) {
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_true(g_hal.motor_nm == 0.0f);
    can_command(UPR_CMD_ARM); /* nothing heard: ARM is refused */
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), 0);
}

static void test_lockstep_one_reply_per_sample(void **s)
{
    int k;
    (void)s;
    setup_app(1);
    for (k = 0; k < 50; k++) {
        can_sample(0.05, 5.4, 5.4);
    }
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), 50);
    {
        struct upright_torque_t t;
        upright_torque_unpack(&t, last_id(UPR_CAN_TORQUE_ID)->data, UPR_CAN_TORQUE_DLC);
        assert_int_equal(t.tau, 0); /* IDLE: zero torque */
    }
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    for (k = 0; k < 10; k++) {
        can_sample(0.05, 5.4, 5.4);
    }
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), 60);
    assert_int_equal(count_id(UPR_CAN_TORQUE_PARTS_ID), 6);
    {
        struct upright_torque_t t;
        struct upright_torque_parts_t p;
        upright_torque_unpack(&t, last_id(UPR_CAN_TORQUE_ID)->data, UPR_CAN_TORQUE_DLC);
        upright_torque_parts_unpack(&p, last_id(UPR_CAN_TORQUE_PARTS_ID)->data, UPR_CAN_TORQUE_PARTS_DLC);
        /* tau_theta = -2.5 * 0.05 = -0.125 N m = -1250 counts of 1e-4 */
        assert_true(p.tau_theta < -1200 && p.tau_theta > -1300);
        assert_int_equal(t.sample_ctr, 59 % 15); /* the counter of the 60th SENSOR frame */
        assert_int_equal(p.sample_ctr, 50 % 15); /* the parts ride with every 10th: the 51st */
    }
    assert_true(g_hal.motor_nm < -0.1f);
}

static void test_watchdog(void **s)
{
    int k;
    (void)s;
    setup_armed();
    for (k = 0; k < 19; k++) { /* 19 ms + the 1 ms after the sample: not yet */
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    upr_app_poll(&node.app);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    g_hal.now_us += 1001u;
    upr_app_poll(&node.app);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_WATCHDOG);
    assert_true(g_hal.motor_nm == 0.0f);
    /* samples again: the fault stays latched, torque stays zero */
    for (k = 0; k < 5; k++) {
        can_sample(0.1, 5.4, 5.4);
    }
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_true(g_hal.motor_nm == 0.0f);
}

static void test_rejected_frames_do_not_feed_the_watchdog(void **s)
{
    int k;
    uint8_t a[8];
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    for (k = 0; k < 25; k++) {
        sensor_frame(0.0, 5.4, 5.4, a);
        a[3 + k % 4] ^= 0x10; /* corrupt: CRC fails */
        upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 8);
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    /* five net E2E errors make the sensor channel invalid: FAULT at the fifth
     * corrupted frame, before the watchdog's 20 ms */
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_E2E);
    assert_true(node.can.e2e_rx[0].invalid);
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_CRC], 25);
    assert_int_equal(node.can.e2e_rx[0].count[UPR_E2E_ERROR], 25);
    assert_true(g_hal.motor_nm == 0.0f);
    assert_int_equal(node.app.samples_ok, 1);
}

static void test_fault_latch_and_clearing_rule(void **s)
{
    int k;
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    can_sample(1.1, 5.4, 5.4); /* a jump of 1.1 rad in 1 ms: an encoder glitch, rejected */
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_int_equal(node.app.health.rej_glitch, 1);
    can_sample(1.1, 5.4, 5.4); /* it persists: accepted, beyond THETA_LIMIT 1.0: fall */
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_TILT);
    assert_true(g_hal.motor_nm == 0.0f);
    can_command(UPR_CMD_CLEAR_FAULT); /* posture still bad: refused */
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    can_sample(0.0, 0.05, 10.0); /* upright, but the toe is off the ground */
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    can_sample(0.0, 5.4, 5.4);
    g_hal.now_us += 30000u; /* stale sample: refused */
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    can_sample(0.02, 5.4, 5.4);
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_IDLE); /* cleared to IDLE, not straight to ACTIVE */
    assert_int_equal(node.app.fault, UPR_FAULT_NONE);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    /* contact loss: 50 ticks with the heel below CONTACT_MIN */
    for (k = 0; k < 60; k++) {
        can_sample(0.0, 10.8, 0.0);
    }
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_CONTACT);
}

/* ------------------------------------------------------------ reject counters */

static void test_reject_every_dlc_but_the_dbcs(void **s)
{
    uint8_t a[8], b[8];
    int dlc;
    (void)s;
    setup_app(1);
    for (dlc = 0; dlc <= 8; dlc++) {
        sensor_frame(0.0, 5.4, 5.4, a);
        cells_frame(0, 32800, 32801, b);
        upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, (uint8_t)dlc);
        upr_link_can_rx(&node.can, UPR_CAN_SENSOR_CELLS_A_ID, b, (uint8_t)dlc);
    }
    /* SENSOR is 8 bytes, SENSOR_CELLS_A 6: 8 wrong lengths of each */
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_LENGTH], 16);
    assert_int_equal(node.app.samples_ok, 1);
    assert_int_equal(total_rejects(), 16);
}

static void test_reject_unknown_ids(void **s)
{
    /* 0x101: SENSOR_B of protocol 1, whose senders must not be taken for SENSOR */
    const uint32_t ids[] = { 0x000, 0x07F, 0x101, 0x105, 0x180, 0x181, 0x183, 0x7F0, 0x7FF, 0x1FFFFFFF };
    uint8_t a[8];
    size_t i;
    (void)s;
    setup_app(1);
    sensor_frame(0.0, 5.4, 5.4, a);
    for (i = 0; i < sizeof ids / sizeof ids[0]; i++) {
        upr_link_can_rx(&node.can, ids[i], a, 8); /* our own TX ids are not RX ids either */
    }
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_UNKNOWN], sizeof ids / sizeof ids[0]);
    assert_int_equal(node.app.samples_ok, 0);
}

static void test_every_single_bit_flip_is_rejected(void **s)
{
    uint8_t a[8], f[8];
    int bit, which;
    (void)s;
    for (which = 0; which < 2; which++) {
        const int len = which ? (int)UPR_CAN_SENSOR_CELLS_A_DLC : (int)UPR_CAN_SENSOR_DLC;
        setup_app(1);
        for (bit = 0; bit < 8 * len; bit++) {
            if (which) {
                cells_frame(0, 32800, 32801, a);
            } else {
                sensor_frame(0.3, 5.4, 5.4, a);
            }
            memcpy(f, a, 8);
            f[bit / 8] ^= (uint8_t)(1u << (bit % 8));
            upr_link_can_rx(&node.can, which ? UPR_CAN_SENSOR_CELLS_A_ID : UPR_CAN_SENSOR_ID, f, (uint8_t)len);
        }
        /* CRC-8 with polynomial 0x1D detects every single-bit error */
        assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_CRC], 8 * len);
        assert_int_equal(total_rejects(), 8 * len);
        assert_int_equal(node.app.samples_ok, 0);
    }
}

static void test_repeated_and_skipped_counters(void **s)
{
    uint8_t a[8], a2[8];
    (void)s;
    setup_app(1);
    sensor_frame(0.0, 5.4, 5.4, a);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 8);
    assert_int_equal(node.app.samples_ok, 1);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 8); /* repeated */
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_SEQ], 1);
    assert_int_equal(node.app.samples_ok, 1);
    sensor_frame(0.0, 5.4, 5.4, a);  /* counter 1: lost */
    sensor_frame(0.0, 5.4, 5.4, a2); /* counter 2: one lost, within MaxDeltaCounter 2 */
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a2, 8);
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_SEQ], 1);
    assert_int_equal(node.app.samples_ok, 2);
    assert_int_equal(node.can.e2e_rx[0].count[UPR_E2E_OK_SOME_LOST], 1);
    sensor_frame(0.0, 5.4, 5.4, a); /* counters 3, 4 lost: a jump of 3 */
    sensor_frame(0.0, 5.4, 5.4, a);
    sensor_frame(0.0, 5.4, 5.4, a2);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a2, 8);
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_SEQ], 2);
    assert_int_equal(node.can.e2e_rx[0].count[UPR_E2E_WRONG_SEQUENCE], 1);
    assert_int_equal(node.app.samples_ok, 2);
    sensor_frame(0.0, 5.4, 5.4, a); /* resynchronised: in order again */
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 8);
    assert_int_equal(node.app.samples_ok, 3);
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_SEQ], 2);
}

static void test_status_reports_rejects(void **s)
{
    uint8_t a[8];
    struct upright_status_t st;
    int k;
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    sensor_frame(0.0, 5.4, 5.4, a);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 7);
    upr_link_can_rx(&node.can, 0x555, a, 8);
    for (k = 0; k < 12; k++) {
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    assert_non_null(last_id(UPR_CAN_STATUS_ID));
    upright_status_unpack(&st, last_id(UPR_CAN_STATUS_ID)->data, 8);
    assert_int_equal(st.rej_len, 1);
    assert_int_equal(st.rej_id, 1);
    assert_int_equal(st.state, UPR_STATE_IDLE);
}

/* ------------------------------------------------------------ MAVLink */

static void mav_in(const mavlink_message_t *m)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, m);
    upr_link_mav_rx(&node.mav, buf, n);
}

/* One sample over MAVLink, nothing else. */
static void mav_sample_only(uint32_t idx, double theta, double ft, double fh)
{
    mavlink_message_t m;
    mavlink_status_t st;
    uint16_t lc[4] = { lc_of(ft / 2), lc_of(fh / 2), lc_of(ft / 2), lc_of(fh / 2) };
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_upr_sensor_sample_pack_status(255, 0, &st, &m, idx, enc_of(theta), lc, 0);
    mav_in(&m);
}

/* One sample over MAVLink, then 1 ms passes. */
static void mav_sample(uint32_t idx, double theta, double ft, double fh)
{
    mav_sample_only(idx, theta, ft, fh);
    upr_app_poll(&node.app);
    g_hal.now_us += 1000u;
}

static void mav_param_set(const char *id, float v)
{
    mavlink_message_t m;
    mavlink_status_t st;
    char pid[16] = { 0 };
    strncpy(pid, id, sizeof pid);
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_param_set_pack_status(255, 0, &st, &m, 1, 1, pid, v, MAV_PARAM_TYPE_REAL32);
    mav_in(&m);
}

/* Parse what the app wrote; count messages of msgid and keep the last. */
static int mav_out(uint32_t msgid, mavlink_message_t *last)
{
    mavlink_message_t buf, msg;
    mavlink_status_t st, r;
    size_t i;
    int n = 0;
    memset(&st, 0, sizeof st);
    memset(&buf, 0, sizeof buf);
    for (i = 0; i < g_hal.nserial; i++) {
        if (mavlink_frame_char_buffer(&buf, &st, g_hal.serial[i], &msg, &r) == MAVLINK_FRAMING_OK &&
            msg.msgid == msgid) {
            n++;
            if (last) {
                *last = msg;
            }
        }
    }
    return n;
}

static void test_mav_sample_gets_one_torque_reply(void **s)
{
    int k;
    mavlink_message_t m;
    mavlink_upr_torque_t t;
    (void)s;
    setup_app(1);
    for (k = 0; k < 20; k++) {
        mav_sample((uint32_t)k, 0.04, 5.4, 5.4);
    }
    assert_int_equal(mav_out(MAVLINK_MSG_ID_UPR_TORQUE, &m), 20);
    mavlink_msg_upr_torque_decode(&m, &t);
    assert_int_equal(t.sample_idx, 19);
    assert_int_equal(t.state, UPR_STATE_IDLE);
    assert_true(t.tau_nm == 0.0f);
}

static void test_mav_unsafe_gain_refused(void **s)
{
    mavlink_message_t m;
    mavlink_param_value_t pv;
    mavlink_statustext_t txt;
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4); /* the node has heard the link */
    mav_param_set("KP", 1.0f);    /* violates (18): K_p < M L g = 1.67 */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 1);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "KP refused"));
    assert_non_null(strstr(txt.text, "(18)"));
    assert_int_equal(mav_out(MAVLINK_MSG_ID_PARAM_VALUE, &m), 1);
    mavlink_msg_param_value_decode(&m, &pv);
    assert_true(pv.param_value == 2.5f); /* the old value is kept and reported */
    mav_param_set("KF", 5.0f);           /* violates (19): K_f > (l/I) K_d = 1.73 */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 2);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "(19)"));
    mav_param_set("KF", -0.3f); /* eq. (11): K_f < 0 violates (19) */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 3);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "(19)"));
    mav_param_set("KP", 3.0f); /* safe: accepted */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 3);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_PARAM_VALUE, &m), 4);
    mavlink_msg_param_value_decode(&m, &pv);
    assert_true(pv.param_value == 3.0f);
    mav_param_set("NOPE", 1.0f);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 4);
}

static void test_negative_kf_runs_with_the_gain_check_off(void **s)
{
    /* The force-only law (11) is K_f = -l K_I: within the parameter's range,
     * refused by Theorem 1 while the gain check is on, run when it is off. */
    char why[51];
    (void)s;
    setup_app(1);
    assert_false(upr_app_param_set(&node.app, "KF", -0.3f, why));
    assert_non_null(strstr(why, "(19)"));
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "KF", -0.3f, why));
    assert_false(upr_app_param_set(&node.app, "KF", -101.0f, why));
    assert_non_null(strstr(why, "range"));
}

static void test_discrete_check_refuses_what_the_loop_cannot_hold(void **s)
{
    /* K_p 8, K_d 10, K_f 0.01 pass (18)-(20) with margin; behind the 30 Hz
     * filter and the 2 ms motor the sampled loop holds with samples up to 2
     * ticks late, and not 5 (MAX_AGE's default; tests/lib/test_discrete.c):
     * the check names the first delay that fails, 4 ticks. */
    char why[51];
    (void)s;
    setup_app(1);
    assert_true(upr_app_param_set(&node.app, "KP", 8.0f, why));
    assert_false(upr_app_param_set(&node.app, "KD", 10.0f, why));
    assert_string_equal(why, "discrete: radius 1.0025 slow +2.4698/s delay 4");
    assert_true(upr_app_param_set(&node.app, "MAX_AGE", 2.0f, why));
    assert_true(upr_app_param_set(&node.app, "KD", 10.0f, why));
    assert_false(upr_app_param_set(&node.app, "MAX_AGE", 5.0f, why)); /* the whole set is checked again */
    assert_non_null(strstr(why, "discrete: radius 1.0025"));
    assert_false(upr_app_param_set(&node.app, "MAX_AGE", 17.0f, why));
    assert_string_equal(why, "discrete check takes MAX_AGE <= 16");
    assert_true(upr_app_param_set(&node.app, "MOTOR_LAG", 0.0f, why)); /* an ideal motor holds 2 ticks too */
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "MAX_AGE", 5.0f, why)); /* unchecked, with a warning */
    assert_non_null(strstr(why, "GAIN_CHECK=0"));
}

static void test_param_set_refused_while_active(void **s)
{
    char why[51];
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_false(upr_app_param_set(&node.app, "KP", 3.0f, why));
    assert_non_null(strstr(why, "disarm"));
    can_command(UPR_CMD_DISARM);
    assert_true(upr_app_param_set(&node.app, "KP", 3.0f, why));
    assert_false(upr_app_param_set(&node.app, "TAU_LIMIT", -1.0f, why));
    assert_non_null(strstr(why, "range"));
}

/* Saturated, the command is the limit as configured, never above it: the
 * fixed-point limit is rounded toward zero (0.50001 N m is 32768.66 in
 * Q15.16; rounded to nearest it became 32769, 0.5000153 N m). The CAN fuzz
 * target found that. */
static void test_saturated_torque_never_exceeds_the_configured_limit(void **s)
{
    const float lim = 0.50001f;
    char why[51];
    int k;
    (void)s;
    setup_app(1);
    assert_true(upr_app_param_set(&node.app, "TAU_LIMIT", lim, why));
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    g_hal.motor_max_abs = 0.0f;
    for (k = 1; k < 30; k++) {
        can_sample(0.25, 5.4, 5.4); /* tau_theta = -0.625 N m: saturated */
        assert_true(node.app.out.tau_nm >= -lim && node.app.out.tau_nm <= lim);
    }
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_true(g_hal.motor_max_abs > 0.49f); /* it did saturate */
    assert_true(g_hal.motor_max_abs <= lim);  /* and no further */
    /* disarmed, the reported command is the motor's zero, not the last step's */
    can_command(UPR_CMD_DISARM);
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_true(node.app.out.tau_nm == 0.0f);
}

static void can_param(uint8_t index, float v, struct upright_param_value_t *reply)
{
    static uint8_t cnt;
    struct upright_param_set_t m;
    uint8_t f[8];
    upright_param_set_init(&m);
    m.index = index;
    memcpy(&m.value_bits, &v, sizeof v);
    upright_param_set_pack(f, &m, 8);
    upr_e2e_protect(UPR_CAN_PARAM_SET_DATA_ID, cnt, f, 8);
    cnt = (uint8_t)((cnt + 1) % 15);
    upr_link_can_rx(&node.can, UPR_CAN_PARAM_SET_ID, f, 8);
    assert_non_null(last_id(UPR_CAN_PARAM_VALUE_ID));
    upright_param_value_unpack(reply, last_id(UPR_CAN_PARAM_VALUE_ID)->data, 8);
}

static void test_can_param_set(void **s)
{
    struct upright_param_value_t r;
    float v;
    (void)s;
    setup_app(1);
    can_param(UPRIGHT_PARAM_SET_INDEX_KP_CHOICE, 3.0f, &r);
    memcpy(&v, &r.value_bits, sizeof v);
    assert_int_equal(r.accepted, 1);
    assert_true(v == 3.0f);
    can_param(UPRIGHT_PARAM_SET_INDEX_KP_CHOICE, 1.0f, &r); /* fails (18): refused, old value kept */
    memcpy(&v, &r.value_bits, sizeof v);
    assert_int_equal(r.accepted, 0);
    assert_true(v == 3.0f);
    can_param(200, 1.0f, &r);
    assert_int_equal(r.accepted, 0);
    assert_int_equal(r.index, 200);
}

/* Every protected frame the node sends passes a receiver's E2E check in
 * sequence: each message its own counter, moving on by one each frame. */
static void expect_e2e_stream(uint16_t can_id, uint16_t data_id, uint8_t dlc, size_t at_least)
{
    upr_e2e_rx_t rx;
    size_t i, n = 0;
    upr_e2e_rx_init(&rx, 1u); /* MaxDeltaCounter 1: not one frame skipped */
    for (i = 0; i < g_hal.nframes; i++) {
        if (g_hal.frames[i].id == can_id) {
            assert_int_equal(g_hal.frames[i].dlc, dlc);
            assert_int_equal(upr_e2e_check(&rx, data_id, g_hal.frames[i].data, dlc), UPR_E2E_OK);
            n++;
        }
    }
    if (n < at_least) {
        printf("e2e stream 0x%03x: %zu frames, at least %zu expected\n", (unsigned)can_id, n, at_least);
    }
    assert_true(n >= at_least);
}

static void test_can_frames_sent_pass_e2e_in_sequence(void **s)
{
    struct upright_param_value_t r;
    int k;
    (void)s;
    setup_armed();
    for (k = 0; k < 300; k++) {
        can_sample(0.01 * (k % 7), 5.4, 5.5);
        if (k % 50 == 0) {
            can_param(UPRIGHT_PARAM_SET_INDEX_KP_CHOICE, 3.0f, &r);
        }
    }
    expect_e2e_stream(UPR_CAN_TORQUE_ID, UPR_CAN_TORQUE_DATA_ID, UPR_CAN_TORQUE_DLC, 300u);
    expect_e2e_stream(UPR_CAN_TORQUE_PARTS_ID, UPR_CAN_TORQUE_PARTS_DATA_ID, UPR_CAN_TORQUE_PARTS_DLC, 20u);
    expect_e2e_stream(UPR_CAN_STATUS_ID, UPR_CAN_STATUS_DATA_ID, UPR_CAN_STATUS_DLC, 3u);
    expect_e2e_stream(UPR_CAN_PARAM_VALUE_ID, UPR_CAN_PARAM_VALUE_DATA_ID, UPR_CAN_PARAM_VALUE_DLC, 6u);
}

static void test_gain_check_can_be_turned_off_loudly(void **s)
{
    mavlink_message_t m;
    mavlink_statustext_t txt;
    char why[51];
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4);
    assert_false(upr_app_param_set(&node.app, "KP", 1.0f, why));
    mav_param_set("GAIN_CHECK", 0.0f);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 1);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "GAIN_CHECK=0"));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why)); /* now accepted, with a warning */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 2);
    /* turning it back on re-checks the gains in force: KP 1.0 fails (18) */
    assert_false(upr_app_param_set(&node.app, "GAIN_CHECK", 1.0f, why));
    assert_non_null(strstr(why, "(18)"));
}

static void test_mav_rejects(void **s)
{
    mavlink_message_t m;
    mavlink_status_t st;
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    uint16_t lc[4] = { 1, 2, 3, 4 };
    uint16_t n;
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4);
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_upr_sensor_sample_pack_status(255, 0, &st, &m, 1, 0, lc, 0);
    n = mavlink_msg_to_send_buffer(buf, &m);
    buf[12] ^= 0x04; /* payload bit: bad CRC */
    upr_link_mav_rx(&node.mav, buf, n);
    assert_int_equal(node.app.rejects[UPR_LINK_MAV][UPR_REJ_CRC], 1);
    /* an id the dialect does not have */
    n = mavlink_msg_to_send_buffer(buf, &m);
    buf[7] = 0x77;
    upr_link_mav_rx(&node.mav, buf, n);
    assert_int_equal(node.app.rejects[UPR_LINK_MAV][UPR_REJ_UNKNOWN], 1);
    /* sequence: skip ahead by 5 */
    mav_seq = (uint8_t)(mav_seq + 5);
    mav_sample(2, 0.0, 5.4, 5.4);
    assert_int_equal(node.app.rejects[UPR_LINK_MAV][UPR_REJ_SEQ], 1);
    mav_sample(3, 0.0, 5.4, 5.4);
    assert_int_equal(node.app.samples_ok, 2);
}

static void test_free_running_sends_each_period(void **s)
{
    int k;
    (void)s;
    setup_app(0);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    for (k = 0; k < 10; k++) {
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    /* 11 ms: about 11 periods, each with a torque frame; the sample ages and
     * turns stale after MAX_AGE ticks, giving zero torque */
    assert_true(count_id(UPR_CAN_TORQUE_ID) >= 10);
    assert_true(node.app.out.flags & UPR_FLAG_STALE);
    assert_true(g_hal.motor_nm == 0.0f);
}

/* ------------------------------------------------------------ E2E state machine, sample guard */

static void e2e_frame(uint8_t counter, uint8_t f[8])
{
    memset(f, 0, 8);
    f[2] = 0x5A;
    upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, counter, f, 8);
}

static void test_e2e_profile1_statuses_and_error_counter(void **s)
{
    upr_e2e_rx_t rx;
    uint8_t f[8];
    int k;
    (void)s;
    upr_e2e_rx_init(&rx, 2);
    e2e_frame(13, f);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK); /* synchronises */
    e2e_frame(14, f);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK);
    e2e_frame(0, f); /* the wrap, 14 -> 0 */
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_REPEATED);
    e2e_frame(2, f); /* one lost: within MaxDeltaCounter */
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK_SOME_LOST);
    e2e_frame(5, f); /* a jump of 3 */
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_WRONG_SEQUENCE);
    f[0] ^= 0x80u;
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_ERROR);
    e2e_frame(6, f);
    f[1] = (uint8_t)((f[1] & 0xF0u) | 15u); /* 15 is never sent */
    f[0] = upr_e2e_crc(UPR_CAN_SENSOR_DATA_ID, f, 8);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_ERROR);
    assert_int_equal(rx.count[UPR_E2E_OK], 3);
    assert_int_equal(rx.count[UPR_E2E_REPEATED], 1);
    assert_int_equal(rx.count[UPR_E2E_OK_SOME_LOST], 1);
    assert_int_equal(rx.count[UPR_E2E_WRONG_SEQUENCE], 1);
    assert_int_equal(rx.count[UPR_E2E_ERROR], 2);
    /* net errors: +1 REPEATED +1 LOST +1 WRONG +2 ERROR = 5, less the OKs after sync
     * (the two OKs before the first error leave it at 0): invalid now */
    assert_int_equal(rx.errors, 5);
    assert_true(rx.invalid);
    e2e_frame(6, f);
    assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK);
    assert_false(upr_e2e_usable(&rx, UPR_E2E_OK)); /* still invalid until drained */
    for (k = 7; k < 11; k++) {
        e2e_frame((uint8_t)k, f);
        assert_int_equal(upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8), UPR_E2E_OK);
    }
    assert_int_equal(rx.errors, 0);
    assert_false(rx.invalid);
    assert_true(upr_e2e_usable(&rx, UPR_E2E_OK));
    /* one frame in five corrupted: ERROR +1, then OK_SOME_LOST +1, then three
     * OKs -3: never five net, never invalid */
    for (k = 0; k < 40; k++) {
        e2e_frame((uint8_t)((11 + k) % 15), f);
        if (k % 5 == 0) {
            f[3] ^= 1u;
        }
        (void)upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, 8);
        assert_false(rx.invalid);
    }
}

static void test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog(void **s)
{
    int k;
    size_t torques;
    (void)s;
    setup_armed();
    torques = count_id(UPR_CAN_TORQUE_ID);
    for (k = 0; k < 19; k++) {
        can_sample(0.0, 5.4, 40.0); /* 20 N per heel cell: the ADC's rail */
    }
    assert_int_equal(node.app.health.rej_range, 19);
    /* lockstep: each rejected sample is still answered, with the command in force */
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), torques + 19);
    {
        struct upright_torque_t t;
        upright_torque_unpack(&t, last_id(UPR_CAN_TORQUE_ID)->data, UPR_CAN_TORQUE_DLC);
        assert_int_equal(t.sample_ctr, 19 % 15); /* the rejected frame's own counter (setup's was 0) */
        assert_true(fabs(t.tau * 1e-4 - g_hal.motor_nm) < 1e-4);
    }
    assert_int_equal(node.app.samples_ok, 1);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    can_sample(0.0, 5.4, 40.0);
    can_sample(0.0, 5.4, 40.0);
    assert_int_equal(node.app.state, UPR_STATE_FAULT); /* 20 ms after the last valid sample */
    assert_int_equal(node.app.fault, UPR_FAULT_WATCHDOG);
    assert_true(g_hal.motor_nm == 0.0f);
    setup_app(1);
    can_sample(1.6, 5.4, 5.4); /* beyond pi/2 */
    assert_int_equal(node.app.health.rej_range, 1);
    assert_int_equal(node.app.samples_ok, 0);
}

/* A sample whose own age stamp is past MAX_AGE periods (5 ms) is stale: it is
 * rejected and counted, and does not feed the watchdog, which then faults. One
 * just inside (5.999 ms: floor(age / period) = 5, the library's test) is used. */
static void test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog(void **s)
{
    mavlink_message_t m;
    mavlink_status_t st;
    const uint16_t lc[4] = { lc_of(2.7), lc_of(2.7), lc_of(2.7), lc_of(2.7) };
    uint32_t k;
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    for (k = 1; k <= 25; k++) {
        memset(&st, 0, sizeof st);
        st.current_tx_seq = mav_seq++;
        mavlink_msg_upr_sensor_sample_pack_status(255, 0, &st, &m, k, 0, lc, k == 1 ? 5999u : 6000u);
        mav_in(&m);
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    assert_int_equal(node.app.samples_ok, 2); /* the arming sample and the one at 5.999 ms */
    assert_int_equal(node.app.health.rej_age, 24);
    assert_int_equal(node.app.state, UPR_STATE_FAULT); /* 20 ms after the last fresh sample */
    assert_int_equal(node.app.fault, UPR_FAULT_WATCHDOG);
    assert_true(g_hal.motor_nm == 0.0f);
}

static void test_stuck_loadcell_is_stale_after_n(void **s)
{
    int k;
    uint8_t a[8];
    (void)s;
    setup_app(1);
    /* the sums vary (ADC noise) while the encoder stays: no STALE */
    for (k = 0; k < 300; k++) {
        can_sample(0.0, 5.4 + 0.001 * (k % 7), 5.4 - 0.001 * (k % 5));
        if (k == 0) {
            can_command(UPR_CMD_ARM);
        }
    }
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_int_equal(node.app.health.stale_events, 0);
    /* now the heel's sum repeats one value: STALE at exactly the 100th identical sample */
    for (k = 0; k < 100; k++) {
        sensor_frame(0.0, 5.4 + 0.001 * (k % 7), 5.4, a);
        upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, a, 8);
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
        if (k < 99) {
            assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
        }
    }
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_STALE);
    assert_int_equal(node.app.health.stale_events, 1);
    assert_true(g_hal.motor_nm == 0.0f);
    {
        /* the cause goes out at once on CAN too, in a HEARTBEAT, not a second later */
        struct upright_heartbeat_t hb;
        assert_non_null(last_id(UPR_CAN_HEARTBEAT_ID));
        upright_heartbeat_unpack(&hb, last_id(UPR_CAN_HEARTBEAT_ID)->data, 8);
        assert_int_equal(hb.fault_cause, UPR_FAULT_STALE);
        assert_int_equal(hb.state, UPR_STATE_FAULT);
    }
    can_command(UPR_CMD_CLEAR_FAULT); /* refused: a loadcell stuck */
    assert_int_equal(node.app.state, UPR_STATE_FAULT);

    /* one cell stuck while its partner moves: the sum moves, the per-cell
     * frames show it, STALE at the STUCK_N-th identical diagnostic frame */
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    for (k = 0; k < 100; k++) {
        can_cells(0, (uint16_t)(41000 + k % 7), (uint16_t)(41000 - k % 5));
        can_cells(1, 41500, (uint16_t)(41000 + k % 3)); /* cell 3 fixed */
        can_sample(0.0, 5.4 + 0.001 * (k % 7), 5.4 - 0.001 * (k % 5));
        if (k < 99) {
            assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
        }
    }
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_STALE);
    assert_int_equal(node.app.health.stale_events, 1);
    assert_int_equal(node.app.cells.mask, 1u << 2);
    k = (int)node.app.samples_ok;
    can_sample(0.0, 5.4, 5.4); /* the sums are fine, but a cell is known stuck: not fed */
    assert_int_equal((int)node.app.samples_ok, k);
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    can_cells(1, 41501, 41000); /* it moves again: the samples count, the clear is allowed */
    can_sample(0.0, 5.4, 5.4);
    assert_int_equal((int)node.app.samples_ok, k + 1);
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
}

static void test_encoder_spike_costs_two_samples_and_no_fault(void **s)
{
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    can_sample(0.001, 5.4, 5.4);
    can_sample(0.5, 5.4, 5.4);   /* a spike of 0.5 rad in 1 ms */
    can_sample(0.002, 5.4, 5.4); /* and back: rejected too */
    can_sample(0.003, 5.4, 5.4);
    assert_int_equal(node.app.health.rej_glitch, 2);
    assert_int_equal(node.app.samples_ok, 3);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
}

static void test_param_push_is_checked_whole(void **s)
{
    char why[51];
    float kp0;
    (void)s;
    setup_app(1);
    kp0 = node.app.param[UPR_P_KP];
    /* a set whose intermediate steps fail Theorem 1 but whose whole passes:
     * a heavier body needs a larger K_p (18) */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "BODY_MASS", 1.2f, why));
    assert_true(upr_app_param_set(&node.app, "KP", 5.0f, why));
    assert_true(node.app.param[UPR_P_KP] == kp0);                 /* staged, not in force */
    assert_false(upr_app_param_set(&node.app, "KP", -1.0f, why)); /* the range is still checked */
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM); /* refused while the push is open */
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_true(upr_app_params_commit(&node.app, why));
    assert_true(node.app.param[UPR_P_KP] == 5.0f && node.app.param[UPR_P_BODY_MASS] == 1.2f);
    /* a push whose whole fails: the old set stays, the gain check stays on */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why));
    assert_false(upr_app_params_commit(&node.app, why));
    assert_non_null(strstr(why, "(18)"));
    assert_true(node.app.param[UPR_P_KP] == 5.0f);
    assert_true(node.app.param[UPR_P_GAIN_CHECK] == 1.0f);
    /* a push that dies half way (GAIN_CHECK=0 staged, never committed) changes nothing */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why));
    upr_app_params_abort(&node.app);
    assert_true(node.app.param[UPR_P_GAIN_CHECK] == 1.0f && node.app.param[UPR_P_KP] == 5.0f);
    assert_false(upr_app_params_commit(&node.app, why)); /* nothing open */
}

static void test_can_param_commit_answers_every_value(void **s)
{
    struct upright_param_value_t r;
    size_t n0;
    (void)s;
    setup_app(1);
    can_command(UPR_CMD_PARAM_BEGIN);
    can_param(UPRIGHT_PARAM_SET_INDEX_KP_CHOICE, 1.0f, &r); /* unsafe alone: staged, accepted */
    assert_int_equal(r.accepted, 1);
    n0 = count_id(UPR_CAN_PARAM_VALUE_ID);
    can_command(UPR_CMD_PARAM_COMMIT);
    assert_int_equal(count_id(UPR_CAN_PARAM_VALUE_ID) - n0, UPR_P_COUNT);
    upright_param_value_unpack(&r, last_id(UPR_CAN_PARAM_VALUE_ID)->data, 8);
    assert_int_equal(r.accepted, 0); /* refused: (18) */
    assert_true(node.app.param[UPR_P_KP] == 2.5f);
}

static void mav_tick(uint64_t t_us)
{
    mavlink_message_t m;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_upr_sim_tick_pack_status(255, 0, &st, &m, t_us, (uint32_t)(t_us / 1000u));
    mav_in(&m);
}

static void test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    mavlink_message_t m;
    mavlink_upr_torque_t t;
    mavlink_upr_command_t c;
    mavlink_status_t st;
    uint32_t k;
    (void)s;
    cfg.sim_clock = true;
    fake_hal_reset();
    g_hal.now_us = 123456789u; /* the HAL's clock runs on its own: ignored */
    upr_node_init(&node, &cfg);
    mav_seq = 0;
    for (k = 1; k <= 10; k++) {
        mav_sample_only(k, 0.01, 5.4, 5.4);
        mav_tick((uint64_t)k * 1000u);
        if (k == 2) {
            memset(&st, 0, sizeof st);
            st.current_tx_seq = mav_seq++;
            mavlink_msg_upr_command_pack_status(255, 0, &st, &m, 1, 1, UPR_CMD_ARM);
            mav_in(&m);
        }
    }
    assert_int_equal(mav_out(MAVLINK_MSG_ID_UPR_TORQUE, &m), 10); /* one per tick, none per sample */
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    /* the stream stops; ticks go on: FAULT at the tick 20 ms after the last valid sample's */
    for (k = 11; k <= 40; k++) {
        mav_tick((uint64_t)k * 1000u);
        mavlink_msg_upr_torque_decode(&m, &t);
        if (mav_out(MAVLINK_MSG_ID_UPR_TORQUE, &m) > 0) {
            mavlink_msg_upr_torque_decode(&m, &t);
        }
        if (k < 30) {
            assert_int_equal(t.state, UPR_STATE_ACTIVE);
        } else {
            assert_int_equal(t.state, UPR_STATE_FAULT);
            assert_true(t.tau_nm == 0.0f);
        }
    }
    assert_int_equal(node.app.fault, UPR_FAULT_WATCHDOG);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_UPR_HEALTH, NULL) >= 1, 1); /* the snapshot at the fault */
    (void)c;
    /* a node without sim-clock mode counts the tick as unhandled and answers nothing */
    setup_app(1);
    mav_sample(1, 0.0, 5.4, 5.4);
    mav_tick(5000u);
    assert_int_equal(node.app.health.unhandled, 1);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_UPR_TORQUE, NULL), 1);
}

/* SIM_TICK over CAN: the simulator's clock at t_us, the next counter. */
static void can_tick(uint32_t t_us)
{
    struct upright_sim_tick_t m;
    uint8_t f[8];
    memset(f, 0, sizeof f);
    upright_sim_tick_init(&m);
    m.time_us = t_us;
    upright_sim_tick_pack(f, &m, sizeof f);
    upr_e2e_protect(UPR_CAN_SIM_TICK_DATA_ID, cnt_t, f, UPR_CAN_SIM_TICK_DLC);
    cnt_t = (uint8_t)((cnt_t + 1) % 15);
    upr_link_can_rx(&node.can, UPR_CAN_SIM_TICK_ID, f, UPR_CAN_SIM_TICK_DLC);
}

static void test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    struct upright_torque_t t;
    uint8_t f[8];
    uint32_t k;
    size_t n;
    (void)s;
    cfg.sim_clock = true;
    fake_hal_reset();
    g_hal.now_us = 123456789u; /* the HAL's clock runs on its own: ignored */
    upr_node_init(&node, &cfg);
    cnt_a = cnt_b = cnt_c = cnt_d = cnt_t = 0;
    for (k = 1; k <= 10; k++) {
        sensor_frame(0.01, 5.4, 5.4, f);
        upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, f, UPR_CAN_SENSOR_DLC);
        can_tick(k * 1000u);
        if (k == 2) {
            can_command(UPR_CMD_ARM);
        }
    }
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), 10); /* one per tick, none per sample */
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    upright_torque_unpack(&t, last_id(UPR_CAN_TORQUE_ID)->data, UPR_CAN_TORQUE_DLC);
    assert_int_equal(t.sample_ctr, (cnt_t + 14) % 15); /* named by the tick's counter */
    assert_true(t.tau != 0);
    /* the stream stops; ticks go on: FAULT at the tick 20 ms after the last valid sample's */
    for (k = 11; k <= 40; k++) {
        can_tick(k * 1000u);
        assert_int_equal(count_id(UPR_CAN_TORQUE_ID), k);
        upright_torque_unpack(&t, last_id(UPR_CAN_TORQUE_ID)->data, UPR_CAN_TORQUE_DLC);
        assert_int_equal(node.app.state, k < 30 ? UPR_STATE_ACTIVE : UPR_STATE_FAULT);
        if (k >= 30) {
            assert_int_equal(t.tau, 0);
        }
    }
    assert_int_equal(node.app.fault, UPR_FAULT_WATCHDOG);
    assert_int_equal(node.app.rejects[UPR_LINK_CAN][UPR_REJ_CRC] + node.app.rejects[UPR_LINK_CAN][UPR_REJ_SEQ], 0);
    /* a node without sim-clock mode counts the tick as unhandled and answers nothing */
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    n = count_id(UPR_CAN_TORQUE_ID);
    can_tick(5000u);
    assert_int_equal(node.app.health.unhandled, 1);
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), n);
}

static void test_free_running_counts_overruns(void **s)
{
    (void)s;
    setup_app(0);
    can_sample(0.0, 5.4, 5.4);
    upr_app_poll(&node.app);
    g_hal.now_us += 1000u;
    upr_app_poll(&node.app);
    g_hal.now_us += 3000u; /* the loop was held 3 ms */
    upr_app_poll(&node.app);
    assert_int_equal(node.app.health.overruns, 1);
    assert_int_equal(node.app.health.max_gap_us, 3000u); /* the held 3 ms exactly: the fake clock has no jitter */
}

static void test_mav_sequence_per_sender(void **s)
{
    mavlink_message_t m;
    mavlink_status_t gcs;
    char pid[16] = "KP";
    int k;
    (void)s;
    setup_app(1);
    memset(&gcs, 0, sizeof gcs);
    for (k = 0; k < 10; k++) {
        mav_sample((uint32_t)k, 0.0, 5.4, 5.4); /* the rig: sysid 255, in order */
        /* a ground station (sysid 200) interleaved, with a gap of 3 before its PARAM_SET */
        gcs.current_tx_seq = (uint8_t)(k == 5 ? gcs.current_tx_seq + 3u : gcs.current_tx_seq);
        mavlink_msg_heartbeat_pack_status(200, 190, &gcs, &m, MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID, 0, 0, 0);
        mav_in(&m);
        if (k == 5) {
            mavlink_msg_param_set_pack_status(200, 190, &gcs, &m, 1, 1, pid, 3.0f, MAV_PARAM_TYPE_REAL32);
            mav_in(&m);
        }
    }
    assert_int_equal(node.app.samples_ok, 10); /* the other sender's frames never break the sample stream */
    assert_int_equal(node.app.rejects[UPR_LINK_MAV][UPR_REJ_SEQ], 0);
    assert_true(node.app.param[UPR_P_KP] == 3.0f); /* a gap before a PARAM_SET is loss, not a reject */
    assert_int_equal(node.mav.lost, 3);
    assert_int_equal(node.app.health.unhandled, 10); /* the HEARTBEATs: valid, not for us, not errors */
}

static void test_lost_samples_are_a_gap_not_a_rate_kick(void **s)
{
    /* theta ramps 1e-4 rad per period; samples 40..48 are lost on the way. */
    int k;
    mavlink_message_t m;
    mavlink_upr_torque_t t;
    float before = 0.0f;
    (void)s;
    setup_app(1);
    for (k = 0; k < 60; k++) {
        if (k >= 40 && k < 49) {
            mav_seq++; /* the frame was sent, and lost */
            g_hal.now_us += 1000u;
            continue;
        }
        mav_sample((uint32_t)k, 1e-4 * k, 5.4, 5.4);
        if (k == 0) {
            can_command(UPR_CMD_ARM);
        }
        if (k == 39) {
            before = node.app.out.theta_dot_radps;
        }
        if (k == 49) {
            /* the rate over the gap is the true 0.1 rad/s, not ten times it */
            assert_true(fabsf(node.app.out.theta_dot_radps - before) < 0.02f);
        }
    }
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_int_equal(node.app.health.gaps, 1);
    (void)mav_out(MAVLINK_MSG_ID_UPR_TORQUE, &m);
    mavlink_msg_upr_torque_decode(&m, &t);
    assert_int_equal(t.sample_idx, 59);
}

/* CAN names a sample by SENSOR's E2E counter, mod 15: a frame lost at the
 * wrap (14 -> 0) is a gap of one, not of one plus a multiple of 16. */
static void test_can_gap_across_the_counter_wrap(void **s)
{
    uint8_t f[8];
    int k;
    (void)s;
    setup_armed(); /* counter 0 */
    for (k = 1; k <= 13; k++) {
        can_sample(0.0, 5.4 + 0.001 * (k % 7), 5.4 - 0.001 * (k % 5));
    }
    sensor_frame(0.0, 5.4, 5.4, f); /* counter 14: lost */
    g_hal.now_us += 1000u;
    can_sample(0.0, 5.4, 5.4); /* counter 0 */
    assert_int_equal(node.can.e2e_rx[0].count[UPR_E2E_OK_SOME_LOST], 1);
    assert_int_equal(node.app.health.gaps, 1);
    assert_int_equal(node.app.sample.idx, 0);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
}

static void test_heartbeat_from_boot_on_every_link(void **s)
{
    int k;
    (void)s;
    setup_app(1);
    for (k = 0; k < 1500; k++) { /* 1.5 s, hearing nothing: one at boot, one a second later */
        upr_app_poll(&node.app);
        g_hal.now_us += 1000u;
    }
    assert_int_equal(count_id(UPR_CAN_HEARTBEAT_ID), 2);
    {
        mavlink_message_t m;
        assert_int_equal(mav_out(MAVLINK_MSG_ID_HEARTBEAT, &m), 2);
        /* the device's controller, which a ground station targets (MAVProxy ignores INVALID) */
        assert_int_equal(mavlink_msg_heartbeat_get_autopilot(&m), MAV_AUTOPILOT_GENERIC);
    }
    assert_int_equal(mav_out(MAVLINK_MSG_ID_UPR_TORQUE, NULL), 0); /* and nothing else that commands */
    assert_int_equal(count_id(UPR_CAN_TORQUE_ID), 0);
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
}

/* MAVLink FTP: no files here, and the answer comes at once (MAVProxy tries FTP
 * for the parameters first and would wait out its timeouts otherwise). */
static void test_ftp_requests_answered_at_once(void **s)
{
    mavlink_message_t m, out;
    mavlink_status_t st;
    uint8_t p[251];
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4);
    memset(p, 0, sizeof p);
    p[0] = 7u;  /* seq 7 */
    p[3] = 4u;  /* OpenFileRO */
    p[4] = 16u; /* the path's length */
    memcpy(&p[12], "@PARAM/param.pck", 16);
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_file_transfer_protocol_pack_status(255, 190, &st, &m, 0, 1, 1, p);
    g_hal.nserial = 0;
    mav_in(&m);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_FILE_TRANSFER_PROTOCOL, &out), 1);
    {
        uint8_t q[251];
        mavlink_msg_file_transfer_protocol_get_payload(&out, q);
        assert_int_equal(q[0] | (q[1] << 8), 8); /* seq + 1 */
        assert_int_equal(q[3], 129);             /* NAK */
        assert_int_equal(q[5], 4);               /* to OpenFileRO */
        assert_int_equal(q[12], 10);             /* FileNotFound */
        assert_int_equal(mavlink_msg_file_transfer_protocol_get_target_system(&out), 255);
        assert_int_equal(mavlink_msg_file_transfer_protocol_get_target_component(&out), 190);
    }
    assert_int_equal(node.app.health.unhandled, 0);
}

static void test_signing_refuses_unsigned_changes(void **s)
{
    uint8_t key[32];
    (void)s;
    memset(key, 0x4f, sizeof key);
    setup_app(1);
    upr_link_mav_set_signing_key(&node.mav, key);
    mav_sample(0, 0.0, 5.4, 5.4); /* unsigned samples still flow */
    mav_sample(1, 0.0, 5.4, 5.4);
    assert_int_equal(node.app.samples_ok, 2);
    mav_param_set("KP", 3.0f); /* unsigned: refused and counted */
    assert_true(node.app.param[UPR_P_KP] == 2.5f);
    assert_int_equal(node.app.health.rej_signature, 1);
    {
        mavlink_message_t m;
        mavlink_status_t st;
        mavlink_signing_t sg;
        char pid[16] = "KP";
        memset(&st, 0, sizeof st);
        memset(&sg, 0, sizeof sg);
        memcpy(sg.secret_key, key, sizeof key);
        sg.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
        sg.timestamp = 1000u;
        st.signing = &sg;
        st.current_tx_seq = mav_seq++;
        mavlink_msg_param_set_pack_status(255, 0, &st, &m, 1, 1, pid, 3.0f, MAV_PARAM_TYPE_REAL32);
        mav_in(&m); /* signed with the key: accepted */
        assert_true(node.app.param[UPR_P_KP] == 3.0f);
        sg.secret_key[0] ^= 1u; /* another key: refused */
        st.current_tx_seq = mav_seq++;
        mavlink_msg_param_set_pack_status(255, 0, &st, &m, 1, 1, pid, 4.0f, MAV_PARAM_TYPE_REAL32);
        mav_in(&m);
        assert_true(node.app.param[UPR_P_KP] == 3.0f);
        assert_int_equal(node.app.health.rej_signature, 2);
    }
}

static void test_bus_off_faults_and_never_resumes_on_its_own(void **s)
{
    (void)s;
    setup_armed();
    upr_app_can_bus_state(&node.app, UPR_CAN_ERROR_PASSIVE); /* failing, not failed: counted, flagged */
    can_sample(0.0, 5.4, 5.4);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_int_equal(node.app.health.can_error_passive, 1);
    upr_app_can_bus_state(&node.app, UPR_CAN_BUS_OFF);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_BUS_OFF);
    assert_true(g_hal.motor_nm == 0.0f);
    mav_sample(2, 0.0, 5.4, 5.4); /* samples on another link: still FAULT, and CLEAR refused while bus-off */
    upr_app_command(&node.app, UPR_CMD_CLEAR_FAULT, UPR_LINK_MAV);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    upr_app_can_bus_state(&node.app, UPR_CAN_ERROR_ACTIVE); /* the bus is back: nothing resumes by itself */
    mav_sample(3, 0.0, 5.4, 5.4);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    upr_app_command(&node.app, UPR_CMD_CLEAR_FAULT, UPR_LINK_MAV);
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_int_equal(node.app.health.can_bus_off, 1);
}

static void test_port_fault_is_permanent(void **s)
{
    (void)s;
    setup_armed();
    upr_app_port_fault(&node.app, "clock: HSE not ready");
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    assert_int_equal(node.app.fault, UPR_FAULT_PORT);
    assert_true(g_hal.motor_nm == 0.0f);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_CLEAR_FAULT);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_FAULT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc8_check_value),
        cmocka_unit_test(test_crc8_table_matches_the_polynomial),
        cmocka_unit_test(test_crc16_matches_mavgens),
        cmocka_unit_test(test_mav_scanner_matches_mavgens_parser),
        cmocka_unit_test(test_mav_tx_frame_matches_mavgens),
        cmocka_unit_test(test_can_codec_round_trip),
        cmocka_unit_test(test_param_defaults_equal_library_defaults),
        cmocka_unit_test(test_never_hearing_a_sample_stays_idle),
        cmocka_unit_test(test_lockstep_one_reply_per_sample),
        cmocka_unit_test(test_watchdog),
        cmocka_unit_test(test_rejected_frames_do_not_feed_the_watchdog),
        cmocka_unit_test(test_fault_latch_and_clearing_rule),
        cmocka_unit_test(test_reject_every_dlc_but_the_dbcs),
        cmocka_unit_test(test_reject_unknown_ids),
        cmocka_unit_test(test_every_single_bit_flip_is_rejected),
        cmocka_unit_test(test_repeated_and_skipped_counters),
        cmocka_unit_test(test_status_reports_rejects),
        cmocka_unit_test(test_mav_sample_gets_one_torque_reply),
        cmocka_unit_test(test_mav_unsafe_gain_refused),
        cmocka_unit_test(test_negative_kf_runs_with_the_gain_check_off),
        cmocka_unit_test(test_discrete_check_refuses_what_the_loop_cannot_hold),
        cmocka_unit_test(test_param_set_refused_while_active),
        cmocka_unit_test(test_saturated_torque_never_exceeds_the_configured_limit),
        cmocka_unit_test(test_gain_check_can_be_turned_off_loudly),
        cmocka_unit_test(test_can_param_set),
        cmocka_unit_test(test_can_frames_sent_pass_e2e_in_sequence),
        cmocka_unit_test(test_mav_rejects),
        cmocka_unit_test(test_free_running_sends_each_period),
        cmocka_unit_test(test_e2e_profile1_statuses_and_error_counter),
        cmocka_unit_test(test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog),
        cmocka_unit_test(test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog),
        cmocka_unit_test(test_stuck_loadcell_is_stale_after_n),
        cmocka_unit_test(test_encoder_spike_costs_two_samples_and_no_fault),
        cmocka_unit_test(test_param_push_is_checked_whole),
        cmocka_unit_test(test_can_param_commit_answers_every_value),
        cmocka_unit_test(test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time),
        cmocka_unit_test(test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time),
        cmocka_unit_test(test_free_running_counts_overruns),
        cmocka_unit_test(test_mav_sequence_per_sender),
        cmocka_unit_test(test_lost_samples_are_a_gap_not_a_rate_kick),
        cmocka_unit_test(test_can_gap_across_the_counter_wrap),
        cmocka_unit_test(test_heartbeat_from_boot_on_every_link),
        cmocka_unit_test(test_ftp_requests_answered_at_once),
        cmocka_unit_test(test_signing_refuses_unsigned_changes),
        cmocka_unit_test(test_bus_off_faults_and_never_resumes_on_its_own),
        cmocka_unit_test(test_port_fault_is_permanent),
    };
#ifdef UPR_APP_F32
    return cmocka_run_group_tests_name("firmware (float variant)", tests, NULL, NULL);
#else
    return cmocka_run_group_tests_name("firmware (fixed variant)", tests, NULL, NULL);
#endif
}
