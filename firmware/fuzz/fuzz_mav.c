/* libFuzzer target: the MAVLink byte stream into the app, and the same
 * bytes, cut into the same reads, through the receive scanner and mavgen's
 * parser side by side (firmware/tests/mav_frame_diff.h): any difference
 * aborts. Byte 0 selects the mode (bit 1: free-running; bit 2: sim clock, in
 * lockstep; bit 3: signing, the app and the side-by-side check given a
 * key; bit 4 with bit 3: the framed records below signed with it): even, the rest
 * is a raw byte stream (chunks of
 * it, with time passing); odd, the rest is a list of (msgid selector,
 * length, payload) records that the target frames correctly (MAVLink 2,
 * good CRC, sequential seq unless the selector's top bit says frames were
 * lost), so valid messages with arbitrary content (PARAM_SET, commands,
 * samples) reach the app. */
#include "fuzz_common.h"
#include "mav_frame_diff.h"

static const uint32_t MSGIDS[] = {
    MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE,  MAVLINK_MSG_ID_UPR_COMMAND,        MAVLINK_MSG_ID_PARAM_SET,
    MAVLINK_MSG_ID_PARAM_REQUEST_READ, MAVLINK_MSG_ID_PARAM_REQUEST_LIST, MAVLINK_MSG_ID_HEARTBEAT,
    MAVLINK_MSG_ID_UPR_TORQUE,         MAVLINK_MSG_ID_STATUSTEXT,         MAVLINK_MSG_ID_UPR_SIM_TICK,
};

/* The stream the app was given, and its reads, for the side-by-side check. */
static uint8_t g_stream[1u << 16]; /* a longer input is checked on its first 64 KiB */
static uint16_t g_cuts[1u << 16];
static mav_diff_frame_t g_frames[(1u << 16) / 8u + 8u];
static size_t g_nstream, g_ncuts;

static void keep(const uint8_t *p, size_t n)
{
    if (n > 0u && g_nstream + n <= sizeof g_stream && g_ncuts < sizeof g_cuts / sizeof g_cuts[0]) {
        memcpy(&g_stream[g_nstream], p, n);
        g_nstream += n;
        g_cuts[g_ncuts++] = (uint16_t)n;
    }
}

static const uint8_t g_key[32] = { 1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 16,
                                   17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32 };

static void check_scanner(int signing)
{
    const uint8_t *const key = g_key;
    char why[200];
    if (mav_frame_diff(g_stream, g_nstream, g_cuts, g_ncuts, signing ? key : NULL, g_frames,
                       sizeof g_frames / sizeof g_frames[0], why, sizeof why) < 0) {
        fprintf(stderr, "the scanner differs from mavgen's parser: %s\n", why);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t off = 1;
    if (size == 0) {
        return 0;
    }
    g_nstream = 0u;
    g_ncuts = 0u;
    fuzz_reset((data[0] & 2) == 0);
    g_node.app.cfg.sim_clock = (data[0] & 4) != 0 && g_node.app.cfg.lockstep; /* time from UPR_SIM_TICK */
    if ((data[0] & 8) != 0) {
        upr_link_mav_set_signing_key(&g_node.mav, g_key); /* and the records below are signed with it */
    }
    if ((data[0] & 1) == 0) {
        while (off < size) {
            const size_t n = (size_t)(1 + data[off] % 64);
            const size_t take = (off + 1 + n <= size) ? n : size - off - 1;
            upr_link_mav_rx(&g_node.mav, &data[off + 1], take);
            keep(&data[off + 1], take);
            g_hal.now_us += 100u * (data[off] >> 6);
            upr_app_poll(&g_node.app);
            check_torque();
            off += 1 + take;
        }
        check_scanner((data[0] & 8) != 0);
        fuzz_report();
        return 0;
    }
    {
        mavlink_status_t st;
        mavlink_signing_t sg;
        memset(&st, 0, sizeof st);
        memset(&sg, 0, sizeof sg);
        if ((data[0] & 24) == 24) {
            memcpy(sg.secret_key, g_key, sizeof sg.secret_key);
            sg.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
            sg.timestamp = 1000u;
            st.signing = &sg;
        }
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
            upr_link_mav_rx(&g_node.mav, buf, n);
            keep(buf, n);
            g_hal.now_us += 500u;
            upr_app_poll(&g_node.app);
            check_torque();
        }
    }
    check_scanner((data[0] & 8) != 0);
    fuzz_report();
    return 0;
}
