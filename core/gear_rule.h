/*
 * gear_rule.h - the engine-speed gear rule used when neither the options nor the cycle
 * prescribe gears (until the GTR 15 procedure replaces it):
 *   - stopped (v < 0.5 m/s): 1st if traction is demanded, else neutral;
 *   - a gear g is usable when its engine speed is in [shift_down, 0.95 rev limit] and the
 *     torque it needs is <= shift_max_load x full load there;
 *   - keep the current gear while it is usable and held < shift_min_gear_time_s;
 *   - otherwise take the highest usable gear, upshifting only into gears that keep the
 *     engine >= shift_up (hysteresis between shift_down and shift_up);
 *   - no gear usable: 1st (launch slip) when traction is demanded and 1st is below
 *     shift_down, neutral (clutch open) when it is not; else the lowest gear that does not
 *     overspeed (the most wheel torque).
 */
#ifndef HS_GEAR_RULE_H
#define HS_GEAR_RULE_H

#include "engine.h"
#include "vehicle.h"

/* Gear (0 = neutral) for speed v_ms with demanded wheel force f_req (N), current gear and
 * the time it has been held; fl is v's full-load curve (hs_fl_tab_init). */
int hs_gear_rule(const hs_vehicle *v, const hs_fl_tab *fl, int gear, double v_ms, double f_req,
                 double held_s);

#endif
