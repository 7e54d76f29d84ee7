/* Upright: PDF control, float variant. See upr_f32.h. */
#include "upright/upr_f32.h"

#define UPR_PI_F 3.14159265358979f

/* Finite test without math.h: NaN fails x == x, infinities fail the bound. */
static bool is_finite_f(float x)
{
    return (x == x) && (x <= 3.4028234e38f) && (x >= -3.4028234e38f);
}

static float abs_f(float x)
{
    return (x < 0.0f) ? -x : x;
}

static float clamp_f(float x, float lim)
{
    if (x > lim) {
        return lim;
    }
    if (x < -lim) {
        return -lim;
    }
    return x;
}

upr_controller_def_f32_t upr_default_controller_def_f32(void)
{
    upr_controller_def_f32_t d;
    d.kp = 2.5f;
    d.kd = 1.5f;
    d.kf = 0.01f;
    d.theta_d_rad = 0.0f;
    d.dt_s = 0.001f;
    d.rate_cutoff_hz = 30.0f;
    d.toe_m = 0.06f;
    d.heel_m = 0.06f;
    d.foot_com_m = 0.0f;
    d.foot_mass_kg = 0.49f;
    d.gravity_mps2 = 9.81f;
    d.compensate_asymmetry = true;
    d.torque_limit_nm = 3.0f;
    d.theta_limit_rad = 1.0f;
    d.force_max_n = 200.0f;
    d.contact_min_n = 0.2f;
    d.contact_loss_ticks = 50u;
    d.max_age_ticks = 5u;
    d.ankle_height_m = 0.0f;
    d.foot_com_height_m = 0.0f;
    d.compensate_slope = false;
    return d;
}

void upr_force_error_coeffs_f32(const upr_controller_def_f32_t *def, float *gain_heel, float *gain_toe, float *bias_n)
{
    float r = 0.0f;
    float bias = 0.0f;
    if (def->compensate_asymmetry) {
        const float span = def->toe_m + def->heel_m;
        r = (def->toe_m - def->heel_m) / span;
        /* e = F_H - F_T - (m_H - m_T) g - r (F_H + F_T - m g)       (30), (31)
         *   = (1 - r) F_H - (1 + r) F_T + 2 l_G m g / (l_T + l_H)  using (6) */
        bias = 2.0f * def->foot_com_m * def->foot_mass_kg * def->gravity_mps2 / span;
    }
    *gain_heel = 1.0f - r;
    *gain_toe = 1.0f + r;
    *bias_n = bias;
}

