/*
 * sim_hho.h - the HHO answer of a simulate request (issue 5): the BTE-gain model of the
 * request, the per-step trace of the run, the strategies (off, always, smart) per flow, the
 * best flow and the coupled re-run, and their encoding under "hho".
 */
#ifndef HS_SIM_HHO_H
#define HS_SIM_HHO_H

#include <jansson.h>
#include <stdbool.h>

#include "hho_loop.h"
#include "hho_strategy.h"
#include "json_read.h"
#include "json_write.h"
#include "req_hho.h"
#include "sim.h"

/* Root keys this module reads. */
#define SIM_HHO_KEYS "bte_gain", "coupled", "best_flow_range_lpm"

/* Most integration steps a simulate request may take (compute and memory budget: the
 * per-step trace holds 3 doubles a step). 24 h of driving at 0.05 s. */
#define SIM_HHO_MAX_STEPS 2000000
/* Compute budget of one request, in step-runs: integration steps x forward-model runs (the
 * plain run, plus with "coupled" the HHO-off run and two per flow). About 0.25 us a
 * step-run on the 2-core CI machine, so no simulate request holds a computation slot for
 * more than ~2.5 s; beyond it the answer is 400 limit-exceeded before anything runs
 * (docs/reliability-load.md). The plain run alone stays under it (SIM_HHO_MAX_STEPS). */
#define SIM_HHO_MAX_WORK 10000000

typedef struct sim_hho_req {
    hs_gain_model gain;
    bool coupled;
    double best_lo_lpm, best_hi_lpm;   /* best-flow search range */
} sim_hho_req;

typedef struct sim_hho_flow {
    double flow_lpm;
    double crossover_w;             /* NaN when the gain never beats break-even */
    hs_hho_outcome always, smart;
    hs_hho_outcome coupled_always, coupled_smart;   /* when coupled */
    hs_sim_summary coupled_always_sum, coupled_smart_sum;
    double supply_share;            /* coupled: share of the electrolyzer power available */
} sim_hho_flow;

typedef struct sim_hho_result {
    hs_hho_outcome baseline;
    sim_hho_flow flows[REQ_HHO_MAX_FLOWS];
    size_t nflows;
    double best_lpm, best_saving_kg;
    double plain_fuel_kg;           /* the forward model's own cycle fuel (no HHO) */
    double coupled_off_fuel_kg;     /* coupled run with HHO off: equals plain_fuel_kg */
    double *on_series;              /* owned: nflows x npoints, smart on/off at the output times */
    size_t npoints;
    hs_hho_recorder rec;            /* the per-step trace of the plain run */
    double *trace;                  /* owned: the recorder's three arrays */
} sim_hho_result;

/* Decode SIM_HHO_KEYS of root; the gain defaults to a constant reference_gain_pct. */
void sim_hho_decode(jr_ctx *c, json_t *root, const req_hho *h, sim_hho_req *q);

/* Check the request's compute budget (SIM_HHO_MAX_STEPS, SIM_HHO_MAX_WORK for the runs h
 * and q ask for), allocate the per-step trace of a run of cyc with options *o and hook its
 * recorder into *o (so the plain run records it: one run serves the answer and the
 * strategies). */
hs_status sim_hho_attach(jr_ctx *c, const hs_cycle *cyc, hs_sim_opts *o, const req_hho *h,
                         const sim_hho_req *q, sim_hho_result *r);

/* After the plain run (summary plain): every flow and strategy on the recorded trace, the
 * best flow, and, when asked, the coupled runs (options o without the recorder).
 * out_t_s/npoints: the output series' times for the hho_on arrays (NULL/0: none). */
hs_status sim_hho_analyse(jr_ctx *c, const hs_vehicle *v, const hs_cycle *cyc,
                          const hs_sim_opts *o, const req_hho *h, const sim_hho_req *q,
                          const hs_sim_summary *plain, const double *out_t_s, size_t npoints,
                          sim_hho_result *r);

/* Echo the request's gain model and options into the current "inputs" object. */
void sim_hho_write_inputs(jw *w, const sim_hho_req *q);

/* Write the "hho" object of the answer. */
void sim_hho_write(jw *w, const req_hho *h, const sim_hho_req *q, const sim_hho_result *r);

/* Write the time_series member "hho_on": one array per flow (smart strategy). */
void sim_hho_write_on(jw *w, const sim_hho_result *r);

/* Release what sim_hho_run allocated. */
void sim_hho_free(sim_hho_result *r);

#endif
