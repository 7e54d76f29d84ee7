/*
 * Upright firmware: a node with both links on one core, for the ports that
 * have both (or that test both). A port with one link owns that link alone
 * and skips this: the micro:bit's image holds no CAN code.
 */
#ifndef UPR_NODE_H
#define UPR_NODE_H

#include "upr_app.h"
#include "upr_link_can.h"
#include "upr_link_mav.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    upr_app_t app;
    upr_link_can_t can;
    upr_link_mav_t mav;
} upr_node_t;

/** upr_app_init, then both links bound to it; MAVLink ids 1/1 until upr_node_set_ids. */
void upr_node_init(upr_node_t *node, const upr_app_cfg_t *cfg);

/** The node's MAVLink system and component id. */
void upr_node_set_ids(upr_node_t *node, uint8_t sysid, uint8_t compid);

#ifdef __cplusplus
}
#endif
#endif
