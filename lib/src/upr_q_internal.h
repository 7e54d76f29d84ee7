/* Upright: what the fixed-point variant's units share (upr_q.c the step,
 * upr_q_init.c the definition and init, upr_q_arith.c the public
 * saturating helpers). Not a public header. */
#ifndef UPR_Q_INTERNAL_H
#define UPR_Q_INTERNAL_H

#include "upright/upr_q.h"

#define Q_PI_2_QANG ((int32_t)421657428) /* pi/2 in Q3.28 */
/* The step's terms: every product, the rate estimate and tau_theta stay
 * within +-Q_TERM_MAX, so that a sum or difference of two fits int32. */
#define Q_TERM_MAX ((int32_t)0x3FFFFFFF)

/* ------------------------------------------------------------------------
 * The step's own arithmetic: inline, for the paths a control tick takes.
 * Each gives the same result as the public helper it stands for, on the
 * arguments the step passes; the public helpers below take any input. */
#if defined(__GNUC__)
#define Q_INLINE   static inline __attribute__((always_inline))
#define Q_NOINLINE static __attribute__((noinline))
#define Q_RARE(x)  __builtin_expect(!!(x), 0) /* the rare case, and the usual one: */
#define Q_USUAL(x) __builtin_expect(!!(x), 1) /* the compiler lays the usual case out straight */
#else
#define Q_INLINE   static inline
#define Q_NOINLINE static
#define Q_RARE(x)  (x)
#define Q_USUAL(x) (x)
#endif

/* Saturation to [-INT32_MAX, INT32_MAX], for any x (upr_sat_i32 is this):
 * one unsigned comparison decides whether x fits. */
Q_INLINE int32_t sat32(int64_t x)
{
    if ((uint64_t)x + (uint64_t)INT32_MAX <= (uint64_t)2 * (uint64_t)INT32_MAX) {
        return (int32_t)x;
    }
    return x < 0 ? -INT32_MAX : INT32_MAX;
}

#endif
