/* Cross-language golden vectors: the C codecs (cantools-generated CAN,
 * mavgen-generated MAVLink, our E2E) encode here and Python decodes with
 * cantools and pymavlink, and back (tests/py/test_proto.py).
 *
 *   proto_vectors can-encode      JSON lines {name, id, data, fields} for a fixed set of values
 *   proto_vectors can-decode      stdin "ID HEX" lines -> JSON {id, e2e, fields}
 *   proto_vectors mav-encode      one hex line per MAVLink frame, values in a JSON line before it
 *   proto_vectors mav-decode      stdin hex stream -> JSON per decoded frame
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "upr_can_meta.h"
#include "upr_e2e.h"
#include "upright.h"
#include "upright/mavlink.h"

static void hex(const uint8_t *d, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        printf("%02x", d[i]);
    }
}

static void can_encode(void)
{
    int k;
    for (k = 0; k < 8; k++) {
        uint8_t f[8];
        struct upright_sensor_t a;
        struct upright_sensor_cells_a_t c;
        struct upright_torque_t t;
        struct upright_torque_parts_t tp;
        struct upright_status_t st;
        const uint8_t cnt = (uint8_t)(k * 2 % 15);
        upright_sensor_init(&a);
        a.age_ms = (uint8_t)(k * 2 % 16);
        a.enc_count = (int16_t)(k * 4099 - 16000);
        a.ft_sum = (int16_t)(k * 9000 - 32768);
        a.fh_sum = (int16_t)(32767 - k * 7);
        upright_sensor_pack(f, &a, 8);
        upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, cnt, f, UPR_CAN_SENSOR_DLC);
        printf("{\"name\": \"SENSOR\", \"id\": %u, \"data\": \"", UPR_CAN_SENSOR_ID);
        hex(f, UPR_CAN_SENSOR_DLC);
        /* the DBC's physical sums: the raw value + 65536 counts */
        printf("\", \"fields\": {\"COUNTER\": %u, \"AGE_MS\": %u, \"ENC_COUNT\": %d, \"FT_SUM\": %ld, "
               "\"FH_SUM\": %ld}}\n",
               cnt, a.age_ms, a.enc_count, (long)a.ft_sum + 65536L, (long)a.fh_sum + 65536L);
        upright_sensor_cells_a_init(&c);
        c.lc1_count = (uint16_t)(k * 9000);
        c.lc2_count = (uint16_t)(65535 - k);
        upright_sensor_cells_a_pack(f, &c, 8);
        upr_e2e_protect(UPR_CAN_SENSOR_CELLS_A_DATA_ID, cnt, f, UPR_CAN_SENSOR_CELLS_A_DLC);
        printf("{\"name\": \"SENSOR_CELLS_A\", \"id\": %u, \"data\": \"", UPR_CAN_SENSOR_CELLS_A_ID);
        hex(f, UPR_CAN_SENSOR_CELLS_A_DLC);
        printf("\", \"fields\": {\"COUNTER\": %u, \"LC1_COUNT\": %u, \"LC2_COUNT\": %u}}\n", cnt, c.lc1_count,
               c.lc2_count);
        upright_torque_init(&t);
        t.sample_ctr = (uint8_t)(k % 15);
        t.tau = (int16_t)(k * 5000 - 20000);
        upright_torque_pack(f, &t, 8);
        upr_e2e_protect(UPR_CAN_TORQUE_DATA_ID, cnt, f, UPR_CAN_TORQUE_DLC);
        printf("{\"name\": \"TORQUE\", \"id\": %u, \"data\": \"", UPR_CAN_TORQUE_ID);
        hex(f, UPR_CAN_TORQUE_DLC);
        printf("\", \"fields\": {\"COUNTER\": %u, \"SAMPLE_CTR\": %u, \"TAU\": %.4f}}\n", cnt, t.sample_ctr,
               t.tau * 1e-4);
        upright_torque_parts_init(&tp);
        tp.sample_ctr = (uint8_t)(14 - k);
        tp.tau_theta = (int16_t)(-k * 3);
        tp.tau_force = (int16_t)(k * 4681);
        upright_torque_parts_pack(f, &tp, 8);
        upr_e2e_protect(UPR_CAN_TORQUE_PARTS_DATA_ID, cnt, f, UPR_CAN_TORQUE_PARTS_DLC);
        printf("{\"name\": \"TORQUE_PARTS\", \"id\": %u, \"data\": \"", UPR_CAN_TORQUE_PARTS_ID);
        hex(f, UPR_CAN_TORQUE_PARTS_DLC);
        printf("\", \"fields\": {\"COUNTER\": %u, \"SAMPLE_CTR\": %u, \"TAU_THETA\": %.4f, \"TAU_FORCE\": %.4f}}\n",
               cnt, tp.sample_ctr, tp.tau_theta * 1e-4, tp.tau_force * 1e-4);
        upright_status_init(&st);
        st.state = (uint8_t)(k % 4);
        st.flags = (uint16_t)(1u << k | 0x1000u);
        st.rej_id = (uint8_t)k;
        st.rej_len = (uint8_t)(k + 1);
        st.rej_crc = (uint8_t)(k * 30);
        st.rej_seq = 255;
        upright_status_pack(f, &st, 8);
        upr_e2e_protect(UPR_CAN_STATUS_DATA_ID, cnt, f, UPR_CAN_STATUS_DLC);
        printf("{\"name\": \"STATUS\", \"id\": %u, \"data\": \"", UPR_CAN_STATUS_ID);
        hex(f, 8);
        printf("\", \"fields\": {\"COUNTER\": %u, \"STATE\": %u, \"FLAGS\": %u, \"REJ_ID\": %u, \"REJ_LEN\": %u, "
               "\"REJ_CRC\": %u, \"REJ_SEQ\": %u}}\n",
               cnt, st.state, st.flags, st.rej_id, st.rej_len, st.rej_crc, st.rej_seq);
    }
}

