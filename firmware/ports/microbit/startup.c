/*
 * Upright firmware, micro:bit port (nRF51822, Cortex-M0): vector table. Reset
 * and SysTick are shared with the other Cortex-M ports (../cortex-m). No
 * peripheral interrupt is used: the UART is polled.
 */
#include <stdint.h>

#include "cortexm.h"

extern uint32_t __StackTop; /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the linker's */

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16 + 32])(void) = {
    [0] = (void (*)(void))(&__StackTop),
    [1] = Reset_Handler,
    [2] = Default_Handler,  /* NMI */
    [3] = Default_Handler,  /* HardFault */
    [11] = Default_Handler, /* SVC */
    [14] = Default_Handler, /* PendSV */
    [15] = SysTick_Handler,
};
