/* Upright: the fixed-point step of this tree against the same step at
 * another revision, output for output and state for state, on random
 * controllers and samples (tools/step_diff.sh builds it). For a change
 * meant to leave every bit as it was: a faster step, a reordered one.
 *
 * Each revision's step runs behind tools/step_diff_shim.c, compiled
 * against that revision's headers (the other's symbols prefixed with
 * "old_"), so that both link into one program even when their controller
 * structures are laid out differently: each controller lives in a buffer
 * that only its own revision's code touches, and the two states are
 * compared field by field, by name. The definition, the input and the
 * output cross between them, so their layouts must agree: checked first. */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "step_diff.h"
#include "upright/upr_q.h"

/* a controller of either revision: room for any layout, aligned for any field */
typedef union {
    uint64_t align;
    unsigned char bytes[1024];
} ctl_buf_t;

static bool same_state(const ctl_buf_t *a, const ctl_buf_t *b)
{
    int64_t sa[SD_STATE_N];
    int64_t sb[SD_STATE_N];
    upr_controller_def_q_t da;
    upr_controller_def_q_t db;
    memset(&da, 0, sizeof da);
    memset(&db, 0, sizeof db);
    (void)old_sd_state(a, sa, &da);
    (void)sd_state(b, sb, &db);
    return memcmp(sa, sb, sizeof sa) == 0 && memcmp(&da, &db, sizeof da) == 0;
}

/* the shared structures laid out alike, and the state read whole on both sides */
static bool comparable(void)
{
    size_t la[SD_LAYOUT_N];
    size_t lb[SD_LAYOUT_N];
    int64_t st[SD_STATE_N];
    upr_controller_def_q_t d;
    ctl_buf_t c;
    const size_t na = old_sd_layout(la);
    const size_t nb = sd_layout(lb);
    if (na != SD_LAYOUT_N || nb != SD_LAYOUT_N || memcmp(la, lb, sizeof la) != 0) {
        printf("step-diff: the definition, input or output is laid out otherwise at that revision: not comparable\n");
        return false;
    }
    if (old_sd_ctl_size() > sizeof c.bytes || sd_ctl_size() > sizeof c.bytes) {
        printf("step-diff: a controller is larger than the %u bytes kept for it\n", (unsigned)sizeof c.bytes);
        return false;
    }
    memset(&c, 0, sizeof c);
    if (sd_state(&c, st, &d) != SD_STATE_N || old_sd_state(&c, st, &d) != SD_STATE_N) {
        printf("step-diff: the shim's state list and SD_STATE_N disagree\n");
        return false;
    }
    return true;
}

static uint64_t rng = 88172645463325252u;

static uint32_t rnd(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)rng;
}

static int32_t rnd_in(int32_t lo, int32_t hi)
{
    return (int32_t)((int64_t)lo + (int64_t)(rnd() % (uint32_t)((int64_t)hi - lo + 1)));
}

/* A random definition: gains of both forms, K_f of either sign and 0, the
 * options now and then, tight limits now and then. */
static upr_controller_def_q_t random_def(int ep)
{
    upr_controller_def_q_t d = upr_default_controller_def_q();
    const int big = ep % 5 == 0;
    d.kp = rnd_in(0, big ? 1000 << 16 : 60 << 16);
    d.kd = rnd_in(0, big ? 1000 << 16 : 10 << 16);
    d.kf = rnd_in(-(1 << 23), 1 << 23);
    if (ep % 9 == 4) {
        d.kf = 0;
    } else if (ep % 13 == 5) {
        d.kf = rnd_in(-(1 << 30), 1 << 30);
    }
    d.dt_us = (uint32_t)rnd_in(100, big ? 50000 : 10000);
    d.rate_cutoff_hz = rnd_in(1 << 15, (int32_t)((int64_t)(big ? 29491 : 3276) * 1000000 / (int64_t)d.dt_us));
    d.toe_m = rnd_in(1966, 7864);
    d.heel_m = rnd_in(1966, 7864);
    d.foot_com_m = rnd_in(-d.heel_m + 1, d.toe_m - 1);
    d.compensate_asymmetry = ep % 4 != 1;
    d.torque_limit_nm = ep % 17 == 3 ? rnd_in(1, 100) : rnd_in(1 << 14, 80 << 16);
    d.theta_limit_rad = rnd_in(1 << 26, 421657428);
    d.contact_min_n = rnd_in(0, 2000);
    d.contact_loss_ticks = (uint32_t)rnd_in(1, 60);
    d.max_age_ticks = (uint32_t)rnd_in(1, 6);
    if (ep % 7 == 2) {
        d.compensate_slope = true;
        d.ankle_height_m = rnd_in(0, 4000);
        d.foot_com_height_m = rnd_in(0, 2000);
    }
    d.theta_d_rad = rnd_in(-(1 << 24), 1 << 24);
    return d;
}

