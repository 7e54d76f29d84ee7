/*
 * E2E protection in the style of AUTOSAR E2E profile 1 for classic CAN:
 *   byte 0       CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF) over the
 *                data ID (low byte, then high byte) and bytes 1..len-1 of a
 *                frame of len bytes (2..8: the DBC's length of the frame);
 *   byte 1 [3:0] rolling counter 0..14 (15 is never sent).
 *
 * Receive state machine (one per data ID), with profile 1's statuses:
 *   ERROR            bad CRC, or the counter value 15: rejected
 *   REPEATED         the counter did not move: rejected
 *   OK               the counter moved by exactly one: accepted
 *   OK_SOME_LOST     it moved by 2..max_delta (max_delta - 1 frames lost): accepted
 *   WRONG_SEQUENCE   it moved by more than max_delta: rejected, and the
 *                    receiver resynchronises to this frame's counter
 * The first frame after init synchronises and is OK. A leaky error counter
 * adds one for every status but OK and takes one away for every OK; at
 * UPR_E2E_ERROR_LIMIT net errors the channel is invalid, and stays invalid
 * until OK frames have drained the counter back to zero. Every status is
 * counted.
 */
#ifndef UPR_E2E_H
#define UPR_E2E_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "upright/upr_q.h" /* UPR_ALWAYS_INLINE */

#define UPR_E2E_COUNTER_MOD       15u
#define UPR_E2E_ERROR_LIMIT       5u /* net errors that make a channel invalid */
#define UPR_E2E_MAX_DELTA_DEFAULT 2u

/** CRC-8/SAE-J1850 of data, continuing from crc (start with 0xFF, xor the
 *  result with 0xFF): check value of "123456789" is 0x4B. */
uint8_t upr_crc8_j1850_update(uint8_t crc, const uint8_t *data, size_t len);
uint8_t upr_crc8_j1850(const uint8_t *data, size_t len);

#define UPR_E2E_MIN_LEN 2u /* the CRC and the counter's byte */
#define UPR_E2E_MAX_LEN 8u /* classic CAN */

/** CRC of a frame of len bytes under data_id (byte 0 excluded); len is
 *  clamped to UPR_E2E_MIN_LEN..UPR_E2E_MAX_LEN. */
uint8_t upr_e2e_crc(uint16_t data_id, const uint8_t *frame, uint8_t len);

/** Fill in counter (low nibble of byte 1, keeping the high nibble) and CRC.
 *  Inline: a call to it cost a frame more than its work. */
UPR_ALWAYS_INLINE void upr_e2e_protect(uint16_t data_id, uint8_t counter, uint8_t *frame, uint8_t len)
{
    frame[1] = (uint8_t)((frame[1] & 0xF0u) | (counter % UPR_E2E_COUNTER_MOD));
    frame[0] = upr_e2e_crc(data_id, frame, len);
}

typedef enum {
    UPR_E2E_OK = 0,
    UPR_E2E_OK_SOME_LOST,
    UPR_E2E_REPEATED,
    UPR_E2E_WRONG_SEQUENCE,
    UPR_E2E_ERROR,
    UPR_E2E_STATUS_COUNT
} upr_e2e_status_t;

typedef struct {
    uint8_t last;      /* last accepted counter */
    bool synced;       /* a frame has been accepted */
    bool invalid;      /* UPR_E2E_ERROR_LIMIT net errors, not yet drained */
    uint8_t max_delta; /* largest accepted counter step, 1..14 */
    uint8_t errors;    /* the leaky error counter, 0..UPR_E2E_ERROR_LIMIT */
    uint32_t count[UPR_E2E_STATUS_COUNT];
} upr_e2e_rx_t;

/** A receiver that has seen nothing; max_delta is clamped to 1..14. */
void upr_e2e_rx_init(upr_e2e_rx_t *rx, uint8_t max_delta);

/** Check one frame: its status, counted; the error counter and validity updated. */
upr_e2e_status_t upr_e2e_check(upr_e2e_rx_t *rx, uint16_t data_id, const uint8_t *frame, uint8_t len);

/** Whether a frame of this status may be used: OK or OK_SOME_LOST, on a
 *  channel that is not invalid. Inline, as upr_e2e_protect. */
UPR_ALWAYS_INLINE bool upr_e2e_usable(const upr_e2e_rx_t *rx, upr_e2e_status_t status)
{
    return !rx->invalid && (status == UPR_E2E_OK || status == UPR_E2E_OK_SOME_LOST);
}

#endif
