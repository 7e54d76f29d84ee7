/* Upright firmware: text without printf; see upr_fmt.h. */
#include "upr_fmt.h"

#include <stdint.h>

/* Append s to buf (capacity cap incl. NUL), returning the new length. */
size_t upr_fmt_str(char *buf, size_t len, size_t cap, const char *s)
{
    while (*s != '\0' && len + 1u < cap) {
        buf[len++] = *s++;
    }
    buf[len] = '\0';
    return len;
}

/* Append a float with 4 decimals (no printf: keeps newlib-nano's float
 * formatting out of the image). */
size_t upr_fmt_float(char *buf, size_t len, size_t cap, float v)
{
    char tmp[24];
    size_t n = 0u, i;
    uint32_t ip, fp;
    if (!(v == v)) {
        return upr_fmt_str(buf, len, cap, "nan");
    }
    if (v < 0.0f) {
        len = upr_fmt_str(buf, len, cap, "-");
        v = -v;
    }
    if (v > 4.0e9f) {
        return upr_fmt_str(buf, len, cap, "big");
    }
    ip = (uint32_t)v;
    fp = (uint32_t)((v - (float)ip) * 10000.0f + 0.5f);
    if (fp >= 10000u) {
        ip++;
        fp -= 10000u;
    }
    do {
        tmp[n++] = (char)('0' + ip % 10u);
        ip /= 10u;
    } while (ip != 0u && n < sizeof tmp);
    for (i = 0u; i < n && len + 1u < cap; i++) {
        buf[len++] = tmp[n - 1u - i];
    }
    if (len + 1u < cap) {
        buf[len++] = '.';
    }
    for (i = 1000u; i > 0u && len + 1u < cap; i /= 10u) {
        buf[len++] = (char)('0' + (fp / i) % 10u);
    }
    buf[len] = '\0';
    return len;
}

/* Append an unsigned integer in decimal. */
size_t upr_fmt_u32(char *buf, size_t len, size_t cap, uint32_t v)
{
    char tmp[10];
    size_t n = 0u;
    do {
        tmp[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    while (n > 0u && len + 1u < cap) {
        buf[len++] = tmp[--n];
    }
    buf[len] = '\0';
    return len;
}

/* strnlen, which C99 lacks. */
size_t upr_fmt_strnlen(const char *s, size_t max)
{
    size_t n = 0u;
    while (n < max && s[n] != '\0') {
        n++;
    }
    return n;
}
