/* Firmware tests (cmocka): the integer conversions of upr_num.h against the
 * float operations they replace, and against an exact reference. */
#include "fw_test.h"
#include "upr_num.h"
#include "../../tests/support/xorshift.h"

static uint32_t rng_state = 12345u;
static uint32_t rng(void)
{
    return upr_test_xorshift32(&rng_state);
}

static uint32_t bits_of(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static void check_q(int32_t q, unsigned frac)
{
    const float want = (float)q / (float)(1u << frac); /* the float division it replaces, exact: a power of two */
    const float got = upr_num_f32_from_q(q, frac);
    if (bits_of(got) != bits_of(want)) {
        fail_msg("q %ld / 2^%u: got %a, want %a", (long)q, frac, (double)got, (double)want);
    }
}

/* Bit for bit what (float)q / 2^frac gives: every edge (zero, +-1, the
 * rounding boundary at 2^24, ties to even above it, the int32 rails) and a
 * million random values, at the formats the app uses and the extremes. */
void test_f32_from_q_equals_the_float_conversion(void **s)
{
    static const unsigned fracs[] = { 0u, 10u, 16u, 23u, 31u };
    static const int32_t edges[] = {
        0,           1,           -1,         2,          3,          0x00FFFFFF, 0x01000000, 0x01000001,
        0x01000002,  0x01000003,  0x02000005, 0x7FFFFFBF, 0x7FFFFFC0, 0x7FFFFFFF, INT32_MIN,  INT32_MIN + 1,
        -0x01000001, -0x01000003, 65536,      -65536,     32768
    };
    unsigned f, k;
    (void)s;
    for (f = 0u; f < sizeof fracs / sizeof fracs[0]; f++) {
        for (k = 0u; k < sizeof edges / sizeof edges[0]; k++) {
            check_q(edges[k], fracs[f]);
        }
        for (k = 0u; k < 200000u; k++) {
            const uint32_t r = rng();
            check_q((int32_t)(r >> (rng() % 32u)) * ((r & 1u) ? -1 : 1), fracs[f]);
        }
    }
}

/* The exact rounding of x k, half away from zero, saturated (double holds
 * every product of a float and k <= 2^20 exactly). */
static int32_t round_ref(float x, uint32_t k, int32_t lo, int32_t hi)
{
    double p, r;
    if (x != x) {
        return 0;
    }
    p = (double)x * (double)k;
    r = p < 0.0 ? -floor(-p + 0.5) : floor(p + 0.5);
    return r > (double)hi ? hi : r < (double)lo ? lo : (int32_t)r;
}

static float float_of(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* Against the exact reference on every float exponent (a million random bit
 * patterns, NaN and +-inf among them), on exact halves, and on the rails of
 * the CAN torque's 16 bits. */
void test_round_scaled_is_the_exact_rounding(void **s)
{
    static const uint32_t ks[] = { 10000u, 1u, 1000u, 1048576u };
    unsigned i, k;
    (void)s;
    for (i = 0u; i < sizeof ks / sizeof ks[0]; i++) {
        for (k = 0u; k < 250000u; k++) {
            const float x = float_of(rng());
            const int32_t want = round_ref(x, ks[i], INT16_MIN, INT16_MAX);
            const int32_t got = upr_num_round_scaled(x, ks[i], INT16_MIN, INT16_MAX);
            if (got != want) {
                fail_msg("%a * %lu: got %ld, want %ld", (double)x, (unsigned long)ks[i], (long)got, (long)want);
            }
        }
    }
    /* small values, where the torques are: |x| < 4 N m */
    for (k = 0u; k < 500000u; k++) {
        const float x = ((float)(int32_t)rng() / 2147483648.0f) * 4.0f;
        assert_int_equal(upr_num_round_scaled(x, 10000u, INT16_MIN, INT16_MAX),
                         round_ref(x, 10000u, INT16_MIN, INT16_MAX));
    }
    assert_int_equal(upr_num_round_scaled(0.00005f, 10000u, INT16_MIN, INT16_MAX),
                     round_ref(0.00005f, 10000u, INT16_MIN, INT16_MAX));
    assert_int_equal(upr_num_round_scaled(0.5f, 1u, -10, 10), 1); /* halves away from zero */
    assert_int_equal(upr_num_round_scaled(-0.5f, 1u, -10, 10), -1);
    assert_int_equal(upr_num_round_scaled(2.5f, 1u, -10, 10), 3);
    assert_int_equal(upr_num_round_scaled(-2.5f, 1u, -10, 10), -3);
    assert_int_equal(upr_num_round_scaled(float_of(0x7FC00000u), 10000u, INT16_MIN, INT16_MAX), 0); /* NaN */
    assert_int_equal(upr_num_round_scaled(float_of(0x7F800000u), 10000u, INT16_MIN, INT16_MAX), INT16_MAX);
    assert_int_equal(upr_num_round_scaled(float_of(0xFF800000u), 10000u, INT16_MIN, INT16_MAX), INT16_MIN);
    assert_int_equal(upr_num_round_scaled(3.2767f, 10000u, INT16_MIN, INT16_MAX), 32767);
    assert_int_equal(upr_num_round_scaled(3.27675f, 10000u, INT16_MIN, INT16_MAX), INT16_MAX);
    assert_int_equal(upr_num_round_scaled(-3.2768f, 10000u, INT16_MIN, INT16_MAX), INT16_MIN);
    assert_int_equal(upr_num_round_scaled(-4.0f, 10000u, INT16_MIN, INT16_MAX), INT16_MIN);
    assert_int_equal(upr_num_round_scaled(1e30f, 10000u, INT16_MIN, INT16_MAX), INT16_MAX);
}

/* The torque from the controller's Q16.16 straight to the CAN frame's
 * counts is the float path's (Q to float, then the exact rounding) for every
 * Q the fixed-point step gives: all of |q| < 2^20, a million random q, and
 * the rails. */
void test_q_scaled_is_the_float_paths_rounding(void **s)
{
    static const uint32_t ks[] = { 10000u, 1u, 1000u, 65536u };
    unsigned i;
    int32_t q;
    uint32_t k;
    (void)s;
    for (i = 0u; i < sizeof ks / sizeof ks[0]; i++) {
        for (q = -(1 << 20); q <= (1 << 20); q++) {
            const int32_t want = upr_num_round_scaled(upr_num_f32_from_q(q, 16u), ks[i], INT16_MIN, INT16_MAX);
            const int32_t got = upr_num_q_scaled(q, 16u, ks[i], INT16_MIN, INT16_MAX);
            if (got != want) {
                fail_msg("q %ld * %lu: got %ld, want %ld", (long)q, (unsigned long)ks[i], (long)got, (long)want);
            }
        }
    }
    for (k = 0u; k < 1000000u; k++) {
        q = (int32_t)rng();
        assert_int_equal(upr_num_q_scaled(q, 16u, 10000u, INT16_MIN, INT16_MAX),
                         upr_num_round_scaled(upr_num_f32_from_q(q, 16u), 10000u, INT16_MIN, INT16_MAX));
    }
    assert_int_equal(upr_num_q_scaled(INT32_MIN, 16u, 10000u, INT16_MIN, INT16_MAX), INT16_MIN);
    assert_int_equal(upr_num_q_scaled(INT32_MAX, 16u, 10000u, INT16_MIN, INT16_MAX), INT16_MAX);
    assert_int_equal(upr_num_q_scaled(32768, 16u, 1u, -10, 10), 1); /* a half, away from zero */
    assert_int_equal(upr_num_q_scaled(-32768, 16u, 1u, -10, 10), -1);
    assert_int_equal(upr_num_q_scaled(32767, 16u, 1u, -10, 10), 0);
    assert_int_equal(upr_num_q_scaled(-(5 << 15), 16u, 1u, -10, 10), -3);                 /* -2.5 */
    assert_int_equal(upr_num_q_scaled(214745, 16u, 10000u, INT16_MIN, INT16_MAX), 32767); /* 3.27675.. N m */
    assert_int_equal(upr_num_q_scaled(-214750, 16u, 10000u, INT16_MIN, INT16_MAX), INT16_MIN);
    assert_int_equal(upr_num_q_scaled(-(1 << 30), 16u, 1u, INT32_MIN, INT32_MAX), -(1 << 14));
}
