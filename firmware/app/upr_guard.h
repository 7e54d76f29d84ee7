/*
 * Plausibility checks of a raw sensor sample, before it may feed the
 * controller or the watchdog (PX4's stuck-sensor checks, openpilot's
 * receive path):
 *   RANGE   the encoder beyond +-enc_limit counts (|theta| > pi/2), or a
 *           loadcell count at an ADC rail (0 or 65535): the cell saturated
 *   STUCK   a loadcell channel repeated a bit-identical value stuck_n times in
 *           a row (stuck_n = 0: off). A real loadcell's ADC noise changes its
 *           low bits every sample; a frozen driver or a dead bridge repeats
 *           them. The encoder is not checked so: at rest its count is
 *           rightly constant.
 *   GLITCH  the encoder moved more than enc_step_max counts per period since
 *           the previous in-range sample. The reference follows every
 *           in-range sample, so a one-sample spike costs two samples (the
 *           spike, and the return from it) and a real jump that persists is
 *           accepted from its second sample: a glitch never locks the node out.
 * The stuck counters run on every in-range sample.
 */
#ifndef UPR_GUARD_H
#define UPR_GUARD_H

#include <stdbool.h>
#include <stdint.h>

typedef enum { UPR_GUARD_OK = 0, UPR_GUARD_RANGE, UPR_GUARD_GLITCH, UPR_GUARD_STUCK } upr_guard_result_t;

typedef struct {
    uint32_t stuck_n;     /* 0: no stuck check */
    int32_t enc_limit;    /* largest |count| accepted */
    int32_t enc_step_max; /* largest |step| per period, counts */
    bool have_last;
    int32_t last_enc;
    uint16_t last_lc[4];
    uint32_t same[4];   /* repeats of last_lc[i] so far (1: seen once) */
    uint8_t stuck_mask; /* bit i: channel i is stuck now */
} upr_guard_t;

void upr_guard_init(upr_guard_t *g, uint32_t stuck_n, int32_t enc_limit, int32_t enc_step_max);

/** Forget the history (a new session): the next sample is checked for range only. */
void upr_guard_reset(upr_guard_t *g);

/** Check one sample; periods is how many control periods passed since the
 *  last accepted one (at least 1). */
upr_guard_result_t upr_guard_check(upr_guard_t *g, int32_t enc, const uint16_t lc[4], uint32_t periods);

#endif