static upr_err_t validate(const upr_controller_def_f32_t *d)
{
    if (!is_finite_f(d->kp) || d->kp < 0.0f) {
        return UPR_ERR_KP;
    }
    if (!is_finite_f(d->kd) || d->kd < 0.0f) {
        return UPR_ERR_KD;
    }
    if (!is_finite_f(d->kf)) { /* either sign: (11) is K_f < 0; the gain check wants > 0 */
        return UPR_ERR_KF;
    }
    if (!is_finite_f(d->theta_d_rad)) {
        return UPR_ERR_THETA_D;
    }
    if (!is_finite_f(d->dt_s) || d->dt_s <= 0.0f || d->dt_s > 0.1f) {
        return UPR_ERR_DT;
    }
    if (!is_finite_f(d->rate_cutoff_hz) || d->rate_cutoff_hz <= 0.0f || d->rate_cutoff_hz * 2.0f * d->dt_s >= 1.0f) {
        return UPR_ERR_RATE_CUTOFF;
    }
    if (!is_finite_f(d->toe_m) || d->toe_m <= 0.0f) {
        return UPR_ERR_TOE;
    }
    if (!is_finite_f(d->heel_m) || d->heel_m <= 0.0f) {
        return UPR_ERR_HEEL;
    }
    if (!is_finite_f(d->foot_com_m) || d->foot_com_m <= -d->heel_m || d->foot_com_m >= d->toe_m) {
        return UPR_ERR_FOOT_COM;
    }
    if (!is_finite_f(d->foot_mass_kg) || d->foot_mass_kg < 0.0f) {
        return UPR_ERR_FOOT_MASS;
    }
    if (!is_finite_f(d->gravity_mps2) || d->gravity_mps2 <= 0.0f) {
        return UPR_ERR_GRAVITY;
    }
    if (!is_finite_f(d->torque_limit_nm) || d->torque_limit_nm <= 0.0f) {
        return UPR_ERR_TORQUE_LIMIT;
    }
    if (!is_finite_f(d->theta_limit_rad) || d->theta_limit_rad <= 0.0f || d->theta_limit_rad > 0.5f * UPR_PI_F) {
        return UPR_ERR_THETA_LIMIT;
    }
    if (abs_f(d->theta_d_rad) >= d->theta_limit_rad) {
        return UPR_ERR_THETA_D;
    }
    if (!is_finite_f(d->force_max_n) || d->force_max_n <= 0.0f) {
        return UPR_ERR_FORCE_MAX;
    }
    if (!is_finite_f(d->contact_min_n) || d->contact_min_n < 0.0f || d->contact_min_n >= d->force_max_n) {
        return UPR_ERR_CONTACT_MIN;
    }
    if (d->contact_loss_ticks == 0u) {
        return UPR_ERR_CONTACT_TICKS;
    }
    if (d->max_age_ticks == 0u) {
        return UPR_ERR_MAX_AGE;
    }
    if (!is_finite_f(d->ankle_height_m) || d->ankle_height_m < 0.0f || d->ankle_height_m > 1.0f) {
        return UPR_ERR_ANKLE_HEIGHT;
    }
    if (!is_finite_f(d->foot_com_height_m) || d->foot_com_height_m < 0.0f || d->foot_com_height_m > 1.0f) {
        return UPR_ERR_FOOT_COM_HEIGHT;
    }
    return UPR_OK;
}

upr_err_t upr_controller_init_f32(upr_controller_f32_t *ctl, const upr_controller_def_f32_t *def)
{
    upr_err_t err;
    if (ctl == NULL) {
        return UPR_ERR_NULL;
    }
    ctl->ready = false;
    if (def == NULL) {
        return UPR_ERR_NULL;
    }
    err = validate(def);
    if (err != UPR_OK) {
        return err;
    }
    ctl->def = *def;
    if (def->compensate_asymmetry) {
        const float span = def->toe_m + def->heel_m;
        const float m_toe = (def->heel_m + def->foot_com_m) / span * def->foot_mass_kg; /* (6) */
        const float m_heel = (def->toe_m - def->foot_com_m) / span * def->foot_mass_kg; /* (6) */
        ctl->asym_ratio = (def->toe_m - def->heel_m) / span;
        ctl->mass_diff_g_n = (m_heel - m_toe) * def->gravity_mps2;
        ctl->mass_sum_g_n = (m_toe + m_heel) * def->gravity_mps2;
    } else {
        ctl->asym_ratio = 0.0f;
        ctl->mass_diff_g_n = 0.0f;
        ctl->mass_sum_g_n = 0.0f;
    }
    {
        /* First-order low pass on the backward difference:
         * alpha = dt / (dt + 1/(2 pi fc)). */
        const float wc_dt = 2.0f * UPR_PI_F * def->rate_cutoff_hz * def->dt_s;
        ctl->rate_alpha = wc_dt / (1.0f + wc_dt);
    }
    ctl->tau_f_max_ns = (def->kf != 0.0f) ? def->torque_limit_nm / abs_f(def->kf) : 0.0f;
    ctl->ready = true;
    upr_controller_reset_f32(ctl);
    return UPR_OK;
}

