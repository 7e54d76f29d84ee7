/* The step benchmark's reset and vector table, for ARMv6-M and ARMv7E-M:
 * enable the FPU where there is one, copy .data, zero .bss, run main, and
 * leave QEMU through semihosting. No interrupt is enabled. */
#include <stdint.h>

#include "semihost.h"

int main(void);
void Reset_Handler(void);
void bench_reset_c(void);
void bench_fault(void);

extern uint32_t __StackTop;
extern uint32_t __etext[], __data_start__[], __data_end__[], __bss_start__[], __bss_end__[];

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16])(void) = {
    [0] = (void (*)(void))(&__StackTop),
    [1] = Reset_Handler,
    [2] = bench_fault, /* NMI */
    [3] = bench_fault, /* HardFault */
    [4] = bench_fault,
    [5] = bench_fault,
    [6] = bench_fault,
    [11] = bench_fault,
    [14] = bench_fault,
    [15] = bench_fault, /* SysTick: counts with its interrupt off */
};

__attribute__((naked)) void Reset_Handler(void)
{
#if defined(__ARM_FP)
    /* CPACR: CP10 and CP11 full access, before any float instruction. */
    __asm volatile("ldr r0, =0xE000ED88\n"
                   "ldr r1, [r0]\n"
                   "orr r1, r1, #(0xF << 20)\n"
                   "str r1, [r0]\n"
                   "dsb\n"
                   "isb\n");
#endif
    __asm volatile("b bench_reset_c\n");
}

void bench_reset_c(void)
{
    /* sizes from the linker symbols' addresses (distinct objects to C) */
    const uint32_t n_data = (uint32_t)(((uintptr_t)__data_end__ - (uintptr_t)__data_start__) / 4u);
    const uint32_t n_bss = (uint32_t)(((uintptr_t)__bss_end__ - (uintptr_t)__bss_start__) / 4u);
    uint32_t i;
    for (i = 0u; i < n_data; i++) {
        __data_start__[i] = __etext[i];
    }
    for (i = 0u; i < n_bss; i++) {
        __bss_start__[i] = 0u;
    }
    semihost_exit(main() == 0);
}

void bench_fault(void)
{
    semihost_puts("bench: FAULT (an exception was taken)\n");
    semihost_exit(0);
}
