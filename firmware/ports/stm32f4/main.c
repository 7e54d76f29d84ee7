/*
 * Upright firmware, STM32F4 port (STM32F407, e.g. the F4 Discovery board with
 * an 8 MHz crystal). Register-level drivers, no vendor library:
 *   clock   HSE 8 MHz -> PLL 168 MHz; APB1 42 MHz
 *   bxCAN1  PB8 RX / PB9 TX, 1 Mbit/s (BRP 3, 11 + 2 tq, sample point 85.7 %),
 *           FIFO0 interrupt into a ring; all ids accepted in hardware so that
 *           the app sees and counts unknown ones
 *   USART2  PA2 TX / PA3 RX, 921600 baud 8N1 (OVER8, BRR 5 + 6/8: 0.9 % low),
 *           RX interrupt into a ring, TX polled
 *   SysTick 1 kHz time base
 * Both links are live; the app answers on the link a sample came from.
 * Built by `make cross`; it is not run here (no board on this machine).
 */
#include <stddef.h>
#include <stdint.h>

#include "cortexm.h"
#include "stm32f4_regs.h"
#include "upr_app.h"
#include "upr_hal.h"

#define HCLK_HZ 168000000u
#define APB1_HZ 42000000u

static uint32_t g_can_tx_drops, g_can_rx_overruns, g_uart_overruns;

/* Single-producer (ISR) single-consumer (main) rings. */
#define UART_RING 1024u
static volatile uint8_t g_uart_ring[UART_RING];
static volatile uint32_t g_uart_head, g_uart_tail;

typedef struct {
    uint32_t id;
    uint8_t dlc;
    uint8_t data[8];
} can_rx_t;
#define CAN_RING 64u
static volatile can_rx_t g_can_ring[CAN_RING];
static volatile uint32_t g_can_head, g_can_tail;

uint32_t upr_hal_time_us(void)
{
    return cortexm_time_us();
}

void USART2_IRQHandler(void);
void USART2_IRQHandler(void)
{
    const uint32_t sr = USART2_SR;
    if (sr & (USART_SR_RXNE | USART_SR_ORE)) {
        const uint8_t c = (uint8_t)USART2_DR; /* reading DR also clears ORE */
        const uint32_t next = (g_uart_head + 1u) % UART_RING;
        if (sr & USART_SR_ORE) {
            g_uart_overruns++;
        }
        if (next != g_uart_tail) {
            g_uart_ring[g_uart_head] = c;
            g_uart_head = next;
        } else {
            g_uart_overruns++;
        }
    }
}

void CAN1_RX0_IRQHandler(void);
void CAN1_RX0_IRQHandler(void)
{
    while (CAN_RF0R & CAN_RF0R_FMP0) {
        const uint32_t ri = CAN_RI0R;
        const uint32_t next = (g_can_head + 1u) % CAN_RING;
        if (next != g_can_tail) {
            volatile can_rx_t *m = &g_can_ring[g_can_head];
            const uint32_t lo = CAN_RDL0R, hi = CAN_RDH0R;
            unsigned i;
            /* extended or remote frames go to the app as an id it does not know */
            m->id = (ri & (CAN_RI0R_IDE | CAN_RI0R_RTR)) ? 0xFFFFFFFFu : (ri >> 21) & 0x7FFu;
            m->dlc = (uint8_t)(CAN_RDT0R & 0xFu);
            for (i = 0; i < 4u; i++) {
                m->data[i] = (uint8_t)(lo >> (8u * i));
                m->data[4u + i] = (uint8_t)(hi >> (8u * i));
            }
            g_can_head = next;
        } else {
            g_can_rx_overruns++;
        }
        CAN_RF0R = CAN_RF0R_RFOM0; /* release the mailbox */
    }
    if (CAN_RF0R & CAN_RF0R_FOVR0) {
        g_can_rx_overruns++;
        CAN_RF0R = CAN_RF0R_FOVR0;
    }
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    const uint32_t tsr = CAN_TSR;
    unsigned mb;
    for (mb = 0; mb < 3u; mb++) {
        if (tsr & (CAN_TSR_TME0 << mb)) {
            break;
        }
    }
    if (mb == 3u) {
        g_can_tx_drops++; /* all three mailboxes busy: drop, never block the control loop */
        return;
    }
    CAN_TDTR(mb) = dlc & 0xFu;
    CAN_TDLR(mb) = (uint32_t)data[0] | ((uint32_t)data[1] << 8) | ((uint32_t)data[2] << 16) | ((uint32_t)data[3] << 24);
    CAN_TDHR(mb) = (uint32_t)data[4] | ((uint32_t)data[5] << 8) | ((uint32_t)data[6] << 16) | ((uint32_t)data[7] << 24);
    CAN_TIR(mb) = ((uint32_t)(id & 0x7FFu) << 21) | CAN_TIR_TXRQ;
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    size_t i;
    for (i = 0; i < len; i++) {
        while (!(USART2_SR & USART_SR_TXE)) {
        }
        USART2_DR = data[i];
    }
}

void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm; /* the motor driver of your robot goes here (PWM or a driver's CAN frame) */
}

