/*
 * upr_socketcand: a minimal socketcand-compatible bridge (raw mode only)
 * between a SocketCAN interface and one client, so that python-can's
 * "socketcand" interface reaches a CAN bus on another machine.
 *
 *   upr_socketcand --can vcan0 --tcp 29536          listen on 127.0.0.1:29536
 *   upr_socketcand --can vcan0 --port /dev/vport1p1  a virtio-serial port
 *
 * The vcan tier uses the second form inside the guest kernel: QEMU exposes
 * the port on the host as a TCP server (nodelay), the harness connects with
 * python-can, and the frames cross a real SocketCAN vcan0 to the firmware.
 * Protocol (socketcand raw mode): "< hi >" on connect; "< open BUS >" and
 * "< rawmode >" answered "< ok >"; "< send ID DLC B0 B1 ... >" sends a frame;
 * received frames go out as "< frame ID SEC.USEC HEX >".
 */
#define _GNU_SOURCE /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): glibc feature macro */
#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/raw.h>

static volatile sig_atomic_t g_stop;
static void on_signal(int s)
{
    (void)s;
    g_stop = 1;
}

static int open_can(const char *ifname)
{
    struct sockaddr_can addr;
    struct ifreq ifr;
    const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        (void)fprintf(stderr, "upr_socketcand: CAN socket: %s\n", strerror(errno));
        return -1;
    }
    memset(&ifr, 0, sizeof ifr);
    (void)snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", ifname);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        (void)fprintf(stderr, "upr_socketcand: %s: %s\n", ifname, strerror(errno));
        return -1;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        (void)fprintf(stderr, "upr_socketcand: bind %s: %s\n", ifname, strerror(errno));
        return -1;
    }
    {
        /* a deep receive queue: a bridge that is not scheduled for a while
         * (under emulation) must not drop frames */
        int sz = 4 << 20;
        if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &sz, sizeof sz) < 0) {
            (void)setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &sz, sizeof sz);
        }
    }
    return fd;
}

static int write_all(int fd, const char *s, size_t n)
{
    while (n > 0) {
        const ssize_t w = write(fd, s, n);
        if (w < 0) {
            if (errno == EINTR) {
                continue;
            }
            if (errno == EAGAIN) {
                struct pollfd p = { fd, POLLOUT, 0 };
                (void)poll(&p, 1, 50);
                continue;
            }
            return -1;
        }
        s += w;
        n -= (size_t)w;
    }
    return 0;
}

typedef struct {
    int fd;
    int raw; /* rawmode entered */
    struct timespec raw_since;
    char buf[4096];
    size_t len;
} session_t;

/* Handle one "< ... >" command; returns -1 to drop the session. */
static int command(session_t *s, int can_fd, const char *cmd)
{
    if (strncmp(cmd, "open ", 5) == 0 || strcmp(cmd, "rawmode") == 0) {
        if (strcmp(cmd, "rawmode") == 0) {
            s->raw = 1;
            clock_gettime(CLOCK_MONOTONIC, &s->raw_since);
        }
        return write_all(s->fd, "< ok >", 6);
    }
    if (strcmp(cmd, "echo") == 0) {
        return write_all(s->fd, "< echo >", 8);
    }
    if (strncmp(cmd, "send ", 5) == 0) {
        struct can_frame f;
        char *p = (char *)cmd + 5, *end;
        unsigned long id = strtoul(p, &end, 16);
        const int ext = (end - p) > 3;
        unsigned long dlc;
        int i;
        memset(&f, 0, sizeof f);
        dlc = strtoul(end, &end, 16);
        if (dlc > 8) {
            return 0;
        }
        for (i = 0; i < (int)dlc; i++) {
            f.data[i] = (unsigned char)strtoul(end, &end, 16);
        }
        f.can_id = (canid_t)id | (ext ? CAN_EFF_FLAG : 0u);
        f.can_dlc = (unsigned char)dlc;
        if (write(can_fd, &f, sizeof f) != (ssize_t)sizeof f) {
            (void)fprintf(stderr, "upr_socketcand: CAN write: %s\n", strerror(errno));
        }
        return 0;
    }
    return write_all(s->fd, "< error unknown command >", 25) == 0 ? 0 : -1;
}