void upr_controller_reset_f32(upr_controller_f32_t *ctl)
{
    if (ctl == NULL) {
        return;
    }
    ctl->tau_f_ns = 0.0f;
    ctl->theta_prev_rad = 0.0f;
    ctl->theta_dot_radps = 0.0f;
    ctl->contact_low_ticks = 0u;
    ctl->latched = 0u;
    ctl->skipped_ticks = 0u;
    ctl->primed = false;
}

void upr_controller_skip_f32(upr_controller_f32_t *ctl, uint32_t n)
{
    if (ctl == NULL) {
        return;
    }
    ctl->skipped_ticks = (n >= UPR_SKIP_MAX - ctl->skipped_ticks) ? UPR_SKIP_MAX : ctl->skipped_ticks + n;
}

/* sin and cos of |x| <= 1 rad by their Taylor series to x^7 and x^8 (errors
 * below 3e-6 and 3e-7): no libm in the library. */
static void sin_cos_f(float x, float *s, float *c)
{
    const float x2 = x * x;
    *s = x * (1.0f - x2 / 6.0f * (1.0f - x2 / 20.0f * (1.0f - x2 / 42.0f)));
    *c = 1.0f - x2 / 2.0f * (1.0f - x2 / 12.0f * (1.0f - x2 / 30.0f * (1.0f - x2 / 56.0f)));
}

/* The integrand of (16), or of (30) with (31) when compensating; with the
 * options, the foot's weight m g cos(theta) on a slope, and the moments about
 * the contact line of the forces along the sole at a raised ankle and foot
 * centre of mass (docs/theory.md). theta is the ankle angle as measured. */
static float force_error(const upr_controller_f32_t *ctl, float theta_rad, float f_toe_n, float f_heel_n)
{
    const upr_controller_def_f32_t *d = &ctl->def;
    const bool along = d->ankle_height_m > 0.0f || d->foot_com_height_m > 0.0f;
    float sn = 0.0f;
    float cs = 1.0f;
    float mass_diff = ctl->mass_diff_g_n;
    float mass_sum = ctl->mass_sum_g_n;
    float e;
    if (along || d->compensate_slope) {
        sin_cos_f(clamp_f(theta_rad, 1.0f), &sn, &cs);
    }
    if (d->compensate_slope) {
        mass_diff *= cs;
        mass_sum *= cs;
    }
    e = f_heel_n - f_toe_n - mass_diff; /* (30) */
    if (d->compensate_asymmetry) {
        e -= ctl->asym_ratio * (f_heel_n + f_toe_n - mass_sum); /* (31) */
    }
    if (along) {
        /* at rest the body pushes along its own axis: along the sole, -fbar_y tan(theta) */
        const float fbar_y = f_heel_n + f_toe_n - (d->compensate_slope ? cs : 1.0f) * d->foot_mass_kg * d->gravity_mps2;
        const float span = d->toe_m + d->heel_m;
        e += 2.0f / span *
             (-d->ankle_height_m * fbar_y * sn / cs - d->foot_com_height_m * d->foot_mass_kg * d->gravity_mps2 * sn);
    }
    return e;
}

float upr_controller_error_f32(const upr_controller_f32_t *ctl, float theta_rad, float f_toe_n, float f_heel_n)
{
    if (ctl == NULL || !ctl->ready) {
        return 0.0f;
    }
    return force_error(ctl, theta_rad, f_toe_n, f_heel_n);
}

