/*
 * Upright firmware: the HAL, the only seam between the app and a board
 * (tinyusb's board_api.h pattern). A port implements every function here;
 * the app calls nothing else of the platform.
 */
#ifndef UPR_HAL_H
#define UPR_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Monotonic microseconds; wraps at 2^32 (the app uses differences only). */
uint32_t upr_hal_time_us(void);

/** Queue one classic CAN frame (11-bit id, dlc <= 8). Non-blocking: a port
 *  whose queue is full drops the frame and counts it. */
void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc);

/** Write bytes to the serial (MAVLink) link. Non-blocking or bounded. */
void upr_hal_serial_write(const uint8_t *data, size_t len);

/** The torque command for the local motor driver, N*m. Ports without a
 *  local motor (the HIL host, QEMU) ignore it: the rig takes the TORQUE
 *  frame from the link instead. Called once per control tick, and with 0
 *  whenever the app is not ACTIVE. */
void upr_hal_motor_torque(float tau_nm);

#ifdef __cplusplus
}
#endif
#endif
