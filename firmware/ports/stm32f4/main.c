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
 *   IWDG    the independent watchdog, LSI 32 kHz / 4, reloaded 80 counts: a
 *           loop that stops for 10 ms resets the chip (the motor output goes
 *           to its reset state, off); fed only by the main loop
 * Both links are live; the app answers on the link a sample came from.
 *
 * Every wait on the hardware is bounded: a clock that never comes up, or a
 * CAN controller that never answers, is a port fault (FAULT, zero torque,
 * for good, with the reason in a STATUSTEXT), never a hang.
 *
 * UPR_PORT_EMULATED builds the image for QEMU's netduinoplus2 (STM32F405),
 * which models the core, SysTick, NVIC and the USARTs but not RCC, bxCAN or
 * the IWDG: that build does not touch them (QEMU clocks the core at 168 MHz
 * whatever RCC says) and speaks MAVLink on USART2 only. What the emulation
 * cannot show: the clock tree, CAN, the IWDG, real baud-rate error.
 */
#include <stddef.h>
#include <stdint.h>

#include "cortexm.h"
#include "stm32f4_regs.h"
#include "upr_hal.h"
#include "upr_node.h"

#define HCLK_HZ 168000000u
#define APB1_HZ 42000000u

static uint32_t g_can_tx_drops, g_can_rx_overruns, g_uart_overruns;

#ifdef UPR_PORT_EMULATED
#define EMULATED 1 /* QEMU netduinoplus2: RCC, bxCAN and the IWDG are not modelled */
#else
#define EMULATED 0
#endif

#define WAIT_LOOPS 2000000u /* some 50 ms at 168 MHz, far beyond any datasheet start-up time */

/* Wait until (reg & mask) == want, at most WAIT_LOOPS reads. */
static int wait_for(const volatile uint32_t *reg, uint32_t mask, uint32_t want)
{
    uint32_t n;
    for (n = 0u; n < WAIT_LOOPS; n++) {
        if ((*reg & mask) == want) {
            return 1;
        }
    }
    return 0;
}

#define IWDG_KR  REG(0x40003000u)
#define IWDG_PR  REG(0x40003004u)
#define IWDG_RLR REG(0x40003008u)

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

/* NULL when the clock tree is up; otherwise what did not come up. */
static const char *clock_init(void)
{
    RCC_CR |= RCC_CR_HSEON;
    if (!wait_for(&RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY)) {
        return "port: HSE crystal never ready";
    }
    /* PLL: M 8, N 336, P 2 (168 MHz), Q 7 (48 MHz), source HSE */
    RCC_PLLCFGR = 8u | (336u << 6) | (1u << 22) | (7u << 24); /* PLLP bits 0 = /2 */
    RCC_CR |= RCC_CR_PLLON;
    if (!wait_for(&RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY)) {
        return "port: PLL never locked";
    }
    FLASH_ACR = 5u | (1u << 8) | (1u << 9) | (1u << 10); /* 5 wait states, prefetch, I and D cache */
    RCC_CFGR = (5u << 10) | (4u << 13) | 2u;             /* APB1 /4, APB2 /2, SYSCLK = PLL */
    if (!wait_for(&RCC_CFGR, 3u << 2, 2u << 2)) {
        return "port: SYSCLK never switched to the PLL";
    }
    return NULL;
}

static void iwdg_start(void)
{
    IWDG_KR = 0xCCCCu; /* start: from here on it cannot be stopped */
    IWDG_KR = 0x5555u; /* unlock PR and RLR */
    IWDG_PR = 0u;      /* LSI / 4: 8 kHz */
    IWDG_RLR = 80u;    /* 10 ms */
    IWDG_KR = 0xAAAAu;
}

static void iwdg_feed(void)
{
    IWDG_KR = 0xAAAAu;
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

/* NULL when the controller is running; otherwise what it did not do. */
static const char *can1_init(void)
{
    RCC_AHB1ENR |= RCC_AHB1ENR_GPIOB;
    RCC_APB1ENR |= RCC_APB1ENR_CAN1;
    gpio_af(GPIOB_BASE, 8u, 9u);
    gpio_af(GPIOB_BASE, 9u, 9u);
    CAN_MCR = CAN_MCR_INRQ | CAN_MCR_ABOM | CAN_MCR_TXFP; /* init mode, auto bus-off recovery, FIFO tx order */
    if (!wait_for(&CAN_MSR, CAN_MSR_INAK, CAN_MSR_INAK)) {
        return "port: bxCAN never entered init mode";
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
    if (!wait_for(&CAN_MSR, CAN_MSR_INAK, 0u)) {
        return "port: bxCAN never left init mode (bus not idle?)";
    }
    return NULL;
}

/* The controller's error state from ESR: BOFF bit 2, EPVF bit 1. */
static upr_can_bus_t can1_state(void)
{
    const uint32_t esr = CAN_ESR;
    return (esr & 4u) ? UPR_CAN_BUS_OFF : (esr & 2u) ? UPR_CAN_ERROR_PASSIVE : UPR_CAN_ERROR_ACTIVE;
}

int main(void)
{
    static upr_node_t node;
    upr_app_t *app = &node.app;
    upr_app_cfg_t cfg = upr_app_default_cfg();
    const char *fault = EMULATED ? NULL : clock_init();
    cortexm_systick_start(HCLK_HZ);
    usart2_init();
    if (!EMULATED && fault == NULL) {
        fault = can1_init();
    }
    upr_node_init(&node, &cfg);
    /* cppcheck-suppress knownConditionTrueFalse ; always NULL only in the emulator build */
    if (fault != NULL) {
        upr_app_port_fault(app, fault); /* zero torque for good; the links still answer and say why */
    }
    if (!EMULATED) {
        iwdg_start();
    }
    for (;;) {
        if (!EMULATED) {
            iwdg_feed(); /* fed only by the live loop */
            upr_app_can_bus_state(app, can1_state());
        }
        while (g_uart_tail != g_uart_head) {
            uint8_t buf[64];
            size_t n = 0;
            while (n < sizeof buf && g_uart_tail != g_uart_head) {
                buf[n++] = g_uart_ring[g_uart_tail];
                g_uart_tail = (g_uart_tail + 1u) % UART_RING;
            }
            upr_link_mav_rx(&node.mav, buf, n);
        }
        while (g_can_tail != g_can_head) {
            const volatile can_rx_t *m = &g_can_ring[g_can_tail];
            uint8_t d[8];
            unsigned i;
            for (i = 0; i < 8u; i++) {
                d[i] = m->data[i];
            }
            upr_link_can_rx(&node.can, m->id, d, m->dlc);
            g_can_tail = (g_can_tail + 1u) % CAN_RING;
        }
        upr_app_poll(app);
    }
}
