/* Firmware tests: the shared node and helpers; see fw_test.h. */
#include "fw_test.h"

upr_node_t node;

uint8_t cnt_a, cnt_b, cnt_c, cnt_d, cnt_t, mav_seq;

int32_t enc_of(double theta)
{
    return (int32_t)lround(theta / (2 * PI_D / CPR));
}

/* A cell's count, clamped to the ADC's range (20 N and more: the high rail). */
uint16_t lc_of(double f_n)
{
    const long c = lround(f_n / NPC + ZERO);
    return (uint16_t)(c < 0 ? 0 : c > 65535 ? 65535 : c);
}

/* Two cells as SENSOR sums them: the DBC's rails for a cell at its rail. */
int16_t sum_raw(uint16_t c0, uint16_t c1)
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

void setup_app(int lockstep)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    cfg.lockstep = lockstep != 0;
    fake_hal_reset();
    upr_node_init(&node, &cfg);
    cnt_a = cnt_b = cnt_c = cnt_d = cnt_t = 0;
    mav_seq = 0;
}

/* A SENSOR frame: the forces as sums of two equal cells, the next counter. */
void sensor_frame(double theta, double ft, double fh, uint8_t f[8])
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
void cells_frame(int pair, uint16_t c0, uint16_t c1, uint8_t f[8])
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

void can_cells(int pair, uint16_t c0, uint16_t c1)
{
    uint8_t f[8];
    cells_frame(pair, c0, c1, f);
    upr_link_can_rx(&node.can, pair == 0 ? UPR_CAN_SENSOR_CELLS_A_ID : UPR_CAN_SENSOR_CELLS_B_ID, f,
                    pair == 0 ? UPR_CAN_SENSOR_CELLS_A_DLC : UPR_CAN_SENSOR_CELLS_B_DLC);
}

/* One sample over CAN, then 1 ms passes. */
void can_sample(double theta, double ft, double fh)
{
    uint8_t f[8];
    sensor_frame(theta, ft, fh, f);
    upr_link_can_rx(&node.can, UPR_CAN_SENSOR_ID, f, 8);
    upr_app_poll(&node.app);
    g_hal.now_us += 1000u;
}

void can_command(uint8_t cmd)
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
void setup_armed(void)
{
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
}

size_t count_id(uint16_t id)
{
    size_t i, n = 0;
    for (i = 0; i < g_hal.nframes; i++) {
        n += g_hal.frames[i].id == id;
    }
    return n;
}

const fake_frame_t *last_id(uint16_t id)
{
    size_t i;
    for (i = g_hal.nframes; i-- > 0;) {
        if (g_hal.frames[i].id == id) {
            return &g_hal.frames[i];
        }
    }
    return NULL;
}

uint32_t total_rejects(void)
{
    uint32_t t = 0;
    int i;
    for (i = 0; i < UPR_REJ_COUNT; i++) {
        t += node.app.rejects[UPR_LINK_CAN][i];
    }
    return t;
}

void mav_in(const mavlink_message_t *m)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, m);
    upr_link_mav_rx(&node.mav, buf, n);
}

/* One sample over MAVLink, nothing else. */
void mav_sample_only(uint32_t idx, double theta, double ft, double fh)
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
void mav_sample(uint32_t idx, double theta, double ft, double fh)
{
    mav_sample_only(idx, theta, ft, fh);
    upr_app_poll(&node.app);
    g_hal.now_us += 1000u;
}

void mav_param_set(const char *id, float v)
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
int mav_out(uint32_t msgid, mavlink_message_t *last)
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
