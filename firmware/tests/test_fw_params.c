/* Firmware tests (cmocka): parameters: refusal of unsafe gains (Theorem 1, the discrete check), pushes checked whole, the torque limit. */
#include "fw_test.h"

void test_mav_unsafe_gain_refused(void **s)
{
    mavlink_message_t m;
    mavlink_param_value_t pv;
    mavlink_statustext_t txt;
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4); /* the node has heard the link */
    mav_param_set("KP", 1.0f);    /* violates (18): K_p < M L g = 1.67 */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 1);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "KP refused"));
    assert_non_null(strstr(txt.text, "(18)"));
    assert_int_equal(mav_out(MAVLINK_MSG_ID_PARAM_VALUE, &m), 1);
    mavlink_msg_param_value_decode(&m, &pv);
    assert_true(pv.param_value == 2.5f); /* the old value is kept and reported */
    mav_param_set("KF", 5.0f);           /* violates (19): K_f > (l/I) K_d = 1.73 */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 2);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "(19)"));
    mav_param_set("KF", -0.3f); /* eq. (11): K_f < 0 violates (19) */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 3);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "(19)"));
    mav_param_set("KP", 3.0f); /* safe: accepted */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 3);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_PARAM_VALUE, &m), 4);
    mavlink_msg_param_value_decode(&m, &pv);
    assert_true(pv.param_value == 3.0f);
    mav_param_set("NOPE", 1.0f);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 4);
}

void test_negative_kf_runs_with_the_gain_check_off(void **s)
{
    /* The force-only law (11) is K_f = -l K_I: within the parameter's range,
     * refused by Theorem 1 while the gain check is on, run when it is off. */
    char why[51];
    (void)s;
    setup_app(1);
    assert_false(upr_app_param_set(&node.app, "KF", -0.3f, why));
    assert_non_null(strstr(why, "(19)"));
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "KF", -0.3f, why));
    assert_false(upr_app_param_set(&node.app, "KF", -101.0f, why));
    assert_non_null(strstr(why, "range"));
}

void test_discrete_check_refuses_what_the_loop_cannot_hold(void **s)
{
    /* K_p 8, K_d 10, K_f 0.01 pass (18)-(20) with margin; behind the 30 Hz
     * filter and the 2 ms motor the sampled loop holds with samples up to 2
     * ticks late, and not 5 (MAX_AGE's default; tests/lib/test_discrete.c):
     * the check names the first delay that fails, 4 ticks. */
    char why[51];
    (void)s;
    setup_app(1);
    assert_true(upr_app_param_set(&node.app, "KP", 8.0f, why));
    assert_false(upr_app_param_set(&node.app, "KD", 10.0f, why));
    assert_string_equal(why, "discrete: radius 1.0025 slow +2.4698/s delay 4");
    assert_true(upr_app_param_set(&node.app, "MAX_AGE", 2.0f, why));
    assert_true(upr_app_param_set(&node.app, "KD", 10.0f, why));
    assert_false(upr_app_param_set(&node.app, "MAX_AGE", 5.0f, why)); /* the whole set is checked again */
    assert_non_null(strstr(why, "discrete: radius 1.0025"));
    assert_false(upr_app_param_set(&node.app, "MAX_AGE", 17.0f, why));
    assert_string_equal(why, "discrete check takes MAX_AGE <= 16");
    assert_true(upr_app_param_set(&node.app, "MOTOR_LAG", 0.0f, why)); /* an ideal motor holds 2 ticks too */
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "MAX_AGE", 5.0f, why)); /* unchecked, with a warning */
    assert_non_null(strstr(why, "GAIN_CHECK=0"));
}

void test_param_set_refused_while_active(void **s)
{
    char why[51];
    (void)s;
    setup_app(1);
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_false(upr_app_param_set(&node.app, "KP", 3.0f, why));
    assert_non_null(strstr(why, "disarm"));
    can_command(UPR_CMD_DISARM);
    assert_true(upr_app_param_set(&node.app, "KP", 3.0f, why));
    assert_false(upr_app_param_set(&node.app, "TAU_LIMIT", -1.0f, why));
    assert_non_null(strstr(why, "range"));
}

