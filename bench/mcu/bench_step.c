/*
 * Step benchmark: runs one control step per named path of the float and the
 * fixed-point controller, and the PID baselines, each between two marker
 * calls, on a bare core in QEMU. tools/bench_mcu.py counts the instructions
 * executed between the markers from QEMU's single-step execution log, and
 * cross-checks the count once against SysTick under -icount shift=0.
 *
 * Every path states the flags its measured step must return, so a path that
 * silently stopped being the path it names (an unsaturated "saturated" step)
 * fails the run instead of reporting a wrong figure.
 *
 * Every function of the harness is named bench_* (or main): the counter
 * leaves them out, so that a window counts the measured call and all it calls.
 */
#include <stdint.h>
#include <string.h>

#include "bench_common.h"
#include "pid_baseline.h"
#include "upright/upright.h"

#define BENCH_WARMUP 5
#define BENCH_LOOP_N 1000

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

/* The markers: empty, never inlined, so that the execution log shows their
 * addresses around each measured call. */
__attribute__((noinline)) void bench_loop_begin(void);
__attribute__((noinline)) void bench_loop_end(void);
void bench_mark_begin(void)
{
    __asm volatile("" ::: "memory");
}
void bench_mark_end(void)
{
    __asm volatile("" ::: "memory");
}
void bench_loop_begin(void)
{
    __asm volatile("" ::: "memory");
}
void bench_loop_end(void)
{
    __asm volatile("" ::: "memory");
}

static int bench_failures;

/* "upr-bench path <variant> <name> flags=<hex> want=<hex> stack=<bytes>" */
static void bench_report(const char *variant, const char *name, uint32_t flags, uint32_t want, uint32_t stack)
{
    semihost_puts("upr-bench path ");
    semihost_puts(variant);
    semihost_puts(" ");
    semihost_puts(name);
    semihost_puts(" flags=");
    bench_put_u32(flags, 16u);
    semihost_puts(" want=");
    bench_put_u32(want, 16u);
    semihost_puts(" stack=");
    bench_put_u32(stack, 10u);
    semihost_puts(flags == want ? "\n" : " MISMATCH\n");
    if (flags != want) {
        bench_failures++;
    }
}

/* ------------------------------------------------------------------ float */

typedef struct {
    const char *name;
    float warm_theta, meas_theta, f_toe, f_heel;
    uint32_t want;
    void (*edit)(upr_controller_def_f32_t *d);
} bench_path_f32_t;

static void bench_f32_eq16(upr_controller_def_f32_t *d)
{
    d->compensate_asymmetry = false;
}
static void bench_f32_asym(upr_controller_def_f32_t *d)
{
    d->toe_m = 0.08f;
    d->heel_m = 0.04f;
    d->foot_com_m = 0.01f;
}
static void bench_f32_options(upr_controller_def_f32_t *d)
{
    bench_f32_asym(d);
    d->compensate_slope = true;
    d->ankle_height_m = 0.03f;
    d->foot_com_height_m = 0.01f;
}
static void bench_f32_sat(upr_controller_def_f32_t *d)
{
    d->torque_limit_nm = 0.5f;
}

static const bench_path_f32_t bench_paths_f32[] = {
    { "nominal", 0.01f, 0.01f, 5.4f, 5.5f, 0u, NULL },
    { "eq16", 0.01f, 0.01f, 5.4f, 5.5f, 0u, bench_f32_eq16 },
    { "eq30_asym", 0.01f, 0.01f, 5.4f, 5.5f, 0u, bench_f32_asym },
    { "slope_options", 0.01f, 0.01f, 5.4f, 5.5f, 0u, bench_f32_options },
    { "saturated", -0.3f, -0.3f, 3.0f, 8.0f, UPR_FLAG_SATURATED | UPR_FLAG_INT_FROZEN, bench_f32_sat },
    { "fall_latch", 0.01f, 1.2f, 5.4f, 5.5f, UPR_FLAG_FALL | UPR_FLAG_TILT, NULL },
    { "latched", 1.2f, 0.01f, 5.4f, 5.5f, UPR_FLAG_FALL | UPR_FLAG_TILT, NULL },
    { "reject_range", 0.01f, 2.0f, 5.4f, 5.5f, UPR_FLAG_RANGE, NULL },
};

