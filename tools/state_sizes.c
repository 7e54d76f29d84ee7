/* Sizes of the caller-owned state, read back with nm -S by tools/lib_sizes.sh. */
#include "upright/upright.h"
char upr_size_controller_q[sizeof(upr_controller_q_t)];
char upr_size_controller_f32[sizeof(upr_controller_f32_t)];
