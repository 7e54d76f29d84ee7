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
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <linux/can.h>

#include "host_io.h"
#include "upr_hal.h"
#include "upr_node.h"

static volatile sig_atomic_t g_stop = 0;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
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
