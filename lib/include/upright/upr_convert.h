/*
 * Upright: a float definition as the fixed-point variant takes it.
 *
 * A port that is configured in SI floats (a parameter protocol, a file) and
 * runs the fixed-point controller scales its definition once, here, rather
 * than each in its own way: every field in its Q format (upr_q.h), rounded
 * to nearest with halves away from zero; the torque limit toward zero, a
 * bound the output must never pass (rounded to nearest, a limit of 0.50001
 * N m became 0.5000153 and the node commanded 0.500015 N m); dt_us from
 * dt_s, rounded. The firmware and the Python binding both call it.
 *
 * It needs float arithmetic, so it is not in the fixed-only archive (the
 * "float" part of lib/sources.txt).
 */
#ifndef UPR_CONVERT_H
#define UPR_CONVERT_H

#include "upr_common.h"
#include "upr_f32.h"
#include "upr_q.h"

#ifdef __cplusplus
extern "C" {
#endif

/** x in Q(frac) into *out, to nearest with halves away from zero (the rule
 *  below uses for every field but the torque limit). false, and *out left
 *  as it was, when x is not finite or does not fit int32. frac <= 30. */
bool upr_q_from_f32(float x, unsigned frac, int32_t *out);

/** out = def in fixed point. UPR_ERR_<field> when that field is not finite
 *  or does not fit its Q format (int32), and out is then left as it was.
 *  It scales; upr_controller_init_q checks what the values mean. */
upr_err_t upr_controller_def_q_from_f32(upr_controller_def_q_t *out, const upr_controller_def_f32_t *def);

#ifdef __cplusplus
}
#endif
#endif