static int unhex(const char *s, uint8_t *out, size_t max)
{
    size_t n = 0;
    while (s[0] && s[1] && n < max) {
        unsigned v;
        if (sscanf(s, "%2x", &v) != 1) {
            return -1;
        }
        out[n++] = (uint8_t)v;
        s += 2;
    }
    return (int)n;
}

static int dlc_of(unsigned id)
{
    switch (id) {
    case UPR_CAN_SENSOR_ID: return UPR_CAN_SENSOR_DLC;
    case UPR_CAN_SENSOR_CELLS_A_ID: return UPR_CAN_SENSOR_CELLS_A_DLC;
    case UPR_CAN_SENSOR_CELLS_B_ID: return UPR_CAN_SENSOR_CELLS_B_DLC;
    case UPR_CAN_COMMAND_ID: return UPR_CAN_COMMAND_DLC;
    default: return -1;
    }
}

static void can_decode(void)
{
    char line[256], hx[64];
    unsigned id;
    while (fgets(line, sizeof line, stdin)) {
        uint8_t f[8];
        upr_e2e_rx_t rx;
        int n;
        upr_e2e_rx_init(&rx, UPR_E2E_MAX_DELTA_DEFAULT);
        if (sscanf(line, "%x %63s", &id, hx) != 2) {
            printf("{\"error\": \"bad line\"}\n");
            continue;
        }
        n = dlc_of(id);
        if (n < 0) {
            printf("{\"id\": %u, \"error\": \"not a host-to-node frame\"}\n", id);
            continue;
        }
        if (unhex(hx, f, 8) != n) {
            printf("{\"error\": \"bad length\"}\n");
            continue;
        }
        if (id == UPR_CAN_SENSOR_ID) {
            struct upright_sensor_t a;
            const int ok = upr_e2e_check(&rx, UPR_CAN_SENSOR_DATA_ID, f, (uint8_t)n) == UPR_E2E_OK;
            upright_sensor_unpack(&a, f, (size_t)n);
            printf("{\"id\": %u, \"e2e_ok\": %d, \"fields\": {\"COUNTER\": %u, \"AGE_MS\": %u, \"ENC_COUNT\": %d, "
                   "\"FT_SUM\": %ld, \"FH_SUM\": %ld}}\n",
                   id, ok, a.counter, a.age_ms, a.enc_count, (long)a.ft_sum + 65536L, (long)a.fh_sum + 65536L);
        } else if (id == UPR_CAN_SENSOR_CELLS_A_ID) {
            struct upright_sensor_cells_a_t c;
            const int ok = upr_e2e_check(&rx, UPR_CAN_SENSOR_CELLS_A_DATA_ID, f, (uint8_t)n) == UPR_E2E_OK;
            upright_sensor_cells_a_unpack(&c, f, (size_t)n);
            printf(
                "{\"id\": %u, \"e2e_ok\": %d, \"fields\": {\"COUNTER\": %u, \"LC1_COUNT\": %u, \"LC2_COUNT\": %u}}\n",
                id, ok, c.counter, c.lc1_count, c.lc2_count);
        } else if (id == UPR_CAN_SENSOR_CELLS_B_ID) {
            struct upright_sensor_cells_b_t c;
            const int ok = upr_e2e_check(&rx, UPR_CAN_SENSOR_CELLS_B_DATA_ID, f, (uint8_t)n) == UPR_E2E_OK;
            upright_sensor_cells_b_unpack(&c, f, (size_t)n);
            printf(
                "{\"id\": %u, \"e2e_ok\": %d, \"fields\": {\"COUNTER\": %u, \"LC3_COUNT\": %u, \"LC4_COUNT\": %u}}\n",
                id, ok, c.counter, c.lc3_count, c.lc4_count);
        } else {
            struct upright_command_t c;
            const int ok = upr_e2e_check(&rx, UPR_CAN_COMMAND_DATA_ID, f, (uint8_t)n) == UPR_E2E_OK;
            upright_command_unpack(&c, f, 8);
            printf("{\"id\": %u, \"e2e_ok\": %d, \"fields\": {\"COUNTER\": %u, \"CMD\": %u, \"ARG\": %u}}\n", id, ok,
                   c.counter, c.cmd, (unsigned)c.arg);
        }
    }
}

