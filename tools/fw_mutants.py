#!/usr/bin/env python3
"""Negative controls for the firmware's safety checks: break one check at a
time in a copy of the sources, build the firmware tests against it, and
require that the test written for that check fails. A check whose mutant
survives is not tested, whatever the test's name says.

usage: tools/fw_mutants.py BUILD_GEN_DIR   (run by `make test-fw`)
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutants  # noqa: E402

ROOT = mutants.ROOT

# (file, text to replace, replacement, the test that must fail, what the mutant breaks)
MUTANTS = [
    (
        "firmware/app/upr_num.c",
        "    8u, 7u, 6u, 6u, 5u, 5u, 5u, 5u,",
        "    8u, 7u, 6u, 5u, 5u, 5u, 5u, 5u,",
        "test_f32_from_q_without_clz_is_the_same",
        "the Cortex-M0's leading-zero table with one wrong entry",
    ),
    (
        "firmware/app/upr_num.h",
        "    r = (prod >> frac) + ((prod >> (frac - 1u)) & 1u); /* the half counts away from zero */",
        "    r = (prod >> frac); /* the half counts away from zero */",
        "test_q_scaled_is_the_float_paths_rounding",
        "the CAN torque from Q truncated, not rounded",
    ),
    (
        "firmware/app/upr_link_can.c",
        "    can->tx_counter[tx] = (uint8_t)((can->tx_counter[tx] + 1u) % UPR_E2E_COUNTER_MOD);",
        "    can->tx_counter[tx] = (uint8_t)((can->tx_counter[tx] + 0u) % UPR_E2E_COUNTER_MOD);",
        "test_can_frames_sent_pass_e2e_in_sequence",
        "the node's E2E counters standing still",
    ),
    (
        "firmware/app/upr_guard.c",
        "mask = (stuck_n != 0u && same >= stuck_n) ? mask | (1u << i)",
        "mask = (0) ? mask | (1u << i)",
        "test_stuck_loadcell_is_stale_after_n",
        "no stuck-value detection",
    ),
    (
        "firmware/app/upr_guard.c",
        "if (ch[i] == UPR_LC_RAIL_LOW || ch[i] == UPR_LC_RAIL_HIGH)",
        "if (0)",
        "test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog",
        "no loadcell range check",
    ),
    (
        "firmware/app/upr_guard.c",
        "const bool glitch = g->have_last",
        "const bool glitch = 0 && g->have_last",
        "test_encoder_spike_costs_two_samples_and_no_fault",
        "no encoder glitch check",
    ),
    (
        "firmware/app/upr_e2e.c",
        "    0x00u, 0x1Du, 0x3Au,",
        "    0x00u, 0x1Cu, 0x3Au,",
        "test_crc8_table_matches_the_polynomial",
        "a CRC table with one wrong entry",
    ),
    (
        "firmware/app/upr_e2e.c",
        "        if (rx->errors > 0u) {",
        "        if (0) {",
        "test_e2e_profile1_statuses_and_error_counter",
        "an error counter that never leaks",
    ),
    (
        "firmware/app/upr_e2e.c",
        "return delta <= rx->max_delta ? UPR_E2E_OK_SOME_LOST : UPR_E2E_WRONG_SEQUENCE;",
        "return UPR_E2E_OK_SOME_LOST;",
        "test_repeated_and_skipped_counters",
        "no MaxDeltaCounter",
    ),
    (
        "firmware/app/upr_e2e.c",
        "            rx->invalid = true;",
        "            rx->invalid = false;",
        "test_rejected_frames_do_not_feed_the_watchdog",
        "a channel never made invalid",
    ),
    (
        "firmware/app/upr_params.c",
        "    if (app->staging) {\n        app->staged[i] = value;",
        "    if (0) {\n        app->staged[i] = value;",
        "test_param_push_is_checked_whole",
        "a push that is not staged",
    ),
    (
        "firmware/app/upr_params.c",
        "    if (p[UPR_P_GAIN_CHECK] > 0.5f && !discrete_check(&robot, &d, p, why)) {",
        "    if (0 && !discrete_check(&robot, &d, p, why)) {",
        "test_discrete_check_refuses_what_the_loop_cannot_hold",
        "gains the sampled loop cannot hold, accepted",
    ),
    (
        "firmware/app/upr_params.c",
        "upr_loop_from_def_f32(d, p[UPR_P_MOTOR_LAG], (uint32_t)p[UPR_P_MAX_AGE]);",
        "upr_loop_from_def_f32(d, p[UPR_P_MOTOR_LAG], 0u);",
        "test_discrete_check_refuses_what_the_loop_cannot_hold",
        "the discrete check blind to late samples",
    ),
    (
        "firmware/app/upr_state.c",
        "    app->samples_ok++;\n    app->last_sample_us = now;",
        "    app->samples_ok++;\n    app->last_sample_us = now + 100000u;",
        "test_watchdog",
        "a watchdog fed from the future",
    ),
    (
        "firmware/app/upr_state.c",
        "    app->sim_us = time_us;",
        "    app->sim_us = 0u;",
        "test_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time",
        "a sim clock that never advances",
    ),
    (
        "firmware/app/upr_state.c",
        "        if (gap > app->cfg.period_us + app->cfg.period_us / 2u) {",
        "        if (0) {",
        "test_free_running_counts_overruns",
        "no overrun counter",
    ),
    (
        "firmware/app/upr_link_mav.c",
        "mav->peer[i].used && mav->peer[i].sysid == sys && mav->peer[i].compid == comp",
        "mav->peer[i].used",
        "test_mav_sequence_per_sender",
        "one sequence shared by all senders",
    ),
    (
        "firmware/app/upr_state.c",
        "    if (gap == 0u || gap >= UPR_SKIP_MAX) {",
        "    if (1) {",
        "test_lost_samples_are_a_gap_not_a_rate_kick",
        "a gap differentiated as one period",
    ),
    (
        "firmware/app/upr_link_mav.c",
        "    const upr_app_t *app = mav->app;\n    const uint8_t st = app->state == UPR_STATE_ACTIVE",
        "    const upr_app_t *app = mav->app;\n    if (!app->heard[UPR_LINK_MAV]) {\n        return;\n    }\n    const uint8_t st = app->state == UPR_STATE_ACTIVE",
        "test_heartbeat_from_boot_on_every_link",
        "HEARTBEAT only once spoken to",
    ),
    (
        "firmware/app/upr_link_mav.c",
        "    (void)status;\n    return msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE",
        "    (void)status;\n    return 1 || msgid == MAVLINK_MSG_ID_UPR_SENSOR_SAMPLE",
        "test_signing_refuses_unsigned_changes",
        "signing that accepts anything unsigned",
    ),
    (
        "firmware/app/upr_command.c",
        '        } else if (app->can_bus == UPR_CAN_BUS_OFF) {\n            upr_app_say(app, UPR_LEVEL_WARNING, "CLEAR refused: CAN bus-off");',
        '        } else if (0) {\n            upr_app_say(app, UPR_LEVEL_WARNING, "CLEAR refused: CAN bus-off");',
        "test_bus_off_faults_and_never_resumes_on_its_own",
        "a clear accepted on a bus-off bus",
    ),
    (
        "firmware/app/upr_command.c",
        "        if (app->port_fault != NULL) {",
        "        if (0) {",
        "test_port_fault_is_permanent",
        "a port fault that a clear lifts",
    ),
    (
        "lib/src/upr_convert.c",
        "    if (!q_of(def->torque_limit_nm, UPR_QTORQUE_FRAC, false, &q.torque_limit_nm)) {",
        "    if (!q_of(def->torque_limit_nm, UPR_QTORQUE_FRAC, true, &q.torque_limit_nm)) {",
        "test_saturated_torque_never_exceeds_the_configured_limit",
        "the torque limit rounded to nearest",
    ),
    (
        "firmware/app/upr_link_mav.c",
        "MAV_TYPE_GENERIC, MAV_AUTOPILOT_GENERIC,",
        "MAV_TYPE_GENERIC, MAV_AUTOPILOT_INVALID,",
        "test_heartbeat_from_boot_on_every_link",
        "a heartbeat no ground station targets",
    ),
    (
        "firmware/app/upr_state.c",
        "    if (s != UPR_STATE_ACTIVE) {\n        /* the reported command",
        "    if (0) {\n        /* the reported command",
        "test_saturated_torque_never_exceeds_the_configured_limit",
        "a stale torque reported after DISARM",
    ),
    (
        "firmware/app/upr_state.c",
        "    if (s->age_us >= app->age_limit_us) {",
        "    if (0) {",
        "test_samples_stale_by_age_are_rejected_and_do_not_feed_the_watchdog",
        "samples stale by age feed the watchdog",
    ),
    (
        "firmware/app/upr_num.c",
        "    if (low > 0x80u || (low == 0x80u && (m & 1u) != 0u)) {",
        "    if (low >= 0x80u) {",
        "test_f32_from_q_equals_the_float_conversion",
        "torques to float32 with ties away from even, not to even as the conversion",
    ),
    (
        "firmware/app/upr_num.c",
        "        prod = (prod + ((uint64_t)1 << (sh - 1u))) >> sh; /* half away from zero; sh in 1..54 */",
        "        prod = prod >> sh; /* half away from zero; sh in 1..54 */",
        "test_round_scaled_is_the_exact_rounding",
        "CAN torques truncated, not rounded",
    ),
    (
        "firmware/app/upr_params.c",
        "    app->wdg_us = (uint32_t)p[UPR_P_WDG_MS] * 1000u;",
        "    app->wdg_us = (uint32_t)p[UPR_P_WDG_MS] * 10000u;",
        "test_watchdog",
        "the watchdog's integer copy ten times WDG_MS",
    ),
    (
        "firmware/app/upr_link_can.c",
        "    if (upr_stuck_update(&app->cells, first, v, 2u) != 0u) {",
        "    if (0) {",
        "test_stuck_loadcell_is_stale_after_n",
        "CAN's per-cell frames unchecked for a stuck cell",
    ),
    (
        "firmware/app/upr_state.c",
        "        if (s->link == UPR_LINK_CAN && app->cells.mask != 0u) {",
        "        if (0) {",
        "test_stuck_loadcell_is_stale_after_n",
        "CAN samples fed while a cell is known stuck",
    ),
    (
        "firmware/app/upr_command.c",
        '    if ((app->guard.stuck.mask | app->cells.mask) != 0u) {\n        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "a loadcell stuck");',
        '    if (0) {\n        (void)upr_fmt_str(why, 0u, UPR_WHY_LEN, "a loadcell stuck");',
        "test_stuck_loadcell_is_stale_after_n",
        "a fault cleared while a loadcell is stuck",
    ),
    (
        "firmware/app/upr_e2e.c",
        "    switch (n) {",
        "    switch (8u) {",
        "test_can_codec_round_trip",
        "the E2E CRC blind to the frame's length",
    ),
    (
        "firmware/app/upr_link_can.c",
        "        if (app->cfg.lockstep && !app->cfg.sim_clock && app->replies == replies) {",
        "        if (0) {",
        "test_out_of_range_samples_rejected_and_do_not_feed_the_watchdog",
        "a rejected CAN sample unanswered in lockstep (the loop waits for ever)",
    ),
    (
        "firmware/app/upr_link_can.c",
        "    if (can->app->replies % PARTS_EVERY == 0u) {",
        "    if (1) {",
        "test_lockstep_one_reply_per_sample",
        "TORQUE_PARTS every tick (the bus load the frame set exists to save)",
    ),
    (
        "firmware/app/upr_link_mav.c",
        "        return; /* another system's, or an answer */",
        "        return; /* another system's, or an answer */\n    }\n    if (1) {\n        return;",
        "test_ftp_requests_answered_at_once",
        "FTP requests left unanswered",
    ),
    (
        "firmware/app/upr_link_can.c",
        "    if (!app->cfg.sim_clock) {\n        app->health.unhandled++; /* a robot's clock is its own */",
        "    if (0) {\n        app->health.unhandled++; /* a robot's clock is its own */",
        "test_can_sim_clock_one_reply_per_tick_and_watchdog_on_sim_time",
        "a CAN SIM_TICK obeyed by a node not in sim-clock mode (any sender sets a robot's clock)",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "        r = (ck[0] == (uint8_t)(crc & 0xFFu) && ck[1] == (uint8_t)(crc >> 8)) ? MAVLINK_FRAMING_OK",
        "        r = (1) ? MAVLINK_FRAMING_OK",
        "test_mav_scanner_matches_mavgens_parser",
        "MAVLink frames taken without their CRC checked",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "        *bad = true;\n        return 3u;",
        "        *bad = true;\n        return 1u;",
        "test_mav_scanner_matches_mavgens_parser",
        "a frame of unknown incompatibility flags resynchronised at its second byte (not mavgen's fourth)",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "        if (len < fill) {",
        "        if (0) {",
        "test_mav_scanner_matches_mavgens_parser",
        "a trimmed MAVLink frame read with the last frame's bytes where its zeros were",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "    } else if (status->signing != NULL && r != MAVLINK_FRAMING_BAD_CRC &&",
        "    } else if (0 && status->signing != NULL && r != MAVLINK_FRAMING_BAD_CRC &&",
        "test_signing_refuses_unsigned_changes",
        "unsigned MAVLink frames taken on a link that signs",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "    while (n > 1u && out[V2_HEADER + n - 1u] == 0u) {",
        "    while (0) {",
        "test_mav_tx_frame_matches_mavgens",
        "UPR_TORQUE sent untrimmed (not the bytes mavgen sends)",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "    if ((len & 1u) != 0u) {\n        c = (c >> 8)",
        "    if (0) {\n        c = (c >> 8)",
        "test_crc16_matches_mavgens",
        "the CRC blind to an odd length's last byte",
    ),
    (
        "firmware/app/upr_mav_frame.c",
        "        ok = mavlink_signature_check(status->signing, status->signing_streams, msg);\n        if (r == MAVLINK_FRAMING_OK) {\n",
        "        ok = true;\n        if (r == MAVLINK_FRAMING_OK) {\n            ok = mavlink_signature_check(status->signing, status->signing_streams, msg);\n",
        "test_mav_scanner_matches_mavgens_parser",
        "a signed frame with a bad CRC not signature-checked (mavgen's replay timestamps move on it)",
    ),
]


def main() -> int:
    gen = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else ROOT / "build" / "gen"

    def build(work: Path, exe: Path) -> list[str]:
        return [
            "cc",
            "-std=c99",
            "-O1",
            "-w",
            f"-I{work}/lib/include",
            f"-I{work}/firmware/app",
            f"-I{work}/firmware/hal",
            "-isystem",
            f"{gen}/can",
            "-isystem",
            f"{gen}/proto",
            "-isystem",
            f"{gen}/mavlink",
            f"-I{work}/firmware/tests",
            "-o",
            str(exe),
            *sorted(str(p) for p in (work / "firmware/tests").glob("test_fw*.c")),
            str(work / "firmware/tests/fw_test.c"),
            str(work / "firmware/tests/test_support_fake_hal.c"),
            *sorted(str(p) for p in (work / "firmware/app").glob("*.c")),
            *sorted(str(p) for p in (work / "lib/src").glob("*.c")),
            f"{gen}/can/upright.c",
            "-lcmocka",
            "-lm",
        ]

    return mutants.run("fw-mutants", MUTANTS, ("firmware", "lib", "tests/support"), build)


if __name__ == "__main__":
    sys.exit(main())