static void bench_run_f32(void)
{
    unsigned p;
    for (p = 0u; p < sizeof bench_paths_f32 / sizeof bench_paths_f32[0]; p++) {
        const bench_path_f32_t *bp = &bench_paths_f32[p];
        upr_controller_def_f32_t def = upr_default_controller_def_f32();
        upr_controller_f32_t ctl;
        upr_input_f32_t in = { bp->warm_theta, bp->f_toe, bp->f_heel, 0u };
        upr_output_f32_t out;
        uintptr_t sp;
        int i;
        if (bp->edit != NULL) {
            bp->edit(&def);
        }
        if (upr_controller_init_f32(&ctl, &def) != UPR_OK) {
            bench_report("f32", bp->name, 0xdeadu, bp->want, 0u);
            continue;
        }
        for (i = 0; i < BENCH_WARMUP; i++) {
            (void)upr_controller_step_f32(&ctl, &in);
        }
        in.theta_rad = bp->meas_theta;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        out = upr_controller_step_f32(&ctl, &in);
        bench_mark_end();
        bench_report("f32", bp->name, out.flags, bp->want, bench_depth(sp));
    }
}

/* ------------------------------------------------------------ fixed point */

typedef struct {
    const char *name;
    int32_t warm_theta, meas_theta, f_toe, f_heel;
    uint32_t want;
    void (*edit)(upr_controller_def_q_t *d);
} bench_path_q_t;

static void bench_q_eq16(upr_controller_def_q_t *d)
{
    d->compensate_asymmetry = false;
}
static void bench_q_asym(upr_controller_def_q_t *d)
{
    d->toe_m = UPR_Q16(0.08);
    d->heel_m = UPR_Q16(0.04);
    d->foot_com_m = UPR_Q16(0.01);
}
static void bench_q_options(upr_controller_def_q_t *d)
{
    bench_q_asym(d);
    d->compensate_slope = true;
    d->ankle_height_m = UPR_Q16(0.03);
    d->foot_com_height_m = UPR_Q16(0.01);
}
static void bench_q_sat(upr_controller_def_q_t *d)
{
    d->torque_limit_nm = UPR_QTORQUE(0.5);
}

#define QN(x) UPR_QFORCE(x)
static const bench_path_q_t bench_paths_q[] = {
    { "nominal", UPR_QANG(0.01), UPR_QANG(0.01), QN(5.4), QN(5.5), 0u, NULL },
    { "eq16", UPR_QANG(0.01), UPR_QANG(0.01), QN(5.4), QN(5.5), 0u, bench_q_eq16 },
    { "eq30_asym", UPR_QANG(0.01), UPR_QANG(0.01), QN(5.4), QN(5.5), 0u, bench_q_asym },
    { "slope_options", UPR_QANG(0.01), UPR_QANG(0.01), QN(5.4), QN(5.5), 0u, bench_q_options },
    { "saturated", UPR_QANG(-0.3), UPR_QANG(-0.3), QN(3.0), QN(8.0), UPR_FLAG_SATURATED | UPR_FLAG_INT_FROZEN,
      bench_q_sat },
    { "fall_latch", UPR_QANG(0.01), UPR_QANG(1.2), QN(5.4), QN(5.5), UPR_FLAG_FALL | UPR_FLAG_TILT, NULL },
    { "latched", UPR_QANG(1.2), UPR_QANG(0.01), QN(5.4), QN(5.5), UPR_FLAG_FALL | UPR_FLAG_TILT, NULL },
    { "reject_range", UPR_QANG(0.01), UPR_QANG(2.0), QN(5.4), QN(5.5), UPR_FLAG_RANGE, NULL },
};

static void bench_run_q(void)
{
    unsigned p;
    for (p = 0u; p < sizeof bench_paths_q / sizeof bench_paths_q[0]; p++) {
        const bench_path_q_t *bp = &bench_paths_q[p];
        upr_controller_def_q_t def = upr_default_controller_def_q();
        upr_controller_q_t ctl;
        upr_input_q_t in = { bp->warm_theta, bp->f_toe, bp->f_heel, 0u };
        upr_output_q_t out;
        uintptr_t sp;
        int i;
        if (bp->edit != NULL) {
            bp->edit(&def);
        }
        if (upr_controller_init_q(&ctl, &def) != UPR_OK) {
            bench_report("q", bp->name, 0xdeadu, bp->want, 0u);
            continue;
        }
        for (i = 0; i < BENCH_WARMUP; i++) {
            (void)upr_controller_step_q(&ctl, &in);
        }
        in.theta_rad = bp->meas_theta;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        out = upr_controller_step_q(&ctl, &in);
        bench_mark_end();
        bench_report("q", bp->name, out.flags, bp->want, bench_depth(sp));
    }
}

/* The cross-check: BENCH_LOOP_N nominal fixed-point steps timed by SysTick
 * (processor clock, no interrupt). Under -icount shift=0 one instruction is
 * one nanosecond of the guest's clock, so ticks * (1e9 / f_clk) must equal
 * the instructions the log counts between the loop markers. */
