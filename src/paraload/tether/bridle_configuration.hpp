// Which bridle legs carry the riser's pull (manual section III-2).
#pragma once

namespace paraload {

enum class BridleConfiguration {
    both_legs,         // riser at the confluence point (A0BAR, B0BAR)
    at_attach_point2,  // leg 1 slack: riser + leg 2 from attach point 2
    at_attach_point1,  // leg 2 slack: riser + leg 1 from attach point 1
};

}  // namespace paraload
