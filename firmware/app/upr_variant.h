/*
 * Upright firmware: the controller variant, chosen here and nowhere else.
 * The fixed-point library by default; -DUPR_APP_F32 selects the float one.
 * The rest of the app sees one shape (upr_app_internal.h): init from the
 * float definition, step from the raw sample, reset, skip. Internal to the
 * app; upr_app.h includes it for the state's type only.
 */
#ifndef UPR_VARIANT_H
#define UPR_VARIANT_H

#include <stdint.h>

#include "upright/upright.h"

#ifdef UPR_APP_F32
#define UPR_VARIANT_F32 1
typedef struct {
    upr_controller_f32_t ctl;
} upr_variant_t;
#else
#define UPR_VARIANT_F32 0
typedef struct {
    upr_controller_q_t ctl;
    int64_t enc_k;   /* theta_q28 = enc * enc_k >> 20 */
    int32_t npc_q26; /* cell force Q21.10 = (count - zero) * npc_q26 >> 16 */
} upr_variant_t;
#endif

#endif
