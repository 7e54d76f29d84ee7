/*
 * Upright firmware, mps2-an386 port (QEMU's Cortex-M4 MPS2 board): vector
 * table. Reset and SysTick are shared with the other Cortex-M ports
 * (../cortex-m). Memory: code in SSRAM1 at 0x00000000, data in SSRAM2 at
 * 0x20000000 (linker.ld).
 */
#include <stdint.h>

#include "cortexm.h"

void NMI_Handler(void);

extern uint32_t __StackTop; /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the linker's */

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16 + 32])(void) = {
    [0] = (void (*)(void))(&__StackTop),
    [1] = Reset_Handler,
    [2] = NMI_Handler,      /* the CMSDK watchdog's interrupt (main.c) */
    [3] = Default_Handler,  /* HardFault */
    [4] = Default_Handler,  /* MemManage */
    [5] = Default_Handler,  /* BusFault */
    [6] = Default_Handler,  /* UsageFault */
    [11] = Default_Handler, /* SVC */
    [12] = Default_Handler, /* DebugMon */
    [14] = Default_Handler, /* PendSV */
    [15] = SysTick_Handler,
};
