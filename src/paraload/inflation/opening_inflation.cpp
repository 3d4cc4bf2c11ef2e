#include "paraload/inflation/opening_inflation.hpp"

namespace paraload {

OpeningInflation opening_inflation(const OpeningSequence& seq, const CanopyShape& shape,
                                   const OpeningState& state, double t, double rho,
                                   double dry_pitch_inertia, double reference_coefficient) {
    OpeningInflation out;
    const DragAreaSample s = opening_drag_area(seq, state, t);
    out.drag_area = s.drag_area;
    out.drag_area_rate = s.rate;
    out.diameter = canopy_diameter(seq.canopy, s.drag_area);
    const CanopyAirMass air = canopy_air_mass(
        shape, out.diameter, canopy_diameter_rate(seq.canopy, s.drag_area, s.rate), rho);
    out.air_mass_rate = air.mass_rate;
    out.momentum_force = shape.include_momentum_force;
    out.state = {s.drag_area / reference_coefficient, air.total,
                 dry_pitch_inertia + air.pitch_inertia, false};
    return out;
}

}  // namespace paraload