static void clock_init(void)
{
    RCC_CR |= RCC_CR_HSEON;
    while (!(RCC_CR & RCC_CR_HSERDY)) {
    }
    /* PLL: M 8, N 336, P 2 (168 MHz), Q 7 (48 MHz), source HSE */
    RCC_PLLCFGR = 8u | (336u << 6) | (1u << 22) | (7u << 24); /* PLLP bits 0 = /2 */
    RCC_CR |= RCC_CR_PLLON;
    while (!(RCC_CR & RCC_CR_PLLRDY)) {
    }
    FLASH_ACR = 5u | (1u << 8) | (1u << 9) | (1u << 10); /* 5 wait states, prefetch, I and D cache */
    RCC_CFGR = (5u << 10) | (4u << 13) | 2u;             /* APB1 /4, APB2 /2, SYSCLK = PLL */
    while (((RCC_CFGR >> 2) & 3u) != 2u) {
    }
}

static void gpio_af(uint32_t base, unsigned pin, unsigned af)
{
    GPIO_MODER(base) = (GPIO_MODER(base) & ~(3u << (2u * pin))) | (2u << (2u * pin));
    GPIO_OSPEEDR(base) |= 3u << (2u * pin);
    if (pin < 8u) {
        GPIO_AFRL(base) = (GPIO_AFRL(base) & ~(0xFu << (4u * pin))) | ((uint32_t)af << (4u * pin));
    } else {
        GPIO_AFRH(base) = (GPIO_AFRH(base) & ~(0xFu << (4u * (pin - 8u)))) | ((uint32_t)af << (4u * (pin - 8u)));
    }
}

static void usart2_init(void)
{
    RCC_AHB1ENR |= RCC_AHB1ENR_GPIOA;
    RCC_APB1ENR |= RCC_APB1ENR_USART2;
    gpio_af(GPIOA_BASE, 2u, 7u);
    gpio_af(GPIOA_BASE, 3u, 7u);
    /* OVER8: baud = 42 MHz / (8 * (5 + 6/8)) = 913043 (0.9 % below 921600) */
    USART2_BRR = (5u << 4) | 6u;
    USART2_CR1 = USART_CR1_OVER8 | USART_CR1_TE | USART_CR1_RE | USART_CR1_RXNEIE | USART_CR1_UE;
    NVIC_ISER(IRQ_USART2 / 32u) = 1u << (IRQ_USART2 % 32u);
}

static void can1_init(void)
{
    RCC_AHB1ENR |= RCC_AHB1ENR_GPIOB;
    RCC_APB1ENR |= RCC_APB1ENR_CAN1;
    gpio_af(GPIOB_BASE, 8u, 9u);
    gpio_af(GPIOB_BASE, 9u, 9u);
    CAN_MCR = CAN_MCR_INRQ | CAN_MCR_ABOM | CAN_MCR_TXFP; /* init mode, auto bus-off recovery, FIFO tx order */
    while (!(CAN_MSR & CAN_MSR_INAK)) {
    }
    /* 1 Mbit/s at 42 MHz: BRP 3 -> 14 tq: SYNC 1 + BS1 11 + BS2 2, SJW 1 */
    CAN_BTR = ((2u - 1u) << 20) | ((11u - 1u) << 16) | (3u - 1u); /* SJW bits 0 = 1 tq */
    /* filter 0: 32-bit mask mode, mask 0 (accept all), to FIFO0 */
    CAN_FMR |= CAN_FMR_FINIT;
    CAN_FM1R &= ~1u;
    CAN_FS1R |= 1u;
    CAN_FFA1R &= ~1u;
    CAN_F0R1 = 0u;
    CAN_F0R2 = 0u;
    CAN_FA1R |= 1u;
    CAN_FMR &= ~CAN_FMR_FINIT;
    CAN_IER = CAN_IER_FMPIE0;
    NVIC_ISER(IRQ_CAN1_RX0 / 32u) = 1u << (IRQ_CAN1_RX0 % 32u);
    CAN_MCR &= ~CAN_MCR_INRQ;
    while (CAN_MSR & CAN_MSR_INAK) {
    }
}

int main(void)
{
    static upr_app_t app;
    upr_app_cfg_t cfg = upr_app_default_cfg();
    clock_init();
    cortexm_systick_start(HCLK_HZ);
    usart2_init();
    can1_init();
    upr_app_init(&app, &cfg);
    for (;;) {
        while (g_uart_tail != g_uart_head) {
            uint8_t buf[64];
            size_t n = 0;
            while (n < sizeof buf && g_uart_tail != g_uart_head) {
                buf[n++] = g_uart_ring[g_uart_tail];
                g_uart_tail = (g_uart_tail + 1u) % UART_RING;
            }
            upr_app_serial_rx(&app, buf, n);
        }
        while (g_can_tail != g_can_head) {
            const volatile can_rx_t *m = &g_can_ring[g_can_tail];
            uint8_t d[8];
            unsigned i;
            for (i = 0; i < 8u; i++) {
                d[i] = m->data[i];
            }
            upr_app_can_rx(&app, m->id, d, m->dlc);
            g_can_tail = (g_can_tail + 1u) % CAN_RING;
        }
        upr_app_poll(&app);
    }
}
