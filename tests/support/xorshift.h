/* Test support: Marsaglia's xorshift32, the one pseudo-random source of the C
 * tests (deterministic: each test seeds its own state). */
#ifndef UPR_TEST_XORSHIFT_H
#define UPR_TEST_XORSHIFT_H

#include <stdint.h>

static inline uint32_t upr_test_xorshift32(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}

#endif
