/* PID baselines for the step benchmark (see pid_baseline.c). */
#ifndef UPR_BENCH_PID_BASELINE_H
#define UPR_BENCH_PID_BASELINE_H
#include <stdint.h>

typedef struct {
    float a0, a1, a2;
    float x1, x2, y1;
} pid_f32_t;

typedef struct {
    int32_t a0, a1, a2;
    int32_t x1, x2, y1;
} pid_q31_t;

float pid_f32_step(pid_f32_t *s, float in);
int32_t pid_q31_step(pid_q31_t *s, int32_t in);
#endif
