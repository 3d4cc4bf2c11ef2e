// Table look-up as AERO and SUBR do it: the first breakpoint not below the
// argument ends the segment (so at a breakpoint the segment on its LEFT is
// used, with fraction 1); outside the table the end value is held and
// flagged.
#include "paraload/math/interpolation.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace paraload {
namespace {

const std::vector<double> kX = {0.0, 1.0, 3.0};
const std::vector<double> kY = {10.0, 20.0, 60.0};

TEST(Interpolation, BetweenBreakpoints) {
    // x = 2: segment [1, 3], fraction (2 - 1) / 2 = 0.5, y = 20 + 40 * 0.5 = 40.
    const Segment s = locate(kX, 2.0);
    EXPECT_EQ(s.upper, 2u);
    EXPECT_DOUBLE_EQ(s.fraction, 0.5);
    EXPECT_FALSE(s.out_of_range);
    EXPECT_DOUBLE_EQ(interpolate(kY, s), 40.0);
    // x = 0.25: segment [0, 1], y = 10 + 10 * 0.25 = 12.5.
    EXPECT_DOUBLE_EQ(interpolate(kY, locate(kX, 0.25)), 12.5);
}

TEST(Interpolation, AtAnInteriorBreakpointTheLeftSegmentIsUsed) {
    // x = 1 ends segment [0, 1]: upper 1, fraction 1 (not upper 2, fraction 0).
    const Segment s = locate(kX, 1.0);
    EXPECT_EQ(s.upper, 1u);
    EXPECT_EQ(s.fraction, 1.0);
    EXPECT_FALSE(s.out_of_range);
    EXPECT_EQ(interpolate(kY, s), 20.0);
}

TEST(Interpolation, AtBothEnds) {
    const Segment first = locate(kX, 0.0);
    EXPECT_EQ(first.upper, 1u);
    EXPECT_EQ(first.fraction, 0.0);
    EXPECT_FALSE(first.out_of_range);
    EXPECT_EQ(interpolate(kY, first), 10.0);
    const Segment last = locate(kX, 3.0);
    EXPECT_EQ(last.upper, 2u);
    EXPECT_EQ(last.fraction, 1.0);
    EXPECT_FALSE(last.out_of_range);
    EXPECT_EQ(interpolate(kY, last), 60.0);
}

TEST(Interpolation, OutsideTheRangeTheEndValueIsHeldAndFlagged) {
    const Segment below = locate(kX, -5.0);
    EXPECT_TRUE(below.out_of_range);
    EXPECT_EQ(interpolate(kY, below), 10.0);  // not extrapolated to -40
    const Segment above = locate(kX, 7.0);
    EXPECT_TRUE(above.out_of_range);
    EXPECT_EQ(interpolate(kY, above), 60.0);  // not extrapolated to 140
    const Table1D t{kX, kY};
    EXPECT_EQ(lookup(t, -5.0).value, 10.0);
    EXPECT_TRUE(lookup(t, -5.0).out_of_range);
    EXPECT_EQ(lookup(t, 7.0).value, 60.0);
    EXPECT_TRUE(lookup(t, 7.0).out_of_range);
    EXPECT_DOUBLE_EQ(lookup(t, 2.0).value, 40.0);
    EXPECT_FALSE(lookup(t, 2.0).out_of_range);
}

TEST(Interpolation, SinglePointTableIsAConstantNeverOutOfRange) {
    const Table1D t{{5.0}, {42.0}};
    for (double x : {-1e9, 0.0, 5.0, 1e9}) {
        const Lookup1D l = lookup(t, x);
        EXPECT_EQ(l.value, 42.0) << x;
        EXPECT_FALSE(l.out_of_range) << x;
    }
    const Segment s = locate(t.x, 100.0);
    EXPECT_EQ(s.upper, 0u);
    EXPECT_FALSE(s.out_of_range);
}

TEST(Interpolation, NaNArgumentIsFlaggedAndGivesAFiniteEndValue) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Segment s = locate(kX, nan);
    EXPECT_TRUE(s.out_of_range);
    EXPECT_TRUE(std::isfinite(interpolate(kY, s)));
    EXPECT_TRUE(lookup(Table1D{kX, kY}, nan).out_of_range);
}

