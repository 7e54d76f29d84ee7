/* Upright firmware, sim port: the in-memory HAL and the calls of upr_sim.h. */
#define _POSIX_C_SOURCE 200809L /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): clock_gettime */
#include "upr_sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "upr_hal.h"
#include "upr_node.h"

struct upr_sim {
    upr_node_t node;
    upr_sim_link_t link;
    int manual_clock;
    uint32_t now_us;
    uint8_t tx[UPR_SIM_TX_CAP];
    size_t tx_head, tx_len; /* bytes held: tx[tx_head .. tx_head + tx_len) */
    upr_sim_frame_t can[UPR_SIM_CAN_CAP];
    size_t can_len;
    unsigned long dropped_bytes, dropped_frames, other_link;
};

/* The node the HAL's calls belong to: the one whose call is running. */
static upr_sim_t *g_cur;

uint32_t upr_hal_time_us(void)
{
    struct timespec ts;
    if (g_cur != NULL && g_cur->manual_clock) {
        return g_cur->now_us;
    }
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u);
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    upr_sim_t *s = g_cur;
    if (s == NULL) {
        return;
    }
    if (s->link != UPR_SIM_LINK_CAN) {
        s->other_link++;
        return;
    }
    if (s->can_len >= UPR_SIM_CAN_CAP || dlc > 8u) {
        s->dropped_frames++;
        return;
    }
    s->can[s->can_len].id = id;
    s->can[s->can_len].dlc = dlc;
    memset(s->can[s->can_len].data, 0, sizeof s->can[s->can_len].data);
    memcpy(s->can[s->can_len].data, data, dlc);
    s->can_len++;
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    upr_sim_t *s = g_cur;
    size_t room;
    if (s == NULL) {
        return;
    }
    if (s->link != UPR_SIM_LINK_MAV) {
        s->other_link++;
        return;
    }
    if (s->tx_head > 0u && s->tx_head + s->tx_len + len > UPR_SIM_TX_CAP) {
        memmove(s->tx, s->tx + s->tx_head, s->tx_len); /* what is held, to the front */
        s->tx_head = 0u;
    }
    room = UPR_SIM_TX_CAP - s->tx_head - s->tx_len;
    if (len > room) {
        s->dropped_bytes += (unsigned long)(len - room); /* a full UART FIFO drops */
        len = room;
    }
    memcpy(s->tx + s->tx_head + s->tx_len, data, len);
    s->tx_len += len;
}

void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm; /* no local motor: the rig takes TORQUE from the link */
}

/* --test-hooks: the CAN controller states the harness cannot make otherwise. */
static void test_hooks(uint8_t cmd)
{
    if (g_cur == NULL) {
        return;
    }
    if (cmd == 0xF1u) {
        upr_app_can_bus_state(&g_cur->node.app, UPR_CAN_BUS_OFF);
    } else if (cmd == 0xF2u) {
        upr_app_can_bus_state(&g_cur->node.app, UPR_CAN_ERROR_PASSIVE);
    } else if (cmd == 0xF3u) {
        upr_app_can_bus_state(&g_cur->node.app, UPR_CAN_ERROR_ACTIVE);
    }
}

uint32_t upr_sim_abi(void)
{
    return UPR_SIM_ABI;
}

int upr_sim_variant_f32(void)
{
    return UPR_VARIANT_F32 ? 1 : 0;
}

upr_sim_t *upr_sim_create(uint32_t period_us, upr_sim_link_t link, int sim_clock, uint8_t sysid, int test_hooks_on)
{
    upr_sim_t *s;
    upr_app_cfg_t cfg = upr_app_default_cfg();
    if (period_us < 1u || period_us > 100000u || (link != UPR_SIM_LINK_CAN && link != UPR_SIM_LINK_MAV) ||
        sysid == 0u) {
        return NULL;
    }
    s = (upr_sim_t *)calloc(1u, sizeof *s);
    if (s == NULL) {
        return NULL;
    }
    s->link = link;
    cfg.lockstep = true;
    cfg.period_us = period_us;
    cfg.sim_clock = sim_clock != 0;
    cfg.on_unknown_command = test_hooks_on ? test_hooks : NULL;
    g_cur = s;
    upr_node_init(&s->node, &cfg);
    upr_node_set_ids(&s->node, sysid, 1u);
    g_cur = NULL;
    return s;
}

