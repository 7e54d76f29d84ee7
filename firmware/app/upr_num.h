/*
 * Upright firmware: numbers between the fixed-point variant and the float
 * wire formats, by integer operations alone. MAVLink carries torques as
 * float32 and the CAN frames as scaled integers; the fixed-point hot path
 * (decode, guard, step, encode) calls no float helper, which on a core
 * without an FPU is a soft-float call each (tools/check_hot_nofloat.py
 * holds it). Util layer: no app state.
 */
#ifndef UPR_NUM_H
#define UPR_NUM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** q / 2^frac (frac <= 31) as an IEEE 754 single: exactly what
 *  (float)q / 2^frac gives (q rounded to 24 bits, to nearest with ties to
 *  even, as the conversion rounds; the power of two then moves the exponent
 *  alone, and every result is normal or zero). */
float upr_num_f32_from_q(int32_t q, unsigned frac);

/** x * k rounded half away from zero, saturated to [lo, hi], NaN as 0,
 *  +-inf as the rail: the exact rounding of the product (k <= 2^20), from
 *  the float's bits. */
int32_t upr_num_round_scaled(float x, uint32_t k, int32_t lo, int32_t hi);

#ifdef __cplusplus
}
#endif
#endif
