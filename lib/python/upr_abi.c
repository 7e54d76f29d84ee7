/* Layout facts for the Python binding (lib/python/upright_lib.py): the
 * binding compares its ctypes structures against these at load time, so a
 * header change that the binding missed fails loudly instead of corrupting
 * memory. Only built into the host shared library. */
#include <stddef.h>

#include "upright/upright.h"

size_t upr_abi_size(int which);
size_t upr_abi_size(int which)
{
    switch (which) {
    case 0: return sizeof(upr_controller_def_f32_t);
    case 1: return sizeof(upr_input_f32_t);
    case 2: return sizeof(upr_output_f32_t);
    case 3: return sizeof(upr_controller_f32_t);
    case 4: return sizeof(upr_controller_def_q_t);
    case 5: return sizeof(upr_input_q_t);
    case 6: return sizeof(upr_output_q_t);
    case 7: return sizeof(upr_controller_q_t);
    case 8: return sizeof(upr_robot_t);
    case 9: return sizeof(upr_gain_margin_t);
    default: return 0;
    }
}
