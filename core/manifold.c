/* manifold.c - orifice, tables and the implicit manifold steps (see manifold.h). */
#include "manifold.h"

static double psi_isentropic(double pi, double kappa)
{
    double a = pow(pi, 2.0 / kappa) - pow(pi, (kappa + 1.0) / kappa);
    return sqrt(2.0 * kappa / (kappa - 1.0) * (a > 0.0 ? a : 0.0));
}

static double pi_crit(double kappa) { return pow(2.0 / (kappa + 1.0), kappa / (kappa - 1.0)); }

double hs_orifice_psi(double pi, double kappa)
{
    double pc = pi_crit(kappa);
    if (pi <= pc)
        pi = pc;
    if (pi >= HS_ORIFICE_PI_LIN)
        return psi_isentropic(HS_ORIFICE_PI_LIN, kappa) * (1.0 - pi) / (1.0 - HS_ORIFICE_PI_LIN);
    return psi_isentropic(pi, kappa);
}

double hs_orifice_flow(double cda, double p_up, double t_up, double p_down, double r,
                       double kappa)
{
    return cda * p_up / sqrt(r * t_up) * hs_orifice_psi(p_down / p_up, kappa);
}

void hs_tab_pow(hs_tab *t, double lo, double hi, double a)
{
    t->x0 = lo;
    t->h = (hi - lo) / HS_TAB_N;
    t->inv_h = 1.0 / t->h;
    for (int i = 0; i <= HS_TAB_N; i++)
        t->y[i] = pow(lo + i * t->h, a);
}

void hs_psi_tab_init(hs_psi_tab *t, double kappa)
{
    t->pi_cr = pi_crit(kappa);
    t->psi_cr = psi_isentropic(t->pi_cr, kappa);
    t->lin_k = psi_isentropic(HS_ORIFICE_PI_LIN, kappa) / (1.0 - HS_ORIFICE_PI_LIN);
    double s0 = sqrt(1.0 - HS_ORIFICE_PI_LIN), s1 = sqrt(1.0 - t->pi_cr);
    t->s.x0 = s0;
    t->s.h = (s1 - s0) / HS_TAB_N;
    t->s.inv_h = 1.0 / t->s.h;
    for (int i = 0; i <= HS_TAB_N; i++) {
        double s = s0 + i * t->s.h;
        t->s.y[i] = psi_isentropic(1.0 - s * s, kappa);
    }
}

double hs_intake_step(double *p, double *t, double vol, double r, double kappa, double dt,
                      double cond, double p_src, double t_src, double c_cyl, double *mdot_in)
{
    hs_intake_k k;
    hs_intake_prep(&k, vol, r, kappa, dt, cond);
    return hs_intake_k_step(&k, p, t, 1.0 / *t, p_src, t_src, c_cyl, mdot_in);
}

double hs_exhaust_step(double *p, double *t, double vol, double r, double kappa, double dt,
                       double mdot_in, double t_in, double cda, double p_down,
                       const hs_psi_tab *psi)
{
    hs_exhaust_k k;
    hs_exhaust_prep(&k, vol, r, kappa, dt, p_down, psi);
    return hs_exhaust_k_step(&k, p, t, 1.0 / *t, 1.0 / sqrt(r * *t), mdot_in, t_in, cda);
}