/* Saturated, the command is the limit as configured, never above it: the
 * fixed-point limit is rounded toward zero (0.50001 N m is 32768.66 in
 * Q15.16; rounded to nearest it became 32769, 0.5000153 N m). The CAN fuzz
 * target found that. */
void test_saturated_torque_never_exceeds_the_configured_limit(void **s)
{
    const float lim = 0.50001f;
    char why[51];
    int k;
    (void)s;
    setup_app(1);
    assert_true(upr_app_param_set(&node.app, "TAU_LIMIT", lim, why));
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM);
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    g_hal.motor_max_abs = 0.0f;
    for (k = 1; k < 30; k++) {
        can_sample(0.25, 5.4, 5.4); /* tau_theta = -0.625 N m: saturated */
        assert_true(node.app.out.tau_nm >= -lim && node.app.out.tau_nm <= lim);
    }
    assert_int_equal(node.app.state, UPR_STATE_ACTIVE);
    assert_true(g_hal.motor_max_abs > 0.49f); /* it did saturate */
    assert_true(g_hal.motor_max_abs <= lim);  /* and no further */
    /* disarmed, the reported command is the motor's zero, not the last step's */
    can_command(UPR_CMD_DISARM);
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_true(node.app.out.tau_nm == 0.0f);
}

void test_gain_check_can_be_turned_off_loudly(void **s)
{
    mavlink_message_t m;
    mavlink_statustext_t txt;
    char why[51];
    (void)s;
    setup_app(1);
    mav_sample(0, 0.0, 5.4, 5.4);
    assert_false(upr_app_param_set(&node.app, "KP", 1.0f, why));
    mav_param_set("GAIN_CHECK", 0.0f);
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, &m), 1);
    mavlink_msg_statustext_decode(&m, &txt);
    assert_non_null(strstr(txt.text, "GAIN_CHECK=0"));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why)); /* now accepted, with a warning */
    assert_int_equal(mav_out(MAVLINK_MSG_ID_STATUSTEXT, NULL), 2);
    /* turning it back on re-checks the gains in force: KP 1.0 fails (18) */
    assert_false(upr_app_param_set(&node.app, "GAIN_CHECK", 1.0f, why));
    assert_non_null(strstr(why, "(18)"));
}

void test_param_push_is_checked_whole(void **s)
{
    char why[51];
    float kp0;
    (void)s;
    setup_app(1);
    kp0 = node.app.param[UPR_P_KP];
    /* a set whose intermediate steps fail Theorem 1 but whose whole passes:
     * a heavier body needs a larger K_p (18) */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "BODY_MASS", 1.2f, why));
    assert_true(upr_app_param_set(&node.app, "KP", 5.0f, why));
    assert_true(node.app.param[UPR_P_KP] == kp0);                 /* staged, not in force */
    assert_false(upr_app_param_set(&node.app, "KP", -1.0f, why)); /* the range is still checked */
    can_sample(0.0, 5.4, 5.4);
    can_command(UPR_CMD_ARM); /* refused while the push is open */
    assert_int_equal(node.app.state, UPR_STATE_IDLE);
    assert_true(upr_app_params_commit(&node.app, why));
    assert_true(node.app.param[UPR_P_KP] == 5.0f && node.app.param[UPR_P_BODY_MASS] == 1.2f);
    /* a push whose whole fails: the old set stays, the gain check stays on */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why));
    assert_false(upr_app_params_commit(&node.app, why));
    assert_non_null(strstr(why, "(18)"));
    assert_true(node.app.param[UPR_P_KP] == 5.0f);
    assert_true(node.app.param[UPR_P_GAIN_CHECK] == 1.0f);
    /* a push that dies half way (GAIN_CHECK=0 staged, never committed) changes nothing */
    assert_true(upr_app_params_begin(&node.app, why));
    assert_true(upr_app_param_set(&node.app, "GAIN_CHECK", 0.0f, why));
    assert_true(upr_app_param_set(&node.app, "KP", 1.0f, why));
    upr_app_params_abort(&node.app);
    assert_true(node.app.param[UPR_P_GAIN_CHECK] == 1.0f && node.app.param[UPR_P_KP] == 5.0f);
    assert_false(upr_app_params_commit(&node.app, why)); /* nothing open */
}
