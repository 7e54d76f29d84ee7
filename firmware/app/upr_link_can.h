/*
 * Upright firmware: the CAN link (firmware/proto/upright.dbc through the
 * cantools codec, E2E profile 1 on every real-time frame).
 *
 * It owns what is the link's alone: each received frame's E2E channel and
 * each sent frame's counter. It decodes what comes in and calls the core
 * (upr_app_internal.h); the core answers through the table this link
 * registers at init (upr_link.h). Receive checks, in order: known id,
 * exact length, E2E (CRC and counter), then the core's sample checks.
 */
#ifndef UPR_LINK_CAN_H
#define UPR_LINK_CAN_H

#include <stdint.h>

#include "upr_app.h"
#include "upr_e2e.h"

#ifdef __cplusplus
extern "C" {
#endif

#define UPR_CAN_RX_COUNT 6 /* CAN frames received, each its own E2E channel */
#define UPR_CAN_TX_COUNT 4 /* E2E-protected frames sent, each its own counter */

typedef struct {
    upr_app_t *app;
    upr_e2e_rx_t e2e_rx[UPR_CAN_RX_COUNT]; /* SENSOR, COMMAND, PARAM_SET, SENSOR_CELLS_A/B, SIM_TICK */
    uint8_t tx_counter[UPR_CAN_TX_COUNT];  /* TORQUE, STATUS, PARAM_VALUE, TORQUE_PARTS */
} upr_link_can_t;

/** Bind the link to the core (after upr_app_init) and register it. */
void upr_link_can_init(upr_link_can_t *can, upr_app_t *app);

/** A received classic CAN frame. */
void upr_link_can_rx(upr_link_can_t *can, uint32_t id, const uint8_t *data, uint8_t dlc);

#ifdef __cplusplus
}
#endif
#endif
