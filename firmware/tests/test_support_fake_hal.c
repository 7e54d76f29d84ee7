#include "fake_hal.h"

#include <string.h>

#include "upr_hal.h"

fake_hal_t g_hal;

void fake_hal_reset(void)
{
    memset(&g_hal, 0, sizeof g_hal);
    g_hal.now_us = 1000000u;
}

uint32_t upr_hal_time_us(void)
{
    return g_hal.now_us;
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    if (g_hal.nframes < FAKE_MAX_FRAMES) {
        fake_frame_t *f = &g_hal.frames[g_hal.nframes++];
        f->id = id;
        f->dlc = dlc;
        memcpy(f->data, data, dlc);
    }
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    size_t n = len;
    if (g_hal.nserial + n > FAKE_MAX_SERIAL) {
        n = FAKE_MAX_SERIAL - g_hal.nserial;
    }
    memcpy(&g_hal.serial[g_hal.nserial], data, n);
    g_hal.nserial += n;
}

void upr_hal_motor_torque(float tau_nm)
{
    const float a = tau_nm < 0.0f ? -tau_nm : tau_nm;
    g_hal.motor_nm = tau_nm;
    g_hal.motor_calls++;
    if (!(tau_nm == tau_nm) || a > 3.4e38f) {
        g_hal.motor_nonfinite = 1;
    } else if (a > g_hal.motor_max_abs) {
        g_hal.motor_max_abs = a;
    }
}
