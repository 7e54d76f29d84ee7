/* Upright: the public saturating helpers of upr_q.h, free of undefined
 * behaviour for any input. */
#include "upr_q_internal.h"

int32_t upr_sat_i32(int64_t x)
{
    return sat32(x);
}

int32_t upr_rshift_round_sat(int64_t x, unsigned shift)
{
    return upr_rshift_round_sat_inline(x, shift); /* one implementation, in upr_q.h */
}

int32_t upr_mul_shift_sat(int32_t a, int32_t b, unsigned shift)
{
    /* |a*b| <= 2^62: the product always fits int64. */
    return upr_rshift_round_sat((int64_t)a * (int64_t)b, shift);
}

int32_t upr_add_sat(int32_t a, int32_t b)
{
    return sat32((int64_t)a + (int64_t)b);
}

int32_t upr_sub_sat(int32_t a, int32_t b)
{
    return sat32((int64_t)a - (int64_t)b);
}
