/* Upright firmware, host port: the HAL on Linux (the clock, SocketCAN, a
 * serial link) and the link openers and parsers main.c uses; see host_io.h. */
#define _GNU_SOURCE /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): glibc feature macro */
#include "host_io.h"

#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <linux/can/error.h>
#include <linux/can/raw.h>

#include "upr_app.h" /* upr_can_bus_t */
#include "upr_hal.h"

int g_can_fd = -1;
int g_ser_fd = -1;
static unsigned long g_can_tx_drops = 0;

uint32_t upr_hal_time_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint32_t)((uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u);
}

void upr_hal_can_send(uint16_t id, const uint8_t *data, uint8_t dlc)
{
    struct can_frame f;
    if (g_can_fd < 0) {
        return;
    }
    memset(&f, 0, sizeof f);
    f.can_id = id;
    f.can_dlc = dlc;
    memcpy(f.data, data, dlc);
    if (write(g_can_fd, &f, sizeof f) != (ssize_t)sizeof f) {
        g_can_tx_drops++;
    }
}

void upr_hal_serial_write(const uint8_t *data, size_t len)
{
    while (g_ser_fd >= 0 && len > 0u) {
        const ssize_t n = write(g_ser_fd, data, len);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            if (errno == EAGAIN) {
                struct pollfd p = { g_ser_fd, POLLOUT, 0 };
                (void)poll(&p, 1, 10);
                continue;
            }
            return;
        }
        data += n;
        len -= (size_t)n;
    }
}

void upr_hal_motor_torque(float tau_nm)
{
    (void)tau_nm; /* no local motor: the rig takes TORQUE from the link */
}

int open_can(const char *ifname)
{
    struct sockaddr_can addr;
    struct ifreq ifr;
    const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        (void)fprintf(stderr, "upright_fw_host: cannot open a CAN socket: %s%s\n", strerror(errno),
                      errno == EAFNOSUPPORT ? " (this kernel has no CAN support; see README, 'vcan')" : "");
        return -1;
    }
    memset(&ifr, 0, sizeof ifr);
    (void)snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", ifname);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        (void)fprintf(
            stderr,
            "upright_fw_host: CAN interface %s: %s (create it with: ip link add dev %s type vcan && ip link set up "
            "%s)\n",
            ifname, strerror(errno), ifname, ifname);
        close(fd);
        return -1;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        (void)fprintf(stderr, "upright_fw_host: bind to %s: %s\n", ifname, strerror(errno));
        close(fd);
        return -1;
    }
    {
        const can_err_mask_t errs = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED; /* the controller's state */
        (void)setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errs, sizeof errs);
    }
    {
        int sz = 1 << 20; /* rather queue than drop samples while descheduled */
        if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &sz, sizeof sz) < 0) {
            (void)setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &sz, sizeof sz);
        }
    }
    return fd;
}

