// Table look-up as the 1973 AERO and SUBR do it: search for the first
// breakpoint not below the argument, then interpolate linearly in the
// segment that ends there (so at a breakpoint the segment on its left is
// used). Outside the table the end value is held and the caller is told,
// where the listing ran off the end of its arrays.
#pragma once

#include <cstddef>
#include <span>

#include "paraload/case.hpp"

namespace paraload {

struct Segment {
    std::size_t upper = 0;  // index of the segment's right end (>= 1), or 0 for a 1-point table
    double fraction = 0;    // position within the segment, 0..1
    bool out_of_range = false;
};

// Where x falls among strictly increasing breakpoints.
Segment locate(std::span<const double> breakpoints, double x);

// The value of y at a located segment, computed in the listing's order
// y(i-1) + (y(i) - y(i-1)) * fraction.
double interpolate(std::span<const double> y, const Segment& s);

struct Lookup1D {
    double value;
    bool out_of_range;
};
Lookup1D lookup(const Table1D& table, double x);

// Bilinear look-up of a coefficient table at located Mach and alpha
// segments, in the listing's operation order; a held axis has zero slope.
double bilinear(const Table2D& table, const Segment& mach, const Segment& alpha);

}  // namespace paraload
