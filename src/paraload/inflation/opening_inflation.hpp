// What the model reads from the opening at each evaluation, in the form the
// 1973 table model gives it (InflationState: SPI, MA, IYP), so the
// equations of motion can take either: the table's inflation_at(schedule, t)
// or this, from the opening's phase, the stage law and the canopy's air.
#pragma once

#include "paraload/inflation/canopy_air_mass.hpp"
#include "paraload/inflation/inflation_schedule.hpp"
#include "paraload/inflation/opening_phases.hpp"

namespace paraload {

struct OpeningInflation {
    InflationState state;         // area = S / C_A0, added mass = m_a, inertia = dry + air
    double drag_area = 0;         // S [m^2]
    double drag_area_rate = 0;    // [m^2/s]
    double diameter = 0;          // D0 sqrt(S / S_full) [m]
    double air_mass_rate = 0;     // dm_a/dt [kg/s], for the momentum force
    bool momentum_force = false;  // CanopyShape::include_momentum_force
};

// `reference_coefficient` is the decelerator's axial coefficient C_A0 its
// tables give at zero incidence: the model's reference area is S / C_A0,
// so that C_A0 q SPI is the drag. `dry_pitch_inertia` [kg m^2] is the
// decelerator's own, without air.
OpeningInflation opening_inflation(const OpeningSequence& sequence, const CanopyShape& shape,
                                   const OpeningState& state, double t, double air_density,
                                   double dry_pitch_inertia, double reference_coefficient);

}  // namespace paraload
