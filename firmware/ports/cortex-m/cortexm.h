/* Shared by the Cortex-M ports (M4F and M0): reset (the FPU first, where there
 * is one) and a SysTick time base. */
#ifndef UPR_CORTEXM_H
#define UPR_CORTEXM_H
#include <stdint.h>

void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void);

/** Start SysTick at 1 kHz from the core clock, interrupt on. */
void cortexm_systick_start(uint32_t core_hz);

/** Microseconds since start; monotonic (never steps back, even when the
 *  counter has reloaded but its interrupt has not run yet). */
uint32_t cortexm_time_us(void);
#endif
