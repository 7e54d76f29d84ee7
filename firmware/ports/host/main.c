/*
 * Upright firmware, host port: the control task as a Linux process.
 *
 *   upright_fw_host --can vcan0            SocketCAN raw socket
 *   upright_fw_host --serial /dev/pts/7    MAVLink on a tty or pty
 *   upright_fw_host --serial tcp:127.0.0.1:5760
 *   upright_fw_host --serial fd:N          MAVLink on an inherited stream socket
 *                                          (a socketpair end the harness passes)
 * options: --free-running [--period-us N], --param NAME=VALUE (repeatable),
 *          --sysid N, --quiet, --sim-clock (lockstep against a simulator:
 *          time comes from its UPR_SIM_TICK messages; for tests only),
 *          --mav-key HEX (MAVLink 2 signing with this 32-byte key, 64 hex digits),
 *          --spin-us N (lockstep on a serial link: once bytes come, read without
 *          sleeping for up to N us, at most 1000, for the next ones; a peer that
 *          sends within N us is served without a wake-up, at the cost of a busy
 *          core meanwhile; a link quiet for N us is waited for asleep),
 *          --test-hooks (tests only: UPR_COMMAND 0xF1/0xF2/0xF3 report the CAN
 *          controller bus-off / error-passive / error-active through the HAL path,
 *          for the bus states vcan cannot produce)
 *
 * On SocketCAN the controller's error frames (bus-off, error-passive,
 * restarted) are read and reported to the app.
 *
 * The --param values are checked as one set (a parameter push): the node
 * starts with all of them or refuses to start. Every number on the command
 * line is parsed strictly; a bad one is an error that names its option.
 *
 * It prints one line "upright_fw_host: ready ..." on stderr once the link is
 * open, and exits 0 on SIGINT/SIGTERM or when the serial peer hangs up.
 */
#define _GNU_SOURCE /* NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): glibc feature macro */
#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>

#include "upr_hal.h"
#include "upr_node.h"

static int g_can_fd = -1;
static int g_ser_fd = -1;
static volatile sig_atomic_t g_stop = 0;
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

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static int open_can(const char *ifname)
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

static int parse_u32(const char *opt, const char *text, unsigned long lo, unsigned long hi, uint32_t *out);

static int open_serial(const char *path)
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
static int parse_u32(const char *opt, const char *text, unsigned long lo, unsigned long hi, uint32_t *out)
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
static int parse_key(const char *text, uint8_t key[32])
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

/* --test-hooks: CAN controller states vcan cannot produce, as a real port's
 * error-status register would report them. */
static upr_app_t *g_app_for_hooks;
static void test_hooks(uint8_t cmd)
{
    if (cmd == 0xF1u) {
        upr_app_can_bus_state(g_app_for_hooks, UPR_CAN_BUS_OFF);
    } else if (cmd == 0xF2u) {
        upr_app_can_bus_state(g_app_for_hooks, UPR_CAN_ERROR_PASSIVE);
    } else if (cmd == 0xF3u) {
        upr_app_can_bus_state(g_app_for_hooks, UPR_CAN_ERROR_ACTIVE);
    }
}

/* A SocketCAN error frame: the controller's state, or -1 when it says nothing of it. */
static int can_error_state(const struct can_frame *f)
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

/* One read of the serial link into the node: 1 when bytes came, 0 when none
 * were waiting, -1 when a socket's peer has closed it. */
static int serial_read(upr_node_t *node)
{
    uint8_t buf[512];
    const ssize_t n = read(g_ser_fd, buf, sizeof buf);
    if (n > 0) {
        upr_link_mav_rx(&node->mav, buf, (size_t)n);
        return 1;
    }
    return (n == 0 && !isatty(g_ser_fd)) ? -1 : 0;
}

/* Reads until bytes come or spin_us have passed (the fd is non-blocking). */
static int serial_spin(upr_node_t *node, uint32_t spin_us)
{
    const uint32_t t0 = upr_hal_time_us();
    do {
        const int got = serial_read(node);
        if (got != 0) {
            return got;
        }
    } while (!g_stop && (uint32_t)(upr_hal_time_us() - t0) < spin_us);
    return 0;
}

/* One CAN frame read, into the link, or as the controller's error state. */
static void can_read(upr_node_t *node)
{
    struct can_frame f;
    const ssize_t n = read(g_can_fd, &f, sizeof f);
    if (n != (ssize_t)sizeof f) {
        return;
    }
    if (!(f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG))) {
        upr_link_can_rx(&node->can, f.can_id & CAN_SFF_MASK, f.data, f.can_dlc);
    } else if (f.can_id & CAN_ERR_FLAG) {
        const int st = can_error_state(&f);
        if (st >= 0) {
            upr_app_can_bus_state(&node->app, (upr_can_bus_t)st);
        }
    } else {
        upr_link_can_rx(&node->can, 0xFFFFFFFFu, f.data, f.can_dlc); /* extended/RTR: unknown id */
    }
}

