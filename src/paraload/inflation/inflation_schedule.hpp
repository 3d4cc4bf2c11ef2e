// The decelerator's inflation against time (AERO): reference area, added
// mass and pitch inertia, linear between the TTI breakpoints. Reefing stages
// are flat stretches of the table.
#pragma once

#include "paraload/case.hpp"

namespace paraload {

struct InflationState {
    double area;           // SPI [m^2]
    double added_mass;     // MA  [kg]
    double pitch_inertia;  // IYP [kg m^2], added mass included
    bool out_of_range;     // time outside the table: end values held
};

InflationState inflation_at(const InflationSchedule& schedule, double t);

}  // namespace paraload
