/*
 * Upright firmware, mps2-an386 port: the control task on QEMU's Cortex-M4.
 * MAVLink on UART0 (CMSDK APB UART at 0x40004000), SysTick at 1 kHz as the
 * time base (25 MHz core clock). Lockstep: one torque reply per sample.
 * Run: qemu-system-arm -M mps2-an386 -nographic -kernel upright_fw_mps2-an386.elf
 *        -serial tcp:127.0.0.1:PORT,server=on,wait=on,nodelay=on
 */
#include <stddef.h>
#include <stdint.h>

#include "cortexm.h"
#include "upr_app.h"
#include "upr_hal.h"

#define SYSCLK_HZ 25000000u

typedef struct {
    volatile uint32_t DATA;
    volatile uint32_t STATE;   /* bit0 TX full, bit1 RX full, bit2/3 overrun */
    volatile uint32_t CTRL;    /* bit0 TX enable, bit1 RX enable */
    volatile uint32_t INTSTATUS;
    volatile uint32_t BAUDDIV;
} cmsdk_uart_t;

#define UART0 ((cmsdk_uart_t *)0x40004000u)
static uint32_t g_uart_overruns;

uint32_t upr_hal_time_us(void)
{
    return cortexm_time_us();
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    (void)id; /* this board has no CAN: the app talks MAVLink here */
    (void)data;
    (void)dlc;
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    size_t i;
    for (i = 0; i < len; i++) {
        while (UART0->STATE & 1u) {
        }
        UART0->DATA = data[i];
    }
}

void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm; /* no motor: the rig takes UPR_TORQUE from the link */
}

int main(void)
{
    static upr_app_t app;
    upr_app_cfg_t cfg = upr_app_default_cfg();
#ifdef UPR_PORT_SIM_CLOCK
    cfg.sim_clock = true; /* a test image: time from UPR_SIM_TICK (lockstep fault scenarios in PIL) */
#endif
    UART0->BAUDDIV = SYSCLK_HZ / 921600u;
    UART0->CTRL = 3u;
    cortexm_systick_start(SYSCLK_HZ);
    upr_app_init(&app, &cfg);
    for (;;) {
        uint8_t buf[64];
        size_t n = 0;
        while (n < sizeof buf && (UART0->STATE & 2u)) {
            buf[n++] = (uint8_t)UART0->DATA;
        }
        if (UART0->STATE & 0xCu) {
            g_uart_overruns++;
            UART0->STATE = 0xCu; /* write 1 to clear */
        }
        if (n > 0) {
            upr_app_serial_rx(&app, buf, n);
        }
        upr_app_poll(&app);
    }
}
