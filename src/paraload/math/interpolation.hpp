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

// bilinear() in two, for several tables on one grid (a body's four
// coefficient tables): the cell's corners and weights once, then each
// table's values in the same operations, so exactly bilinear()'s result.
struct GridCell {
    // Offsets into Table2D::values (Mach rows, alpha fastest) of the corners
    // at (lower Mach, lower alpha), (upper Mach, lower alpha), (lower Mach,
    // upper alpha), (upper Mach, upper alpha); a held axis repeats an index.
    std::size_t m0a0, m1a0, m0a1, m1a1;
    double mach_weight, alpha_weight;  // 0 on a held or 1-point axis
};
GridCell grid_cell(std::size_t alpha_count, const Segment& mach, const Segment& alpha);
// Inline: a few operations, called four times per body and evaluation.
inline double bilinear(const Table2D& t, const GridCell& g) {
    const double* c = t.values.data();
    // CA=(C(I,J-1)-C(I-1,J-1))*AMSL+C(I-1,J-1)+((C(I,J)-C(I-1,J))*AMSL+C(I-1,J)
    //    -((C(I,J-1)-C(I-1,J-1))*AMSL+C(I-1,J-1)))*ALPSL
    const double left = (c[g.m1a0] - c[g.m0a0]) * g.mach_weight + c[g.m0a0];
    const double right = (c[g.m1a1] - c[g.m0a1]) * g.mach_weight + c[g.m0a1];
    return left + (right - left) * g.alpha_weight;
}

}  // namespace paraload
