/* The few STM32F407 registers this port uses, from RM0090 (no vendor headers:
 * none are packaged in the registries this project builds from). */
#ifndef STM32F4_REGS_H
#define STM32F4_REGS_H
#include <stdint.h>

#define REG(addr) (*(volatile uint32_t *)(addr))

/* RCC (RM0090 6.3) */
#define RCC_BASE           0x40023800u
#define RCC_CR             REG(RCC_BASE + 0x00u)
#define RCC_PLLCFGR        REG(RCC_BASE + 0x04u)
#define RCC_CFGR           REG(RCC_BASE + 0x08u)
#define RCC_AHB1ENR        REG(RCC_BASE + 0x30u)
#define RCC_APB1ENR        REG(RCC_BASE + 0x40u)
#define RCC_CR_HSEON       (1u << 16)
#define RCC_CR_HSERDY      (1u << 17)
#define RCC_CR_PLLON       (1u << 24)
#define RCC_CR_PLLRDY      (1u << 25)
#define RCC_AHB1ENR_GPIOA  (1u << 0)
#define RCC_AHB1ENR_GPIOB  (1u << 1)
#define RCC_APB1ENR_USART2 (1u << 17)
#define RCC_APB1ENR_CAN1   (1u << 25)

/* FLASH interface (RM0090 3.9) */
#define FLASH_ACR REG(0x40023C00u)

/* GPIO (RM0090 8.4) */
#define GPIOA_BASE      0x40020000u
#define GPIOB_BASE      0x40020400u
#define GPIO_MODER(b)   REG((b) + 0x00u)
#define GPIO_OSPEEDR(b) REG((b) + 0x08u)
#define GPIO_PUPDR(b)   REG((b) + 0x0Cu)
#define GPIO_AFRL(b)    REG((b) + 0x20u)
#define GPIO_AFRH(b)    REG((b) + 0x24u)

/* USART2 (RM0090 30.6) */
#define USART2_BASE      0x40004400u
#define USART2_SR        REG(USART2_BASE + 0x00u)
#define USART2_DR        REG(USART2_BASE + 0x04u)
#define USART2_BRR       REG(USART2_BASE + 0x08u)
#define USART2_CR1       REG(USART2_BASE + 0x0Cu)
#define USART_SR_ORE     (1u << 3)
#define USART_SR_RXNE    (1u << 5)
#define USART_SR_TXE     (1u << 7)
#define USART_CR1_RE     (1u << 2)
#define USART_CR1_TE     (1u << 3)
#define USART_CR1_RXNEIE (1u << 5)
#define USART_CR1_UE     (1u << 13)
#define USART_CR1_OVER8  (1u << 15)

/* bxCAN1 (RM0090 32.9) */
#define CAN1_BASE      0x40006400u
#define CAN_MCR        REG(CAN1_BASE + 0x000u)
#define CAN_MSR        REG(CAN1_BASE + 0x004u)
#define CAN_TSR        REG(CAN1_BASE + 0x008u)
#define CAN_RF0R       REG(CAN1_BASE + 0x00Cu)
#define CAN_IER        REG(CAN1_BASE + 0x014u)
#define CAN_ESR        REG(CAN1_BASE + 0x018u)
#define CAN_BTR        REG(CAN1_BASE + 0x01Cu)
#define CAN_TIR(n)     REG(CAN1_BASE + 0x180u + 0x10u * (n))
#define CAN_TDTR(n)    REG(CAN1_BASE + 0x184u + 0x10u * (n))
#define CAN_TDLR(n)    REG(CAN1_BASE + 0x188u + 0x10u * (n))
#define CAN_TDHR(n)    REG(CAN1_BASE + 0x18Cu + 0x10u * (n))
#define CAN_RI0R       REG(CAN1_BASE + 0x1B0u)
#define CAN_RDT0R      REG(CAN1_BASE + 0x1B4u)
#define CAN_RDL0R      REG(CAN1_BASE + 0x1B8u)
#define CAN_RDH0R      REG(CAN1_BASE + 0x1BCu)
#define CAN_FMR        REG(CAN1_BASE + 0x200u)
#define CAN_FM1R       REG(CAN1_BASE + 0x204u)
#define CAN_FS1R       REG(CAN1_BASE + 0x20Cu)
#define CAN_FFA1R      REG(CAN1_BASE + 0x214u)
#define CAN_FA1R       REG(CAN1_BASE + 0x21Cu)
#define CAN_F0R1       REG(CAN1_BASE + 0x240u)
#define CAN_F0R2       REG(CAN1_BASE + 0x244u)
#define CAN_MCR_INRQ   (1u << 0)
#define CAN_MCR_SLEEP  (1u << 1)
#define CAN_MCR_TXFP   (1u << 2)
#define CAN_MCR_ABOM   (1u << 6)
#define CAN_MSR_INAK   (1u << 0)
#define CAN_TSR_TME0   (1u << 26)
#define CAN_TIR_TXRQ   (1u << 0)
#define CAN_RI0R_IDE   (1u << 2)
#define CAN_RI0R_RTR   (1u << 1)
#define CAN_RF0R_FMP0  (3u << 0)
#define CAN_RF0R_FOVR0 (1u << 4)
#define CAN_RF0R_RFOM0 (1u << 5)
#define CAN_IER_FMPIE0 (1u << 1)
#define CAN_FMR_FINIT  (1u << 0)

/* Core (ARMv7-M) */
#define NVIC_ISER(n) REG(0xE000E100u + 4u * (n))

#define IRQ_CAN1_RX0 20u
#define IRQ_USART2   38u

#endif