static int session_rx(session_t *s, int can_fd)
{
    const ssize_t n = read(s->fd, s->buf + s->len, sizeof s->buf - 1 - s->len);
    size_t start = 0, i;
    if (n <= 0) {
        return (n < 0 && (errno == EAGAIN || errno == EINTR)) ? 0 : -1;
    }
    s->len += (size_t)n;
    s->buf[s->len] = '\0';
    for (i = 0; i < s->len; i++) {
        if (s->buf[i] == '>') {
            char *lt = memchr(s->buf + start, '<', i - start);
            if (lt != NULL) {
                char cmd[512];
                size_t m = (size_t)(s->buf + i - (lt + 1));
                if (m >= sizeof cmd) {
                    m = sizeof cmd - 1;
                }
                memcpy(cmd, lt + 1, m);
                cmd[m] = '\0';
                while (m > 0 && cmd[m - 1] == ' ') {
                    cmd[--m] = '\0';
                }
                {
                    char *c = cmd;
                    while (*c == ' ') {
                        c++;
                    }
                    if (command(s, can_fd, c) < 0) {
                        return -1;
                    }
                }
            }
            start = i + 1;
        }
    }
    memmove(s->buf, s->buf + start, s->len - start);
    s->len -= start;
    if (s->len > 2048) {
        s->len = 0; /* garbage without '>' */
    }
    return 0;
}

static int can_to_client(session_t *s, int can_fd)
{
    struct can_frame f;
    struct timeval tv;
    char line[128];
    int n, i;
    if (read(can_fd, &f, sizeof f) != (ssize_t)sizeof f) {
        return 0;
    }
    if (!s->raw || s->fd < 0) {
        return 0;
    }
    {
        /* Hold frames back for 100 ms after "< ok >" to rawmode: python-can's
         * client reads that answer with one recv() and takes anything glued
         * to it as a protocol error. */
        struct timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        if ((now.tv_sec - s->raw_since.tv_sec) * 1000L + (now.tv_nsec - s->raw_since.tv_nsec) / 1000000L < 100L) {
            return 0;
        }
    }
    gettimeofday(&tv, NULL);
    n = (f.can_id & CAN_EFF_FLAG) ? snprintf(line, sizeof line, "< frame %08X %ld.%06ld ", f.can_id & CAN_EFF_MASK,
                                             (long)tv.tv_sec, (long)tv.tv_usec)
                                  : snprintf(line, sizeof line, "< frame %03X %ld.%06ld ", f.can_id & CAN_SFF_MASK,
                                             (long)tv.tv_sec, (long)tv.tv_usec);
    for (i = 0; i < f.can_dlc && i < 8; i++) {
        n += snprintf(line + n, sizeof line - (size_t)n, "%02X", f.data[i]);
    }
    n += snprintf(line + n, sizeof line - (size_t)n, " >");
    return write_all(s->fd, line, (size_t)n);
}

/* A TCP port, 1..65535, the whole argument a decimal number; -1 otherwise. */
static int parse_port(const char *text)
{
    char *end = NULL;
    unsigned long v;
    errno = 0;
    v = strtoul(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || text[0] == '-' || v < 1 || v > 65535) {
        return -1;
    }
    return (int)v;
}

