/*
 * Upright firmware, micro:bit port: the fixed-point control task on the
 * nRF51822's Cortex-M0 (ARMv6-M, the instruction set of the M0+ in small
 * motor drivers), as QEMU's microbit machine models it. MAVLink on the
 * UART (0x40002000, polled), SysTick as the time base (16 MHz core clock).
 * Lockstep: one torque reply per sample.
 * Run: qemu-system-arm -M microbit -nographic -kernel upright_fw_microbit.elf
 *        -serial tcp:127.0.0.1:PORT,server=on,wait=on,nodelay=on
 *
 * What the emulation cannot cover: QEMU 7.2 models no nRF51 watchdog (WDT)
 * and no clock tree, so this port starts no hardware watchdog (a board
 * build would start the WDT at 10 ms and feed it from the loop, as the
 * mps2 and STM32 ports do) and takes the core clock as 16 MHz. The UART's
 * baud rate is not modelled either; on hardware, set BAUDRATE for the link.
 */
#include <stddef.h>
#include <stdint.h>

#include "cortexm.h"
#include "upr_hal.h"
#include "upr_link_mav.h" /* MAVLink alone: the image holds no CAN code */

#define SYSCLK_HZ 16000000u

/* nRF51 UART registers (nRF51 Series Reference Manual, "UART"). */
#define UART_BASE          0x40002000u
#define UART_REG(off)      (*(volatile uint32_t *)(UART_BASE + (off)))
#define UART_TASKS_STARTRX UART_REG(0x000u)
#define UART_TASKS_STARTTX UART_REG(0x008u)
#define UART_EVENTS_RXDRDY UART_REG(0x108u)
#define UART_EVENTS_TXDRDY UART_REG(0x11Cu)
#define UART_EVENTS_ERROR  UART_REG(0x124u)
#define UART_ERRORSRC      UART_REG(0x480u)
#define UART_ENABLE        UART_REG(0x500u)
#define UART_RXD           UART_REG(0x518u)
#define UART_TXD           UART_REG(0x51Cu)
#define UART_BAUDRATE      UART_REG(0x524u)
#define UART_ENABLE_ON     4u
#define UART_BAUD_1M       0x10000000u

static uint32_t g_uart_errors;

uint32_t upr_hal_time_us(void)
{
    return cortexm_time_us();
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    (void)id; /* the nRF51 has no CAN: the app talks MAVLink here */
    (void)data;
    (void)dlc;
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    size_t i;
    for (i = 0; i < len; i++) {
        /* one byte in flight: the next is written after TXDRDY (the model
         * drops a byte written while one is pending) */
        UART_EVENTS_TXDRDY = 0u;
        UART_TXD = data[i];
        while (UART_EVENTS_TXDRDY == 0u) {
        }
    }
}

void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm; /* no motor: the rig takes UPR_TORQUE from the link */
}

int main(void)
{
    static upr_app_t app;
    static upr_link_mav_t mav;
    upr_app_cfg_t cfg = upr_app_default_cfg();
#ifdef UPR_PORT_SIM_CLOCK
    cfg.sim_clock = true; /* a test image: time from UPR_SIM_TICK (lockstep fault scenarios in PIL) */
#endif
    UART_BAUDRATE = UART_BAUD_1M;
    UART_ENABLE = UART_ENABLE_ON;
    UART_TASKS_STARTRX = 1u;
    UART_TASKS_STARTTX = 1u;
    cortexm_systick_start(SYSCLK_HZ);
    upr_app_init(&app, &cfg);
    upr_link_mav_init(&mav, &app, 1u, 1u);
    for (;;) {
        uint8_t buf[64];
        size_t n = 0;
        /* clear the event before each read: reading RXD raises it again
         * while bytes remain */
        while (n < sizeof buf && UART_EVENTS_RXDRDY != 0u) {
            UART_EVENTS_RXDRDY = 0u;
            buf[n++] = (uint8_t)UART_RXD;
        }
        if (UART_EVENTS_ERROR != 0u) {
            g_uart_errors++;
            UART_EVENTS_ERROR = 0u;
            UART_ERRORSRC = UART_ERRORSRC; /* write 1 to clear what was read */
        }
        if (n > 0) {
            upr_link_mav_rx(&mav, buf, n);
        }
        upr_app_poll(&app);
    }
}
