/* Firmware tests (cmocka): the CAN link: every reject cause, E2E on what it sends, parameters by index, the counter wrap. */
#include "fw_test.h"

void test_reject_every_dlc_but_the_dbcs(void **s)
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

void test_reject_unknown_ids(void **s)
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

void test_every_single_bit_flip_is_rejected(void **s)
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

void test_repeated_and_skipped_counters(void **s)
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

void test_status_reports_rejects(void **s)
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

void test_can_param_set(void **s)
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

void test_can_frames_sent_pass_e2e_in_sequence(void **s)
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

void test_can_param_commit_answers_every_value(void **s)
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

/* CAN names a sample by SENSOR's E2E counter, mod 15: a frame lost at the
 * wrap (14 -> 0) is a gap of one, not of one plus a multiple of 16. */
void test_can_gap_across_the_counter_wrap(void **s)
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
