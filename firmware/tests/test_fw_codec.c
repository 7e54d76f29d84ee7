/* Firmware tests (cmocka): the CRCs, the MAVLink frame scanner and framer against mavgen, the CAN codec, the E2E receiver, the parameter defaults. */
#include "fw_test.h"
#include "mav_frame_diff.h"

/* The table-driven CRC against the bitwise definition, for every CRC state
 * and every byte. */
void test_crc8_table_matches_the_polynomial(void **s)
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

void test_crc8_check_value(void **s)
{
    (void)s;
    assert_int_equal(upr_crc8_j1850((const uint8_t *)"123456789", 9), 0x4B); /* CRC-8/SAE-J1850 check */
}

/* The CRC-16/MCRF4XX tables against mavgen's bitwise crc_accumulate: every
 * entry, and buffers of every length to 300 from random states. */
void test_crc16_matches_mavgens(void **s)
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
void test_mav_scanner_matches_mavgens_parser(void **s)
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
void test_mav_tx_frame_matches_mavgens(void **s)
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

void test_can_codec_round_trip(void **s)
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

void test_param_defaults_equal_library_defaults(void **s)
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

static void e2e_frame(uint8_t counter, uint8_t f[8])
{
    memset(f, 0, 8);
    f[2] = 0x5A;
    upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, counter, f, 8);
}

void test_e2e_profile1_statuses_and_error_counter(void **s)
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