upr_output_f32_t upr_controller_step_f32(upr_controller_f32_t *ctl, const upr_input_f32_t *in)
{
    upr_output_f32_t out = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0u };
    const upr_controller_def_f32_t *d;
    float e;
    float tau_f;
    float tau_force;
    float tau_unsat;

    if (ctl == NULL || in == NULL || !ctl->ready) {
        out.flags = UPR_FLAG_NOT_INIT;
        return out;
    }
    d = &ctl->def;
    out.tau_f_ns = ctl->tau_f_ns;
    out.theta_dot_radps = ctl->theta_dot_radps;

    /* 1. Input validation: a bad sample commands zero torque, touches no
     *    state but the rate filter's priming, and is reported. */
    if (!is_finite_f(in->theta_rad) || !is_finite_f(in->f_toe_n) || !is_finite_f(in->f_heel_n)) {
        out.flags |= UPR_FLAG_NONFINITE;
    } else if (abs_f(in->theta_rad) > 0.5f * UPR_PI_F || abs_f(in->f_toe_n) > d->force_max_n ||
               abs_f(in->f_heel_n) > d->force_max_n) {
        out.flags |= UPR_FLAG_RANGE;
    }
    if (in->age_ticks > d->max_age_ticks) {
        out.flags |= UPR_FLAG_STALE;
    }
    if (out.flags != 0u) {
        ctl->primed = false; /* do not differentiate across the gap */
        out.flags |= ctl->latched;
        return out;
    }

    /* 2. Fall and contact-loss detection, latched until reset. */
    if (ctl->latched == 0u) {
        if (abs_f(in->theta_rad) > d->theta_limit_rad) {
            ctl->latched = UPR_FLAG_FALL | UPR_FLAG_TILT;
        } else if (in->f_toe_n < d->contact_min_n || in->f_heel_n < d->contact_min_n) {
            ctl->contact_low_ticks++;
            if (ctl->contact_low_ticks >= d->contact_loss_ticks) {
                ctl->latched = UPR_FLAG_FALL | UPR_FLAG_CONTACT_LOSS;
            }
        } else {
            ctl->contact_low_ticks = 0u;
        }
    }

    /* 3. thetadot: low-pass filtered backward difference. */
    if (ctl->primed) {
        const float raw = (in->theta_rad - ctl->theta_prev_rad) / (d->dt_s * (float)(1u + ctl->skipped_ticks));
        ctl->theta_dot_radps += ctl->rate_alpha * (raw - ctl->theta_dot_radps);
    } else {
        ctl->theta_dot_radps = 0.0f;
        ctl->primed = true;
    }
    ctl->theta_prev_rad = in->theta_rad;
    ctl->skipped_ticks = 0u;
    out.theta_dot_radps = ctl->theta_dot_radps;

    /* 4. Force error, the integrand of (16) or (30). */
    e = force_error(ctl, in->theta_rad, in->f_toe_n, in->f_heel_n);
    out.error_n = e;

    if (ctl->latched != 0u) {
        out.flags |= ctl->latched;
        return out; /* zero torque, integrator held */
    }

    /* 5. PD (12), integrator with anti-windup, PDF (17). */
    out.tau_theta_nm = -d->kd * ctl->theta_dot_radps + d->kp * (d->theta_d_rad - in->theta_rad);
    tau_f = ctl->tau_f_ns + e * d->dt_s;
    tau_unsat = out.tau_theta_nm + d->kf * tau_f;
    if (abs_f(tau_unsat) > d->torque_limit_nm && (d->kf * e) * tau_unsat > 0.0f) {
        tau_f = ctl->tau_f_ns; /* conditional integration: hold while pushing into saturation */
        out.flags |= UPR_FLAG_INT_FROZEN;
    }
    if (d->kf == 0.0f) {
        tau_f = 0.0f; /* no force feedback: nothing to integrate for */
    } else if (abs_f(tau_f) >= ctl->tau_f_max_ns) {
        tau_f = clamp_f(tau_f, ctl->tau_f_max_ns);
        out.flags |= UPR_FLAG_INT_CLAMPED;
    }
    ctl->tau_f_ns = tau_f;
    tau_force = d->kf * tau_f;
    tau_unsat = out.tau_theta_nm + tau_force;
    out.tau_nm = clamp_f(tau_unsat, d->torque_limit_nm);
    if (out.tau_nm != tau_unsat) {
        out.flags |= UPR_FLAG_SATURATED;
    }
    out.tau_force_nm = tau_force;
    out.tau_f_ns = tau_f;
    return out;
}
