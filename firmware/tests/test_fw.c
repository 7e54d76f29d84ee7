/* Firmware tests (cmocka): codecs, E2E, the state machine, the watchdog,
 * the fault latch and its clearing rule, refusal of unsafe gains, and the
 * reject counters, one file a unit (test_fw_*.c, helpers in fw_test.c).
 * Built twice: fixed-point (default) and -DUPR_APP_F32. */
#include "fw_test.h"

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc8_check_value),
        cmocka_unit_test(test_crc8_table_matches_the_polynomial),
        cmocka_unit_test(test_crc16_matches_mavgens),
        cmocka_unit_test(test_mav_scanner_matches_mavgens_parser),
        cmocka_unit_test(test_mav_tx_frame_matches_mavgens),
        cmocka_unit_test(test_can_codec_round_trip),
        cmocka_unit_test(test_f32_from_q_equals_the_float_conversion),
        cmocka_unit_test(test_round_scaled_is_the_exact_rounding),
        cmocka_unit_test(test_q_scaled_is_the_float_paths_rounding),
        cmocka_unit_test(test_f32_from_q_without_clz_is_the_same),
        cmocka_unit_test(test_param_defaults_equal_library_defaults),
        cmocka_unit_test(test_never_hearing_a_sample_stays_idle),
        cmocka_unit_test(test_lockstep_one_reply_per_sample),
        cmocka_unit_test(test_watchdog),
        cmocka_unit_test(test_rejected_frames_do_not_feed_the_watchdog),
        cmocka_unit_test(test_fault_latch_and_clearing_rule),
        cmocka_unit_test(test_reject_every_dlc_but_the_dbcs),
        cmocka_unit_test(test_reject_unknown_ids),
        cmocka_unit_test(test_every_single_bit_flip_is_rejected),
        cmocka_unit_test(test_repeated_and_skipped_counters),
        cmocka_unit_test(test_status_reports_rejects),
        cmocka_unit_test(test_mav_sample_gets_one_torque_reply),
        cmocka_unit_test(test_mav_unsafe_gain_refused),
        cmocka_unit_test(test_negative_kf_runs_with_the_gain_check_off),
        cmocka_unit_test(test_discrete_check_refuses_what_the_loop_cannot_hold),
        cmocka_unit_test(test_param_set_refused_while_active),
        cmocka_unit_test(test_saturated_torque_never_exceeds_the_configured_limit),
        cmocka_unit_test(test_gain_check_can_be_turned_off_loudly),
        cmocka_unit_test(test_can_param_set),
        cmocka_unit_test(test_can_frames_sent_pass_e2e_in_sequence),
        cmocka_unit_test(test_mav_rejects),
        cmocka_unit_test(test_free_running_sends_each_period),
        cmocka_unit_test(test_e2e_profile1_statuses_and_error_counter),
        cmocka_unit_test(test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog),
        cmocka_unit_test(test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog),
        cmocka_unit_test(test_stuck_loadcell_is_stale_after_n),
        cmocka_unit_test(test_encoder_spike_costs_two_samples_and_no_fault),
        cmocka_unit_test(test_param_push_is_checked_whole),
        cmocka_unit_test(test_can_param_commit_answers_every_value),
        cmocka_unit_test(test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time),
        cmocka_unit_test(test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time),
        cmocka_unit_test(test_free_running_counts_overruns),
        cmocka_unit_test(test_mav_sequence_per_sender),
        cmocka_unit_test(test_lost_samples_are_a_gap_not_a_rate_kick),
        cmocka_unit_test(test_can_gap_across_the_counter_wrap),
        cmocka_unit_test(test_heartbeat_from_boot_on_every_link),
        cmocka_unit_test(test_ftp_requests_answered_at_once),
        cmocka_unit_test(test_signing_refuses_unsigned_changes),
        cmocka_unit_test(test_bus_off_faults_and_never_resumes_on_its_own),
        cmocka_unit_test(test_port_fault_is_permanent),
    };
#ifdef UPR_APP_F32
    return cmocka_run_group_tests_name("firmware (float variant)", tests, NULL, NULL);
#else
    return cmocka_run_group_tests_name("firmware (fixed variant)", tests, NULL, NULL);
#endif
}
