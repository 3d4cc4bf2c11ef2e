// The two-leg bridle of eqs. 97-122 in vector form, for the converged solve.
//
// The confluence point is where a circle of radius LH1 about attach point 1
// meets one of radius LH2 about attach point 2, on the left of the line
// from 1 to 2 (Figure 6); the angles the manual works with (sigma1, sigma2,
// phi) appear only through sines and cosines, which are cross and dot
// products of unit vectors. Mathematically the same as
// bridle_geometry.hpp (the tests cross-check them to 1e-12), it takes no
// trigonometric function, so the fixed point can afford several passes.
#pragma once

#include <Eigen/Core>

#include "paraload/case.hpp"
#include "paraload/tether/bridle_configuration.hpp"

namespace paraload {

using Vector2 = Eigen::Vector2d;

inline double cross(const Vector2& a, const Vector2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

// `v` turned a quarter to the left.
inline Vector2 quarter_left(const Vector2& v) {
    return {-v.y(), v.x()};
}

struct BridleLegs {
    Vector2 confluence;  // (A0BAR, B0BAR), eqs. 113-114
    Vector2 leg1;        // unit vector from attach point 1 to the confluence point
    Vector2 leg2;        // unit vector from attach point 2 to the confluence point
    double inv_leg1_length, inv_leg2_length;  // 1 / LH1, 1 / LH2 (stretched)
    // The pull may lie anywhere from leg1 (phi = -sigma1) to leg2
    // (phi = sigma2) with both legs taut.
};

// NaN members when the legs cannot meet.
BridleLegs bridle_legs(const Bridle& b, double leg1_length, double leg2_length);

// What bridle_legs() takes from the attach points alone, formed once for
// the passes of a solve.
struct BridleFrame {
    Vector2 attach1, attach2;
    double span;          // DL, |attach2 - attach1|
    double inv_two_span;  // 1 / (2 DL)
    Vector2 axis;         // unit vector from attach point 1 to 2
    Vector2 left;         // axis turned a quarter to the left: the confluence point's side
};
BridleFrame bridle_frame(const Bridle& b);
BridleLegs bridle_legs(const BridleFrame& f, double leg1_length, double leg2_length);

// Sines and cosines of the manual's angles for a pull in direction `pull`
// (unit, forebody axes) on the two-leg bridle `g`.
struct PullAngles {
    double sin_phi, cos_phi;    // phi from the ray origin -> confluence point
    double sin_sig1, cos_sig1;  // sigma1
    double sin_sig2, cos_sig2;  // sigma2
    double sin_sig12;           // sin(sigma1 + sigma2)
    double sin_sig2_minus_phi;  // sin(sigma2 - phi): leg 1's share, eq. 115
    double sin_sig1_plus_phi;   // sin(sigma1 + phi): leg 2's share, eq. 116
    double inv_ray_length;      // 1 / |confluence point|
};
PullAngles pull_angles(const BridleLegs& g, const Vector2& pull);
// The same with 1 / |confluence point| given.
PullAngles pull_angles(const BridleLegs& g, const Vector2& pull, double inv_ray_length);

// The bridle unstretched, where every converged solve starts (u = 0): its
// frame, legs and 1 / |C|, formed once by build_model() and used by the
// solve only while `bridle` is still the one they were formed from.
struct UnstretchedBridle {
    Bridle bridle;
    BridleFrame frame;
    BridleLegs legs;
    double inv_ray_length;
};
UnstretchedBridle unstretched_bridle(const Bridle& b);

// The bridle's compliances 1 / KBT and 1 / KBL (eqs. 119-120).
struct BridleCompliance {
    double transverse;    // 1 / KBT [m/N]
    double longitudinal;  // 1 / KBL [m/N]
};

// 1 / K_phi, the bridle's compliance at the pull's angle (eqs. 119-120 and
// 135: cos^2 phi / KBL + sin^2 phi / KBT, with 1 / KBL = (sin^2 sigma2 / KH1
// + sin^2 sigma1 / KH2) / sin^2(sigma1 + sigma2) and 1 / KBT the same with
// cosines), as numerator / denominator, from the confluence point C (not
// normalised), the riser's vector v from it and the legs' unit vectors: the
// sines and cosines are cross and dot products over |C| and |v|, which
// enter squared, so no square root or division is taken before K. The
// converged solve's tension waits on this chain at every pass. The same
// value as 1 / pull_off_stiffness() of bridle_stiffness() to a rounding.
struct ComplianceRatio {
    double numerator, denominator;
};
// KBT, KBL of the stretched bridle (eqs. 119-120).
ComplianceRatio stretched_compliance_ratio(const BridleLegs& g, const Vector2& riser,
                                           double inv_kh1, double inv_kh2);
// KBT, KBL given, as their inverses.
ComplianceRatio fixed_compliance_ratio(const BridleLegs& g, const Vector2& riser,
                                       const BridleCompliance& c);

// Which legs are taut. The confluence point is the point nearest the
// riser's end of the lens the two legs can reach (the intersection of the
// discs of radius LH1 about attach point 1 and LH2 about attach point 2): a
// corner of the lens (both legs taut; inside the cone of the legs, the
// manual's test -sigma1 <= phi <= sigma2), or a point of circle 1 (leg 2
// slack: the riser and leg 1 in line from attach point 1, eq. 137) or of
// circle 2 (leg 1 slack, eq. 138). Outside the cone the slack side is the
// one that leaves the riser the longer: this is exact on the arcs and keeps
// the tension continuous where the choice changes. The lens's other corner
// (the legs taut on the body's side of the line between the attach points)
// is not in the manual's model: there the same rule is used and
// `behind_bridle` says so.
struct BridleChoice {
    BridleConfiguration configuration;
    bool behind_bridle;
};
BridleChoice choose_configuration(const Bridle& b, double leg1_length, double leg2_length,
                                  const BridleLegs& g, const PullAngles& pull,
                                  const Vector2& riser_end);

}  // namespace paraload
