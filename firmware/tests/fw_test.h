/* Firmware tests: what the test units share (the node under test, frame
 * builders, the fake HAL's readers). Not a test itself. */
#ifndef FW_TEST_H
#define FW_TEST_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "fake_hal.h"
#include "upr_node.h"
#include "upr_can_meta.h"
#include "upright.h"
#include "upr_app_internal.h" /* upr_variant_theta_dot */

#define CPR  102400
#define PI_D 3.14159265358979323846
#define ZERO 32768
#define NPC  (20.0 / 32768.0)

extern upr_node_t node;
extern uint8_t cnt_a, cnt_b, cnt_c, cnt_d, cnt_t, mav_seq;
int32_t enc_of(double theta);
uint16_t lc_of(double f_n);
int16_t sum_raw(uint16_t c0, uint16_t c1);
void setup_app(int lockstep);
void sensor_frame(double theta, double ft, double fh, uint8_t f[8]);
void cells_frame(int pair, uint16_t c0, uint16_t c1, uint8_t f[8]);
void can_cells(int pair, uint16_t c0, uint16_t c1);
void can_sample(double theta, double ft, double fh);
void can_command(uint8_t cmd);
void setup_armed(void);
size_t count_id(uint16_t id);
const fake_frame_t *last_id(uint16_t id);
uint32_t total_rejects(void);
void mav_in(const mavlink_message_t *m);
void mav_sample_only(uint32_t idx, double theta, double ft, double fh);
void mav_sample(uint32_t idx, double theta, double ft, double fh);
void mav_param_set(const char *id, float v);
int mav_out(uint32_t msgid, mavlink_message_t *last);

/* the tests, by unit (test_fw_*.c), run in this order by test_fw.c */
/* codec */
void test_crc8_table_matches_the_polynomial(void **s);
void test_crc8_check_value(void **s);
void test_crc16_matches_mavgens(void **s);
void test_mav_scanner_matches_mavgens_parser(void **s);
void test_mav_tx_frame_matches_mavgens(void **s);
void test_can_codec_round_trip(void **s);
void test_param_defaults_equal_library_defaults(void **s);
void test_e2e_profile1_statuses_and_error_counter(void **s);
/* state */
void test_never_hearing_a_sample_stays_idle(void **s);
void test_lockstep_one_reply_per_sample(void **s);
void test_watchdog(void **s);
void test_rejected_frames_do_not_feed_the_watchdog(void **s);
void test_fault_latch_and_clearing_rule(void **s);
void test_free_running_sends_each_period(void **s);
void test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog(void **s);
void test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog(void **s);
void test_stuck_loadcell_is_stale_after_n(void **s);
void test_encoder_spike_costs_two_samples_and_no_fault(void **s);
void test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s);
void test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time(void **s);
void test_free_running_counts_overruns(void **s);
void test_lost_samples_are_a_gap_not_a_rate_kick(void **s);
void test_heartbeat_from_boot_on_every_link(void **s);
void test_bus_off_faults_and_never_resumes_on_its_own(void **s);
void test_port_fault_is_permanent(void **s);
/* can */
void test_reject_every_dlc_but_the_dbcs(void **s);
void test_reject_unknown_ids(void **s);
void test_every_single_bit_flip_is_rejected(void **s);
void test_repeated_and_skipped_counters(void **s);
void test_status_reports_rejects(void **s);
void test_can_param_set(void **s);
void test_can_frames_sent_pass_e2e_in_sequence(void **s);
void test_can_param_commit_answers_every_value(void **s);
void test_can_gap_across_the_counter_wrap(void **s);
/* params */
void test_mav_unsafe_gain_refused(void **s);
void test_negative_kf_runs_with_the_gain_check_off(void **s);
void test_discrete_check_refuses_what_the_loop_cannot_hold(void **s);
void test_param_set_refused_while_active(void **s);
void test_saturated_torque_never_exceeds_the_configured_limit(void **s);
void test_gain_check_can_be_turned_off_loudly(void **s);
void test_param_push_is_checked_whole(void **s);
/* num */
void test_f32_from_q_equals_the_float_conversion(void **s);
void test_round_scaled_is_the_exact_rounding(void **s);
void test_q_scaled_is_the_float_paths_rounding(void **s);
void test_f32_from_q_without_clz_is_the_same(void **s);
/* mav */
void test_mav_sample_gets_one_torque_reply(void **s);
void test_mav_rejects(void **s);
void test_mav_sequence_per_sender(void **s);
void test_ftp_requests_answered_at_once(void **s);
void test_signing_refuses_unsigned_changes(void **s);

#endif
