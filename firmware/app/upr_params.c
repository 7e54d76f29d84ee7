/* Upright firmware: the parameter table (firmware/app/upr_params.def), its
 * checks, and pushes checked whole; see upr_app.h. */
#include "upr_app_internal.h"

#include <string.h>

#define TWO_PI_D 6.283185307179586

typedef struct {
    const char *name;
    float def, min, max;
    bool integer;
} param_info_t;

/* The table itself: firmware/app/upr_params.def (defaults, ranges, kinds). */
#define UPR_KIND_REAL false
#define UPR_KIND_INT  true
static const param_info_t PARAMS[UPR_P_COUNT] = {
#define UPR_PARAM(name, def, min, max, kind, unit, theorem1, text) { #name, def, min, max, UPR_KIND_##kind },
#include "upr_params.def"
#undef UPR_PARAM
};

const char *upr_param_name(unsigned i)
{
    return i < (unsigned)UPR_P_COUNT ? PARAMS[i].name : "";
}

float upr_param_default(unsigned i)
{
    return i < (unsigned)UPR_P_COUNT ? PARAMS[i].def : 0.0f;
}

int upr_app_param_index(const char *name)
{
    int i;
    for (i = 0; i < (int)UPR_P_COUNT; i++) {
        if (strncmp(name, PARAMS[i].name, 16) == 0) {
            return i;
        }
    }
    return -1;
}

bool upr_app_param_get(const upr_app_t *app, unsigned index, const char **name, float *value)
{
    if (index >= (unsigned)UPR_P_COUNT) {
        return false;
    }
    *name = PARAMS[index].name;
    *value = app->param[index];
    return true;
}

static upr_controller_def_f32_t def_from(const float *p, uint32_t period_us)
{
    upr_controller_def_f32_t d = upr_default_controller_def_f32();
    d.kp = p[UPR_P_KP];
    d.kd = p[UPR_P_KD];
    d.kf = p[UPR_P_KF];
    d.theta_d_rad = p[UPR_P_THETA_D];
    d.dt_s = (float)period_us * 1e-6f;
    d.rate_cutoff_hz = p[UPR_P_RATE_FC];
    d.toe_m = p[UPR_P_TOE_M];
    d.heel_m = p[UPR_P_HEEL_M];
    d.foot_com_m = p[UPR_P_FOOT_COM_M];
    d.foot_mass_kg = p[UPR_P_FOOT_MASS];
    d.compensate_asymmetry = p[UPR_P_COMP_ASYM] > 0.5f;
    d.torque_limit_nm = p[UPR_P_TAU_LIMIT];
    d.theta_limit_rad = p[UPR_P_THETA_LIMIT];
    d.contact_min_n = p[UPR_P_CONTACT_MIN];
    d.contact_loss_ticks = (uint32_t)p[UPR_P_CONTACT_TICKS];
    d.max_age_ticks = (uint32_t)p[UPR_P_MAX_AGE];
    d.ankle_height_m = p[UPR_P_ANKLE_H];
    d.foot_com_height_m = p[UPR_P_FOOT_COM_H];
    d.compensate_slope = p[UPR_P_COMP_SLOPE] > 0.5f;
    return d;
}

/* The loop as this node runs it (its period, RATE_FC, the motor's lag, and
 * samples up to MAX_AGE ticks late) must hold: upr_discrete_check_delays. */
