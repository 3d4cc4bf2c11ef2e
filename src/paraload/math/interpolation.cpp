#include "paraload/math/interpolation.hpp"

namespace paraload {

Segment locate(std::span<const double> x, double value) {
    Segment s;
    const std::size_t n = x.size();
    if (n <= 1) return s;  // a constant: no segment, never out of range
    if (value < x[0]) {
        s.upper = 1;
        s.fraction = 0;
        s.out_of_range = true;
        return s;
    }
    for (std::size_t i = 1; i < n; ++i) {
        if (value <= x[i]) {
            s.upper = i;
            s.fraction = (value - x[i - 1]) / (x[i] - x[i - 1]);
            return s;
        }
    }
    s.upper = n - 1;
    s.fraction = 1;
    // NaN compares false everywhere and lands here too: flag it.
    s.out_of_range = true;
    return s;
}

double interpolate(std::span<const double> y, const Segment& s) {
    if (s.upper == 0) return y[0];
    // Held ends return the end value exactly.
    if (s.out_of_range) return s.fraction == 0 ? y[s.upper - 1] : y[s.upper];
    return y[s.upper - 1] + (y[s.upper] - y[s.upper - 1]) * s.fraction;
}

Lookup1D lookup(const Table1D& table, double x) {
    const Segment s = locate(table.x, x);
    return {interpolate(table.y, s), s.out_of_range};
}

GridCell grid_cell(std::size_t na, const Segment& m, const Segment& a) {
    // Indices of the cell corners; a 1-point axis uses its only row/column,
    // and a held end uses the end row/column with a zero slope.
    const std::size_t i1 = m.upper, i0 = m.upper == 0 ? 0 : m.upper - 1;
    const std::size_t j1 = a.upper, j0 = a.upper == 0 ? 0 : a.upper - 1;
    double ms = m.upper == 0 ? 0.0 : m.fraction;
    double as = a.upper == 0 ? 0.0 : a.fraction;
    std::size_t mi0 = i0, mi1 = i1, aj0 = j0, aj1 = j1;
    if (m.out_of_range) mi0 = mi1 = (m.fraction == 0 ? i0 : i1), ms = 0;
    if (a.out_of_range) aj0 = aj1 = (a.fraction == 0 ? j0 : j1), as = 0;
    return {mi0 * na + aj0, mi1 * na + aj0, mi0 * na + aj1, mi1 * na + aj1, ms, as};
}

double bilinear(const Table2D& t, const Segment& m, const Segment& a) {
    return bilinear(t, grid_cell(t.alpha.size(), m, a));
}

}  // namespace paraload