void upr_sim_destroy(upr_sim_t *sim)
{
    if (g_cur == sim) {
        g_cur = NULL;
    }
    free(sim);
}

void upr_sim_set_signing_key(upr_sim_t *sim, const uint8_t key[32])
{
    g_cur = sim;
    upr_link_mav_set_signing_key(&sim->node.mav, key);
}

int upr_sim_params_begin(upr_sim_t *sim, char why[51])
{
    g_cur = sim;
    return upr_app_params_begin(&sim->node.app, why) ? 1 : 0;
}

int upr_sim_param_set(upr_sim_t *sim, const char *name, float value, char why[51])
{
    g_cur = sim;
    return upr_app_param_set(&sim->node.app, name, value, why) ? 1 : 0;
}

int upr_sim_params_commit(upr_sim_t *sim, char why[51])
{
    g_cur = sim;
    return upr_app_params_commit(&sim->node.app, why) ? 1 : 0;
}

void upr_sim_set_time_us(upr_sim_t *sim, uint32_t now_us)
{
    sim->manual_clock = 1;
    sim->now_us = now_us;
}

void upr_sim_poll(upr_sim_t *sim)
{
    g_cur = sim;
    upr_app_poll(&sim->node.app);
}

size_t upr_sim_serial_exchange(upr_sim_t *sim, const uint8_t *in, size_t len, uint8_t *out, size_t cap)
{
    size_t n;
    g_cur = sim;
    if (len > 0u) {
        upr_link_mav_rx(&sim->node.mav, in, len);
    }
    upr_app_poll(&sim->node.app);
    n = sim->tx_len < cap ? sim->tx_len : cap;
    memcpy(out, sim->tx + sim->tx_head, n);
    sim->tx_head += n;
    sim->tx_len -= n;
    if (sim->tx_len == 0u) {
        sim->tx_head = 0u;
    }
    return n;
}

size_t upr_sim_can_exchange(upr_sim_t *sim, const upr_sim_frame_t *in, size_t count, upr_sim_frame_t *out, size_t max)
{
    size_t i, n, rest;
    g_cur = sim;
    for (i = 0; i < count; i++) {
        const uint8_t dlc = in[i].dlc <= 8u ? in[i].dlc : 8u;
        const uint32_t id = in[i].id <= 0x7FFu ? in[i].id : 0xFFFFFFFFu; /* extended/RTR: unknown id */
        upr_link_can_rx(&sim->node.can, id, in[i].data, dlc);
    }
    upr_app_poll(&sim->node.app);
    n = sim->can_len < max ? sim->can_len : max;
    memcpy(out, sim->can, n * sizeof *out);
    rest = sim->can_len - n; /* kept for the next call */
    if (rest > 0u) {
        memmove(sim->can, sim->can + n, rest * sizeof *out);
    }
    sim->can_len = rest;
    return n;
}

void upr_sim_can_bus_state(upr_sim_t *sim, int state)
{
    g_cur = sim;
    if (state >= 0 && state <= 2) {
        upr_app_can_bus_state(&sim->node.app, (upr_can_bus_t)state);
    }
}

size_t upr_sim_info(const upr_sim_t *sim, char *buf, size_t cap)
{
    const upr_app_t *a = &sim->node.app;
    int n;
    if (cap == 0u) {
        return 0u;
    }
    n = snprintf(buf, cap,
                 "state %s, %lu samples, %lu replies, rejects can %lu/%lu/%lu/%lu mav %lu/%lu/%lu/%lu, "
                 "dropped %lu bytes %lu frames",
                 upr_state_name(a->state), (unsigned long)a->samples_ok, (unsigned long)a->replies,
                 (unsigned long)a->rejects[0][0], (unsigned long)a->rejects[0][1], (unsigned long)a->rejects[0][2],
                 (unsigned long)a->rejects[0][3], (unsigned long)a->rejects[1][0], (unsigned long)a->rejects[1][1],
                 (unsigned long)a->rejects[1][2], (unsigned long)a->rejects[1][3], sim->dropped_bytes,
                 sim->dropped_frames);
    if (n < 0) {
        buf[0] = '\0';
        return 0u;
    }
    return (size_t)n < cap ? (size_t)n : cap - 1u;
}
