/* Upright firmware: numbers between the fixed-point variant and the float
 * wire formats, by integer operations alone; see upr_num.h. */
#include "upr_num.h"

#include <string.h>

#if !(defined(__ARM_FEATURE_CLZ) || defined(__x86_64__) || defined(__aarch64__)) || defined(UPR_NUM_NO_CLZ)
/* leading zeros of a byte that is not zero: entry i is 7 - floor(log2 i) */
static const uint8_t clz8[256] = {
    8u, 7u, 6u, 6u, 5u, 5u, 5u, 5u, 4u, 4u, 4u, 4u, 4u, 4u, 4u, 4u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u, 3u,
    3u, 3u, 3u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u, 2u,
    2u, 2u, 2u, 2u, 2u, 2u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u,
    1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u,
    1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 1u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u,
    0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u,
    0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u,
    0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u,
    0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u
};
#endif

float upr_num_f32_from_q(int32_t q, unsigned frac)
{
    uint32_t mag, m, low, bits;
    unsigned e = 31u; /* the top bit's place once mag is normalised to bit 31 */
    float f;
    if (q == 0) {
        return 0.0f;
    }
    mag = q < 0 ? 0u - (uint32_t)q : (uint32_t)q;
#if (defined(__ARM_FEATURE_CLZ) || defined(__x86_64__) || defined(__aarch64__)) && !defined(UPR_NUM_NO_CLZ)
    {
        const unsigned z = (unsigned)__builtin_clz(mag); /* one instruction where the core has it */
        mag <<= z;
        e -= z;
    }
#else
    /* ARMv6-M has no CLZ, and libgcc's __clzsi2 is a call: two halvings of
     * the range, then the top byte's leading zeros from a table */
    {
        unsigned z;
        if ((mag >> 16) == 0u) {
            mag <<= 16;
            e -= 16u;
        }
        if ((mag >> 24) == 0u) {
            mag <<= 8;
            e -= 8u;
        }
        z = clz8[mag >> 24];
        mag <<= z;
        e -= z;
    }
#endif
    /* 24 bits stay, 8 go: to nearest, ties to even (below 2^24 the 8 are zero) */
    m = mag >> 8;
    low = mag & 0xFFu;
    if (low > 0x80u || (low == 0x80u && (m & 1u) != 0u)) {
        m++;
        if (m == 0x01000000u) { /* rounded up to the next power of two */
            m = 0x00800000u;
            e++;
        }
    }
    bits = (q < 0 ? 0x80000000u : 0u) | ((uint32_t)(e + 127u - frac) << 23) | (m & 0x007FFFFFu);
    memcpy(&f, &bits, sizeof f);
    return f;
}

int32_t upr_num_round_scaled(float x, uint32_t k, int32_t lo, int32_t hi)
{
    uint32_t bits, e;
    uint64_t prod;
    int64_t v;
    memcpy(&bits, &x, sizeof bits);
    e = (bits >> 23) & 0xFFu;
    if (e == 0xFFu) {
        return (bits & 0x007FFFFFu) != 0u ? 0 : (bits >> 31) ? lo : hi; /* NaN; +-inf */
    }
    if (e < 96u) {
        return 0; /* |x| < 2^-31, zero and subnormals too: |x k| < 2^-11, 0 */
    }
    if (e > 150u + 20u) {
        return (bits >> 31) ? lo : hi; /* |x| >= 2^21: |x k| beyond any int32 rail with k >= 2^11 */
    }
    /* |x| = m 2^(e - 150), m of 24 bits, so |x| k = m k 2^(e - 150), m k < 2^44 */
    prod = (uint64_t)((bits & 0x007FFFFFu) | 0x00800000u) * (uint64_t)k;
    if (e >= 150u) {
        const unsigned up = e - 150u;
        prod = (prod >> (63u - up)) != 0u ? UINT64_MAX >> 1 : prod << up; /* saturated below */
    } else {
        const unsigned sh = 150u - e;
        prod = (prod + ((uint64_t)1 << (sh - 1u))) >> sh; /* half away from zero; sh in 1..54 */
    }
    if (prod > (uint64_t)INT32_MAX + 1u) {
        prod = (uint64_t)INT32_MAX + 1u;
    }
    v = (bits >> 31) ? -(int64_t)prod : (int64_t)prod;
    return v > hi ? hi : v < lo ? lo : (int32_t)v;
}
