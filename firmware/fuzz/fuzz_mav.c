/* libFuzzer target: the MAVLink byte stream into the app.
 * Byte 0 selects the mode (bit 1: free-running; bit 2: sim clock, in
 * lockstep): even, the rest is a raw byte stream (chunks of
 * it, with time passing); odd, the rest is a list of (msgid selector,
 * length, payload) records that the target frames correctly (MAVLink 2,
 * good CRC, sequential seq unless the selector's top bit says frames were
 * lost), so valid messages with arbitrary content (PARAM_SET, commands,
 * samples) reach the app. */
#include "fuzz_common.h"

static const uint32_t MSGIDS[] = {
    MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE,  MAVLINK_MSG_ID_UPR_COMMAND,        MAVLINK_MSG_ID_PARAM_SET,
    MAVLINK_MSG_ID_PARAM_REQUEST_READ, MAVLINK_MSG_ID_PARAM_REQUEST_LIST, MAVLINK_MSG_ID_HEARTBEAT,
    MAVLINK_MSG_ID_UPR_TORQUE,         MAVLINK_MSG_ID_STATUSTEXT,         MAVLINK_MSG_ID_UPR_SIM_TICK,
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t off = 1;
    if (size == 0) {
        return 0;
    }
    fuzz_reset((data[0] & 2) == 0);
    g_app.cfg.sim_clock = (data[0] & 4) != 0 && g_app.cfg.lockstep; /* time from UPR_SIM_TICK */
    if ((data[0] & 1) == 0) {
        while (off < size) {
            const size_t n = (size_t)(1 + data[off] % 64);
            const size_t take = (off + 1 + n <= size) ? n : size - off - 1;
            upr_app_serial_rx(&g_app, &data[off + 1], take);
            g_hal.now_us += 100u * (data[off] >> 6);
            upr_app_poll(&g_app);
            check_torque();
            off += 1 + take;
        }
        fuzz_report();
        return 0;
    }
    {
        mavlink_status_t st;
        memset(&st, 0, sizeof st);
        while (off + 2 <= size) {
            mavlink_message_t m;
            uint8_t buf[MAVLINK_MAX_PACKET_LEN];
            const uint32_t msgid = MSGIDS[(data[off] & 0x7Fu) % (sizeof MSGIDS / sizeof MSGIDS[0])];
            const mavlink_msg_entry_t *e = mavlink_get_msg_entry(msgid);
            size_t len = data[off + 1];
            uint16_t n;
            if (data[off] & 0x80u) {
                st.current_tx_seq = (uint8_t)(st.current_tx_seq + 1u + (data[off + 1] & 3u)); /* frames lost */
            }
            off += 2;
            if (e == NULL) {
                break;
            }
            if (len > e->max_msg_len) {
                len = e->max_msg_len;
            }
            if (off + len > size) {
                len = size - off;
            }
            memset(&m, 0, sizeof m);
            memcpy(_MAV_PAYLOAD_NON_CONST(&m), &data[off], len);
            m.msgid = msgid;
            off += len;
            (void)mavlink_finalize_message_buffer(&m, 255, 0, &st, e->min_msg_len, e->max_msg_len, e->crc_extra);
            n = mavlink_msg_to_send_buffer(buf, &m);
            upr_app_serial_rx(&g_app, buf, n);
            g_hal.now_us += 500u;
            upr_app_poll(&g_app);
            check_torque();
        }
    }
    fuzz_report();
    return 0;
}
