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

/** q / 2^frac * k rounded half away from zero, saturated to [lo, hi] (lo <=
 *  0 <= hi, both within 2^(32 - frac) in size; 1 <= frac <= 31, k >= 1),
 *  by 32-bit operations: what upr_num_round_scaled gives for the float of
 *  q / 2^frac whenever that float is exact (|q| < 2^24), and for any q when
 *  the rails are the CAN torque's. */
static inline int32_t upr_num_q_scaled(int32_t q, unsigned frac, uint32_t k, int32_t lo, int32_t hi)
{
    /* inline: the CAN torque's every tick, where a call cost a third of it */
    const uint32_t mag = q < 0 ? 0u - (uint32_t)q : (uint32_t)q;
    uint32_t prod, r;
    if (mag > UINT32_MAX / k) {
        return q < 0 ? lo : hi; /* |q k| / 2^frac >= 2^(32 - frac): beyond either rail */
    }
    prod = mag * k;
    r = (prod >> frac) + ((prod >> (frac - 1u)) & 1u); /* the half counts away from zero */
    if (q < 0) {
        return r > 0u - (uint32_t)lo ? lo : r == 0x80000000u ? INT32_MIN : -(int32_t)r;
    }
    return r > (uint32_t)hi ? hi : (int32_t)r;
}

#ifdef __cplusplus
}
#endif
#endif