static void bench_loop_q(void)
{
    upr_controller_def_q_t def = upr_default_controller_def_q();
    upr_controller_q_t ctl;
    const upr_input_q_t in = { UPR_QANG(0.01), QN(5.4), QN(5.5), 0u };
    uint32_t t0, t1;
    int i;
    (void)upr_controller_init_q(&ctl, &def);
    SYST_RVR = 0x00FFFFFFu;
    SYST_CVR = 0u;
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
    bench_loop_begin();
    t0 = SYST_CVR;
    for (i = 0; i < BENCH_LOOP_N; i++) {
        (void)upr_controller_step_q(&ctl, &in);
    }
    t1 = SYST_CVR;
    bench_loop_end();
    semihost_puts("upr-bench loop q nominal n=");
    bench_put_u32(BENCH_LOOP_N, 10u);
    semihost_puts(" ticks=");
    bench_put_u32((t0 - t1) & 0x00FFFFFFu, 10u);
    semihost_puts("\n");
}

/* -------------------------------------------------------------- baselines */

static void bench_run_pid(void)
{
    /* Kp 2.5, Ki 0.01, Kd 1.5 at 1 ms as the incremental form's A0..A2
     * (float), and a Q1.31 PID with coefficients below one. */
    pid_f32_t pf = {
        2.5f + 0.01f * 0.001f + 1.5f / 0.001f, -(2.5f + 2.0f * 1.5f / 0.001f), 1.5f / 0.001f, 0.0f, 0.0f, 0.0f
    };
    pid_q31_t pq = { 0x40000000, -0x20000000, 0x10000000, 0, 0, 0 };
    volatile float vf = 0.01f;
    volatile int32_t vq = 0x01000000;
    uintptr_t sp;
    int i;
    for (i = 0; i < BENCH_WARMUP; i++) {
        (void)pid_f32_step(&pf, vf);
        (void)pid_q31_step(&pq, vq);
    }
    {
        const float x = vf;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        vf = pid_f32_step(&pf, x);
        bench_mark_end();
        bench_report("pid_f32", "nominal", 0u, 0u, bench_depth(sp));
    }
    {
        const int32_t x = vq;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        vq = pid_q31_step(&pq, x);
        bench_mark_end();
        bench_report("pid_q31", "nominal", 0u, 0u, bench_depth(sp));
    }
}

/* ------------------------------------------------------- the gain checks */

/* Not on the control path: they run when parameters are committed. "flags"
 * is 1 when the check refuses, so a loop that stopped being the one named
 * fails the run. */
static void bench_run_checks(void)
{
    static const struct {
        const char *name;
        float kd;
        float lag;
        uint32_t delay;
    } loops[] = {
        { "discrete_d0", 1.5f, 0.0f, 0u },   /* the paper's gains, an ideal motor, no delay */
        { "discrete_d5", 1.5f, 0.002f, 5u }, /* with the rig's 2 ms motor, samples 5 ticks late */
    };
    const upr_robot_t robot = upr_default_robot();
    upr_gain_margin_t gm;
    upr_discrete_margin_t m;
    upr_loop_t l;
    upr_err_t err;
    uint32_t at;
    uintptr_t sp;
    unsigned i;
    BENCH_SP(sp);
    BENCH_PAINT(sp);
    bench_mark_begin();
    (void)upr_gain_check(&robot, 2.5f, 1.5f, 0.01f, 1.0f, &gm);
    bench_mark_end();
    bench_report("check", "theorem1", gm.ok ? 0u : 1u, 0u, bench_depth(sp));
    l.kp = 2.5f;
    l.kf = 0.01f;
    l.dt_s = 0.001f;
    l.rate_cutoff_hz = 30.0f;
    for (i = 0u; i < sizeof loops / sizeof loops[0]; i++) {
        l.kd = loops[i].kd;
        l.motor_lag_s = loops[i].lag;
        l.delay_ticks = loops[i].delay;
        BENCH_SP(sp);
        BENCH_PAINT(sp);
        bench_mark_begin();
        err = upr_discrete_check(&robot, &l, 1.0f, &m);
        bench_mark_end();
        bench_report("check", loops[i].name, (err == UPR_OK && m.ok) ? 0u : 1u, 0u, bench_depth(sp));
    }
    /* what a firmware commit runs by default: every delay up to MAX_AGE 5 */
    l.kd = 1.5f;
    l.motor_lag_s = 0.002f;
    l.delay_ticks = 5u;
    BENCH_SP(sp);
    BENCH_PAINT(sp);
    bench_mark_begin();
    err = upr_discrete_check_delays(&robot, &l, 1.0f, &m, &at);
    bench_mark_end();
    bench_report("check", "commit_max_age5", (err == UPR_OK && m.ok && at == 5u) ? 0u : 1u, 0u, bench_depth(sp));
}

int main(void)
{
    semihost_puts("upr-bench begin\n");
    bench_run_q();
    bench_run_f32();
    bench_run_pid();
    bench_run_checks();
    bench_loop_q();
    semihost_puts(bench_failures == 0 ? "upr-bench done\n" : "upr-bench FAILED\n");
    return bench_failures == 0 ? 0 : 1;
}
