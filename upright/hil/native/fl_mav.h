/*
 * The MAVLink 2 framing of upright.hil._fastlink (fl_mav_codec.c), for MavTick (fl_mav.c).
 */
#ifndef UPR_FL_MAV_H
#define UPR_FL_MAV_H

#include "fastlink.h"

#include <stddef.h>

#define FL_STX_V2     0xFDu
#define FL_HEADER_LEN 10u /* STX, LEN, INCOMPAT, COMPAT, SEQ, SYSID, COMPID, MSGID (3) */
#define FL_MAX_FIELDS 16u /* fields a message's layout may have (the tick's have 7 at most) */
#define FL_MAX_FRAME  (FL_HEADER_LEN + 255u + 2u)

/* One message's layout: its fields' struct codes in wire order, its id and CRC_EXTRA. */
typedef struct {
    char code[FL_MAX_FIELDS];
    unsigned n;
    unsigned size; /* the payload's length, untruncated */
    uint32_t msgid;
    uint8_t extra;
} fl_layout_t;

/** CRC-16/MCRF4XX (X.25) of n bytes at p, on from crc. */
uint16_t fl_crc(const uint8_t *p, size_t n, uint16_t crc);

/** The bytes of a field of this struct code, 0 for a code not taken. */
unsigned fl_code_size(char c);

/** A layout from (struct format, msgid, crc_extra); -1 with a Python error naming `what`. */
int fl_layout(PyObject *spec, fl_layout_t *l, const char *what);

/** A MAVLink 2 frame of this layout and these values (in wire order) at out: its length, or 0 on error. */
size_t fl_frame(const fl_layout_t *l, uint8_t seq, uint8_t sysid, uint8_t compid, PyObject *const *vals, uint8_t *out);

/** The length of the whole, unsigned, CRC-good frame of layout l at p (n bytes there), or 0. */
size_t fl_is_frame(const fl_layout_t *l, const uint8_t *p, size_t n);

/** The frame's fields (its payload zero-extended) and its seq as one tuple. */
PyObject *fl_fields(const fl_layout_t *l, const uint8_t *frame);

/** An 8-byte big-endian time stamp at p. */
void fl_stamp(uint8_t *p, uint64_t us);

#endif
