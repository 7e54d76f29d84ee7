/* Upright firmware: the commands from either link (ARM, DISARM, CLEAR_FAULT,
 * the parameter push), each with its refusal rules; see upr_app.h. */
#include "upr_app_internal.h"

static float absf(float x)
{
    return x < 0.0f ? -x : x;
}

static bool posture_ok(const upr_app_t *app, uint32_t now, char why[UPR_WHY_LEN])
{
    const upr_sample_t *r = &app->sample;
    const upr_variant_scale_t sc = upr_app_scale(app);
    const upr_sample_si_t si = upr_sample_decode(r, &sc); /* in SI units here, not on every tick */
    const upr_sample_si_t *s = &si;
    if (!r->valid || upr_elapsed(now, app->last_sample_us) > app->wdg_us) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "no fresh sensor sample");
        return false;
    }
    if ((app->guard.stuck.mask | app->cells.mask) != 0u) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "a loadcell stuck");
        return false;
    }
    if (absf(s->theta_rad) > app->param[UPR_P_CLR_THETA]) {
        size_t n = upr_fmt_str(why, 0u, UPR_WHY_LEN, "|theta| ");
        n = upr_fmt_float(why, n, UPR_WHY_LEN, absf(s->theta_rad));
        n = upr_fmt_str(why, n, UPR_WHY_LEN, " > CLR_THETA ");
        (void)upr_fmt_float(why, n, UPR_WHY_LEN, app->param[UPR_P_CLR_THETA]);
        return false;
    }
    if (s->f_toe_n < app->param[UPR_P_CONTACT_MIN] || s->f_heel_n < app->param[UPR_P_CONTACT_MIN]) {
        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "foot contact: F_T or F_H below CONTACT_MIN");
        return false;
    }
    return true;
}

/* One case per command, each with its refusal rules in place: long
 * because the rules read together. */
void upr_app_command(upr_app_t *app, upr_cmd_t cmd, upr_link_t link)
{
    const uint32_t now = upr_app_now_us(app);
    char why[UPR_WHY_LEN];
    char msg[51];
    switch (cmd) {
    case UPR_CMD_ARM:
        if (app->state != UPR_STATE_IDLE) {
            upr_app_say(app, UPR_LEVEL_WARNING, "ARM refused: not IDLE");
        } else if (app->staging) {
            upr_app_say(app, UPR_LEVEL_WARNING, "ARM refused: a parameter push is open");
        } else if (!posture_ok(app, now, why)) {
            const size_t n = upr_fmt_str(msg, 0u, sizeof msg, "ARM refused: ");
            (void)upr_fmt_str(msg, n, sizeof msg, why);
            upr_app_say(app, UPR_LEVEL_WARNING, msg);
        } else {
            upr_variant_reset(&app->var);
            upr_app_set_state(app, UPR_STATE_ACTIVE, UPR_FAULT_NONE);
            upr_app_say(app, UPR_LEVEL_INFO, "ACTIVE");
        }
        break;
    case UPR_CMD_DISARM:
        if (app->state == UPR_STATE_ACTIVE) {
            upr_app_set_state(app, UPR_STATE_IDLE, UPR_FAULT_NONE);
        }
        break;
    case UPR_CMD_CLEAR_FAULT:
        if (app->state != UPR_STATE_FAULT) {
            break;
        }
        if (app->port_fault != NULL) {
            const size_t n = upr_fmt_str(msg, 0u, sizeof msg, "CLEAR refused: ");
            (void)upr_fmt_str(msg, n, sizeof msg, app->port_fault);
            upr_app_say(app, UPR_LEVEL_WARNING, msg);
        } else if (app->can_bus == UPR_CAN_BUS_OFF) {
            upr_app_say(app, UPR_LEVEL_WARNING, "CLEAR refused: CAN bus-off");
        } else if (!posture_ok(app, now, why)) {
            const size_t n = upr_fmt_str(msg, 0u, sizeof msg, "CLEAR refused: ");
            (void)upr_fmt_str(msg, n, sizeof msg, why);
            upr_app_say(app, UPR_LEVEL_WARNING, msg);
        } else {
            upr_variant_reset(&app->var);
            upr_app_set_state(app, UPR_STATE_IDLE, UPR_FAULT_NONE);
        }
        break;
    case UPR_CMD_PARAM_BEGIN:
        if (!upr_app_params_begin(app, why)) {
            const size_t n = upr_fmt_str(msg, 0u, sizeof msg, "PARAM_BEGIN refused: ");
            (void)upr_fmt_str(msg, n, sizeof msg, why);
            upr_app_say(app, UPR_LEVEL_WARNING, msg);
        }
        break;
    case UPR_CMD_PARAM_COMMIT: {
        const bool ok = upr_app_params_commit(app, why);
        if (!ok) {
            const size_t n = upr_fmt_str(msg, 0u, sizeof msg, "params refused: ");
            (void)upr_fmt_str(msg, n, sizeof msg, why);
            upr_app_say(app, UPR_LEVEL_ERROR, msg);
        } else {
            upr_app_say(app, UPR_LEVEL_INFO, "params committed");
        }
        upr_app_send_all_params(app, link, ok); /* the values in force, whichever set that is */
        break;
    }
    case UPR_CMD_PARAM_ABORT: upr_app_params_abort(app); break;
    default:
        if (app->cfg.on_unknown_command != NULL) {
            app->cfg.on_unknown_command((uint8_t)cmd); /* a test build's hook, say, to hang the loop */
        }
        break;
    }
}

void upr_app_send_all_params(upr_app_t *app, upr_link_t link, bool accepted)
{
    const upr_link_ops_t *ops = app->link[link].ops;
    unsigned i;
    if (ops == NULL || ops->param_value == NULL) {
        return;
    }
    for (i = 0u; i < (unsigned)UPR_P_COUNT; i++) {
        ops->param_value(app->link[link].self, i, app->param[i], accepted);
    }
}