int main(int argc, char **argv)
{
    const int controllers = argc > 1 ? atoi(argv[1]) : 2000;
    long steps = 0;
    long diffs = 0;
    long flag_count[12] = { 0 };
    int ep;
    if (!comparable()) {
        return 2;
    }
    for (ep = 0; ep < controllers; ep++) {
        const upr_controller_def_q_t d = random_def(ep);
        ctl_buf_t a;
        ctl_buf_t b;
        upr_input_q_t in;
        int k;
        upr_err_t ea;
        upr_err_t eb;
        memset(&a, 0, sizeof a);
        memset(&b, 0, sizeof b);
        ea = old_sd_init(&a, &d);
        eb = sd_init(&b, &d);
        if (ea != eb) {
            printf("step-diff: controller %d: init gives %d, before %d\n", ep, (int)eb, (int)ea);
            return 1;
        }
        if (ea != UPR_OK) {
            continue;
        }
        in.theta_rad = rnd_in(-(1 << 25), 1 << 25);
        in.f_toe_n = rnd_in(0, 50000);
        in.f_heel_n = rnd_in(0, 50000);
        in.age_ticks = 0u;
        for (k = 0; k < 2000; k++) {
            const uint32_t r = rnd() % 1000u;
            upr_output_q_t oa;
            upr_output_q_t ob;
            int q;
            in.theta_rad += rnd_in(-(1 << 20), 1 << 20);
            if (r < 8u) {
                in.theta_rad = rnd_in(-430000000, 430000000); /* a jump, or out of range */
            } else if (r < 10u) {
                in.theta_rad = (int32_t)rnd();
            }
            if (in.theta_rad > 421657428 || in.theta_rad < -421657428) {
                in.theta_rad /= 2;
            }
            in.f_toe_n += rnd_in(-3000, 3000);
            in.f_heel_n += rnd_in(-3000, 3000);
            if (r >= 10u && r < 14u) {
                in.f_toe_n = (int32_t)rnd();
            } else if (r >= 14u && r < 17u) {
                in.f_heel_n = rnd_in(-100, 300); /* contact lost */
            }
            if (in.f_toe_n < -1000 || in.f_toe_n > 300000) {
                in.f_toe_n = rnd_in(0, 50000);
            }
            if (in.f_heel_n < -1000 || in.f_heel_n > 300000) {
                in.f_heel_n = rnd_in(0, 50000);
            }
            in.age_ticks = r >= 30u && r < 40u ? (uint32_t)rnd_in(0, 10) : 0u;
            if (r >= 40u && r < 50u) {
                const uint32_t gap = (uint32_t)rnd_in(1, 5);
                old_sd_skip(&a, gap);
                sd_skip(&b, gap);
            } else if (r >= 50u && r < 60u) {
                old_sd_reset(&a);
                sd_reset(&b);
            }
            oa = old_sd_step(&a, &in);
            ob = sd_step(&b, &in);
            steps++;
            for (q = 0; q < 12; q++) {
                flag_count[q] += (long)((ob.flags >> q) & 1u);
            }
            if (memcmp(&oa, &ob, sizeof oa) != 0 || !same_state(&a, &b)) {
                if (diffs < 5) {
                    printf("step-diff: controller %d step %d (short form %d): tau %d, before %d; tau_theta %d, %d; "
                           "tau_force %d, %d; sum %d, %d; e %d, %d; rate %d, %d; flags %#x, %#x\n",
                           ep, k, (int)sd_fast(&b), (int)ob.tau_nm, (int)oa.tau_nm, (int)ob.tau_theta_nm,
                           (int)oa.tau_theta_nm, (int)ob.tau_force_nm, (int)oa.tau_force_nm, (int)ob.tau_f_sum,
                           (int)oa.tau_f_sum, (int)ob.error_n, (int)oa.error_n, (int)ob.theta_dot_radps,
                           (int)oa.theta_dot_radps, (unsigned)ob.flags, (unsigned)oa.flags);
                }
                diffs++;
                break; /* the states part here: the next controller */
            }
        }
    }
    printf("step-diff: %ld steps of %d controllers, %ld controllers differing (each stopped at its first); steps "
           "with each flag:",
           steps, controllers, diffs);
    {
        int q;
        for (q = 0; q < 12; q++) {
            printf(" %ld", flag_count[q]);
        }
    }
    printf("\n");
    return diffs == 0 ? 0 : 1;
}
