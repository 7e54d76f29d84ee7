/*
 * upr_num.c built a second time as for a core without CLZ (ARMv6-M: the
 * micro:bit's Cortex-M0), so that its leading-zero table runs on the host
 * too, held to the build that counts with the core's CLZ.
 */
#define UPR_NUM_NO_CLZ       1
#define upr_num_f32_from_q   upr_num_f32_from_q_noclz
#define upr_num_round_scaled upr_num_round_scaled_noclz
#include "../app/upr_num.c"
#undef upr_num_f32_from_q
#undef upr_num_round_scaled

#include "fw_test.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

float upr_num_f32_from_q(int32_t q, unsigned frac);

static uint32_t bits_of(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

/* every bit position and its neighbours, and a million values of a simple
 * generator, at the variant's Q formats and the ends of frac */
void test_f32_from_q_without_clz_is_the_same(void **s)
{
    static const unsigned fracs[] = { 16u, 23u, 0u, 31u };
    uint32_t x = 2463534242u;
    unsigned i, k;
    (void)s;
    for (i = 0u; i < sizeof fracs / sizeof fracs[0]; i++) {
        for (k = 0u; k < 32u; k++) {
            int32_t d;
            for (d = -2; d <= 2; d++) {
                /* in unsigned arithmetic: 2^31 - 2 and the like wrap, as intended, without overflow */
                const uint32_t u = (1u << k) + (uint32_t)d;
                const int32_t q = (int32_t)u, nq = (int32_t)(0u - u);
                assert_int_equal(bits_of(upr_num_f32_from_q_noclz(q, fracs[i])),
                                 bits_of(upr_num_f32_from_q(q, fracs[i])));
                assert_int_equal(bits_of(upr_num_f32_from_q_noclz(nq, fracs[i])),
                                 bits_of(upr_num_f32_from_q(nq, fracs[i])));
            }
        }
        for (k = 0u; k < 250000u; k++) {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            {
                const int32_t q = (int32_t)(x >> (x & 31u)); /* every magnitude */
                if (bits_of(upr_num_f32_from_q_noclz(q, fracs[i])) != bits_of(upr_num_f32_from_q(q, fracs[i]))) {
                    fail_msg("q %ld frac %u", (long)q, fracs[i]);
                }
            }
        }
    }
    assert_int_equal(bits_of(upr_num_f32_from_q_noclz(INT32_MIN, 16u)), bits_of(upr_num_f32_from_q(INT32_MIN, 16u)));
    assert_int_equal(bits_of(upr_num_f32_from_q_noclz(0, 16u)), 0u);
}
