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

/void bench_reset_c(void)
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

*void bench_reset_c(void)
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

Tvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

'void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

Avoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

6void bench_reset_c(void)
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

-void bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

Avoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

7void bench_reset_c(void)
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

Evoid bench_reset_c(void)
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

-void bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

:void bench_reset_c(void)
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

*void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

Fvoid bench_reset_c(void)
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

Pvoid bench_reset_c(void)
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

Uvoid bench_reset_c(void)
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

wvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

yvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

zvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

Qvoid bench_reset_c(void)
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

Evoid bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

Uvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

gvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

gvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

Nvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

*void bench_reset_c(void)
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

/void bench_reset_c(void)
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

#void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

<void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

>void bench_reset_c(void)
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

#void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

Hvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

3void bench_reset_c(void)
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

2void bench_reset_c(void)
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

_void bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

Svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

Tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

;void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

3void bench_reset_c(void)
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

2void bench_reset_c(void)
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

_void bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

[void bench_reset_c(void)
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

]void bench_reset_c(void)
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

,void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

[void bench_reset_c(void)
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

]void bench_reset_c(void)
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

,void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

[void bench_reset_c(void)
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

]void bench_reset_c(void)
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

,void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

[void bench_reset_c(void)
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

]void bench_reset_c(void)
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

,void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

[void bench_reset_c(void)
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

]void bench_reset_c(void)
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

;void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

(void bench_reset_c(void)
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

(void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

"void bench_reset_c(void)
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

.void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

)void bench_reset_c(void)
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

,void bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

)void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

*void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

[void bench_reset_c(void)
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

1void bench_reset_c(void)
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

6void bench_reset_c(void)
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

]void bench_reset_c(void)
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

)void bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

=void bench_reset_c(void)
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

{void bench_reset_c(void)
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

[void bench_reset_c(void)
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

0void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

*void bench_reset_c(void)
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

)void bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

)void bench_reset_c(void)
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

(void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

Svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

Tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

1void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

Hvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

2void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

/void bench_reset_c(void)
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

*void bench_reset_c(void)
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

Nvoid bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

Ivoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

/void bench_reset_c(void)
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

[void bench_reset_c(void)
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

3void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

/void bench_reset_c(void)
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

*void bench_reset_c(void)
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

Hvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

Fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

/void bench_reset_c(void)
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

[void bench_reset_c(void)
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

4void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

5void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

6void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

1void bench_reset_c(void)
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

1void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

1void bench_reset_c(void)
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

4void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

1void bench_reset_c(void)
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

5void bench_reset_c(void)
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

]void bench_reset_c(void)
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

=void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

/void bench_reset_c(void)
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

*void bench_reset_c(void)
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

Svoid bench_reset_c(void)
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

yvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

Tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

:void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

wvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

/void bench_reset_c(void)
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

}void bench_reset_c(void)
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

;void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

(void bench_reset_c(void)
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

(void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

)void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

Hvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

{void bench_reset_c(void)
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

#void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

Avoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

Mvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

Fvoid bench_reset_c(void)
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

Pvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

/void bench_reset_c(void)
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

*void bench_reset_c(void)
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

Cvoid bench_reset_c(void)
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

Pvoid bench_reset_c(void)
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

Avoid bench_reset_c(void)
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

Cvoid bench_reset_c(void)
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

Rvoid bench_reset_c(void)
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

:void bench_reset_c(void)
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

Cvoid bench_reset_c(void)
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

Pvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

0void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

Cvoid bench_reset_c(void)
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

Pvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

1void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

,void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

yvoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

.void bench_reset_c(void)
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

*void bench_reset_c(void)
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

/void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

"void bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

0void bench_reset_c(void)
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

,void bench_reset_c(void)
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

=void bench_reset_c(void)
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

0void bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

Evoid bench_reset_c(void)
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

0void bench_reset_c(void)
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

0void bench_reset_c(void)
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

0void bench_reset_c(void)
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

Evoid bench_reset_c(void)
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

Dvoid bench_reset_c(void)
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

8void bench_reset_c(void)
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

8void bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

"void bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

0void bench_reset_c(void)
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

]void bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

"void bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

,void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

,void bench_reset_c(void)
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

#void bench_reset_c(void)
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

(void bench_reset_c(void)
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

0void bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

Fvoid bench_reset_c(void)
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

<void bench_reset_c(void)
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

<void bench_reset_c(void)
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

2void bench_reset_c(void)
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

0void bench_reset_c(void)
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

)void bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

"void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

1void bench_reset_c(void)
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

,void bench_reset_c(void)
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

[void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

0void bench_reset_c(void)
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

]void bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

"void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

"void bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

#void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

"void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

}void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

{void bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

3void bench_reset_c(void)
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

2void bench_reset_c(void)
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

_void bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

=void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

;void bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

3void bench_reset_c(void)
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

2void bench_reset_c(void)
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

_void bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

*void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

=void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

;void bench_reset_c(void)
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

wvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

<void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

)void bench_reset_c(void)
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

{void bench_reset_c(void)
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

*void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

+void bench_reset_c(void)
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

+void bench_reset_c(void)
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

=void bench_reset_c(void)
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

*void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

+void bench_reset_c(void)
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

+void bench_reset_c(void)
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

;void bench_reset_c(void)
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

}void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

=void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

rvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

;void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

<void bench_reset_c(void)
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

&void bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

_void bench_reset_c(void)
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

;void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

+void bench_reset_c(void)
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

+void bench_reset_c(void)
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

)void bench_reset_c(void)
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

{void bench_reset_c(void)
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

*void bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

=void bench_reset_c(void)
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

0void bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

;void bench_reset_c(void)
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

}void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

)void bench_reset_c(void)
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

=void bench_reset_c(void)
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

=void bench_reset_c(void)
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

0void bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

}void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

fvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

lvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

vvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

dvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

{void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

uvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

"void bench_reset_c(void)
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

bvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

:void bench_reset_c(void)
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

Fvoid bench_reset_c(void)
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

Avoid bench_reset_c(void)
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

Uvoid bench_reset_c(void)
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

Lvoid bench_reset_c(void)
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

Tvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

avoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

cvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

pvoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

wvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

avoid bench_reset_c(void)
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

kvoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

)void bench_reset_c(void)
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

\void bench_reset_c(void)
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

nvoid bench_reset_c(void)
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

"void bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

svoid bench_reset_c(void)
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

evoid bench_reset_c(void)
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

mvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

hvoid bench_reset_c(void)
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

ovoid bench_reset_c(void)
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

svoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

_void bench_reset_c(void)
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

evoid bench_reset_c(void)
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

xvoid bench_reset_c(void)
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

ivoid bench_reset_c(void)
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

tvoid bench_reset_c(void)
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

(void bench_reset_c(void)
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

0void bench_reset_c(void)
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

)void bench_reset_c(void)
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

;void bench_reset_c(void)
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

}void bench_reset_c(void)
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

