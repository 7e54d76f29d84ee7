/* E2E profile 1 style protection and its receive state machine; see upr_e2e.h. */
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

void upr_e2e_rx_init(upr_e2e_rx_t *rx, uint8_t max_delta)
{
    unsigned i;
    rx->last = 0u;
    rx->synced = false;
    rx->invalid = false;
    rx->errors = 0u;
    rx->max_delta = max_delta < 1u ? 1u : max_delta > (UPR_E2E_COUNTER_MOD - 1u) ? (uint8_t)(UPR_E2E_COUNTER_MOD - 1u) : max_delta;
    for (i = 0u; i < (unsigned)UPR_E2E_STATUS_COUNT; i++) {
        rx->count[i] = 0u;
    }
}

static upr_e2e_status_t classify(upr_e2e_rx_t *rx, uint16_t data_id, const uint8_t frame[8])
{
    const uint8_t cnt = (uint8_t)(frame[1] & 0x0Fu);
    uint8_t delta;
    if (frame[0] != upr_e2e_crc(data_id, frame) || cnt >= UPR_E2E_COUNTER_MOD) {
        return UPR_E2E_ERROR; /* 15 is never sent */
    }
    if (!rx->synced) {
        rx->synced = true;
        rx->last = cnt;
        return UPR_E2E_OK;
    }
    delta = (uint8_t)((cnt + UPR_E2E_COUNTER_MOD - rx->last) % UPR_E2E_COUNTER_MOD);
    if (delta == 0u) {
        return UPR_E2E_REPEATED;
    }
    rx->last = cnt; /* accepted, or resynchronised after a wrong sequence */
    if (delta == 1u) {
        return UPR_E2E_OK;
    }
    return delta <= rx->max_delta ? UPR_E2E_OK_SOME_LOST : UPR_E2E_WRONG_SEQUENCE;
}

upr_e2e_status_t upr_e2e_check(upr_e2e_rx_t *rx, uint16_t data_id, const uint8_t frame[8])
{
    const upr_e2e_status_t st = classify(rx, data_id, frame);
    rx->count[st]++;
    if (st == UPR_E2E_OK) {
        if (rx->errors > 0u) {
            rx->errors--;
        }
        if (rx->errors == 0u) {
            rx->invalid = false;
        }
    } else if (rx->errors < UPR_E2E_ERROR_LIMIT) {
        rx->errors++;
        if (rx->errors >= UPR_E2E_ERROR_LIMIT) {
            rx->invalid = true;
        }
    }
    return st;
}

bool upr_e2e_usable(const upr_e2e_rx_t *rx, upr_e2e_status_t status)
{
    return !rx->invalid && (status == UPR_E2E_OK || status == UPR_E2E_OK_SOME_LOST);
}

const char *upr_e2e_status_name(upr_e2e_status_t status)
{
    switch (status) {
    case UPR_E2E_OK: return "OK";
    case UPR_E2E_OK_SOME_LOST: return "OK_SOME_LOST";
    case UPR_E2E_REPEATED: return "REPEATED";
    case UPR_E2E_WRONG_SEQUENCE: return "WRONG_SEQUENCE";
    case UPR_E2E_ERROR: return "ERROR";
    default: return "?";
    }
}
