/* Upright firmware: text without printf (keeps newlib-nano's float
 * formatting out of the images). Internal to the app. */
#ifndef UPR_FMT_H
#define UPR_FMT_H

#include <stddef.h>
#include <stdint.h>

/** Append s to buf (capacity cap incl. the NUL), returning the new length. */
size_t upr_fmt_str(char *buf, size_t len, size_t cap, const char *s);

/** Append v with 4 decimals ("nan", "big" beyond 4e9), returning the new length. */
size_t upr_fmt_float(char *buf, size_t len, size_t cap, float v);

/** Append v in decimal, returning the new length. */
size_t upr_fmt_u32(char *buf, size_t len, size_t cap, uint32_t v);

/** strnlen, which C99 lacks. */
size_t upr_fmt_strnlen(const char *s, size_t max);

#endif