static bool discrete_check(const upr_robot_t *robot, const upr_controller_def_f32_t *d, const float *p,
                           char why[UPR_WHY_LEN])
{
    const upr_loop_t loop = upr_loop_from_def_f32(d, p[UPR_P_MOTOR_LAG], (uint32_t)p[UPR_P_MAX_AGE]);
    upr_discrete_margin_t m;
    uint32_t at = 0u;
    size_t n;
    const upr_err_t err = upr_discrete_check_delays(robot, &loop, p[UPR_P_ENV_MAX], &m, &at);
    if (err == UPR_OK && m.ok) {
        return true;
    }
    if (err == UPR_ERR_DELAY) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "discrete check takes MAX_AGE <= 16");
        return false;
    }
    if (err != UPR_OK) {
        n = upr_fmt_str(why, 0u, UPR_WHY_LEN, "discrete check refuses ");
        (void)upr_fmt_str(why, n, UPR_WHY_LEN, upr_err_field(err));
        return false;
    }
    /* "discrete: radius 1.0087 slow +8.6414/s delay 5" */
    n = upr_fmt_str(why, 0u, UPR_WHY_LEN, "discrete: radius ");
    n = upr_fmt_float(why, n, UPR_WHY_LEN, m.radius);
    n = upr_fmt_str(why, n, UPR_WHY_LEN, m.slow_mode_per_s >= 0.0f ? " slow +" : " slow ");
    n = upr_fmt_float(why, n, UPR_WHY_LEN, m.slow_mode_per_s);
    n = upr_fmt_str(why, n, UPR_WHY_LEN, "/s delay ");
    (void)upr_fmt_u32(why, n, UPR_WHY_LEN, at);
    return false;
}

/* why names the failing field or condition. */
bool upr_params_apply(upr_app_t *app, const float *p, char why[UPR_WHY_LEN])
{
    const upr_controller_def_f32_t d = def_from(p, app->cfg.period_us);
    upr_robot_t robot = upr_default_robot();
    upr_gain_margin_t m;
    upr_err_t err;
    robot.body_mass_kg = p[UPR_P_BODY_MASS];
    robot.body_com_m = p[UPR_P_BODY_COM];
    robot.body_inertia_kgm2 = p[UPR_P_BODY_INERTIA];
    robot.toe_m = p[UPR_P_TOE_M];
    robot.heel_m = p[UPR_P_HEEL_M];
    (void)upr_gain_check(&robot, d.kp, d.kd, d.kf, p[UPR_P_ENV_MAX], &m);
    if (!m.ok && p[UPR_P_GAIN_CHECK] > 0.5f) {
        size_t n = 0u;
        const char *cond = !(m.m18 > 0.0f)                               ? "(18) Kp>MLg"
                           : !(m.m19_upper > 0.0f && m.m19_lower > 0.0f) ? "(19) l/I Kd>Kf>0"
                           : !(m.m20 > 0.0f)                             ? "(20)"
                                                                         : "(29) Hurwitz";
        const float margin = !(m.m18 > 0.0f)         ? m.m18
                             : !(m.m19_upper > 0.0f) ? m.m19_upper
                             : !(m.m19_lower > 0.0f) ? m.m19_lower
                             : !(m.m20 > 0.0f)       ? m.m20
                                                     : m.hurwitz;
        n = upr_fmt_str(why, n, UPR_WHY_LEN, "unsafe gains: ");
        n = upr_fmt_str(why, n, UPR_WHY_LEN, cond);
        n = upr_fmt_str(why, n, UPR_WHY_LEN, " margin ");
        (void)upr_fmt_float(why, n, UPR_WHY_LEN, margin);
        return false;
    }
    if (p[UPR_P_GAIN_CHECK] > 0.5f && !discrete_check(&robot, &d, p, why)) {
        return false;
    }
    err = upr_variant_init(&app->var, &d, app->cfg.period_us, p[UPR_P_ENC_CPR], p[UPR_P_LC_NPC]);
    if (err != UPR_OK) {
        size_t n = upr_fmt_str(why, 0u, UPR_WHY_LEN, "refused by the library: ");
        (void)upr_fmt_str(why, n, UPR_WHY_LEN, upr_err_field(err));
        return false;
    }
    /* sensor scaling, once here rather than per sample (the double division
     * would be a soft-float call on an M4) */
    app->enc_cpr = (int32_t)p[UPR_P_ENC_CPR];
    app->lc_zero = (int32_t)p[UPR_P_LC_ZERO];
    app->rad_per_count = (float)(TWO_PI_D / (double)p[UPR_P_ENC_CPR]);
    {
        /* the encoder's largest step per period, and +-pi/2 as its range */
        const float step = p[UPR_P_ENC_RATE_MAX] * ((float)app->cfg.period_us * 1e-6f) / app->rad_per_count + 1.0f;
        uint8_t k;
        upr_guard_init(&app->guard, (uint32_t)p[UPR_P_STUCK_N], app->enc_cpr / 4,
                       step >= 2.0e9f ? INT32_MAX : (int32_t)step);
        upr_stuck_init(&app->cells, (uint32_t)p[UPR_P_STUCK_N]);
        app->e2e_max_delta = (uint8_t)p[UPR_P_MAX_DELTA_CTR];
        for (k = 0u; k < app->e2e_rx_count; k++) {
            app->e2e_rx[k].max_delta = app->e2e_max_delta;
        }
    }
    /* what the hot path reads, as integers: it converts no float parameter */
    app->wdg_us = (uint32_t)p[UPR_P_WDG_MS] * 1000u;
    app->age_limit_us = ((uint32_t)p[UPR_P_MAX_AGE] + 1u) * app->cfg.period_us;
    return true;
}

