/* Upright firmware, STM32F4 port: vector table (reset and SysTick: ../cortex-m). */
#include <stdint.h>

#include "cortexm.h"

extern uint32_t __StackTop; /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): the linker's */
void CAN1_RX0_IRQHandler(void);
void USART2_IRQHandler(void);

#define IRQ(n) [16 + (n)]
__attribute__((section(".isr_vector"), used)) static void (*const vectors[16 + 82])(void) = {
    [0] = (void (*)(void))(&__StackTop),
    [1] = Reset_Handler,
    [2] = Default_Handler,  /* NMI */
    [3] = Default_Handler,  /* HardFault */
    [4] = Default_Handler,  /* MemManage */
    [5] = Default_Handler,  /* BusFault */
    [6] = Default_Handler,  /* UsageFault */
    [11] = Default_Handler, /* SVC */
    [14] = Default_Handler, /* PendSV */
    [15] = SysTick_Handler,
    IRQ(20) = CAN1_RX0_IRQHandler,
    IRQ(38) = USART2_IRQHandler,
};