int open_serial(const char *path)
{
    int fd;
    if (strncmp(path, "fd:", 3) == 0) {
        /* a stream socket the parent made and left open for us (a socketpair) */
        uint32_t n;
        int type = 0;
        socklen_t len = sizeof type;
        if (parse_u32("--serial fd:", path + 3, 0ul, 65535ul, &n) != 0) {
            return -1;
        }
        fd = (int)n;
        if (getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) != 0 || type != SOCK_STREAM) {
            (void)fprintf(stderr, "upright_fw_host: --serial %s: not an open stream socket\n", path);
            return -1;
        }
        return fd;
    }
    if (strncmp(path, "tcp:", 4) == 0) {
        char host[256];
        const char *colon = strrchr(path + 4, ':');
        struct addrinfo hints, *res = NULL;
        int one = 1, rc;
        if (colon == NULL || (size_t)(colon - (path + 4)) >= sizeof host) {
            (void)fprintf(stderr, "upright_fw_host: --serial %s: expected tcp:HOST:PORT\n", path);
            return -1;
        }
        memcpy(host, path + 4, (size_t)(colon - (path + 4)));
        host[colon - (path + 4)] = '\0';
        memset(&hints, 0, sizeof hints);
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        rc = getaddrinfo(host, colon + 1, &hints, &res);
        if (rc != 0) {
            (void)fprintf(stderr, "upright_fw_host: %s: %s\n", path, gai_strerror(rc));
            return -1;
        }
        fd = socket(res->ai_family, res->ai_socktype, res->ai_protocol);
        if (fd < 0 || connect(fd, res->ai_addr, res->ai_addrlen) < 0) {
            (void)fprintf(stderr, "upright_fw_host: connect %s: %s\n", path, strerror(errno));
            freeaddrinfo(res);
            if (fd >= 0) {
                close(fd);
            }
            return -1;
        }
        freeaddrinfo(res);
        (void)setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one); /* a byte per exchange, not 40 ms */
        return fd;
    }
    fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        (void)fprintf(stderr, "upright_fw_host: cannot open serial %s: %s\n", path, strerror(errno));
        return -1;
    }
    if (isatty(fd)) {
        struct termios t;
        if (tcgetattr(fd, &t) == 0) {
            cfmakeraw(&t);
            cfsetispeed(&t, B921600); /* README: 921600 baud carries 1 kHz both ways */
            cfsetospeed(&t, B921600);
            t.c_cc[VMIN] = 0;
            t.c_cc[VTIME] = 0;
            (void)tcsetattr(fd, TCSANOW, &t);
        }
    }
    return fd;
}

/* A whole decimal number in [lo, hi], or an error naming the option. */
int parse_u32(const char *opt, const char *text, unsigned long lo, unsigned long hi, uint32_t *out)
{
    char *end = NULL;
    unsigned long v;
    errno = 0;
    if (text[0] < '0' || text[0] > '9') {
        (void)fprintf(stderr, "upright_fw_host: %s '%s': expected a whole number %lu..%lu\n", opt, text, lo, hi);
        return -1;
    }
    v = strtoul(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) {
        (void)fprintf(stderr, "upright_fw_host: %s '%s': expected a whole number %lu..%lu\n", opt, text, lo, hi);
        return -1;
    }
    *out = (uint32_t)v;
    return 0;
}

/* A 32-byte key from 64 hex digits, or an error naming the option. */
int parse_key(const char *text, uint8_t key[32])
{
    size_t i;
    if (strlen(text) != 64u) {
        (void)fprintf(stderr, "upright_fw_host: --mav-key: expected 64 hex digits (32 bytes), got %u characters\n",
                      (unsigned)strlen(text));
        return -1;
    }
    for (i = 0; i < 64u; i++) {
        const char c = text[i];
        const int v = (c >= '0' && c <= '9')   ? c - '0'
                      : (c >= 'a' && c <= 'f') ? c - 'a' + 10
                      : (c >= 'A' && c <= 'F') ? c - 'A' + 10
                                               : -1;
        if (v < 0) {
            (void)fprintf(stderr, "upright_fw_host: --mav-key: '%c' at %u is not a hex digit\n", c, (unsigned)i);
            return -1;
        }
        key[i / 2u] = (uint8_t)((i % 2u) ? (key[i / 2u] | v) : (v << 4));
    }
    return 0;
}

/* A SocketCAN error frame: the controller's state, or -1 when it says nothing of it. */
int can_error_state(const struct can_frame *f)
{
    if (f->can_id & CAN_ERR_BUSOFF) {
        return (int)UPR_CAN_BUS_OFF;
    }
    if (f->can_id & CAN_ERR_RESTARTED) {
        return (int)UPR_CAN_ERROR_ACTIVE;
    }
    if ((f->can_id & CAN_ERR_CRTL) && (f->data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE))) {
        return (int)UPR_CAN_ERROR_PASSIVE;
    }
    if ((f->can_id & CAN_ERR_CRTL) && (f->data[1] & CAN_ERR_CRTL_ACTIVE)) {
        return (int)UPR_CAN_ERROR_ACTIVE;
    }
    return -1;
}
