/* The README's ten lines: calling the fixed-point controller from firmware.
 * Built by `make cross` for the Cortex-M0+ so the example cannot rot. */
#include "upright/upr_q.h"

int32_t example_tick(int32_t enc_q28, int32_t toe_q10, int32_t heel_q10);

static upr_controller_q_t ctl; /* the caller owns the state: no allocation */

int32_t example_tick(int32_t enc_q28, int32_t toe_q10, int32_t heel_q10)
{
    static bool ready = false;
    if (!ready) {
        upr_controller_def_q_t def = upr_default_controller_def_q();
        def.kf = UPR_QKF(0.01); /* compile-time constant: folded, no float code */
        ready = (upr_controller_init_q(&ctl, &def) == UPR_OK);
    }
    {
        const upr_input_q_t in = { enc_q28, toe_q10, heel_q10, 0u };
        const upr_output_q_t out = upr_controller_step_q(&ctl, &in);
        return out.tau_nm; /* Q15.16 N*m; zero whenever out.flags & UPR_FLAGS_ZERO_TORQUE */
    }
}
