/* Firmware tests (cmocka): the state machine: replies, the watchdog, the fault latch and its clearing rule, the sample guard, the clocks, gaps, heartbeats, bus-off and port faults. */
#include "fw_test.h"

void test_never_hearing_a_sample_stays_idle(void **s)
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

void test_lockstep_one_reply_per_sample(void **s)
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

void test_watchdog(void **s)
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

void test_rejected_frames_do_not_feed_the_watchdog(void **s)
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

void test_fault_latch_and_clearing_rule(void **s)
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

void test_free_running_sends_each_period(void **s)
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

void test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog(void **s)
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
void test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog(void **s)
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

void test_stuck_loadcell_is_stale_after_n(void **s)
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

void test_encoder_spike_costs_two_samples_and_no_fault(void **s)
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

static void mav_tick(uint64_t t_us)
{
    mavlink_message_t m;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    st.current_tx_seq = mav_seq++;
    mavlink_msg_upr_sim_tick_pack_status(255, 0, &st, &m, t_us, (uint32_t)(t_us / 1000u));
    mav_in(&m);
}

void test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s)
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

void test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s)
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

void test_free_running_counts_overruns(void **s)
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

void test_lost_samples_are_a_gap_not_a_rate_kick(void **s)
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
            before = upr_variant_theta_dot(&node.app.out);
        }
        if (k == 49) {
            /* the rate over the gap is the true 0.1 rad/s, not ten times it */
            assert_true(fabsf(upr_variant_theta_dot(&node.app.out) - before) < 0.02f);
        }
    }
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_int_equal(node.app.health.gaps, 1);
    (void)mav_out(MAVLINK_MSG_ID_UPR_TORQUE, &m);
    mavlink_msg_upr_torque_decode(&m, &t);
    assert_int_equal(t.sample_idx, 59);
}

void test_heartbeat_from_boot_on_every_link(void **s)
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

void test_bus_off_faults_and_never_resumes_on_its_own(void **s)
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

void test_port_fault_is_permanent(void **s)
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