// A 2-Mach x 3-alpha table with distinct rows:
//   Mach 0:  0, 10, 20  at alpha 0, 1, 2
//   Mach 10: 100, 110, 120
Table2D two_by_three() {
    return {{0.0, 10.0}, {0.0, 1.0, 2.0}, {0.0, 10.0, 20.0, 100.0, 110.0, 120.0}};
}

double at(const Table2D& t, double mach, double alpha) {
    return bilinear(t, locate(t.mach, mach), locate(t.alpha, alpha));
}

TEST(Interpolation, BilinearAtTheFourCornersAndTheCellCentre) {
    const Table2D t = two_by_three();
    EXPECT_EQ(at(t, 0.0, 0.0), 0.0);
    EXPECT_EQ(at(t, 0.0, 2.0), 20.0);
    EXPECT_EQ(at(t, 10.0, 0.0), 100.0);
    EXPECT_EQ(at(t, 10.0, 2.0), 120.0);
    // Centre of the cell Mach 0-10, alpha 0-1: (0 + 10 + 100 + 110) / 4 = 55.
    EXPECT_DOUBLE_EQ(at(t, 5.0, 0.5), 55.0);
    // Centre of the cell Mach 0-10, alpha 1-2: (10 + 20 + 110 + 120) / 4 = 65.
    EXPECT_DOUBLE_EQ(at(t, 5.0, 1.5), 65.0);
    // Mach 2.5, alpha 1.75: row values 17.5 and 117.5, 17.5 + 100 * 0.25 = 42.5.
    EXPECT_DOUBLE_EQ(at(t, 2.5, 1.75), 42.5);
}

TEST(Interpolation, HeldMachWithInterpolatedAlpha) {
    const Table2D t = two_by_three();
    // Mach 12 > 10: row Mach 10 held, alpha 1.5 interpolated: 115.
    const Segment m = locate(t.mach, 12.0);
    EXPECT_TRUE(m.out_of_range);
    EXPECT_DOUBLE_EQ(bilinear(t, m, locate(t.alpha, 1.5)), 115.0);
    // Mach -1 < 0: row Mach 0 held: 15.
    EXPECT_DOUBLE_EQ(at(t, -1.0, 1.5), 15.0);
    // Alpha held above its range with Mach interpolated: Mach 5, alpha 3:
    // column alpha 2 held, (20 + 120) / 2 = 70.
    EXPECT_DOUBLE_EQ(at(t, 5.0, 3.0), 70.0);
}

TEST(Interpolation, SingleMachRowTable) {
    // One Mach number: the row is used at every Mach, never out of range.
    const Table2D t{{0.6}, {0.0, 1.0, 2.0}, {0.0, 10.0, 20.0}};
    for (double mach : {0.0, 0.6, 5.0}) {
        const Segment m = locate(t.mach, mach);
        EXPECT_FALSE(m.out_of_range);
        EXPECT_DOUBLE_EQ(bilinear(t, m, locate(t.alpha, 1.5)), 15.0) << mach;
        EXPECT_EQ(bilinear(t, m, locate(t.alpha, 2.0)), 20.0) << mach;
    }
}

TEST(Interpolation, SampleForebodyAxialForceAt166Degrees) {
    // The sample's CCA: two identical Mach rows (Mach 0 and 10) of
    // 4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55 at 0, 45, 80, 90, 110, 135,
    // 180 deg. At Mach 0.6, alpha = 166 deg: segment 135-180, fraction 31/45,
    // CA = -1.1 + 0.55 * 31 / 45 = -0.721111 (the manual prints CA -0.72111).
    constexpr double deg = std::numbers::pi / 180.0;
    const std::vector<double> row = {4.85, 2.3, -0.68, -1.0, -1.2, -1.1, -0.55};
    Table2D cca;
    cca.mach = {0.0, 10.0};
    for (double a : {0.0, 45.0, 80.0, 90.0, 110.0, 135.0, 180.0}) cca.alpha.push_back(a * deg);
    cca.values = row;
    cca.values.insert(cca.values.end(), row.begin(), row.end());
    const Segment m = locate(cca.mach, 0.6);
    const Segment a = locate(cca.alpha, 166.0 * deg);
    EXPECT_EQ(a.upper, 6u);
    EXPECT_NEAR(a.fraction, 31.0 / 45.0, 1e-14);
    const double ca = bilinear(cca, m, a);
    EXPECT_NEAR(ca, -1.1 + 0.55 * 31.0 / 45.0, 1e-14);
    EXPECT_NEAR(ca, -0.72111, 5e-6);  // printed to 5 decimals
}

}  // namespace
}  // namespace paraload

