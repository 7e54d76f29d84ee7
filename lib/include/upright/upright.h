/* Upright: the whole public API. Include this, or only the variant you use. */
#ifndef UPRIGHT_UPRIGHT_H
#define UPRIGHT_UPRIGHT_H
#include "upr_common.h"
#include "upr_f32.h"
#include "upr_q.h"
#include "upr_convert.h"
#include "upr_analysis.h"
#endif
