/*
 * manifold.h - mean-value gas path: compressible orifice, intake and exhaust manifolds as
 * filling-emptying volumes with pressure and temperature states (mass and energy balance
 * of an adiabatic ideal-gas volume):
 *
 *   dp/dt = kappa R / V (mdot_in T_in - mdot_out T)
 *   dT/dt = (1/m) (mdot_in (kappa T_in - T) - (kappa - 1) mdot_out T),   m = p V / (R T)
 *
 * Scheme. The manifolds' time constants (intake ~0.1 s, exhaust 0.02-0.08 s, the intake
 * conductance ~3 ms) are far below any useful vehicle step, so both volumes use a linearly
 * implicit (Rosenbrock-Euler) step: pressure first, with the outflow linearised around
 * the current pressure, then temperature implicit with the mass flows of the new pressure.
 * Each is one division, unconditionally stable and exact at steady state (mass balance
 * and T = T_in), which is what a 0.1 s vehicle step needs from a 3 ms subsystem.
 */
#ifndef HS_MANIFOLD_H
#define HS_MANIFOLD_H

#include <math.h>

/* Pressure ratio above which the orifice flow function is replaced by its secant to
 * (1, 0): removes the infinite slope at Pi -> 1 (LiU diesel model's PI_lin, MP 2.3). */
#define HS_ORIFICE_PI_LIN 0.99
/* Points of the tabulated functions: linear interpolation error < 1e-4 relative. */
#define HS_TAB_N 64

/* Compressible orifice flow function Psi(Pi), Pi = p_down / p_up (MP 2.3): choked below
 * (2/(k+1))^(k/(k-1)), isentropic above, linear for Pi > HS_ORIFICE_PI_LIN (negative for
 * Pi > 1: reverse flow of the same law, first order). Exact (pow); for tests and setup. */
double hs_orifice_psi(double pi, double kappa);

/* Mass flow (kg/s) through effective area cdA (m^2) from (p_up, T_up) to p_down. */
double hs_orifice_flow(double cda, double p_up, double t_up, double p_down, double r,
                       double kappa);

/* A function tabulated on a uniform grid of x in [x0, x0 + HS_TAB_N h]. */
typedef struct hs_tab {
    double x0, h, inv_h;
    double y[HS_TAB_N + 1];
} hs_tab;

/* Tabulate x^a on [lo, hi] (lo > 0). */
void hs_tab_pow(hs_tab *t, double lo, double hi, double a);

/* Linear interpolation, clamped to the table's range; *slope (if not NULL) gets dy/dx. */
static inline double hs_tab_eval(const hs_tab *t, double x, double *slope)
{
    double u = (x - t->x0) * t->inv_h;
    if (u < 0.0)
        u = 0.0;
    if (u > HS_TAB_N - 1e-9)
        u = HS_TAB_N - 1e-9;
    int i = (int)u;
    double f = u - i, d = t->y[i + 1] - t->y[i];
    if (slope)
        *slope = d * t->inv_h;
    return t->y[i] + f * d;
}

/* Psi(Pi) for one kappa, without pow per call: tabulated in s = sqrt(1 - Pi), in which Psi
 * is smooth down to the linear zone, plus the choke and linear zones in closed form. */
typedef struct hs_psi_tab {
    double pi_cr, psi_cr;   /* choke ratio and Psi there */
    double lin_k;           /* Psi = lin_k (1 - Pi) for Pi >= HS_ORIFICE_PI_LIN */
    hs_tab s;               /* Psi(s), s in [sqrt(1 - PI_LIN), sqrt(1 - pi_cr)] */
} hs_psi_tab;

void hs_psi_tab_init(hs_psi_tab *t, double kappa);

/* Psi(Pi) and dPsi/dPi (into *dpsi). */
static inline double hs_psi_eval(const hs_psi_tab *t, double pi, double *dpsi)
{
    if (pi <= t->pi_cr) {
        *dpsi = 0.0;
        return t->psi_cr;
    }
    if (pi >= HS_ORIFICE_PI_LIN) {
        *dpsi = -t->lin_k;
        return t->lin_k * (1.0 - pi);
    }
    double s = sqrt(1.0 - pi), ds;
    double psi = hs_tab_eval(&t->s, s, &ds);
    *dpsi = -ds / (2.0 * s);
    return psi;
}

/* Intake manifold step (implicit, see above). Inflow mdot_in = cond (p_src - p) at T_src
 * (reverse flow leaves at T); outflow to the cylinders mdot_cyl = c_cyl p / T (speed-
 * density, c_cyl = eta_v V_d omega / (4 pi R)). Updates *p, *t; returns the cylinder flow
 * of the step and writes the inflow to *mdot_in. */
double hs_intake_step(double *p, double *t, double vol, double r, double kappa, double dt,
                      double cond, double p_src, double t_src, double c_cyl, double *mdot_in);

/* Exhaust manifold step (implicit, see above): inflow mdot_in at t_in, outflow through the
 * orifice cda to p_down. Updates *p, *t; returns the outflow of the step. */
double hs_exhaust_step(double *p, double *t, double vol, double r, double kappa, double dt,
                       double mdot_in, double t_in, double cda, double p_down,
                       const hs_psi_tab *psi);

#endif
