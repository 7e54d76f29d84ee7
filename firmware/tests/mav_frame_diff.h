/*
 * The MAVLink receive scanner (upr_mav_frame.c) against mavgen's parser,
 * frame for frame. The reference is mavlink_frame_char_buffer, one byte at a
 * time, as the firmware ran it before the scanner; the scanner gets the same
 * bytes cut into reads at the given lengths. For every frame the two must
 * give the same framing result, header, payload (and its zero fill), check
 * bytes, checksum and signature, and leave the same status counters; and
 * they must find the same number of frames (but for one mavgen quirk, below).
 * Used by firmware/tests and by the MAVLink fuzz target, on every input.
 */
#ifndef MAV_FRAME_DIFF_H
#define MAV_FRAME_DIFF_H

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "upr_link_mav.h"
#include "upr_mav_frame.h"

typedef struct {
    mavlink_status_t status;
    mavlink_signing_t signing;
    mavlink_signing_streams_t streams;
} mav_diff_side_t;

static void mav_diff_side_init(mav_diff_side_t *d, const uint8_t *key)
{
    memset(d, 0, sizeof *d);
    if (key != NULL) {
        memcpy(d->signing.secret_key, key, sizeof d->signing.secret_key);
        d->signing.accept_unsigned_callback = upr_link_mav_accepts_unsigned; /* the node's own rule */
        d->status.signing = &d->signing;
        d->status.signing_streams = &d->streams;
    }
}

/* One frame as the reference produced it. */
typedef struct {
    uint8_t result;
    mavlink_message_t msg;
    mavlink_status_t status;
    uint64_t timestamp;
} mav_diff_frame_t;

/* The bytes of msg that a frame defines: its payload, zero-filled to the
 * message's length when the message is known. */
static size_t mav_diff_payload_len(const mavlink_message_t *m)
{
    const mavlink_msg_entry_t *e = mavlink_get_msg_entry(m->msgid);
    size_t n = m->len;
    if (e != NULL && e->max_msg_len > n) {
        n = e->max_msg_len;
    }
    return n;
}

static int mav_diff_same(const mav_diff_frame_t *want, uint8_t result, const mavlink_message_t *m,
                         const mav_diff_side_t *got, char *why, size_t why_len)
{
    const mavlink_message_t *w = &want->msg;
    const char *what = NULL;
    if (result != want->result) {
        what = "framing result";
    } else if (m->magic != w->magic || m->len != w->len || m->incompat_flags != w->incompat_flags ||
               m->compat_flags != w->compat_flags || m->seq != w->seq || m->sysid != w->sysid ||
               m->compid != w->compid || m->msgid != w->msgid) {
        what = "header";
    } else if (memcmp(_MAV_PAYLOAD(m), _MAV_PAYLOAD(w), mav_diff_payload_len(w)) != 0) {
        what = "payload or its zero fill";
    } else if (m->ck[0] != w->ck[0] || m->ck[1] != w->ck[1] || m->checksum != w->checksum) {
        what = "checksum";
    } else if ((w->incompat_flags & MAVLINK_IFLAG_SIGNED) != 0u && w->magic == MAVLINK_STX &&
               memcmp(m->signature, w->signature, MAVLINK_SIGNATURE_BLOCK_LEN) != 0) {
        what = "signature";
    } else if (got->status.packet_rx_success_count != want->status.packet_rx_success_count ||
               got->status.current_rx_seq != want->status.current_rx_seq ||
               got->status.packet_rx_drop_count != want->status.packet_rx_drop_count ||
               got->status.msg_received != want->status.msg_received) {
        what = "status counters";
    } else if (got->signing.timestamp != want->timestamp) {
        what = "signing timestamp";
    }
    if (what != NULL) {
        (void)snprintf(why, why_len,
                       "%s differs (result %u vs mavgen's %u, magic %02x vs %02x, msgid %u vs %u, len %u vs %u, seq %u "
                       "vs %u)",
                       what, (unsigned)result, (unsigned)want->result, (unsigned)m->magic, (unsigned)w->magic,
                       (unsigned)m->msgid, (unsigned)w->msgid, (unsigned)m->len, (unsigned)w->len, (unsigned)m->seq,
                       (unsigned)w->seq);
        return 0;
    }
    return 1;
}