static void emit(const mavlink_message_t *m)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, m);
    hex(buf, n);
    printf("\n");
}

static void mav_encode(void)
{
    mavlink_message_t m;
    mavlink_status_t st;
    char text[50] = "KP refused: unsafe gains: (18) Kp>MLg margin -0.6";
    char pid[16] = "KP";
    memset(&st, 0, sizeof st);
    printf("{\"msg\": \"UPR_TORQUE\", \"sample_idx\": 123456, \"tau_nm\": -0.75, \"tau_theta_nm\": 0.125, "
           "\"tau_force_nm\": -0.875, \"flags\": 4097, \"state\": 2}\n");
    mavlink_msg_upr_torque_pack_status(1, 1, &st, &m, 123456u, -0.75f, 0.125f, -0.875f, 4097u, 2u, 0u);
    emit(&m);
    printf("{\"msg\": \"UPR_TELEMETRY\", \"uptime_ms\": 4000000000, \"tau_f_ns\": 75.5, \"theta_dot_radps\": -0.25, "
           "\"samples_ok\": 42000, \"rej_unknown\": 1, \"rej_length\": 2, \"rej_crc\": 3, \"rej_seq\": 4, \"flags\": "
           "64, \"state\": 3, \"fault_cause\": 2}\n");
    mavlink_msg_upr_telemetry_pack_status(1, 1, &st, &m, 4000000000u, 75.5f, -0.25f, 42000u, 1u, 2u, 3u, 4u, 64u, 3u,
                                          2u);
    emit(&m);
    printf("{\"msg\": \"STATUSTEXT\", \"severity\": 3, \"text\": \"%.50s\"}\n", text);
    mavlink_msg_statustext_pack_status(1, 1, &st, &m, 3u, text, 0u, 0u);
    emit(&m);
    printf("{\"msg\": \"PARAM_VALUE\", \"param_id\": \"KP\", \"param_value\": 2.5, \"param_type\": 9, \"param_count\": "
           "24, \"param_index\": 0}\n");
    mavlink_msg_param_value_pack_status(1, 1, &st, &m, pid, 2.5f, 9u, 24u, 0u);
    emit(&m);
    printf("{\"msg\": \"HEARTBEAT\", \"type\": 0, \"autopilot\": 8, \"base_mode\": 128, \"custom_mode\": 2, "
           "\"system_status\": 4}\n");
    mavlink_msg_heartbeat_pack_status(1, 1, &st, &m, 0u, 8u, 128u, 2u, 4u);
    emit(&m);
}

