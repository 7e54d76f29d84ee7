/* What the step and tick benchmark programs share: the marker calls around
 * a measured window, stack painting, and numbers on the semihosting console.
 * Every function here is named bench_*: the counter leaves them out. */
#ifndef UPR_BENCH_COMMON_H
#define UPR_BENCH_COMMON_H

#include <stdint.h>

#include "semihost.h"

/* The markers: empty, never inlined, so that the execution log shows their
 * addresses around each measured call (defined once per program, in its
 * own file, so that each has one address). */
__attribute__((noinline)) void bench_mark_begin(void);
__attribute__((noinline)) void bench_mark_end(void);

/* Stack use of a measured call, found by painting: the words below the
 * caller's stack pointer are filled with a pattern before the call (no
 * interrupt is enabled, so nothing else writes there), and the lowest word
 * changed afterwards marks the call's deepest point, libgcc helpers and all.
 * Done inline in the caller, which must not move its stack pointer between
 * BENCH_PAINT and BENCH_DEPTH (GCC keeps it fixed after the prologue). */
#define BENCH_PAINT_WORDS 1024u
#define BENCH_PAINT_WORD  0xA5A5A5A5u
#define BENCH_SP(sp)      __asm volatile("mov %0, sp" : "=r"(sp))
#define BENCH_PAINT(sp)                                    \
    do {                                                   \
        volatile uint32_t *w_ = (volatile uint32_t *)(sp); \
        uint32_t k_;                                       \
        for (k_ = 1u; k_ <= BENCH_PAINT_WORDS; k_++) {     \
            w_[-(int32_t)k_] = BENCH_PAINT_WORD;           \
        }                                                  \
    } while (0)
static uint32_t bench_depth(uintptr_t sp)
{
    /* the deepest changed word, counted from the caller's stack pointer */
    const volatile uint32_t *w = (const volatile uint32_t *)sp;
    uint32_t k;
    for (k = BENCH_PAINT_WORDS; k >= 1u; k--) {
        if (w[-(int32_t)k] != BENCH_PAINT_WORD) {
            return 4u * k;
        }
    }
    return 0u;
}

static void bench_put_u32(uint32_t v, unsigned base)
{
    char buf[12];
    unsigned i = sizeof buf - 1u;
    buf[i] = '\0';
    do {
        const uint32_t d = v % base;
        buf[--i] = (char)(d < 10u ? '0' + d : 'a' + (d - 10u));
        v /= base;
    } while (v != 0u && i > 0u);
    semihost_puts(&buf[i]);
}

#endif
