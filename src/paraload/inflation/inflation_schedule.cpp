#include "paraload/inflation/inflation_schedule.hpp"

#include "paraload/math/interpolation.hpp"

namespace paraload {

InflationState inflation_at(const InflationSchedule& s, double t) {
    const Segment seg = locate(s.time, t);
    return {interpolate(s.area, seg), interpolate(s.added_mass, seg),
            interpolate(s.pitch_inertia, seg), seg.out_of_range};
}

}  // namespace paraload
