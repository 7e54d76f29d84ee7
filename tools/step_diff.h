/* Upright: the interface of tools/step_diff_shim.c, one revision's step
 * behind layout-neutral calls (tools/step_diff.c uses two of them). */
#ifndef UPRIGHT_TOOLS_STEP_DIFF_H
#define UPRIGHT_TOOLS_STEP_DIFF_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "upright/upr_q.h"

#define SD_STATE_N  41 /* 6 gains of 4 fields, 17 more (sd_state) */
#define SD_LAYOUT_N 67 /* 3 sizes, 32 fields of 2 (sd_layout) */

#define SD_API(p)                                                                              \
    size_t p##sd_ctl_size(void);                                                               \
    upr_err_t p##sd_init(void *ctl, const upr_controller_def_q_t *def);                        \
    upr_output_q_t p##sd_step(void *ctl, const upr_input_q_t *in);                             \
    void p##sd_skip(void *ctl, uint32_t n);                                                    \
    void p##sd_reset(void *ctl);                                                               \
    bool p##sd_fast(const void *ctl);                                                          \
    size_t p##sd_state(const void *ctl, int64_t out[SD_STATE_N], upr_controller_def_q_t *def); \
    size_t p##sd_layout(size_t out[SD_LAYOUT_N])

SD_API();
SD_API(old_);

#endif
