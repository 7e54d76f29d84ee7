/*
 * Firmware tick benchmark: the whole control task for one sample, as a port
 * runs it, between two marker calls: a MAVLink UPR_SENSOR_SAMPLE frame
 * handed to upr_app_serial_rx (framing, CRC, sequence, guard, step, the
 * UPR_TORQUE reply encoded) then upr_app_poll; and the same over CAN, the
 * SENSOR frame through upr_app_can_rx (DBC decode, E2E, guard, step, the
 * TORQUE frame encoded, and on the tick in ten TORQUE_PARTS too) then
 * upr_app_poll. Lockstep and ACTIVE, fixed
 * point, nominal inputs. The HAL here is a stub (named upr_hal_*, and left
 * out of the count with the harness): what a board's UART or CAN driver
 * costs is the port's, not the app's.
 */
#include <stdint.h>
#include <string.h>

#include "bench_common.h"
#include "upr_node.h"
#include "upr_can_meta.h"
#include "upr_hal.h"
#include "upright.h"

#define BENCH_TICKS 8
#define CPR         102400
#define ZERO        32768

void bench_mark_begin(void)
{
    __asm volatile("" ::: "memory");
}
void bench_mark_end(void)
{
    __asm volatile("" ::: "memory");
}

static uint32_t g_now_us = 1000000u;
static uint32_t g_tx_bytes, g_tx_frames;

uint32_t upr_hal_time_us(void)
{
    return g_now_us;
}
void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    (void)id;
    (void)data;
    (void)dlc;
    g_tx_frames++;
}
void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    (void)data;
    g_tx_bytes += (uint32_t)len;
}
void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm;
}

static upr_node_t bench_node;
static uint8_t bench_cnt_a, bench_cnt_c, bench_seq;

/* the nominal sample: theta 0.01 rad, F_T 5.4 N, F_H 5.5 N, half on each cell
 * (20 N over 32768 counts per cell) */
static uint16_t bench_lc(int32_t milli_n)
{
    return (uint16_t)(ZERO + milli_n * 32768 / 20000);
}
static int32_t bench_enc(void)
{
    return 163; /* 0.01 rad at 102400 counts/rev */
}

static void bench_can_frame(uint8_t f[8])
{
    struct upright_sensor_t m;
    upright_sensor_init(&m);
    m.enc_count = (int16_t)bench_enc();
    m.ft_sum = (int16_t)(2 * (int32_t)bench_lc(2700) - 65536);
    m.fh_sum = (int16_t)(2 * (int32_t)bench_lc(2750) - 65536);
    upright_sensor_pack(f, &m, 8);
    upr_e2e_protect(UPR_CAN_SENSOR_DATA_ID, bench_cnt_a, f, UPR_CAN_SENSOR_DLC);
    bench_cnt_a = (uint8_t)((bench_cnt_a + 1u) % 15u);
}

static void bench_can_command(uint8_t cmd)
{
    struct upright_command_t m;
    uint8_t f[8];
    upright_command_init(&m);
    m.cmd = cmd;
    upright_command_pack(f, &m, 8);
    upr_e2e_protect(UPR_CAN_COMMAND_DATA_ID, bench_cnt_c, f, 8);
    bench_cnt_c = (uint8_t)((bench_cnt_c + 1u) % 15u);
    upr_link_can_rx(&bench_node.can, UPR_CAN_COMMAND_ID, f, 8);
}

static uint16_t bench_mav_frame(uint32_t idx, uint8_t *buf)
{
    mavlink_message_t m;
    mavlink_status_t st;
    const uint16_t lc[4] = { bench_lc(2700), bench_lc(2750), bench_lc(2700), bench_lc(2750) };
    memset(&st, 0, sizeof st);
    st.current_tx_seq = bench_seq++;
    (void)mavlink_msg_upr_sensor_sample_pack_status(255, 0, &st, &m, idx, bench_enc(), lc, 0);
    return mavlink_msg_to_send_buffer(buf, &m);
}

static void bench_report(const char *name, uint32_t ok, uint32_t stack)
{
    semihost_puts("upr-bench path tick ");
    semihost_puts(name);
    semihost_puts(ok ? " flags=0 want=0 stack=" : " flags=1 want=0 stack=");
    bench_put_u32(stack, 10u);
    semihost_puts(ok ? "\n" : " MISMATCH\n");
}

int main(void)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    uint8_t a[8];
    static uint8_t mbuf[MAVLINK_MAX_PACKET_LEN];
    uint32_t idx = 0u;
    uintptr_t sp;
    int failures = 0;
    int k;
    cfg.lockstep = true;
    upr_node_init(&bench_node, &cfg);
    semihost_puts("upr-bench begin\n");
    /* warm up over CAN and arm */
    bench_can_frame(a);
    idx++;
    upr_link_can_rx(&bench_node.can, UPR_CAN_SENSOR_ID, a, 8);
    upr_app_poll(&bench_node.app);
    g_now_us += 1000u;
    bench_can_command(UPR_CMD_ARM);
    /* ten ticks: the 9th is the common one (TORQUE alone), the 10th also
     * sends TORQUE_PARTS (every 10th reply; the warm-up sample's was the 1st) */
    for (k = 0; k < BENCH_TICKS + 2; k++) {
        const uint32_t frames = g_tx_frames;
        bench_can_frame(a);
        idx++;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        upr_link_can_rx(&bench_node.can, UPR_CAN_SENSOR_ID, a, 8);
        upr_app_poll(&bench_node.app);
        bench_mark_end();
        g_now_us += 1000u;
        {
            const int ok = bench_node.app.state == UPR_STATE_ACTIVE && g_tx_frames > frames;
            failures += !ok;
            const uint32_t sent = g_tx_frames - frames;
            failures += k == BENCH_TICKS + 1 && sent != 2u; /* TORQUE and TORQUE_PARTS */
            bench_report(k == BENCH_TICKS       ? "can"
                         : k == BENCH_TICKS + 1 ? "can_parts"
                                                : "can_warmup",
                         (uint32_t)ok, bench_depth(sp));
        }
    }
    for (k = 0; k < BENCH_TICKS; k++) {
        const uint32_t bytes = g_tx_bytes;
        const uint16_t n = bench_mav_frame(idx++, mbuf);
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        upr_link_mav_rx(&bench_node.mav, mbuf, n);
        upr_app_poll(&bench_node.app);
        bench_mark_end();
        g_now_us += 1000u;
        {
            const int ok = bench_node.app.state == UPR_STATE_ACTIVE && g_tx_bytes > bytes;
            failures += !ok;
            bench_report(k == BENCH_TICKS - 1 ? "mavlink" : "mavlink_warmup", (uint32_t)ok, bench_depth(sp));
        }
    }
    semihost_puts(failures == 0 ? "upr-bench done\n" : "upr-bench FAILED\n");
    return failures == 0 ? 0 : 1;
}
