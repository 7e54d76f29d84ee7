/*
 * Upright firmware, mps2-an386 port (QEMU's Cortex-M4 MPS2 board): startup.
 * Vector table, Reset_Handler (FPU on first, then .data/.bss, then main) and
 * default handlers. Memory: code in SSRAM1 at 0x00000000, data in SSRAM2 at
 * 0x20000000 (linker.ld).
 */
#include <stdint.h>

extern uint32_t __etext, __data_start__, __data_end__, __bss_start__, __bss_end__, __StackTop;
int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void HardFault_Handler(void);
void SysTick_Handler(void);

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
    /* The FPU must be enabled (CPACR CP10/CP11 full access) before the first
     * float instruction, or the core locks up. Done in assembly so that no
     * compiled code runs before it. */
    __asm volatile(
        "ldr r0, =0xE000ED88\n"
        "ldr r1, [r0]\n"
        "orr r1, r1, #(0xF << 20)\n"
        "str r1, [r0]\n"
        "dsb\n"
        "isb\n"
        /* copy .data from its load address, zero .bss */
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

void HardFault_Handler(void)
{
    for (;;) {
    }
}

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16 + 32])(void) = {
    (void (*)(void))(&__StackTop),
    Reset_Handler,
    Default_Handler,   /* NMI */
    HardFault_Handler,
    Default_Handler,   /* MemManage */
    Default_Handler,   /* BusFault */
    Default_Handler,   /* UsageFault */
    0, 0, 0, 0,
    Default_Handler,   /* SVC */
    Default_Handler,   /* DebugMon */
    0,
    Default_Handler,   /* PendSV */
    SysTick_Handler,
};