namespace paraload {
namespace {

// bilinear() as it was written before the cell was split off, the
// listing's formula on the corner indices: the reference the one-cell
// look-up must reproduce bit for bit.
double listing_bilinear(const Table2D& t, const Segment& m, const Segment& a) {
    const std::size_t na = t.alpha.size();
    auto c = [&](std::size_t i, std::size_t j) { return t.values[i * na + j]; };
    const std::size_t i1 = m.upper, i0 = m.upper == 0 ? 0 : m.upper - 1;
    const std::size_t j1 = a.upper, j0 = a.upper == 0 ? 0 : a.upper - 1;
    double ms = m.upper == 0 ? 0.0 : m.fraction;
    double as = a.upper == 0 ? 0.0 : a.fraction;
    std::size_t mi0 = i0, mi1 = i1, aj0 = j0, aj1 = j1;
    if (m.out_of_range) mi0 = mi1 = (m.fraction == 0 ? i0 : i1), ms = 0;
    if (a.out_of_range) aj0 = aj1 = (a.fraction == 0 ? j0 : j1), as = 0;
    const double left = (c(mi1, aj0) - c(mi0, aj0)) * ms + c(mi0, aj0);
    const double right = (c(mi1, aj1) - c(mi0, aj1)) * ms + c(mi0, aj1);
    return left + (right - left) * as;
}

TEST(Interpolation, OneCellServesEveryTableOnItsGridExactly) {
    // Four tables on one 3 x 4 grid with unrelated values; one cell per
    // point, swept inside, on the breakpoints and beyond both ends of each
    // axis (NaN included), against the listing's formula table by table.
    const std::vector<double> mach = {0.0, 0.8, 2.5};
    const std::vector<double> alpha = {0.0, 0.7, 1.9, 3.1};
    std::vector<Table2D> tables;
    for (int k = 0; k < 4; ++k) {
        Table2D t{mach, alpha, {}};
        for (int i = 0; i < 12; ++i) t.values.push_back(std::sin(1.7 * i + k) * (k + 1) * 3.3);
        tables.push_back(t);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    int points = 0;
    for (double m : {-0.5, 0.0, 0.1, 0.8, 1.3, 2.5, 3.0, nan}) {
        for (double a : {-1.0, 0.0, 0.33, 0.7, 1.0, 1.9, 2.2, 3.1, 4.0, nan}) {
            const Segment sm = locate(mach, m), sa = locate(alpha, a);
            const GridCell cell = grid_cell(alpha.size(), sm, sa);
            for (const Table2D& t : tables) {
                const double want = listing_bilinear(t, sm, sa);
                EXPECT_EQ(bilinear(t, cell), want) << m << " " << a;
                EXPECT_EQ(bilinear(t, sm, sa), want) << m << " " << a;
            }
            ++points;
        }
    }
    EXPECT_EQ(points, 80);
}

TEST(Interpolation, OneCellOnOnePointAxes) {
    // A single Mach row and a single alpha column: the only row or column,
    // never held.
    const Table2D row{{0.6}, {0.0, 1.0, 2.0}, {0.0, 10.0, 20.0}};
    const Table2D column{{0.0, 1.0}, {0.5}, {3.0, 7.0}};
    for (double x : {-1.0, 0.25, 0.6, 1.5, 5.0}) {
        const Segment m1 = locate(row.mach, x), a1 = locate(row.alpha, x);
        EXPECT_EQ(bilinear(row, grid_cell(row.alpha.size(), m1, a1)),
                  listing_bilinear(row, m1, a1));
        const Segment m2 = locate(column.mach, x), a2 = locate(column.alpha, x);
        EXPECT_EQ(bilinear(column, grid_cell(column.alpha.size(), m2, a2)),
                  listing_bilinear(column, m2, a2));
    }
}

}  // namespace
}  // namespace paraload
