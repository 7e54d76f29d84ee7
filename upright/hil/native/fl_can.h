/*
 * The DBC's frames for CanTick (fl_can.c), packed and decoded by signal
 * tables as proto.FastLayout compiles them, with E2E profile 1 as
 * proto.CanCodec applies it (fl_can_codec.c).
 */
#ifndef UPR_FL_CAN_H
#define UPR_FL_CAN_H

#include "fastlink.h"
#include "upr_sim.h"

#include <stddef.h>

#define FL_CAN_MAX_SIGS 16u
#define FL_CAN_RX_NONE  0xFFu /* proto.RX_NONE: no frame of this message received yet */
#define FL_ASC_LINE     80u   /* a bus.asc line's length at most: a time below 10^9 s, 8 data bytes */

typedef struct {
    PyObject *name; /* the signal's name: a key of the decoded fields */
    unsigned start, length;
    int is_signed, scaled, checked; /* scaled: scale != 1 or an offset; checked: a range in the DBC */
    int integral;                   /* scale and offset both ints: a scaled value decodes as an int */
    double scale, offset, lo, hi;
    long long iscale, ioffset;
    uint64_t mask;
} fl_sig_t;

typedef struct {
    PyObject *name;
    uint16_t frame_id;
    unsigned length, data_id, n_sigs, first_data; /* first_data: the first signal after CRC and COUNTER */
    fl_sig_t sig[FL_CAN_MAX_SIGS];
} fl_msg_t;

enum { E2E_NONE, E2E_OK, E2E_CRC, E2E_REPEATED, E2E_SKIPPED };

/** CRC-8/SAE-J1850 (poly 0x1D, start 0xFF, xor 0xFF) over the data ID and bytes 1..len-1. */
uint8_t fl_e2e_crc(unsigned data_id, const uint8_t *frame, unsigned len);

/** One message from (name, frame_id, length, data_id, signals), each signal
 *  (name, start, length, signed, scale, offset, minimum, maximum) as
 *  FastLayout.sigs; -1 with a Python error. fl_can_msg_clear lets go of it. */
int fl_can_msg(PyObject *spec, fl_msg_t *m);
void fl_can_msg_clear(fl_msg_t *m);

/** FastLayout.pack then CanCodec._protected: the data signals by position,
 *  the E2E header with *counter, which moves on (mod its modulus). -1 with a
 *  Python error (a value out of the DBC's range, the wrong count), nothing counted. */
int fl_can_pack(const fl_msg_t *m, PyObject *vals, uint8_t *counter, unsigned mod, upr_sim_frame_t *f);

/** proto.e2e_check on the message's last received counter *last: an E2E_* verdict. */
int fl_can_e2e_rx(const fl_msg_t *m, const upr_sim_frame_t *f, uint8_t *last, unsigned mod);

/** FastLayout.decode: a dict of every signal. */
PyObject *fl_can_fields(const fl_msg_t *m, const upr_sim_frame_t *f);

/** One frame's line of bus.asc at ts seconds, as AscLog._lines writes it: the count of characters. */
size_t fl_asc_line(char *buf, size_t cap, double ts, const upr_sim_frame_t *f, const char *dir);

#endif