bool upr_app_param_set(upr_app_t *app, const char *name, float value, char why[UPR_WHY_LEN])
{
    float cand[UPR_P_COUNT];
    const int i = upr_app_param_index(name);
    why[0] = '\0';
    if (i < 0) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "unknown parameter");
        return false;
    }
    if (app->state == UPR_STATE_ACTIVE) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "disarm before changing parameters");
        return false;
    }
    if (!(value >= PARAMS[i].min && value <= PARAMS[i].max)) {
        size_t n = upr_fmt_str(why, 0u, UPR_WHY_LEN, "out of range [");
        n = upr_fmt_float(why, n, UPR_WHY_LEN, PARAMS[i].min);
        n = upr_fmt_str(why, n, UPR_WHY_LEN, ", ");
        n = upr_fmt_float(why, n, UPR_WHY_LEN, PARAMS[i].max);
        (void)upr_fmt_str(why, n, UPR_WHY_LEN, "]");
        return false;
    }
    if (PARAMS[i].integer) {
        value = (float)(int32_t)(value + 0.5f);
    }
    if (app->staging) {
        app->staged[i] = value; /* checked whole at the commit */
        return true;
    }
    memcpy(cand, app->param, sizeof cand);
    cand[i] = value;
    if (!upr_params_apply(app, cand, why)) {
        return false;
    }
    memcpy(app->param, cand, sizeof cand);
    if (cand[UPR_P_GAIN_CHECK] < 0.5f) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "GAIN_CHECK=0: gains not checked");
        upr_app_say(app, UPR_LEVEL_WARNING, why);
    }
    return true;
}

bool upr_app_params_begin(upr_app_t *app, char why[UPR_WHY_LEN])
{
    why[0] = '\0';
    if (app->state == UPR_STATE_ACTIVE) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "disarm before changing parameters");
        return false;
    }
    memcpy(app->staged, app->param, sizeof app->staged);
    app->staging = true;
    return true;
}

bool upr_app_params_commit(upr_app_t *app, char why[UPR_WHY_LEN])
{
    why[0] = '\0';
    if (!app->staging) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "no parameter push open");
        return false;
    }
    app->staging = false;
    if (!upr_params_apply(app, app->staged, why)) {
        return false; /* the old set stays in force */
    }
    memcpy(app->param, app->staged, sizeof app->param);
    if (app->param[UPR_P_GAIN_CHECK] < 0.5f) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "GAIN_CHECK=0: gains not checked");
        upr_app_say(app, UPR_LEVEL_WARNING, why);
    }
    return true;
}

void upr_app_params_abort(upr_app_t *app)
{
    app->staging = false;
}
