// The horizontal gust VG against time (SUBR): it enters the relative wind,
// the Mach number and the dynamic pressure of both bodies.
#pragma once

#include "paraload/case.hpp"
#include "paraload/math/interpolation.hpp"

namespace paraload {

inline Lookup1D gust_at(const Table1D& gust, double t) {
    return lookup(gust, t);
}

}  // namespace paraload
