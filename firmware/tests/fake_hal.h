/* A fake HAL for the firmware tests and fuzzers: a settable clock, and
 * captures of everything the app sends. */
#ifndef FAKE_HAL_H
#define FAKE_HAL_H
#include <stddef.h>
#include <stdint.h>

#define FAKE_MAX_FRAMES 4096
#define FAKE_MAX_SERIAL 65536

typedef struct {
    uint16_t id;
    uint8_t dlc;
    uint8_t data[8];
} fake_frame_t;

typedef struct {
    uint32_t now_us;
    fake_frame_t frames[FAKE_MAX_FRAMES];
    size_t nframes;
    uint8_t serial[FAKE_MAX_SERIAL];
    size_t nserial;
    float motor_nm;
    unsigned long motor_calls;
    float motor_max_abs;
    int motor_nonfinite;
} fake_hal_t;

extern fake_hal_t g_hal;
void fake_hal_reset(void);
#endif
