/* The pty's own cost, for the benchmark of the SIL loop: open the pty (or
 * any tty) named on the command line, raw, and write back every byte read,
 * at once, as the SIL firmware's port would answer. Exits at EOF or on
 * SIGTERM. */
#define _DEFAULT_SOURCE /* cfmakeraw */
#include <fcntl.h>
#include <stdio.h>
#include <termios.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    unsigned char buf[256];
    struct termios t;
    int fd;
    if (argc != 2) {
        fprintf(stderr, "usage: pty_echo TTY\n");
        return 2;
    }
    fd = open(argv[1], O_RDWR | O_NOCTTY);
    if (fd < 0) {
        perror(argv[1]);
        return 1;
    }
    if (tcgetattr(fd, &t) == 0) {
        cfmakeraw(&t);
        (void)tcsetattr(fd, TCSANOW, &t);
    }
    for (;;) {
        const ssize_t n = read(fd, buf, sizeof buf);
        if (n <= 0) {
            return 0;
        }
        if (write(fd, buf, (size_t)n) != n) {
            return 1;
        }
    }
}
