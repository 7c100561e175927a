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
    double p0 = *p, t0 = *t;
    double t_in = p_src >= p0 ? t_src : t0;
    double g = dt * kappa * r / vol;
    /* implicit in p: p1 = p0 + g (cond (p_src - p1) t_in - c_cyl p1); mdot_out T = c_cyl p */
    double p1 = (p0 + g * cond * p_src * t_in) / (1.0 + g * (cond * t_in + c_cyl));
    double mi = cond * (p_src - p1);
    double mo = c_cyl * p1 / t0;
    double in = mi > 0.0 ? mi : 0.0;
    double out = mo + (mi < 0.0 ? -mi : 0.0);
    double k = dt * r * t0 / (p1 * vol); /* dt / m */
    *t = (t0 + k * kappa * in * t_src) / (1.0 + k * (in + (kappa - 1.0) * out));
    *p = p1;
    *mdot_in = mi;
    return mo;
}

double hs_exhaust_step(double *p, double *t, double vol, double r, double kappa, double dt,
                       double mdot_in, double t_in, double cda, double p_down,
                       const hs_psi_tab *psi)
{
    double p0 = *p, t0 = *t;
    double c = cda / sqrt(r * t0);
    double g = dt * kappa * r / vol;
    /* implicit Euler in p, p1 = p0 + g (mdot_in t_in - mo(p1) t0), by Newton from p0: the
     * first iterate is the linearly implicit step; more only after a large pressure drop
     * (a sudden loss of inflow can overshoot the convex outflow law), at most 4 */
    double p1 = p0, mo = 0.0, dmo = 0.0;
    for (int it = 0; it < 4; it++) {
        double pi = p_down / p1, dpsi;
        double ps = hs_psi_eval(psi, pi, &dpsi);
        mo = c * p1 * ps;
        dmo = c * (ps - pi * dpsi); /* d(p Psi(p_down/p))/dp */
        double res = p1 - p0 - g * (mdot_in * t_in - mo * t0);
        double step = res / (1.0 + g * t0 * dmo);
        double pn = p1 - step;
        if (pn < 0.5 * p1)
            pn = 0.5 * p1;
        p1 = pn;
        /* the linearly implicit step is accurate unless it dropped far towards p_down */
        if (it == 0 && p1 > p0 - 0.3 * (p0 - p_down))
            break;
        if (fabs(step) < 1e-6 * p0)
            break;
    }
    /* mass conserved in the step: the outflow that the pressure update used */
    mo = (mdot_in * t_in - (p1 - p0) / g) / t0;
    double k = dt * r * t0 / (p1 * vol); /* dt / m */
    double in = mdot_in > 0.0 ? mdot_in : 0.0;
    double out = mo > 0.0 ? mo : 0.0;
    *t = (t0 + k * kappa * in * t_in) / (1.0 + k * (in + (kappa - 1.0) * out));
    *p = p1;
    return mo;
}
