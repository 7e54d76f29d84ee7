/* E2E profile 1 style protection; see upr_e2e.h. */
#include "upr_e2e.h"

uint8_t upr_crc8_j1850_update(uint8_t crc, const uint8_t *data, size_t len)
{
    size_t i;
    unsigned b;
    for (i = 0u; i < len; i++) {
        crc = (uint8_t)(crc ^ data[i]);
        for (b = 0u; b < 8u; b++) {
            crc = (uint8_t)((crc & 0x80u) ? (uint8_t)((crc << 1) ^ 0x1Du) : (uint8_t)(crc << 1));
        }
    }
    return crc;
}

uint8_t upr_crc8_j1850(const uint8_t *data, size_t len)
{
    return (uint8_t)(upr_crc8_j1850_update(0xFFu, data, len) ^ 0xFFu);
}

uint8_t upr_e2e_crc(uint16_t data_id, const uint8_t frame[8])
{
    const uint8_t id[2] = {(uint8_t)(data_id & 0xFFu), (uint8_t)(data_id >> 8)};
    uint8_t crc = upr_crc8_j1850_update(0xFFu, id, 2u);
    crc = upr_crc8_j1850_update(crc, &frame[1], 7u);
    return (uint8_t)(crc ^ 0xFFu);
}

void upr_e2e_protect(uint16_t data_id, uint8_t counter, uint8_t frame[8])
{
    frame[1] = (uint8_t)((frame[1] & 0xF0u) | (counter % UPR_E2E_COUNTER_MOD));
    frame[0] = upr_e2e_crc(data_id, frame);
}

upr_e2e_result_t upr_e2e_check(upr_e2e_rx_t *rx, uint16_t data_id, const uint8_t frame[8])
{
    const uint8_t cnt = (uint8_t)(frame[1] & 0x0Fu);
    if (frame[0] != upr_e2e_crc(data_id, frame)) {
        return UPR_E2E_BAD_CRC;
    }
    if (cnt >= UPR_E2E_COUNTER_MOD) {
        return UPR_E2E_SKIPPED; /* 15 is never sent: treat as a sequence error */
    }
    if (rx->synced) {
        const uint8_t delta = (uint8_t)((cnt + UPR_E2E_COUNTER_MOD - rx->last) % UPR_E2E_COUNTER_MOD);
        rx->last = cnt;
        if (delta == 0u) {
            return UPR_E2E_REPEATED;
        }
        if (delta != 1u) {
            return UPR_E2E_SKIPPED;
        }
        return UPR_E2E_OK;
    }
    rx->synced = true;
    rx->last = cnt;
    return UPR_E2E_OK;
}
