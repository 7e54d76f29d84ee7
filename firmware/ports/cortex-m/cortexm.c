/* Shared by the Cortex-M4F ports: reset and the SysTick time base. */
#include "cortexm.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)
#define ICSR_PENDSTSET (1u << 26)

int main(void);

__attribute__((naked, noreturn)) void Reset_Handler(void)
{
    /* The FPU must be enabled (CPACR CP10/CP11 full access) before the first
     * float instruction, or the core locks up: done in assembly so that no
     * compiled code runs before it. Then .data is copied from its load
     * address and .bss zeroed (symbols from each port's linker.ld). */
    __asm volatile(
        "ldr r0, =0xE000ED88\n"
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
