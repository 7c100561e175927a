/*
 * bench_sim.c - speed of the forward model: WLTC class 3b at the default step, one thread,
 * median of 31 runs (after 3 warm-up runs), as ms per cycle and ns per step.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sim.h"

#define RUNS 31
#define WARMUP 3

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    const hs_vehicle *v = hs_vehicle_preset("segment-b-diesel");
    const hs_cycle *c = hs_cycle_builtin("wltc-class3b");
    hs_sim_opts o = hs_sim_opts_default();
    hs_sim_summary s;
    hs_diag d;
    double times[RUNS];
    double sink = 0.0;
    for (int i = 0; i < WARMUP + RUNS; i++) {
        double t0 = now_s();
        if (hs_sim_run(v, c, &o, NULL, &s, &d) != HS_OK) {
            fprintf(stderr, "bench_sim: run failed: %s %s\n", d.field, d.rule);
            return 1;
        }
        double t1 = now_s();
        sink += s.fuel_kg;
        if (i >= WARMUP)
            times[i - WARMUP] = t1 - t0;
    }
    qsort(times, RUNS, sizeof times[0], cmp);
    double med = times[RUNS / 2];
    printf("sim wltc-class3b dt=%.3g s: %zu steps, median of %d runs %.3f ms/cycle, %.1f ns/step "
           "(min %.3f ms, max %.3f ms; %.2f M simulated s per CPU s)\n",
           o.dt_s, s.steps, RUNS, med * 1e3, med * 1e9 / (double)s.steps, times[0] * 1e3,
           times[RUNS - 1] * 1e3, s.duration_s / med / 1e6);
    return sink > 0.0 ? 0 : 1;
}
