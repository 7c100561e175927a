/* gear_rule.c - the engine-speed gear rule (see gear_rule.h). */
#include "gear_rule.h"

/* Below this speed (m/s) the car counts as stopped for gear choice. */
#define STOP_MS 0.5

int hs_gear_rule(const hs_vehicle *v, const hs_fl_tab *fl, int gear, double v_ms, double f_req,
                 double held_s)
{
    if (v_ms < STOP_MS)
        return f_req > 0.0 ? 1 : 0;
    double eta = v->gearbox_eff * v->final_drive_eff;
    double wr = v_ms / v->wheel_radius_m;
    double w_hi = 0.95 * v->rev_limit_rads;
    int usable[HS_VEHICLE_MAX_GEARS + 1] = {0};
    double w[HS_VEHICLE_MAX_GEARS + 1] = {0};
    for (int g = 1; g <= v->n_gears; g++) {
        double gr = v->gear_ratio[g - 1] * v->final_drive_ratio;
        w[g] = wr * gr;
        if (w[g] < v->shift_down_speed_rads || w[g] > w_hi)
            continue;
        double t_need = 0.0;
        if (f_req > 0.0)
            t_need = (f_req * v->wheel_radius_m / gr + v->gearbox_drag_nm +
                      v->gearbox_drag_nm_s * w[g]) / eta;
        usable[g] = t_need <= v->shift_max_load * hs_fl_eval(fl, w[g]);
    }
    if (gear >= 1 && gear <= v->n_gears && usable[gear] && held_s < v->shift_min_gear_time_s)
        return gear;
    for (int g = v->n_gears; g >= 1; g--) {
        if (!usable[g])
            continue;
        if (gear >= 1 && g > gear && w[g] < v->shift_up_speed_rads)
            continue;
        return g;
    }
    if (gear >= 1 && gear <= v->n_gears && usable[gear])
        return gear;
    if (w[1] < v->shift_down_speed_rads)
        return f_req > 0.0 ? 1 : 0;
    /* overloaded in every gear that does not overspeed: the lowest of them (most torque) */
    for (int g = 1; g <= v->n_gears; g++)
        if (w[g] <= w_hi)
            return g;
    return v->n_gears;
}
