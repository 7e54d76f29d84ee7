/*
 * upright.hil._fastlink: what its parts share (fastlink.c, fl_mav.c, fl_can.c).
 */
#ifndef UPR_FASTLINK_H
#define UPR_FASTLINK_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>

/** Microseconds of the wall clock (CLOCK_REALTIME), as a tlog stamps its records. */
uint64_t fl_now_us(void);

/** Seconds of the wall clock, as time.time() gives them. */
double fl_now_s(void);

/** The sim port's node (upr_sim_t *) a Python int names; NULL (0) unbinds. -1 on error. */
int fl_handle(PyObject *arg, void **out);

extern PyTypeObject fl_MavTickType; /* fl_mav.c */
extern PyTypeObject fl_CanTickType; /* fl_can.c */

#endif
