/* A host program built against the library as a consumer would build it:
 * both variants, one step each on the same nominal sample, and the torques
 * must agree (exit status 0) within a fixed-point LSB budget. */
#include <stdio.h>

#include "upright/upright.h"

int main(void)
{
    upr_controller_def_f32_t df = upr_default_controller_def_f32();
    upr_controller_def_q_t dq = upr_default_controller_def_q();
    upr_controller_f32_t cf;
    upr_controller_q_t cq;
    const upr_input_f32_t inf = { -0.05f, 5.0f, 5.8f, 0u };
    const upr_input_q_t inq = { UPR_QANG(-0.05), UPR_QFORCE(5.0), UPR_QFORCE(5.8), 0u };
    upr_output_f32_t of = { 0 };
    upr_output_q_t oq = { 0 };
    float tq, diff;
    int i;
    if (upr_controller_init_f32(&cf, &df) != UPR_OK || upr_controller_init_q(&cq, &dq) != UPR_OK) {
        fprintf(stderr, "consumer: init failed\n");
        return 1;
    }
    for (i = 0; i < 10; i++) {
        of = upr_controller_step_f32(&cf, &inf);
        oq = upr_controller_step_q(&cq, &inq);
    }
    tq = (float)oq.tau_nm / 65536.0f;
    diff = of.tau_nm - tq;
    printf("consumer: tau f32 %.6f N m, fixed %.6f N m, flags %u/%u\n", (double)of.tau_nm, (double)tq,
           (unsigned)of.flags, (unsigned)oq.flags);
    if (of.tau_nm <= 0.0f || diff > 1e-3f || diff < -1e-3f || of.flags != 0u || oq.flags != 0u) {
        fprintf(stderr, "consumer: the variants disagree or the step is not nominal\n");
        return 1;
    }
    return 0;
}
