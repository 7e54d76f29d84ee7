/* Shared by the Cortex-M ports (M4F and M0): reset and the SysTick time base. */
#include "cortexm.h"

#define SYST_CSR       (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR       (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR       (*(volatile uint32_t *)0xE000E018u)
#define SCB_ICSR       (*(volatile uint32_t *)0xE000ED04u)
#define ICSR_PENDSTSET (1u << 26)

int main(void);

void cortexm_reset_c(void);
/* the linker script's symbols, named by the toolchain's convention */
/* NOLINTBEGIN(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp) */
extern uint32_t __etext[], __data_start__[], __data_end__[], __bss_start__[], __bss_end__[];
/* NOLINTEND(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp) */

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
#if defined(__ARM_FP)
    /* The FPU must be enabled (CPACR CP10/CP11 full access) before the first
     * float instruction, or the core locks up: done in assembly so that no
     * compiled code runs before it. */
    __asm volatile("ldr r0, =0xE000ED88\n"
                   "ldr r1, [r0]\n"
                   "orr r1, r1, #(0xF << 20)\n"
                   "str r1, [r0]\n"
                   "dsb\n"
                   "isb\n");
#endif
    __asm volatile("b cortexm_reset_c\n");
}

/* .data copied from its load address, .bss zeroed (symbols from each port's
 * linker.ld), then main. Plain C, for ARMv6-M (Thumb-1) as for ARMv7E-M;
 * integer copies only, so no float register is touched before the FPU is on. */
__attribute__((noreturn)) void cortexm_reset_c(void)
{
    /* sizes from the symbols' addresses: the linker's symbols are distinct
     * objects to C, so their pointers are not compared */
    const uint32_t n_data = (uint32_t)(((uintptr_t)__data_end__ - (uintptr_t)__data_start__) / 4u);
    const uint32_t n_bss = (uint32_t)(((uintptr_t)__bss_end__ - (uintptr_t)__bss_start__) / 4u);
    uint32_t i;
    for (i = 0u; i < n_data; i++) {
        __data_start__[i] = __etext[i];
    }
    for (i = 0u; i < n_bss; i++) {
        __bss_start__[i] = 0u;
    }
    (void)main();
    for (;;) {
    }
}

void Default_Handler(void)
{
    for (;;) {
    }
}

static volatile uint32_t g_ms;
static uint32_t g_ticks_per_us;

void SysTick_Handler(void)
{
    g_ms++;
}

void cortexm_systick_start(uint32_t core_hz)
{
    g_ticks_per_us = core_hz / 1000000u;
    SYST_RVR = core_hz / 1000u - 1u;
    SYST_CVR = 0u;
    SYST_CSR = 7u; /* processor clock, interrupt, enable */
}

uint32_t cortexm_time_us(void)
{
    static uint32_t last;
    uint32_t ms, cvr, pending, t;
    do { /* a consistent (ms, counter) pair across a tick */
        ms = g_ms;
        cvr = SYST_CVR;
        pending = SCB_ICSR & ICSR_PENDSTSET;
    } while (ms != g_ms);
    if (pending && cvr > SYST_RVR / 2u) {
        ms++; /* the counter reloaded but its interrupt has not run yet */
    }
    t = ms * 1000u + (SYST_RVR - cvr) / g_ticks_per_us;
    if ((int32_t)(t - last) < 0) {
        t = last; /* never backwards: the app's timeouts use differences */
    }
    last = t;
    return t;
}
