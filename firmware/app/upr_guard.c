/* Plausibility checks of raw sensor samples; see upr_guard.h. */
#include "upr_guard.h"

void upr_stuck_init(upr_stuck_t *st, uint32_t stuck_n)
{
    st->stuck_n = stuck_n;
    upr_stuck_reset(st);
}

void upr_stuck_reset(upr_stuck_t *st)
{
    unsigned i;
    st->mask = 0u;
    for (i = 0u; i < UPR_GUARD_CHANNELS; i++) {
        st->last[i] = 0u;
        st->same[i] = 0u;
    }
}

uint8_t upr_stuck_update(upr_stuck_t *st, unsigned first, const uint16_t *v, unsigned n)
{
    const unsigned end = first >= UPR_GUARD_CHANNELS      ? first
                         : n > UPR_GUARD_CHANNELS - first ? UPR_GUARD_CHANNELS
                                                          : first + n;
    const uint32_t stuck_n = st->stuck_n;
    uint32_t mask = st->mask;
    unsigned i;
    for (i = first; i < end; i++) {
        const uint16_t x = v[i - first];
        uint32_t same = st->same[i];
        if (same != 0u && x == st->last[i]) {
            same += same != UINT32_MAX ? 1u : 0u;
        } else {
            same = 1u;
            st->last[i] = x;
        }
        st->same[i] = same;
        mask = (stuck_n != 0u && same >= stuck_n) ? mask | (1u << i) : mask & ~(1u << i);
    }
    st->mask = (uint8_t)mask;
    return st->mask;
}

void upr_guard_init(upr_guard_t *g, uint32_t stuck_n, int32_t enc_limit, int32_t enc_step_max)
{
    g->enc_limit = enc_limit;
    g->enc_step_max = enc_step_max < 1 ? 1 : enc_step_max;
    upr_stuck_init(&g->stuck, stuck_n);
    upr_guard_reset(g);
}

void upr_guard_reset(upr_guard_t *g)
{
    g->have_last = false;
    g->last_enc = 0;
    g->n_ch = 0u;
    upr_stuck_reset(&g->stuck);
}

upr_guard_result_t upr_guard_check(upr_guard_t *g, int32_t enc, const uint16_t *ch, unsigned n_ch, uint32_t periods)
{
    unsigned i;
    const unsigned n = n_ch < 1u ? 1u : n_ch > UPR_GUARD_CHANNELS ? UPR_GUARD_CHANNELS : n_ch;
    if (enc > g->enc_limit || enc < -g->enc_limit) {
        return UPR_GUARD_RANGE;
    }
    for (i = 0u; i < n; i++) {
        if (ch[i] == UPR_LC_RAIL_LOW || ch[i] == UPR_LC_RAIL_HIGH) {
            return UPR_GUARD_RANGE;
        }
    }
    if (n != g->n_ch) {
        upr_stuck_reset(&g->stuck); /* another link's channels: not comparable */
        g->n_ch = (uint8_t)n;
    }
    {
        const int64_t step = (int64_t)enc - (int64_t)g->last_enc;
        const int64_t lim = (int64_t)g->enc_step_max * (int64_t)(periods < 1u ? 1u : periods > 1000u ? 1000u : periods);
        const bool glitch = g->have_last && (step > lim || step < -lim);
        g->have_last = true;
        g->last_enc = enc; /* a jump that persists is accepted from its second sample */
        if (upr_stuck_update(&g->stuck, 0u, ch, n) != 0u) {
            return UPR_GUARD_STUCK;
        }
        return glitch ? UPR_GUARD_GLITCH : UPR_GUARD_OK;
    }
}
