/*
 * Plausibility checks of a raw sensor sample, before it may feed the
 * controller or the watchdog (PX4's stuck-sensor checks, openpilot's
 * receive path). A sample's loadcell channels are what its link carries:
 * MAVLink the four cells, CAN the two sums (toe 1 + 3, heel 2 + 4, biased
 * into 0..65535, the rails kept at 0 and 65535).
 *   RANGE   the encoder beyond +-enc_limit counts (|theta| > pi/2), or a
 *           loadcell channel at an ADC rail (0 or 65535): a cell saturated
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
 * The stuck counters run on every in-range sample. The same stuck check
 * (upr_stuck_t) also runs alone on CAN's per-cell diagnostic frames.
 */
#ifndef UPR_GUARD_H
#define UPR_GUARD_H

#include <stdbool.h>
#include <stdint.h>

#define UPR_GUARD_CHANNELS 4u
#define UPR_LC_RAIL_LOW    0u
#define UPR_LC_RAIL_HIGH   65535u

typedef enum { UPR_GUARD_OK = 0, UPR_GUARD_RANGE, UPR_GUARD_GLITCH, UPR_GUARD_STUCK } upr_guard_result_t;

/* Repeats of bit-identical values, per channel. */
typedef struct {
    uint32_t stuck_n; /* 0: no stuck check */
    uint16_t last[UPR_GUARD_CHANNELS];
    uint32_t same[UPR_GUARD_CHANNELS]; /* repeats of last[i] so far (1: seen once; 0: never) */
    uint8_t mask;                      /* bit i: channel i is stuck now */
} upr_stuck_t;

void upr_stuck_init(upr_stuck_t *st, uint32_t stuck_n);
void upr_stuck_reset(upr_stuck_t *st);
/** Channels first..first+n-1 take the values v[0..n-1]; the mask of every
 *  channel stuck now (channels outside the range keep their state). */
uint8_t upr_stuck_update(upr_stuck_t *st, unsigned first, const uint16_t *v, unsigned n);

typedef struct {
    int32_t enc_limit;    /* largest |count| accepted */
    int32_t enc_step_max; /* largest |step| per period, counts */
    bool have_last;
    int32_t last_enc;
    uint8_t n_ch; /* the channel count of the last sample: a change restarts the stuck counters */
    upr_stuck_t stuck;
} upr_guard_t;

void upr_guard_init(upr_guard_t *g, uint32_t stuck_n, int32_t enc_limit, int32_t enc_step_max);

/** Forget the history (a new session): the next sample is checked for range only. */
void upr_guard_reset(upr_guard_t *g);

/** Check one sample of n_ch (1..4) loadcell channels; periods is how many
 *  control periods passed since the last accepted one (at least 1). */
upr_guard_result_t upr_guard_check(upr_guard_t *g, int32_t enc, const uint16_t *ch, unsigned n_ch, uint32_t periods);

#endif
