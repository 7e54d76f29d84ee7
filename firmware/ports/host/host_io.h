/* Upright firmware, host port: the Linux side of the port (host_io.c). */
#ifndef UPR_HOST_IO_H
#define UPR_HOST_IO_H

#include <stdint.h>

#include <linux/can.h>

extern int g_can_fd; /* the SocketCAN socket, or -1 */
extern int g_ser_fd; /* the serial link's descriptor, or -1 */

/** A raw CAN socket on ifname, with the controller's error frames: its fd, or -1 with a message. */
int open_can(const char *ifname);
/** A tty or pty path, tcp:HOST:PORT, or fd:N: its fd, or -1 with a message. */
int open_serial(const char *path);
/** text as an integer in [lo, hi] into out: 0, or -1 with a message naming opt. */
int parse_u32(const char *opt, const char *text, unsigned long lo, unsigned long hi, uint32_t *out);
/** 64 hex digits into a 32-byte key: 0, or -1 with a message. */
int parse_key(const char *text, uint8_t key[32]);
/** A SocketCAN error frame's controller state (upr_can_bus_t), or -1 for none. */
int can_error_state(const struct can_frame *f);

#endif
