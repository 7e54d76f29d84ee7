/* cmocka suites of the lib tests; each returns cmocka's failure count. */
#ifndef TESTS_LIB_SUITES_H
#define TESTS_LIB_SUITES_H
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "upright/upright.h"

int suite_equations(void);
int suite_f32(void);
int suite_q(void);
int suite_golden(void);
int suite_closed_loop(void);
int suite_discrete(void);
int suite_convert(void);

/* Float <-> Q conversion for tests (the library itself never converts). */
int32_t tq(double x, int frac);
double fq(int32_t x, int frac);
/* A Q definition equal to a float definition, field by field. */
upr_controller_def_q_t def_q_from_f32(const upr_controller_def_f32_t *d);

#define assert_near(a, b, tol)                                                              \
    do {                                                                                    \
        const double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);                \
        if (!(a_ - b_ <= t_ && b_ - a_ <= t_)) {                                            \
            fail_msg("%s = %.9g, %s = %.9g, differ by more than %.3g", #a, a_, #b, b_, t_); \
        }                                                                                   \
    } while (0)
#endif
