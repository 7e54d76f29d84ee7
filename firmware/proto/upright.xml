<?xml version="1.0"?>
<!-- Upright MAVLink 2 dialect: the serial link between the rig (or a host)
     and the controller node. HEARTBEAT comes from minimal.xml; STATUSTEXT and
     the PARAM_* messages are copied unchanged from common.xml (same ids,
     fields and so the same CRC_EXTRA: tests/py/test_proto.py checks it), so
     that any MAVLink tool reads them, without pulling in all of common.xml.
     Custom messages use ids 52500-52505. SI units, + toward the toe. -->
<mavlink>
  <include>minimal.xml</include>
  <version>3</version>
  <dialect>0</dialect>
  <enums>
    <enum name="MAV_SEVERITY">
      <entry value="0" name="MAV_SEVERITY_EMERGENCY"/>
      <entry value="1" name="MAV_SEVERITY_ALERT"/>
      <entry value="2" name="MAV_SEVERITY_CRITICAL"/>
      <entry value="3" name="MAV_SEVERITY_ERROR"/>
      <entry value="4" name="MAV_SEVERITY_WARNING"/>
      <entry value="5" name="MAV_SEVERITY_NOTICE"/>
      <entry value="6" name="MAV_SEVERITY_INFO"/>
      <entry value="7" name="MAV_SEVERITY_DEBUG"/>
    </enum>
    <enum name="MAV_PARAM_TYPE">
      <entry value="1" name="MAV_PARAM_TYPE_UINT8"/>
      <entry value="2" name="MAV_PARAM_TYPE_INT8"/>
      <entry value="3" name="MAV_PARAM_TYPE_UINT16"/>
      <entry value="4" name="MAV_PARAM_TYPE_INT16"/>
      <entry value="5" name="MAV_PARAM_TYPE_UINT32"/>
      <entry value="6" name="MAV_PARAM_TYPE_INT32"/>
      <entry value="7" name="MAV_PARAM_TYPE_UINT64"/>
      <entry value="8" name="MAV_PARAM_TYPE_INT64"/>
      <entry value="9" name="MAV_PARAM_TYPE_REAL32"/>
      <entry value="10" name="MAV_PARAM_TYPE_REAL64"/>
    </enum>
    <enum name="UPR_STATE">
      <entry value="0" name="UPR_STATE_BOOT"/>
      <entry value="1" name="UPR_STATE_IDLE"><description>Zero torque; waits for ARM.</description></entry>
      <entry value="2" name="UPR_STATE_ACTIVE"><description>PDF control.</description></entry>
      <entry value="3" name="UPR_STATE_FAULT"><description>Latched, zero torque, until CLEAR_FAULT with acceptable posture and contact.</description></entry>
    </enum>
    <enum name="UPR_APP_FLAG" bitmask="true">
      <description>The firmware's flags beside the library's UPR_FLAG_* (bits 0..9), in UPR_TORQUE and UPR_TELEMETRY flags.</description>
      <entry value="2048" name="UPR_APP_FLAG_CAN_PASSIVE"><description>The CAN controller is error-passive (or bus-off): the bus is failing.</description></entry>
      <entry value="4096" name="UPR_APP_FLAG_WATCHDOG"><description>The watchdog tripped: no valid sample in time (a FAULT cause).</description></entry>
      <entry value="8192" name="UPR_APP_FLAG_REJECTS"><description>Frames were rejected since the last status.</description></entry>
      <entry value="16384" name="UPR_APP_FLAG_STALE"><description>A loadcell channel repeated a bit-identical value STUCK_N times (a FAULT cause).</description></entry>
      <entry value="32768" name="UPR_APP_FLAG_F32"><description>The float variant runs.</description></entry>
    </enum>
    <enum name="UPR_CMD">
      <entry value="0" name="UPR_CMD_NOP"><description>No operation (a CAN sender's first frame, to synchronise E2E counters).</description></entry>
      <entry value="1" name="UPR_CMD_ARM"/>
      <entry value="2" name="UPR_CMD_DISARM"/>
      <entry value="3" name="UPR_CMD_CLEAR_FAULT"/>
      <entry value="4" name="UPR_CMD_PARAM_BEGIN"><description>Open a parameter push: later PARAM_SETs are staged (range-checked only) and answered with the staged value; ARM is refused until the push ends.</description></entry>
      <entry value="5" name="UPR_CMD_PARAM_COMMIT"><description>Check the staged set as a whole (Theorem 1 when its GAIN_CHECK is 1) and put it in force, or keep the old set; either way every parameter's value in force is sent back.</description></entry>
      <entry value="6" name="UPR_CMD_PARAM_ABORT"><description>Drop the staged set.</description></entry>
    </enum>
    <enum name="UPR_FAULT">
      <description>Why the node is in FAULT (UPR_TELEMETRY, UPR_HEALTH and the CAN HEARTBEAT's FAULT_CAUSE).</description>
      <entry value="0" name="UPR_FAULT_NONE"/>
      <entry value="1" name="UPR_FAULT_WATCHDOG"><description>No valid, in-range sample for WDG_MS.</description></entry>
      <entry value="2" name="UPR_FAULT_TILT"><description>The library's fall latch: |theta| beyond THETA_LIMIT.</description></entry>
      <entry value="3" name="UPR_FAULT_CONTACT"><description>The library's fall latch: foot contact lost for CONTACT_TICKS.</description></entry>
      <entry value="4" name="UPR_FAULT_STALE"><description>A loadcell channel stuck: STUCK_N bit-identical values in a row.</description></entry>
      <entry value="5" name="UPR_FAULT_E2E"><description>A sample channel's E2E error counter reached its limit.</description></entry>
      <entry value="6" name="UPR_FAULT_LOOP"><description>The control loop overran: a gap between control steps beyond WDG_MS.</description></entry>
      <entry value="8" name="UPR_FAULT_PORT"><description>The board's own check failed (a clock that never came up, a peripheral that never answered): permanent, CLEAR_FAULT is refused.</description></entry>
      <entry value="7" name="UPR_FAULT_BUS_OFF"><description>The CAN controller went bus-off (no automatic resume: CLEAR_FAULT once the bus is error-active again).</description></entry>
    </enum>
  </enums>
  <messages>
    <message id="20" name="PARAM_REQUEST_READ">
      <description>Request to read the onboard parameter with the param_id string id (common.xml).</description>
      <field type="uint8_t" name="target_system">System ID</field>
      <field type="uint8_t" name="target_component">Component ID</field>
      <field type="char[16]" name="param_id">Onboard parameter id</field>
      <field type="int16_t" name="param_index" invalid="-1">Parameter index. Send -1 to use the param ID field as identifier</field>
    </message>
    <message id="21" name="PARAM_REQUEST_LIST">
      <description>Request all parameters of this component (common.xml).</description>
      <field type="uint8_t" name="target_system">System ID</field>
      <field type="uint8_t" name="target_component">Component ID</field>
    </message>
    <message id="22" name="PARAM_VALUE">
      <description>Emit the value of an onboard parameter (common.xml).</description>
      <field type="char[16]" name="param_id">Onboard parameter id</field>
      <field type="float" name="param_value">Onboard parameter value</field>
      <field type="uint8_t" name="param_type" enum="MAV_PARAM_TYPE">Onboard parameter type.</field>
      <field type="uint16_t" name="param_count">Total number of onboard parameters</field>
      <field type="uint16_t" name="param_index">Index of this onboard parameter</field>
    </message>
    <message id="23" name="PARAM_SET">
      <description>Set a parameter value; answered by PARAM_VALUE with the value in force (common.xml).</description>
      <field type="uint8_t" name="target_system">System ID</field>
      <field type="uint8_t" name="target_component">Component ID</field>
      <field type="char[16]" name="param_id">Onboard parameter id</field>
      <field type="float" name="param_value">Onboard parameter value</field>
      <field type="uint8_t" name="param_type" enum="MAV_PARAM_TYPE">Onboard parameter type.</field>
    </message>
    <message id="110" name="FILE_TRANSFER_PROTOCOL">
      <description>MAVLink FTP (common.xml). The node has no files: it answers every request at once (a NAK, or an ACK to a session reset), so that a ground station trying FTP for the parameters falls back to PARAM_REQUEST_LIST without waiting out its timeouts.</description>
      <field type="uint8_t" name="target_network">Network ID (0 for broadcast)</field>
      <field type="uint8_t" name="target_system">System ID (0 for broadcast)</field>
      <field type="uint8_t" name="target_component">Component ID (0 for broadcast)</field>
      <field type="uint8_t[251]" name="payload">The FTP header (seq, session, opcode, size, req_opcode, burst_complete, padding, offset) and data</field>
    </message>
    <message id="253" name="STATUSTEXT">
      <description>Status text message (common.xml).</description>
      <field type="uint8_t" name="severity" enum="MAV_SEVERITY">Severity of status.</field>
      <field type="char[50]" name="text">Status text message, without null termination character.</field>
      <extensions/>
      <field type="uint16_t" name="id">Unique (opaque) identifier for this statustext message.</field>
      <field type="uint8_t" name="chunk_seq">This chunk's sequence number; indexing is from zero.</field>
    </message>
    <message id="52500" name="UPR_SENSOR_SAMPLE">
      <description>One sensor sample of the rig: raw encoder and loadcell counts (cells 1, 3 toe; 2, 4 heel).</description>
      <field type="uint32_t" name="sample_idx">Sample index, +1 per sample</field>
      <field type="int32_t" name="encoder_count">Ankle encoder count, + toward the toe</field>
      <field type="uint16_t[4]" name="loadcell_count">Raw ADC counts of loadcells 1..4</field>
      <field type="uint16_t" name="age_us" units="us">Age of the sample when sent</field>
    </message>
    <message id="52501" name="UPR_TORQUE">
      <description>Torque command of the controller: exactly one per valid sample in lockstep. Parts before saturation.</description>
      <field type="uint32_t" name="sample_idx">Index of the sample this answers</field>
      <field type="float" name="tau_nm" units="N.m">Torque command after saturation</field>
      <field type="float" name="tau_theta_nm" units="N.m">PD part tau_theta (12)</field>
      <field type="float" name="tau_force_nm" units="N.m">Force part K_f tau_f (17)</field>
      <field type="uint16_t" name="flags">Library UPR_FLAG_* (bits 0..9) and app flags (bits 12..15)</field>
      <field type="uint8_t" name="state" enum="UPR_STATE">Controller state</field>
      <extensions/>
      <field type="uint32_t" name="tick">Sim-clock mode: the UPR_SIM_TICK this answers; 0 otherwise</field>
    </message>
    <message id="52502" name="UPR_TELEMETRY">
      <description>Controller status, 10 Hz: integrator, rate estimate and reject counters per cause.</description>
      <field type="uint32_t" name="uptime_ms" units="ms">Time since boot</field>
      <field type="float" name="tau_f_ns" units="N.s">Force integrator tau_f</field>
      <field type="float" name="theta_dot_radps" units="rad/s">Filtered ankle rate</field>
      <field type="uint32_t" name="samples_ok">Valid samples</field>
      <field type="uint32_t" name="rej_unknown">Frames rejected: unknown id</field>
      <field type="uint32_t" name="rej_length">Frames rejected: wrong length</field>
      <field type="uint32_t" name="rej_crc">Frames rejected: bad CRC</field>
      <field type="uint32_t" name="rej_seq">Frames rejected: repeated or skipped counter</field>
      <field type="uint16_t" name="flags">As in UPR_TORQUE</field>
      <field type="uint8_t" name="state" enum="UPR_STATE">Controller state</field>
      <field type="uint8_t" name="fault_cause" enum="UPR_FAULT">Why the node is in FAULT</field>
    </message>
    <message id="52503" name="UPR_COMMAND">
      <description>Command to the controller node.</description>
      <field type="uint8_t" name="target_system">System ID</field>
      <field type="uint8_t" name="target_component">Component ID</field>
      <field type="uint8_t" name="command" enum="UPR_CMD">Command</field>
    </message>
    <message id="52504" name="UPR_SIM_TICK">
      <description>The simulator's clock, for lockstep runs: the node's time becomes time_us, its periodic work runs, and it answers with one UPR_TORQUE holding its motor command. Honoured only by a node started in sim-clock mode (a test build option, never on a robot); counted as unhandled otherwise.</description>
      <field type="uint64_t" name="time_us" units="us">Simulated time since the start of the run</field>
      <field type="uint32_t" name="tick">Tick number, +1 per tick</field>
    </message>
    <message id="52505" name="UPR_HEALTH">
      <description>The node's health counters, 10 Hz, and at once on every state change (the last thing it says before it goes silent, when it can).</description>
      <field type="uint32_t" name="uptime_ms" units="ms">Time since boot</field>
      <field type="uint32_t" name="e2e_ok">CAN frames with E2E status OK</field>
      <field type="uint32_t" name="e2e_ok_some_lost">E2E status OK_SOME_LOST (accepted, frames lost before)</field>
      <field type="uint32_t" name="e2e_repeated">E2E status REPEATED (rejected)</field>
      <field type="uint32_t" name="e2e_wrong_sequence">E2E status WRONG_SEQUENCE (rejected)</field>
      <field type="uint32_t" name="e2e_error">E2E status ERROR: bad CRC or counter (rejected)</field>
      <field type="uint32_t" name="rej_range">Samples rejected: a value out of range (encoder beyond +-pi/2, a loadcell at an ADC rail)</field>
      <field type="uint32_t" name="rej_glitch">Samples rejected: an encoder step beyond ENC_RATE_MAX</field>
      <field type="uint32_t" name="stale_events">Loadcell channels found stuck (STUCK_N bit-identical values)</field>
      <field type="uint32_t" name="overruns">Control steps later than 1.5 periods after the previous one</field>
      <field type="uint32_t" name="max_gap_us" units="us">Longest gap between control steps</field>
      <field type="uint32_t" name="last_valid_ms" units="ms">Uptime of the last valid sample</field>
      <field type="uint32_t" name="unhandled">Valid MAVLink frames of messages this node does not handle (not errors)</field>
      <field type="uint32_t" name="gaps">Accepted samples that followed lost ones (lockstep): the rate is differentiated over the gap</field>
      <field type="uint32_t" name="can_error_passive">Times the CAN controller went error-passive</field>
      <field type="uint32_t" name="can_bus_off">Times the CAN controller went bus-off</field>
      <field type="uint32_t" name="rej_signature">MAVLink frames refused by signing: unsigned where a signature is due, or badly signed</field>
      <field type="uint32_t" name="rej_age">Samples rejected: older than MAX_AGE periods by their own age stamp (never fed to the watchdog)</field>
      <field type="uint32_t" name="mav_lost">MAVLink frames missing from a sender's stream, seen as sequence gaps before frames that are not samples (loss, not rejects)</field>
      <field type="uint8_t" name="fault_cause" enum="UPR_FAULT">Why the node is in FAULT</field>
      <field type="uint8_t" name="state" enum="UPR_STATE">Controller state</field>
      <field type="uint8_t" name="can_state">0 error-active, 1 error-passive, 2 bus-off</field>
      <field type="uint8_t" name="e2e_invalid">Bit i: CAN receive channel i is invalid (0 SENSOR, 1 COMMAND, 2 PARAM_SET, 3 SENSOR_CELLS_A, 4 SENSOR_CELLS_B)</field>
    </message>
  </messages>
</mavlink>