static void usage(void)
{
    (void)fprintf(
        stderr,
        "usage: upright_fw_host (--can IFACE | --serial PATH|tcp:HOST:PORT|fd:N) [--free-running] [--period-us N]\n"
        "                       [--param NAME=VALUE ...] [--sysid N] [--quiet] [--sim-clock] [--mav-key HEX]\n"
        "                       [--spin-us N] [--test-hooks]\n");
}

typedef struct {
    upr_app_cfg_t cfg;
    const char *can_if, *serial;
    const char *params[64];
    int nparams, quiet, have_key;
    uint32_t spin_us, sysid;
    uint8_t key[32];
} options_t;

/* The command line, every number parsed strictly: 0, or the exit status
 * (2 for a bad option, with its message; -1 for --help). */
static int parse_options(int argc, char **argv, options_t *o)
{
    int i;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const int more = i + 1 < argc;
        if (strcmp(a, "--can") == 0 && more) {
            o->can_if = argv[++i];
        } else if (strcmp(a, "--serial") == 0 && more) {
            o->serial = argv[++i];
        } else if (strcmp(a, "--free-running") == 0 || strcmp(a, "--lockstep") == 0) {
            o->cfg.lockstep = strcmp(a, "--lockstep") == 0;
        } else if (strcmp(a, "--period-us") == 0 && more) {
            if (parse_u32(a, argv[++i], 1ul, 100000ul, &o->cfg.period_us) != 0) {
                return 2;
            }
        } else if (strcmp(a, "--sysid") == 0 && more) {
            if (parse_u32(a, argv[++i], 1ul, 255ul, &o->sysid) != 0) {
                return 2;
            }
        } else if (strcmp(a, "--spin-us") == 0 && more) {
            if (parse_u32(a, argv[++i], 0ul, 1000ul, &o->spin_us) != 0) {
                return 2;
            }
        } else if (strcmp(a, "--sim-clock") == 0) {
            o->cfg.sim_clock = true;
        } else if (strcmp(a, "--test-hooks") == 0) {
            o->cfg.on_unknown_command = test_hooks;
        } else if (strcmp(a, "--mav-key") == 0 && more) {
            if (parse_key(argv[++i], o->key) != 0) {
                return 2;
            }
            o->have_key = 1;
        } else if (strcmp(a, "--param") == 0 && more && o->nparams < 64) {
            o->params[o->nparams++] = argv[++i];
        } else if (strcmp(a, "--quiet") == 0) {
            o->quiet = 1;
        } else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage();
            return -1;
        } else {
            (void)fprintf(stderr, "upright_fw_host: unknown or incomplete option '%s'\n", a);
            usage();
            return 2;
        }
    }
    if ((o->can_if == NULL) == (o->serial == NULL)) {
        (void)fprintf(stderr, "upright_fw_host: give exactly one link, --can IFACE or --serial PATH\n");
        usage();
        return 2;
    }
    if (o->cfg.sim_clock && !o->cfg.lockstep) {
        (void)fprintf(stderr, "upright_fw_host: --sim-clock needs lockstep (the simulator keeps the time)\n");
        return 2;
    }
    if (o->spin_us > 0u && (!o->cfg.lockstep || o->can_if != NULL)) {
        (void)fprintf(stderr, "upright_fw_host: --spin-us is for a lockstep node on a serial link\n");
        return 2;
    }
    return 0;
}

/* The --param values, pushed as one set: all of them, or a refusal (2). */
static int push_params(upr_app_t *app, const options_t *o)
{
    char why[51];
    int i;
    if (o->nparams == 0) {
        return 0;
    }
    (void)upr_app_params_begin(app, why); /* IDLE after init: cannot be refused */
    for (i = 0; i < o->nparams; i++) {
        char name[32];
        const char *p = o->params[i];
        const char *eq = strchr(p, '=');
        char *end = NULL;
        float v;
        if (eq == NULL || (size_t)(eq - p) >= sizeof name) {
            (void)fprintf(stderr, "upright_fw_host: --param %s: expected NAME=VALUE\n", p);
            return 2;
        }
        memcpy(name, p, (size_t)(eq - p));
        name[eq - p] = '\0';
        v = strtof(eq + 1, &end);
        if (end == eq + 1 || *end != '\0') {
            (void)fprintf(stderr, "upright_fw_host: --param %s: value is not a number\n", p);
            return 2;
        }
        if (!upr_app_param_set(app, name, v, why)) {
            (void)fprintf(stderr, "upright_fw_host: --param %s refused: %s\n", p, why);
            return 2;
        }
    }
    if (!upr_app_params_commit(app, why)) {
        (void)fprintf(stderr, "upright_fw_host: --param set refused: %s\n", why);
        return 2;
    }
    return 0;
}

