/* ARM semihosting (bkpt 0xAB), the two calls the benchmark needs: write a
 * string to the host's console and stop the emulator. QEMU runs with
 * -semihosting-config enable=on,target=native. */
#ifndef UPR_BENCH_SEMIHOST_H
#define UPR_BENCH_SEMIHOST_H

static inline int semihost_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static inline void semihost_puts(const char *s)
{
    (void)semihost_call(0x04, s); /* SYS_WRITE0 */
}

__attribute__((noreturn)) static inline void semihost_exit(int ok)
{
    /* SYS_EXIT with ADP_Stopped_ApplicationExit (status 0) or
     * ADP_Stopped_RunTimeErrorUnknown (status 1). */
    (void)semihost_call(0x18, (const void *)(ok ? 0x20026u : 0x20023u));
    for (;;) {
    }
}
#endif
