#include "paraload/tether/spring_law.hpp"

#include <cmath>

namespace paraload {

RiserForce riser_force(double lt, double lt0, double ltd, double k, double c) {
    if (lt < lt0) return {0., 0.};
    return {k * (lt - lt0), c * ltd};
}

double system_stiffness(double ks, double kb) {
    if (std::isinf(kb)) return 2. * ks;
    return 2. * ks * kb / (2. * ks + kb);
}

}  // namespace paraload
