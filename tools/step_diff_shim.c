/* Upright: one revision's fixed-point step behind a layout-neutral
 * interface, for tools/step_diff.c. step_diff.sh compiles this file twice,
 * against this tree's headers and against another revision's, and
 * prefixes the other's symbols with "old_", so that two revisions whose
 * controller structures are laid out differently still run side by side:
 * each controller lives in a buffer only its own revision's code touches,
 * and its state is compared field by field, by name. */
#include <stddef.h>
#include <string.h>

#include "step_diff.h"
#include "upright/upr_q.h"

size_t sd_ctl_size(void)
{
    return sizeof(upr_controller_q_t);
}

upr_err_t sd_init(void *ctl, const upr_controller_def_q_t *def)
{
    return upr_controller_init_q((upr_controller_q_t *)ctl, def);
}

upr_output_q_t sd_step(void *ctl, const upr_input_q_t *in)
{
    return upr_controller_step_q((upr_controller_q_t *)ctl, in);
}

void sd_skip(void *ctl, uint32_t n)
{
    upr_controller_skip_q((upr_controller_q_t *)ctl, n);
}

void sd_reset(void *ctl)
{
    upr_controller_reset_q((upr_controller_q_t *)ctl);
}

bool sd_fast(const void *ctl)
{
    return ((const upr_controller_q_t *)ctl)->fast;
}

#define GAIN(g)                     \
    out[n++] = (int64_t)c->g.m;     \
    out[n++] = (int64_t)c->g.half;  \
    out[n++] = (int64_t)c->g.shift; \
    out[n++] = (int64_t)c->g.short_shift

/* Every field of the state but `fast` (init's choice of form, which a
 * revision may draw differently), in SD_STATE_NAMES' order; the
 * definition's copy is compared as bytes (its layout is checked equal). */
size_t sd_state(const void *ctl, int64_t out[SD_STATE_N], upr_controller_def_q_t *def)
{
    const upr_controller_q_t *c = (const upr_controller_q_t *)ctl;
    size_t n = 0u;
    GAIN(kp_g);
    GAIN(kd_g);
    GAIN(kf_dt);
    GAIN(alpha_g);
    GAIN(asym_g);
    GAIN(rate_scale);
    out[n++] = (int64_t)c->theta_prev_rad;
    out[n++] = (int64_t)c->theta_dot_radps;
    out[n++] = (int64_t)c->tau_f_sum;
    out[n++] = (int64_t)c->latched;
    out[n++] = (int64_t)c->skipped_ticks;
    out[n++] = (int64_t)c->contact_low_ticks;
    out[n++] = (int64_t)c->rate_fast_max;
    out[n++] = (int64_t)c->e_bias_n;
    out[n++] = (int64_t)c->tau_f_max_sum;
    out[n++] = (int64_t)c->rate_alpha_q30;
    out[n++] = (int64_t)c->asym_ratio_q30;
    out[n++] = (int64_t)c->weight_n;
    out[n++] = (int64_t)c->along_k_q16;
    out[n++] = (int64_t)c->foot_w_n;
    out[n++] = (int64_t)c->primed;
    out[n++] = (int64_t)c->ready;
    out[n++] = (int64_t)c->rate_pre;
    memcpy(def, &c->def, sizeof *def);
    return n;
}

#define AT(T, f) (size_t) offsetof(T, f), sizeof(((T *)0)->f)

/* Where the structures that cross between the two revisions keep their
 * fields: the definition, the input and the output must agree. */
size_t sd_layout(size_t out[SD_LAYOUT_N])
{
    const size_t l[] = {
        sizeof(upr_controller_def_q_t),
        AT(upr_controller_def_q_t, kp),
        AT(upr_controller_def_q_t, kd),
        AT(upr_controller_def_q_t, kf),
        AT(upr_controller_def_q_t, theta_d_rad),
        AT(upr_controller_def_q_t, dt_us),
        AT(upr_controller_def_q_t, rate_cutoff_hz),
        AT(upr_controller_def_q_t, toe_m),
        AT(upr_controller_def_q_t, heel_m),
        AT(upr_controller_def_q_t, foot_com_m),
        AT(upr_controller_def_q_t, foot_mass_kg),
        AT(upr_controller_def_q_t, gravity_mps2),
        AT(upr_controller_def_q_t, compensate_asymmetry),
        AT(upr_controller_def_q_t, torque_limit_nm),
        AT(upr_controller_def_q_t, theta_limit_rad),
        AT(upr_controller_def_q_t, force_max_n),
        AT(upr_controller_def_q_t, contact_min_n),
        AT(upr_controller_def_q_t, contact_loss_ticks),
        AT(upr_controller_def_q_t, max_age_ticks),
        AT(upr_controller_def_q_t, ankle_height_m),
        AT(upr_controller_def_q_t, foot_com_height_m),
        AT(upr_controller_def_q_t, compensate_slope),
        sizeof(upr_input_q_t),
        AT(upr_input_q_t, theta_rad),
        AT(upr_input_q_t, f_toe_n),
        AT(upr_input_q_t, f_heel_n),
        AT(upr_input_q_t, age_ticks),
        sizeof(upr_output_q_t),
        AT(upr_output_q_t, tau_nm),
        AT(upr_output_q_t, tau_theta_nm),
        AT(upr_output_q_t, tau_force_nm),
        AT(upr_output_q_t, tau_f_sum),
        AT(upr_output_q_t, error_n),
        AT(upr_output_q_t, theta_dot_radps),
        AT(upr_output_q_t, flags),
    };
    const size_t n = sizeof l / sizeof l[0];
    memcpy(out, l, (n < SD_LAYOUT_N ? n : SD_LAYOUT_N) * sizeof l[0]);
    return n;
}
