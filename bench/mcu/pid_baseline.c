/* Baselines for the step benchmark: a plain PID step in the form of
 * CMSIS-DSP's arm_pid_f32 and arm_pid_q31 (the incremental form with
 * A0 = Kp + Ki + Kd, A1 = -(Kp + 2 Kd), A2 = Kd), written here and compiled
 * with the library's flags, so that a PDF step can be read as a ratio to the
 * cheapest controller a user might pick instead. */
#include "pid_baseline.h"

float pid_f32_step(pid_f32_t *s, float in)
{
    /* y[n] = y[n-1] + A0 x[n] + A1 x[n-1] + A2 x[n-2] */
    const float out = s->a0 * in + s->a1 * s->x1 + s->a2 * s->x2 + s->y1;
    s->x2 = s->x1;
    s->x1 = in;
    s->y1 = out;
    return out;
}

int32_t pid_q31_step(pid_q31_t *s, int32_t in)
{
    /* Q1.31 coefficients and samples, a 64-bit accumulator; the output
     * wraps as CMSIS's does (its documentation leaves saturation to the
     * caller's scaling). */
    int64_t acc = (int64_t)s->a0 * in;
    acc += (int64_t)s->a1 * s->x1;
    acc += (int64_t)s->a2 * s->x2;
    const int32_t out = (int32_t)((uint32_t)(int32_t)(acc >> 31) + (uint32_t)s->y1);
    s->x2 = s->x1;
    s->x1 = in;
    s->y1 = out;
    return out;
}
