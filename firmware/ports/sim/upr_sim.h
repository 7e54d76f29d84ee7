/*
 * Upright firmware, sim port: the app as a host library, driven in-process.
 *
 * The same app sources as every other port (the state machine, the receive
 * guard, E2E, the watchdog, the parameter table, the fault latch and both
 * links), with an in-memory HAL in place of a board: the caller feeds the
 * link's bytes or CAN frames, and takes what the node sent. Nothing is
 * stubbed but the board. The harness loads it with ctypes
 * (upright/hil/dut/fwsim.py); the SIL host port is the same node as a
 * process.
 *
 * A node keeps one link's output, as a host-port process opens one link:
 * the other link's frames are dropped (counted in upr_sim_info). Its clock
 * is the host's monotonic clock, as the SIL node's, until
 * upr_sim_set_time_us sets it by hand; in sim-clock mode the app takes its
 * time from UPR_SIM_TICK / SIM_TICK, as a SIL node with --sim-clock does.
 *
 * One thread at a time: the HAL has no context argument, so each call makes
 * its node the current one. Every call is bounded: output that does not fit
 * its buffer is kept for the next call (bytes) or dropped and counted
 * (frames beyond UPR_SIM_CAN_CAP).
 */
#ifndef UPR_SIM_H
#define UPR_SIM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define UPR_SIM_ABI     1u
#define UPR_SIM_TX_CAP  16384u /* serial bytes held between calls */
#define UPR_SIM_CAN_CAP 256u   /* CAN frames held between calls */

typedef struct upr_sim upr_sim_t;

typedef enum { UPR_SIM_LINK_CAN = 0, UPR_SIM_LINK_MAV = 1 } upr_sim_link_t;

typedef struct {
    uint16_t id;
    uint8_t dlc;
    uint8_t data[8];
} upr_sim_frame_t;

/** UPR_SIM_ABI, and the variant: 1 float, 0 fixed point. */
uint32_t upr_sim_abi(void);
int upr_sim_variant_f32(void);

/** A node in lockstep (one reply per sample) with this period, on one link;
 *  sim_clock: its time from the simulator's ticks; test_hooks: commands
 *  0xF1/0xF2/0xF3 report bus-off / error-passive / error-active through the
 *  HAL's path, as the host port's --test-hooks. NULL for a bad argument or no
 *  memory. */
upr_sim_t *upr_sim_create(uint32_t period_us, upr_sim_link_t link, int sim_clock, uint8_t sysid, int test_hooks);
void upr_sim_destroy(upr_sim_t *sim);

/** MAVLink 2 signing with this key (32 bytes). */
void upr_sim_set_signing_key(upr_sim_t *sim, const uint8_t key[32]);

/** Parameters as one push, as the host port's --param: begin, set each by
 *  name, commit. 1 accepted, 0 refused with the reason in why. */
int upr_sim_params_begin(upr_sim_t *sim, char why[51]);
int upr_sim_param_set(upr_sim_t *sim, const char *name, float value, char why[51]);
int upr_sim_params_commit(upr_sim_t *sim, char why[51]);

/** The HAL's clock from now on is this (microseconds), not the host's. */
void upr_sim_set_time_us(upr_sim_t *sim, uint32_t now_us);

/** One poll of the app (watchdog, status, heartbeat). */
void upr_sim_poll(upr_sim_t *sim);

/** Serial: len bytes into the MAVLink link (len may be 0), one poll, then
 *  what the node wrote, at most cap bytes into out: the count. The rest
 *  stays for the next call. */
size_t upr_sim_serial_exchange(upr_sim_t *sim, const uint8_t *in, size_t len, uint8_t *out, size_t cap);

/** CAN: count frames into the CAN link (ids above 0x7FF are extended: the
 *  link's unknown id), one poll, then the frames the node queued, at most
 *  max into out: the count. */
size_t upr_sim_can_exchange(upr_sim_t *sim, const upr_sim_frame_t *in, size_t count, upr_sim_frame_t *out, size_t max);

/** The port reports its CAN controller's state (0 error-active, 1 passive, 2 bus-off). */
void upr_sim_can_bus_state(upr_sim_t *sim, int state);

/** One line on the node: state, samples, replies, rejects per link and
 *  cause, output dropped; the count of characters written (at most cap - 1). */
size_t upr_sim_info(const upr_sim_t *sim, char *buf, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
