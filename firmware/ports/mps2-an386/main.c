/*
 * Upright firmware, mps2-an386 port: the control task on QEMU's Cortex-M4.
 * MAVLink on UART0 (CMSDK APB UART at 0x40004000), SysTick at 1 kHz as the
 * time base (25 MHz core clock). Lockstep: one torque reply per sample.
 * Run: qemu-system-arm -M mps2-an386 -nographic -kernel upright_fw_mps2-an386.elf
 *        -serial tcp:127.0.0.1:PORT,server=on,wait=on,nodelay=on
 *
 * Hardware watchdog: the CMSDK APB watchdog (0x40008000, clocked at the core
 * clock, its interrupt wired to NMI by the board), fed by the main loop only.
 * A loop that stops for WDOG_MS takes the NMI: the motor command is zeroed and
 * a STATUSTEXT says how long after the last feed; WDOG_MS later still, the
 * watchdog resets the chip. The test image (UPR_PORT_SIM_CLOCK) also takes a
 * test command, UPR_TEST_CMD_HANG, that stops the loop (interrupts still on).
 */
#include <stddef.h>
#include <stdint.h>

#include "cortexm.h"
#include "upr_hal.h"
#include "upr_link_mav.h" /* MAVLink alone: the image holds no CAN code */

#define SYSCLK_HZ 25000000u

typedef struct {
    volatile uint32_t DATA;
    volatile uint32_t STATE; /* bit0 TX full, bit1 RX full, bit2/3 overrun */
    volatile uint32_t CTRL;  /* bit0 TX enable, bit1 RX enable */
    volatile uint32_t INTSTATUS;
    volatile uint32_t BAUDDIV;
} cmsdk_uart_t;

#define UART0 ((cmsdk_uart_t *)0x40004000u)
static uint32_t g_uart_overruns;

typedef struct {
    volatile uint32_t LOAD;
    volatile uint32_t VALUE;
    volatile uint32_t CTRL;   /* bit0 INTEN, bit1 RESEN */
    volatile uint32_t INTCLR; /* any write: clear the interrupt and reload */
    volatile uint32_t RIS;
    volatile uint32_t MIS;
} cmsdk_wdog_t;

#define WDOG              ((cmsdk_wdog_t *)0x40008000u)
#define WDOG_LOCK         (*(volatile uint32_t *)0x40008C00u)
#define WDOG_UNLOCK_KEY   0x1ACCE551u
#define WDOG_MS           10u
#define UPR_TEST_CMD_HANG 0xF0u

static volatile uint32_t g_last_feed_us;

static void wdog_start(void)
{
    WDOG_LOCK = WDOG_UNLOCK_KEY;
    WDOG->LOAD = SYSCLK_HZ / 1000u * WDOG_MS;
    WDOG->CTRL = 3u; /* interrupt (NMI) at the first expiry, reset at the second */
    WDOG_LOCK = 0u;
}

static void wdog_feed(void)
{
    WDOG_LOCK = WDOG_UNLOCK_KEY;
    WDOG->INTCLR = 1u;
    WDOG_LOCK = 0u;
    g_last_feed_us = cortexm_time_us();
}

static void uart_write_raw(const uint8_t *data, uint16_t len)
{
    uint16_t i;
    for (i = 0; i < len; i++) {
        while (UART0->STATE & 1u) {
        }
        UART0->DATA = data[i];
    }
}

/* The loop stopped feeding the watchdog: zero the motor, say so once, and
 * wait for the reset. Its own MAVLink buffers: the main loop may have been
 * stopped in the middle of its own. */
void NMI_Handler(void)
{
    static mavlink_message_t msg;
    static mavlink_status_t st;
    static bool said;
    upr_hal_motor_torque(0.0f);
    if (!said) {
        static uint8_t buf[MAVLINK_MAX_PACKET_LEN];
        char text[50] = "HW WATCHDOG: torque 0, us after feed ";
        uint32_t us = cortexm_time_us() - g_last_feed_us;
        size_t n = 37u;
        char digits[10];
        size_t k = 0u;
        do {
            digits[k++] = (char)('0' + us % 10u);
            us /= 10u;
        } while (us != 0u && k < sizeof digits);
        while (k > 0u && n < sizeof text - 1u) {
            text[n++] = digits[--k];
        }
        said = true;
        (void)mavlink_msg_statustext_pack_status(1u, 1u, &st, &msg, MAV_SEVERITY_CRITICAL, text, 0u, 0u);
        uart_write_raw(buf, mavlink_msg_to_send_buffer(buf, &msg));
    }
    WDOG_LOCK = WDOG_UNLOCK_KEY;
    WDOG->CTRL = 2u; /* keep the reset armed, stop the interrupt: the next expiry resets */
    WDOG_LOCK = 0u;
    for (;;) {
    }
}

#ifdef UPR_PORT_SIM_CLOCK
static void test_command(uint8_t cmd)
{
    if (cmd == UPR_TEST_CMD_HANG) {
        for (;;) { /* a stuck control loop: interrupts still run, the watchdog is not fed */
        }
    }
}
#endif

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
    static upr_link_mav_t mav;
    upr_app_cfg_t cfg = upr_app_default_cfg();
#ifdef UPR_PORT_SIM_CLOCK
    cfg.sim_clock = true; /* a test image: time from UPR_SIM_TICK (lockstep fault scenarios in PIL) */
    cfg.on_unknown_command = test_command;
#endif
    UART0->BAUDDIV = SYSCLK_HZ / 921600u;
    UART0->CTRL = 3u;
    cortexm_systick_start(SYSCLK_HZ);
    upr_app_init(&app, &cfg);
    upr_link_mav_init(&mav, &app, 1u, 1u);
    wdog_start();
    for (;;) {
        wdog_feed(); /* fed only by the live loop */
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
            upr_link_mav_rx(&mav, buf, n);
        }
        upr_app_poll(&app);
    }
}