static void mav_decode(void)
{
    static char line[8192];
    static uint8_t bytes[4096];
    mavlink_message_t rx, msg;
    mavlink_status_t st, r;
    memset(&rx, 0, sizeof rx);
    memset(&st, 0, sizeof st);
    while (fgets(line, sizeof line, stdin)) {
        const int n = unhex(line, bytes, sizeof bytes);
        int i;
        for (i = 0; i < n; i++) {
            const uint8_t res = mavlink_frame_char_buffer(&rx, &st, bytes[i], &msg, &r);
            if (res == MAVLINK_FRAMING_INCOMPLETE) {
                continue;
            }
            if (res != MAVLINK_FRAMING_OK) {
                printf("{\"error\": \"bad frame\", \"msgid\": %u}\n", (unsigned)msg.msgid);
                continue;
            }
            if (msg.msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE) {
                mavlink_upr_sensor_sample_t s;
                mavlink_msg_upr_sensor_sample_decode(&msg, &s);
                printf("{\"msg\": \"UPR_SENSOR_SAMPLE\", \"seq\": %u, \"sample_idx\": %u, \"encoder_count\": %d, "
                       "\"loadcell_count\": [%u, %u, %u, %u], \"age_us\": %u}\n",
                       msg.seq, (unsigned)s.sample_idx, (int)s.encoder_count, s.loadcell_count[0], s.loadcell_count[1],
                       s.loadcell_count[2], s.loadcell_count[3], s.age_us);
            } else if (msg.msgid == MAVLINK_MSG_ID_UPR_COMMAND) {
                mavlink_upr_command_t c;
                mavlink_msg_upr_command_decode(&msg, &c);
                printf("{\"msg\": \"UPR_COMMAND\", \"seq\": %u, \"command\": %u}\n", msg.seq, c.command);
            } else if (msg.msgid == MAVLINK_MSG_ID_PARAM_SET) {
                mavlink_param_set_t p;
                char id[17];
                mavlink_msg_param_set_decode(&msg, &p);
                memcpy(id, p.param_id, 16);
                id[16] = '\0';
                printf("{\"msg\": \"PARAM_SET\", \"seq\": %u, \"param_id\": \"%s\", \"param_value\": %.9g}\n", msg.seq,
                       id, (double)p.param_value);
            } else {
                printf("{\"msg\": \"other\", \"msgid\": %u}\n", (unsigned)msg.msgid);
            }
        }
    }
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: proto_vectors can-encode|can-decode|mav-encode|mav-decode\n");
        return 2;
    }
    if (strcmp(argv[1], "can-encode") == 0) {
        can_encode();
    } else if (strcmp(argv[1], "can-decode") == 0) {
        can_decode();
    } else if (strcmp(argv[1], "mav-encode") == 0) {
        mav_encode();
    } else if (strcmp(argv[1], "mav-decode") == 0) {
        mav_decode();
    } else {
        fprintf(stderr, "proto_vectors: unknown mode %s\n", argv[1]);
        return 2;
    }
    return 0;
}