/* The link's descriptor, opened (1 on failure, with its message). */
static int open_link(const options_t *o)
{
    if (o->can_if != NULL) {
        g_can_fd = open_can(o->can_if);
        return g_can_fd < 0 ? 1 : 0;
    }
    g_ser_fd = open_serial(o->serial);
    if (g_ser_fd < 0) {
        return 1;
    }
    /* every serial link reads without waiting (--spin-us depends on it; a tty is opened so) */
    (void)fcntl(g_ser_fd, F_SETFL, fcntl(g_ser_fd, F_GETFL) | O_NONBLOCK);
    return 0;
}

/* Until a signal, or the serial peer hangs up. */
static void serve(upr_node_t *node, const options_t *o)
{
    const upr_app_cfg_t *cfg = &o->cfg;
    bool spinning = false; /* --spin-us: bytes came since the last spin ran out */
    while (!g_stop) {
        struct pollfd p = { o->can_if ? g_can_fd : g_ser_fd, POLLIN, 0 };
        if (spinning) {
            /* --spin-us: after bytes came, read without sleeping for up to spin_us,
             * so a lockstep peer's next frame is taken without a wake-up; a link
             * quiet for that long is waited for in the poll below, and the spin
             * starts again only once bytes come (an idle node sleeps) */
            const int got = serial_spin(node, o->spin_us);
            if (got < 0) {
                break;
            }
            spinning = got > 0;
            if (spinning) {
                upr_app_poll(&node->app);
                continue;
            }
        }
        /* the poll tick for the watchdog, status and free-running periods: 0.2 ms
         * free-running; 1 ms in lockstep, where samples wake the loop anyway; 100 ms
         * on the simulator's clock, where only its ticks make time pass (an idle
         * sim-clock node under emulation then costs next to nothing) */
        struct timespec to = { 0, cfg->sim_clock ? 100000000 : cfg->lockstep ? 1000000 : 200000 };
        const int rc = ppoll(&p, 1, &to, NULL);
        if (rc < 0 && errno != EINTR) {
            (void)fprintf(stderr, "upright_fw_host: poll: %s\n", strerror(errno));
            break;
        }
        if (rc > 0 && (p.revents & POLLIN) && o->can_if) {
            can_read(node);
        } else if (rc > 0 && (p.revents & POLLIN)) {
            const int got = serial_read(node);
            if (got < 0) {
                break; /* the socket's peer closed */
            }
            spinning = o->spin_us > 0u && got > 0;
        } else if (rc > 0 && (p.revents & POLLHUP) && !o->can_if) {
            break; /* a pty whose master closed: the harness is gone */
        }
        upr_app_poll(&node->app);
    }
}

int main(int argc, char **argv)
{
    static upr_node_t node;
    static options_t o;
    struct sigaction sa;
    int rc;
    const upr_app_t *app = &node.app;
    o.cfg = upr_app_default_cfg();
    o.sysid = 1u;
    rc = parse_options(argc, argv, &o);
    if (rc != 0) {
        return rc < 0 ? 0 : rc;
    }
    upr_node_init(&node, &o.cfg);
    upr_node_set_ids(&node, (uint8_t)o.sysid, 1u);
    g_app_for_hooks = &node.app;
    if (o.have_key) {
        upr_link_mav_set_signing_key(&node.mav, o.key);
    }
    rc = push_params(&node.app, &o);
    if (rc == 0) {
        rc = open_link(&o);
    }
    if (rc != 0) {
        return rc;
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    (void)signal(SIGPIPE, SIG_IGN);
    (void)fprintf(stderr, "upright_fw_host: ready on %s %s (%s%s, %s variant, period %u us)\n",
                  o.can_if ? "can" : "serial", o.can_if ? o.can_if : o.serial,
                  o.cfg.lockstep ? "lockstep" : "free-running", o.cfg.sim_clock ? ", sim clock" : "",
                  UPR_VARIANT_F32 ? "float" : "fixed", (unsigned)o.cfg.period_us);
    (void)fflush(stderr);
    serve(&node, &o);
    if (!o.quiet) {
        (void)fprintf(stderr,
                      "upright_fw_host: exit: state %s, %lu samples, %lu replies, rejects can %lu/%lu/%lu/%lu mav "
                      "%lu/%lu/%lu/%lu\n",
                      upr_state_name(app->state), (unsigned long)app->samples_ok, (unsigned long)app->replies,
                      (unsigned long)app->rejects[0][0], (unsigned long)app->rejects[0][1],
                      (unsigned long)app->rejects[0][2], (unsigned long)app->rejects[0][3],
                      (unsigned long)app->rejects[1][0], (unsigned long)app->rejects[1][1],
                      (unsigned long)app->rejects[1][2], (unsigned long)app->rejects[1][3]);
    }
    return 0;
}
