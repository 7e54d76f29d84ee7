/* libFuzzer target: CAN frames into the app.
 * Input: records of 12 bytes: id (2, little endian, 11 bits; bit 15 the fix-up
 * flag; bit 14 of the first record selects free-running instead of lockstep,
 * and bit 13 sim-clock mode (in lockstep: time from SIM_TICK); bit 14 of a
 * later one without the fix-up flag skips 1-3 counter values of a frame: E2E
 * losses),
 * dlc (1), dt_us (1, x50), data (8). Flag bit 15 set: the target fixes up
 * the E2E CRC and counter, so valid frames with arbitrary content are
 * explored too; clear: raw bytes as they came. */
#include "fuzz_common.h"

#define RX_FRAMES   6u
#define LOSS_FRAMES 5u /* the frames a loss can hit: all but SIM_TICK (the regress inputs were found so) */

static uint8_t g_cnt[RX_FRAMES];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t off = 0;
    fuzz_reset(!(size >= 2 && (data[1] & 0x40u))); /* bit 14 of the first id: free-running */
    g_node.app.cfg.sim_clock = size >= 2 && (data[1] & 0x20u) && g_node.app.cfg.lockstep; /* bit 13: sim clock */
    memset(g_cnt, 0, sizeof g_cnt);
    while (off + 12 <= size) {
        const uint8_t *r = &data[off];
        const uint16_t raw_id = (uint16_t)(r[0] | (r[1] << 8));
        uint16_t id = (uint16_t)(raw_id & 0x7FFu);
        uint8_t dlc = (uint8_t)(r[2] & 0x0Fu);
        uint8_t f[8];
        memcpy(f, &r[4], 8);
        if (raw_id & 0x8000u) {
            /* map onto the RX frames, at their DBC length, and make it pass E2E */
            static const uint16_t ids[RX_FRAMES] = { UPR_CAN_SENSOR_ID,         UPR_CAN_COMMAND_ID,
                                                     UPR_CAN_PARAM_SET_ID,      UPR_CAN_SENSOR_CELLS_A_ID,
                                                     UPR_CAN_SENSOR_CELLS_B_ID, UPR_CAN_SIM_TICK_ID };
            static const uint16_t dids[RX_FRAMES] = { UPR_CAN_SENSOR_DATA_ID,         UPR_CAN_COMMAND_DATA_ID,
                                                      UPR_CAN_PARAM_SET_DATA_ID,      UPR_CAN_SENSOR_CELLS_A_DATA_ID,
                                                      UPR_CAN_SENSOR_CELLS_B_DATA_ID, UPR_CAN_SIM_TICK_DATA_ID };
            static const uint8_t dlcs[RX_FRAMES] = { UPR_CAN_SENSOR_DLC,         UPR_CAN_COMMAND_DLC,
                                                     UPR_CAN_PARAM_SET_DLC,      UPR_CAN_SENSOR_CELLS_A_DLC,
                                                     UPR_CAN_SENSOR_CELLS_B_DLC, UPR_CAN_SIM_TICK_DLC };
            const unsigned k = (unsigned)((raw_id & 0x3FFFu) % RX_FRAMES);
            id = ids[k];
            dlc = dlcs[k];
            upr_e2e_protect(dids[k], g_cnt[k], f, dlc);
            g_cnt[k] = (uint8_t)((g_cnt[k] + 1u) % 15u);
        } else if (raw_id & 0x4000u && off > 0) {
            /* lose frames */
            g_cnt[raw_id % LOSS_FRAMES] = (uint8_t)((g_cnt[raw_id % LOSS_FRAMES] + 1u + (raw_id >> 4) % 3u) % 15u);
        }
        upr_link_can_rx(&g_node.can, id, f, dlc > 8 ? 8 : dlc);
        g_hal.now_us += 50u * r[3];
        upr_app_poll(&g_node.app);
        check_torque();
        off += 12;
    }
    fuzz_report();
    return 0;
}
