/* Plausibility checks of raw sensor samples; see upr_guard.h. */
#include "upr_guard.h"

#define LC_RAIL_LOW  0u
#define LC_RAIL_HIGH 65535u

void upr_guard_init(upr_guard_t *g, uint32_t stuck_n, int32_t enc_limit, int32_t enc_step_max)
{
    g->stuck_n = stuck_n;
    g->enc_limit = enc_limit;
    g->enc_step_max = enc_step_max < 1 ? 1 : enc_step_max;
    upr_guard_reset(g);
}

void upr_guard_reset(upr_guard_t *g)
{
    unsigned i;
    g->have_last = false;
    g->last_enc = 0;
    g->stuck_mask = 0u;
    for (i = 0u; i < 4u; i++) {
        g->last_lc[i] = 0u;
        g->same[i] = 0u;
    }
}

/* Update the repeat counters; true when some channel is stuck. */
static bool stuck(upr_guard_t *g, const uint16_t lc[4])
{
    unsigned i;
    g->stuck_mask = 0u;
    for (i = 0u; i < 4u; i++) {
        if (g->same[i] > 0u && lc[i] == g->last_lc[i]) {
            if (g->same[i] < UINT32_MAX) {
                g->same[i]++;
            }
        } else {
            g->same[i] = 1u;
            g->last_lc[i] = lc[i];
        }
        if (g->stuck_n > 0u && g->same[i] >= g->stuck_n) {
            g->stuck_mask = (uint8_t)(g->stuck_mask | (1u << i));
        }
    }
    return g->stuck_mask != 0u;
}

upr_guard_result_t upr_guard_check(upr_guard_t *g, int32_t enc, const uint16_t lc[4], uint32_t periods)
{
    unsigned i;
    if (enc > g->enc_limit || enc < -g->enc_limit) {
        return UPR_GUARD_RANGE;
    }
    for (i = 0u; i < 4u; i++) {
        if (lc[i] == LC_RAIL_LOW || lc[i] == LC_RAIL_HIGH) {
            return UPR_GUARD_RANGE;
        }
    }
    {
        const int64_t step = (int64_t)enc - (int64_t)g->last_enc;
        const int64_t lim = (int64_t)g->enc_step_max * (int64_t)(periods < 1u ? 1u : periods > 1000u ? 1000u : periods);
        const bool glitch = g->have_last && (step > lim || step < -lim);
        g->have_last = true;
        g->last_enc = enc; /* a jump that persists is accepted from its second sample */
        if (stuck(g, lc)) {
            return UPR_GUARD_STUCK;
        }
        return glitch ? UPR_GUARD_GLITCH : UPR_GUARD_OK;
    }
}
