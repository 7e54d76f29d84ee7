/* Runner of the lib unit tests (cmocka from Debian's libcmocka-dev). */
#include <math.h>
#include <stdio.h>

#include "suites.h"

int32_t tq(double x, int frac)
{
    return (int32_t)llround(x * (double)(1LL << frac));
}

double fq(int32_t x, int frac)
{
    return (double)x / (double)(1LL << frac);
}

upr_controller_def_q_t def_q_from_f32(const upr_controller_def_f32_t *d)
{
    upr_controller_def_q_t q;
    q.kp = tq(d->kp, 16);
    q.kd = tq(d->kd, 16);
    q.kf = tq(d->kf, 24);
    q.theta_d_rad = tq(d->theta_d_rad, 28);
    q.dt_us = (uint32_t)llround(d->dt_s * 1e6);
    q.rate_cutoff_hz = tq(d->rate_cutoff_hz, 16);
    q.toe_m = tq(d->toe_m, 16);
    q.heel_m = tq(d->heel_m, 16);
    q.foot_com_m = tq(d->foot_com_m, 16);
    q.foot_mass_kg = tq(d->foot_mass_kg, 16);
    q.gravity_mps2 = tq(d->gravity_mps2, 16);
    q.compensate_asymmetry = d->compensate_asymmetry;
    q.torque_limit_nm = tq(d->torque_limit_nm, 16);
    q.theta_limit_rad = tq(d->theta_limit_rad, 28);
    q.force_max_n = tq(d->force_max_n, 10);
    q.contact_min_n = tq(d->contact_min_n, 10);
    q.contact_loss_ticks = d->contact_loss_ticks;
    q.max_age_ticks = d->max_age_ticks;
    return q;
}

int main(void)
{
    int failed = 0;
    failed += suite_equations();
    failed += suite_f32();
    failed += suite_q();
    failed += suite_golden();
    failed += suite_closed_loop();
    failed += suite_discrete();
    failed += suite_convert();
    printf("lib tests: %s (%d failed)\n", failed ? "FAILED" : "all suites passed", failed);
    return failed ? 1 : 0;
}
