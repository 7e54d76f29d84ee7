/* Upright firmware, STM32F4 port: vector table and reset (FPU first). */
#include <stdint.h>

extern uint32_t __etext, __data_start__, __data_end__, __bss_start__, __bss_end__, __StackTop;
void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void);
void CAN1_RX0_IRQHandler(void);
void USART2_IRQHandler(void);

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
    __asm volatile(
        "ldr r0, =0xE000ED88\n" /* CPACR: CP10, CP11 full access before any float code */
        "ldr r1, [r0]\n"
        "orr r1, r1, #(0xF << 20)\n"
        "str r1, [r0]\n"
        "dsb\n"
        "isb\n"
        "ldr r0, =__etext\n"
        "ldr r1, =__data_start__\n"
        "ldr r2, =__data_end__\n"
        "1: cmp r1, r2\n"
        "ittt lt\n"
        "ldrlt r3, [r0], #4\n"
        "strlt r3, [r1], #4\n"
        "blt 1b\n"
        "ldr r1, =__bss_start__\n"
        "ldr r2, =__bss_end__\n"
        "movs r3, #0\n"
        "2: cmp r1, r2\n"
        "itt lt\n"
        "strlt r3, [r1], #4\n"
        "blt 2b\n"
        "bl main\n"
        "3: b 3b\n");
}

void Default_Handler(void)
{
    for (;;) {
    }
}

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
