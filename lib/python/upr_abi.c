/* Layout facts for the Python binding (upright/lib): the binding
 * compares its ctypes structures against these at load time, field by field
 * (name, offset, size), so a header change that the binding missed fails
 * loudly instead of corrupting memory. Only built into the host shared
 * library. */
#include <stddef.h>
#include <string.h>

#include "upright/upright.h"

typedef struct {
    const char *type;  /* the C type's name */
    const char *field; /* "" for the whole structure's size */
    size_t offset;
    size_t size;
} upr_abi_field_t;

#define F(T, f)                                     \
    {                                               \
#T, #f, offsetof(T, f), sizeof(((T *)0)->f) \
    }
#define S(T)                  \
    {                         \
#T, "", 0u, sizeof(T) \
    }

static const upr_abi_field_t FIELDS[] = {
    S(upr_controller_def_f32_t),
    F(upr_controller_def_f32_t, kp),
    F(upr_controller_def_f32_t, kd),
    F(upr_controller_def_f32_t, kf),
    F(upr_controller_def_f32_t, theta_d_rad),
    F(upr_controller_def_f32_t, dt_s),
    F(upr_controller_def_f32_t, rate_cutoff_hz),
    F(upr_controller_def_f32_t, toe_m),
    F(upr_controller_def_f32_t, heel_m),
    F(upr_controller_def_f32_t, foot_com_m),
    F(upr_controller_def_f32_t, foot_mass_kg),
    F(upr_controller_def_f32_t, gravity_mps2),
    F(upr_controller_def_f32_t, compensate_asymmetry),
    F(upr_controller_def_f32_t, torque_limit_nm),
    F(upr_controller_def_f32_t, theta_limit_rad),
    F(upr_controller_def_f32_t, force_max_n),
    F(upr_controller_def_f32_t, contact_min_n),
    F(upr_controller_def_f32_t, contact_loss_ticks),
    F(upr_controller_def_f32_t, max_age_ticks),
    F(upr_controller_def_f32_t, ankle_height_m),
    F(upr_controller_def_f32_t, foot_com_height_m),
    F(upr_controller_def_f32_t, compensate_slope),
    S(upr_input_f32_t),
    F(upr_input_f32_t, theta_rad),
    F(upr_input_f32_t, f_toe_n),
    F(upr_input_f32_t, f_heel_n),
    F(upr_input_f32_t, age_ticks),
    S(upr_output_f32_t),
    F(upr_output_f32_t, tau_nm),
    F(upr_output_f32_t, tau_theta_nm),
    F(upr_output_f32_t, tau_force_nm),
    F(upr_output_f32_t, tau_f_ns),
    F(upr_output_f32_t, error_n),
    F(upr_output_f32_t, theta_dot_radps),
    F(upr_output_f32_t, flags),
    S(upr_controller_f32_t),
    F(upr_controller_f32_t, def),
    F(upr_controller_f32_t, tau_f_ns),
    F(upr_controller_f32_t, tau_f_max_ns),
    F(upr_controller_f32_t, theta_prev_rad),
    F(upr_controller_f32_t, theta_dot_radps),
    F(upr_controller_f32_t, rate_alpha),
    F(upr_controller_f32_t, asym_ratio),
    F(upr_controller_f32_t, mass_diff_g_n),
    F(upr_controller_f32_t, mass_sum_g_n),
    F(upr_controller_f32_t, contact_low_ticks),
    F(upr_controller_f32_t, latched),
    F(upr_controller_f32_t, skipped_ticks),
    F(upr_controller_f32_t, primed),
    F(upr_controller_f32_t, ready),
    S(upr_controller_def_q_t),
    F(upr_controller_def_q_t, kp),
    F(upr_controller_def_q_t, kd),
    F(upr_controller_def_q_t, kf),
    F(upr_controller_def_q_t, theta_d_rad),
    F(upr_controller_def_q_t, dt_us),
    F(upr_controller_def_q_t, rate_cutoff_hz),
    F(upr_controller_def_q_t, toe_m),
    F(upr_controller_def_q_t, heel_m),
    F(upr_controller_def_q_t, foot_com_m),
    F(upr_controller_def_q_t, foot_mass_kg),
    F(upr_controller_def_q_t, gravity_mps2),
    F(upr_controller_def_q_t, compensate_asymmetry),
    F(upr_controller_def_q_t, torque_limit_nm),
    F(upr_controller_def_q_t, theta_limit_rad),
    F(upr_controller_def_q_t, force_max_n),
    F(upr_controller_def_q_t, contact_min_n),
    F(upr_controller_def_q_t, contact_loss_ticks),
    F(upr_controller_def_q_t, max_age_ticks),
    F(upr_controller_def_q_t, ankle_height_m),
    F(upr_controller_def_q_t, foot_com_height_m),
    F(upr_controller_def_q_t, compensate_slope),
    S(upr_input_q_t),
    F(upr_input_q_t, theta_rad),
    F(upr_input_q_t, f_toe_n),
    F(upr_input_q_t, f_heel_n),
    F(upr_input_q_t, age_ticks),
    S(upr_output_q_t),
    F(upr_output_q_t, tau_nm),
    F(upr_output_q_t, tau_theta_nm),
    F(upr_output_q_t, tau_force_nm),
    F(upr_output_q_t, tau_f_sum),
    F(upr_output_q_t, error_n),
    F(upr_output_q_t, theta_dot_radps),
    F(upr_output_q_t, flags),
    S(upr_qgain_t),
    F(upr_qgain_t, m),
    F(upr_qgain_t, half),
    F(upr_qgain_t, shift),
    F(upr_qgain_t, short_shift),
    S(upr_qlimits_t),
    F(upr_qlimits_t, theta_d_rad),
    F(upr_qlimits_t, torque_limit_nm),
    F(upr_qlimits_t, theta_limit_rad),
    F(upr_qlimits_t, force_max_n),
    F(upr_qlimits_t, contact_min_n),
    F(upr_qlimits_t, max_age_ticks),
    S(upr_controller_q_t),
    F(upr_controller_q_t, fast),
    F(upr_controller_q_t, primed),
    F(upr_controller_q_t, rate_pre),
    F(upr_controller_q_t, ready),
    F(upr_controller_q_t, kp_g),
    F(upr_controller_q_t, kd_g),
    F(upr_controller_q_t, kf_dt),
    F(upr_controller_q_t, alpha_g),
    F(upr_controller_q_t, asym_g),
    F(upr_controller_q_t, theta_prev_rad),
    F(upr_controller_q_t, theta_dot_radps),
    F(upr_controller_q_t, tau_f_sum),
    F(upr_controller_q_t, latched),
    F(upr_controller_q_t, skipped_ticks),
    F(upr_controller_q_t, contact_low_ticks),
    F(upr_controller_q_t, rate_fast_max),
    F(upr_controller_q_t, e_bias_n),
    F(upr_controller_q_t, tau_f_max_sum),
    F(upr_controller_q_t, lim),
    F(upr_controller_q_t, rate_scale),
    F(upr_controller_q_t, def),
    F(upr_controller_q_t, rate_alpha_q30),
    F(upr_controller_q_t, asym_ratio_q30),
    F(upr_controller_q_t, weight_n),
    F(upr_controller_q_t, along_k_q16),
    F(upr_controller_q_t, foot_w_n),
    S(upr_robot_t),
    F(upr_robot_t, body_mass_kg),
    F(upr_robot_t, body_com_m),
    F(upr_robot_t, body_inertia_kgm2),
    F(upr_robot_t, toe_m),
    F(upr_robot_t, heel_m),
    F(upr_robot_t, gravity_mps2),
    S(upr_gain_margin_t),
    F(upr_gain_margin_t, m18),
    F(upr_gain_margin_t, m19_upper),
    F(upr_gain_margin_t, m19_lower),
    F(upr_gain_margin_t, m20),
    F(upr_gain_margin_t, hurwitz),
    F(upr_gain_margin_t, ok),
    S(upr_loop_t),
    F(upr_loop_t, kp),
    F(upr_loop_t, kd),
    F(upr_loop_t, kf),
    F(upr_loop_t, dt_s),
    F(upr_loop_t, rate_cutoff_hz),
    F(upr_loop_t, motor_lag_s),
    F(upr_loop_t, delay_ticks),
    S(upr_discrete_margin_t),
    F(upr_discrete_margin_t, radius),
    F(upr_discrete_margin_t, slow_mode_per_s),
    F(upr_discrete_margin_t, order),
    F(upr_discrete_margin_t, ok),
    S(upr_discrete_causes_t),
    F(upr_discrete_causes_t, full_per_s),
    F(upr_discrete_causes_t, no_delay_per_s),
    F(upr_discrete_causes_t, no_motor_per_s),
    F(upr_discrete_causes_t, no_filter_per_s),
    F(upr_discrete_causes_t, continuous_per_s),
};

size_t upr_abi_count(void);
size_t upr_abi_count(void)
{
    return sizeof FIELDS / sizeof FIELDS[0];
}

/* The i-th entry: its type and field names (field "" is the whole type), offset and size. */
int upr_abi_field(size_t i, const char **type, const char **field, size_t *offset, size_t *size);
int upr_abi_field(size_t i, const char **type, const char **field, size_t *offset, size_t *size)
{
    if (i >= upr_abi_count()) {
        return 0;
    }
    *type = FIELDS[i].type;
    *field = FIELDS[i].field;
    *offset = FIELDS[i].offset;
    *size = FIELDS[i].size;
    return 1;
}
