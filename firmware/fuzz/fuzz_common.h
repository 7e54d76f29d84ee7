/* Shared by the fuzz targets: a fresh app per input, armed with one valid
 * sample so that ACTIVE paths are reached, and the torque invariant. */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fake_hal.h"
#include "upr_node.h"
#include "upr_can_meta.h"
#include "upright.h"

static upr_node_t g_node;

/* Every torque the app commanded since the last check is finite and within
 * TAU_LIMIT (the limit cannot change while torque is non-zero: parameters
 * are refused while ACTIVE). Abort otherwise: libFuzzer reports the input. */
static void check_torque(void)
{
    const float lim = g_node.app.param[UPR_P_TAU_LIMIT];
    if (g_hal.motor_nonfinite || g_hal.motor_max_abs > lim * 1.000001f) {
        fprintf(stderr, "torque invariant violated: max |tau| %g > limit %g, nonfinite %d\n",
                (double)g_hal.motor_max_abs, (double)lim, g_hal.motor_nonfinite);
        abort();
    }
    if (!(g_node.app.out.tau_nm == g_node.app.out.tau_nm) || g_node.app.out.tau_nm > lim ||
        g_node.app.out.tau_nm < -lim) {
        fprintf(stderr, "reported torque %g out of limit %g\n", (double)g_node.app.out.tau_nm, (double)lim);
        abort();
    }
    g_hal.motor_max_abs = 0.0f;
}

/* UPR_FUZZ_VERBOSE=1: one line per input (to check that seeds reach ACTIVE). */
static void fuzz_report(void)
{
    if (getenv("UPR_FUZZ_VERBOSE") != NULL) {
        fprintf(stderr, "fuzz input: state %s, %u samples, %u replies, last |tau| %g\n",
                upr_state_name(g_node.app.state), (unsigned)g_node.app.samples_ok, (unsigned)g_node.app.replies,
                (double)g_node.app.out.tau_nm);
    }
}

static void fuzz_reset(int lockstep)
{
    upr_app_cfg_t cfg = upr_app_default_cfg();
    cfg.lockstep = lockstep != 0;
    fake_hal_reset();
    upr_node_init(&g_node, &cfg);
}
#endif
