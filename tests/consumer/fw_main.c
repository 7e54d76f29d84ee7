/* A bare-metal consumer for the Cortex-M4: the fixed-point step in a loop.
 * Linking it proves the library builds and links with the target's
 * toolchain through CMake; it is not run. */
#include "upright/upr_q.h"

int main(void);

static upr_controller_q_t ctl;
volatile int32_t g_tau;

int main(void)
{
    upr_controller_def_q_t def = upr_default_controller_def_q();
    if (upr_controller_init_q(&ctl, &def) != UPR_OK) {
        return 1;
    }
    for (;;) {
        const upr_input_q_t in = { UPR_QANG(0.01), UPR_QFORCE(5.4), UPR_QFORCE(5.5), 0u };
        g_tau = upr_controller_step_q(&ctl, &in).tau_nm;
    }
}
