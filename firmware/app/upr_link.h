/*
 * Upright firmware: what the core asks of a link.
 *
 * The core (the state machine, the parameters, the variant adapter) never
 * calls a link. Each link registers a table of what it does when the core
 * has something to say (as a USB stack's core reaches its class drivers
 * only through their table), and the core calls what is in the table of
 * the link concerned, or of every link. An entry may be NULL: that link
 * has nothing to say of it. The links call the core (upr_app_internal.h);
 * the core never names them.
 */
#ifndef UPR_LINK_H
#define UPR_LINK_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How serious a text is: each link maps it to its own (MAVLink's STATUSTEXT severity, say). */
typedef enum { UPR_LEVEL_CRITICAL = 0, UPR_LEVEL_ERROR, UPR_LEVEL_WARNING, UPR_LEVEL_INFO } upr_level_t;

typedef struct {
    /** The torque reply for the sample just stepped, or for the simulator's tick. */
    void (*torque)(void *self);
    /** Every status period: state, flags and counters. */
    void (*status)(void *self, uint32_t now_us);
    /** Every heartbeat period, from boot, heard or not. */
    void (*heartbeat)(void *self, uint32_t now_us);
    /** At a FAULT: its cause, at once, before the node may go silent. */
    void (*fault)(void *self, uint32_t now_us);
    /** A one-line text of at most 50 characters. */
    void (*text)(void *self, upr_level_t level, const char *text);
    /** A parameter in force (after a commit, or in answer to a set on this link). */
    void (*param_value)(void *self, unsigned index, float value, bool accepted);
} upr_link_ops_t;

#ifdef __cplusplus
}
#endif
#endif
