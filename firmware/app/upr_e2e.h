/*
 * E2E protection in the style of AUTOSAR E2E profile 1 for classic CAN:
 *   byte 0       CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF) over the
 *                data ID (low byte, then high byte) and bytes 1..7;
 *   byte 1 [3:0] rolling counter 0..14 (15 is never sent).
 * The receiver accepts a frame only on a good CRC and a counter exactly one
 * ahead of the last accepted one (modulo 15); the first frame synchronises.
 */
#ifndef UPR_E2E_H
#define UPR_E2E_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define UPR_E2E_COUNTER_MOD 15u

/** CRC-8/SAE-J1850 of data, continuing from crc (start with 0xFF, xor the
 *  result with 0xFF): check value of "123456789" is 0x4B. */
uint8_t upr_crc8_j1850_update(uint8_t crc, const uint8_t *data, size_t len);
uint8_t upr_crc8_j1850(const uint8_t *data, size_t len);

/** CRC of an 8-byte frame under data_id (byte 0 excluded). */
uint8_t upr_e2e_crc(uint16_t data_id, const uint8_t frame[8]);

/** Fill in counter (low nibble of byte 1, keeping the high nibble) and CRC. */
void upr_e2e_protect(uint16_t data_id, uint8_t counter, uint8_t frame[8]);

typedef struct {
    uint8_t last;     /* last accepted counter */
    bool synced;      /* a frame has been accepted */
} upr_e2e_rx_t;

typedef enum { UPR_E2E_OK = 0, UPR_E2E_BAD_CRC, UPR_E2E_REPEATED, UPR_E2E_SKIPPED } upr_e2e_result_t;

/** Check CRC then counter; on a counter error resynchronise to this frame's
 *  counter, so one lost frame costs exactly one rejection. */
upr_e2e_result_t upr_e2e_check(upr_e2e_rx_t *rx, uint16_t data_id, const uint8_t frame[8]);

#endif
