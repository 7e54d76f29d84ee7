/*
 * Upright firmware: MAVLink framing over a buffer, not a byte at a time.
 *
 * mavgen's parser (mavlink_frame_char_buffer) runs a state machine and a
 * bitwise CRC step for every byte, then copies its whole 290-byte message:
 * about 2,400 of the 3,800 instructions of a MAVLink tick on a Cortex-M4.
 * This scanner finds a frame's length from its first three bytes, takes
 * the rest in bulk (in place when a read holds the whole frame) and checks
 * the CRC-16/MCRF4XX two bytes per table step. Its results are mavgen's, frame
 * for frame: the same framing result, message, checksum and status counters
 * for any byte stream cut anywhere (firmware/tests, and the MAVLink fuzz
 * target compares the two on every input). Signed frames are checked by
 * mavgen's own mavlink_signature_check.
 */
#ifndef UPR_MAV_FRAME_H
#define UPR_MAV_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "upright/mavlink.h"

#ifdef __cplusplus
extern "C" {
#endif

/** CRC-16/MCRF4XX (MAVLink's X.25 checksum) of data, continuing from crc. */
uint16_t upr_crc16_mcrf4xx(uint16_t crc, const uint8_t *data, size_t len);

/** Its table: entry i is the register i run through eight zero bits. */
extern const uint16_t upr_crc16_table[256];

/** One byte more (a message's CRC_EXTRA), inline. */
static inline uint16_t upr_crc16_mcrf4xx_byte(uint16_t crc, uint8_t b)
{
    return (uint16_t)((crc >> 8) ^ upr_crc16_table[(crc ^ b) & 0xFFu]);
}

/** The receive side: the bytes of the frame being assembled. */
typedef struct {
    const mavlink_msg_entry_t *last;     /* the last frame's entry: a sample stream looks it up once */
    uint16_t n;                          /* bytes held; 0 while hunting for a start byte */
    uint8_t buf[MAVLINK_MAX_PACKET_LEN]; /* the frame so far */
} upr_mav_rx_t;

/**
 * Reads data up to the end of the next complete frame, or all of it.
 * Returns the bytes consumed; *result is MAVLINK_FRAMING_INCOMPLETE when no
 * frame completed (then all of data was consumed), else the frame's
 * MAVLINK_FRAMING_OK, _BAD_CRC or _BAD_SIGNATURE, with msg filled as
 * mavlink_frame_char_buffer fills its r_message, and status updated as it
 * updates its status (but parse_state, which this scanner neither uses nor
 * changes). *entry is the message's entry in mavgen's table, NULL when unknown.
 */
size_t upr_mav_rx_feed(upr_mav_rx_t *rx, mavlink_status_t *status, const uint8_t *data, size_t len,
                       mavlink_message_t *msg, uint8_t *result, const mavlink_msg_entry_t **entry);

/**
 * Makes frame an unsigned MAVLink 2 frame around the len payload bytes it
 * holds from byte MAVLINK_NUM_HEADER_BYTES (room for 12 + len bytes): the
 * header from status (its tx sequence, then incremented) and the ids, the
 * payload's trailing zeros trimmed, the checksum. The bytes mavgen's
 * finalize and to_send_buffer give. Returns the frame's length; 0, with
 * frame and status untouched, when status signs or sends MAVLink 1: then
 * use mavgen.
 */
uint16_t upr_mav_tx_frame(uint8_t *frame, mavlink_status_t *status, uint8_t sysid, uint8_t compid, uint32_t msgid,
                          uint8_t len, uint8_t crc_extra);

#ifdef __cplusplus
}
#endif

#endif