/*
 * data through both; the scanner's reads are cuts[0], cuts[1], ... bytes
 * long (cycling; a 0 is read as 1; no cuts: one read of everything).
 * key: sign-checking on both sides with it, or NULL. Returns the number of
 * frames both found, or -1 at the first difference, described in why.
 * frames: room for the reference's frames (a frame takes at least 8 bytes,
 * so len / 8 + 1 is enough).
 */
static long mav_frame_diff(const uint8_t *data, size_t len, const uint16_t *cuts, size_t ncuts, const uint8_t *key,
                           mav_diff_frame_t *frames, size_t max_frames, char *why, size_t why_len)
{
    static mav_diff_side_t ref, got;
    static mavlink_message_t rxmsg, msg;
    static upr_mav_rx_t rx;
    size_t nref = 0u, ngot = 0u, k = 0u, cut = 0u;
    mav_diff_side_init(&ref, key);
    mav_diff_side_init(&got, key);
    memset(&rxmsg, 0, sizeof rxmsg);
    memset(&msg, 0, sizeof msg);
    memset(&rx, 0, sizeof rx);
    for (k = 0u; k < len; k++) {
        mavlink_status_t st;
        const uint8_t r = mavlink_frame_char_buffer(&rxmsg, &ref.status, data[k], &frames[nref].msg, &st);
        /* mavgen reports a signed frame whose CRC is wrong twice: at its
         * second CRC byte (without copying the message out) and again after
         * its signature. The old firmware counted such a frame two rejects;
         * the scanner reports it once, at its end, which is the second. */
        const bool early =
            r == MAVLINK_FRAMING_BAD_CRC && ref.status.parse_state == MAVLINK_PARSE_STATE_SIGNATURE_WAIT_BAD_CRC;
        if (r != MAVLINK_FRAMING_INCOMPLETE && !early) {
            if (nref + 1u >= max_frames) {
                (void)snprintf(why, why_len, "more frames than room for them");
                return -1;
            }
            frames[nref].result = r;
            frames[nref].status = ref.status;
            frames[nref].timestamp = ref.signing.timestamp;
            nref++;
        }
    }
    k = 0u;
    while (k < len) {
        size_t n = ncuts == 0u ? len - k : (size_t)(cuts[cut++ % ncuts]);
        size_t j = 0u;
        if (n == 0u) {
            n = 1u;
        }
        if (n > len - k) {
            n = len - k;
        }
        while (j < n) {
            uint8_t r;
            const mavlink_msg_entry_t *e;
            j += upr_mav_rx_feed(&rx, &got.status, &data[k + j], n - j, &msg, &r, &e);
            if (r == MAVLINK_FRAMING_INCOMPLETE) {
                continue;
            }
            if (ngot >= nref) {
                (void)snprintf(why, why_len, "a frame mavgen does not find (frame %zu, ending at byte %zu)", ngot,
                               k + j);
                return -1;
            }
            /* (each unit has its own copy of mavgen's table: compare ids, not pointers) */
            if ((e == NULL) != (mavlink_get_msg_entry(msg.msgid) == NULL) || (e != NULL && e->msgid != msg.msgid)) {
                (void)snprintf(why, why_len, "frame %zu: the entry is not the message's", ngot);
                return -1;
            }
            if (!mav_diff_same(&frames[ngot], r, &msg, &got, why, why_len)) {
                return -1;
            }
            ngot++;
        }
        k += n;
    }
    if (ngot != nref) {
        (void)snprintf(why, why_len, "%zu frames, mavgen %zu", ngot, nref);
        return -1;
    }
    return (long)ngot;
}

#endif
