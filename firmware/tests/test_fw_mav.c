/* Firmware tests (cmocka): the MAVLink link: one reply per sample, rejects, per-sender sequences, FTP, signing. */
#include "fw_test.h"

void test_mav_sample_gets_one_torque_reply(void **s)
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

void test_mav_rejects(void **s)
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

void test_mav_sequence_per_sender(void **s)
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

/* MAVLink FTP: no files here, and the answer comes at once (MAVProxy tries FTP
 * for the parameters first and would wait out its timeouts otherwise). */
void test_ftp_requests_answered_at_once(void **s)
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

void test_signing_refuses_unsigned_changes(void **s)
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