int main(int argc, char **argv)
{
    const char *ifname = NULL, *port = NULL;
    int tcp = 0, i, can_fd, lfd = -1;
    session_t s;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--can") && i + 1 < argc) {
            ifname = argv[++i];
        } else if (!strcmp(argv[i], "--tcp") && i + 1 < argc) {
            tcp = parse_port(argv[++i]);
            if (tcp < 0) {
                (void)fprintf(stderr, "upr_socketcand: --tcp '%s': expected a port number 1..65535\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(argv[i], "--port") && i + 1 < argc) {
            port = argv[++i];
        } else {
            (void)fprintf(stderr, "usage: upr_socketcand --can IFACE (--tcp PORT | --port DEVICE)\n");
            return 2;
        }
    }
    if (ifname == NULL || (tcp == 0) == (port == NULL)) {
        (void)fprintf(stderr, "usage: upr_socketcand --can IFACE (--tcp PORT | --port DEVICE)\n");
        return 2;
    }
    (void)signal(SIGINT, on_signal);
    (void)signal(SIGTERM, on_signal);
    (void)signal(SIGPIPE, SIG_IGN);
    can_fd = open_can(ifname);
    if (can_fd < 0) {
        return 1;
    }
    if (tcp) {
        struct sockaddr_in a;
        int one = 1;
        lfd = socket(AF_INET, SOCK_STREAM, 0);
        setsockopt(lfd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        memset(&a, 0, sizeof a);
        a.sin_family = AF_INET;
        a.sin_port = htons((unsigned short)tcp);
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (bind(lfd, (struct sockaddr *)&a, sizeof a) < 0 || listen(lfd, 1) < 0) {
            (void)fprintf(stderr, "upr_socketcand: listen on %d: %s\n", tcp, strerror(errno));
            return 1;
        }
    }
    memset(&s, 0, sizeof s);
    s.fd = -1;
    (void)fprintf(stderr, "upr_socketcand: ready (%s <-> %s)\n", ifname, port ? port : "tcp");
    if (port != NULL) {
        /* A virtio-serial port stays open: the host's connection comes and
         * goes underneath it, seen as POLLHUP while nobody is connected. */
        int pfd = open(port, O_RDWR | O_NONBLOCK);
        int connected = 0;
        if (pfd < 0) {
            (void)fprintf(stderr, "upr_socketcand: %s: %s\n", port, strerror(errno));
            return 1;
        }
        s.fd = pfd;
        while (!g_stop) {
            struct pollfd p[2] = { { pfd, POLLIN, 0 }, { can_fd, POLLIN, 0 } };
            if (poll(p, 2, connected ? 100 : 20) < 0) {
                continue;
            }
            if (p[0].revents & POLLHUP) {
                if (connected) {
                    (void)fprintf(stderr, "upr_socketcand: host disconnected\n");
                }
                connected = 0;
                s.raw = 0;
                s.len = 0;
                if (p[1].revents & POLLIN) {
                    struct can_frame f;
                    (void)read(can_fd, &f, sizeof f);
                }
                usleep(10000);
                continue;
            }
            if (!connected) {
                connected = 1;
                s.raw = 0;
                s.len = 0;
                (void)fprintf(stderr, "upr_socketcand: host connected\n");
                if (write_all(pfd, "< hi >", 6) < 0) {
                    connected = 0;
                    continue;
                }
            }
            if (p[1].revents & POLLIN) {
                (void)can_to_client(&s, can_fd);
            }
            if (p[0].revents & POLLIN) {
                (void)session_rx(&s, can_fd);
            }
        }
        return 0;
    }
    while (!g_stop) {
        if (s.fd < 0) {
            s.fd = accept(lfd, NULL, NULL);
            if (s.fd < 0) {
                continue;
            }
            {
                int one = 1;
                setsockopt(s.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            }
            s.raw = 0;
            s.len = 0;
            if (write_all(s.fd, "< hi >", 6) < 0) {
                close(s.fd);
                s.fd = -1;
                continue;
            }
        }
        {
            struct pollfd p[2] = { { s.fd, POLLIN, 0 }, { can_fd, POLLIN, 0 } };
            if (poll(p, 2, 100) < 0) {
                continue;
            }
            if (p[1].revents & POLLIN) {
                if (can_to_client(&s, can_fd) < 0) {
                    close(s.fd);
                    s.fd = -1;
                    continue;
                }
            }
            if (p[0].revents & (POLLHUP | POLLERR)) {
                close(s.fd);
                s.fd = -1;
                continue;
            }
            if (p[0].revents & POLLIN) {
                if (session_rx(&s, can_fd) < 0) {
                    close(s.fd);
                    s.fd = -1;
                    continue;
                }
            }
        }
    }
    return 0;
}
