/*
 * Upright firmware: the MAVLink link (firmware/proto/upright.xml through
 * mavgen's C headers; per-sender sequences, signing).
 *
 * It owns what is the link's alone: the frame being received, mavgen's
 * buffers and statuses, the signing state, each sender's sequence, and the
 * node's MAVLink ids. It decodes what comes in and calls the core
 * (upr_app_internal.h); the core answers through the table this link
 * registers at init (upr_link.h), and its texts become STATUSTEXT.
 */
#ifndef UPR_LINK_MAV_H
#define UPR_LINK_MAV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "upr_app.h"
#include "upr_mav_frame.h"
#include "upright/mavlink.h"

#ifdef __cplusplus
extern "C" {
#endif

#define UPR_MAV_PEERS 4 /* MAVLink senders whose sequence numbers are tracked apart */

typedef struct {
    upr_app_t *app;
    uint8_t sysid, compid;     /* this node's MAVLink system and component id */
    upr_mav_rx_t rx;           /* the frame being received */
    mavlink_message_t msg, tx; /* the last frame, mavgen's transmit buffer */
    mavlink_status_t rx_status, tx_status;
    mavlink_signing_t signing; /* MAVLink 2 signing, when a key is set */
    mavlink_signing_streams_t streams;
    struct {
        bool used;
        uint8_t sysid, compid, last_seq;
    } peer[UPR_MAV_PEERS]; /* sequence per sender */
    uint8_t peer_next;     /* the slot a new sender takes when all are used */
    uint32_t lost;         /* frames lost by the senders' sequences */
    uint16_t statustext_id;
} upr_link_mav_t;

/** Bind the link to the core (after upr_app_init) with the node's ids, and register it. */
void upr_link_mav_init(upr_link_mav_t *mav, upr_app_t *app, uint8_t sysid, uint8_t compid);

/** Received serial bytes (any split). */
void upr_link_mav_rx(upr_link_mav_t *mav, const uint8_t *data, size_t len);

/** MAVLink 2 message signing (as ArduPilot and PX4 offer it), with a 32-byte
 *  shared key provisioned over a trusted path (the host port's --mav-key, a
 *  build-time define on a board). From then on the node signs what it sends,
 *  and refuses, counting them, unsigned or badly signed frames of every
 *  message that changes it (PARAM_SET, UPR_COMMAND); sensor samples, sim
 *  ticks, heartbeats and parameter reads may still come unsigned. NULL turns
 *  signing off. */
void upr_link_mav_set_signing_key(upr_link_mav_t *mav, const uint8_t key[32]);

/** That rule: true for the message ids a signing node still takes unsigned
 *  (mavgen's accept_unsigned_callback on the node's signing state). */
bool upr_link_mav_accepts_unsigned(const mavlink_status_t *status, uint32_t msgid);

#ifdef __cplusplus
}
#endif
#endif
