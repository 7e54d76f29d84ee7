/* Upright firmware: both links on one core; see upr_node.h. */
#include "upr_node.h"

void upr_node_init(upr_node_t *node, const upr_app_cfg_t *cfg)
{
    upr_app_init(&node->app, cfg);
    upr_link_can_init(&node->can, &node->app);
    upr_link_mav_init(&node->mav, &node->app, 1u, 1u);
}

void upr_node_set_ids(upr_node_t *node, uint8_t sysid, uint8_t compid)
{
    node->mav.sysid = sysid;
    node->mav.compid = compid;
}
