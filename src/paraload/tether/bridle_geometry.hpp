// Bridle geometry and loads, manual section III-2 (Figures 6 and 8).
//
// Two legs of lengths LH1, LH2 run from attach points 1 and 2 on the
// forebody to the confluence point, where the riser starts. While both legs
// are taut the riser pulls from the confluence point (A0BAR, B0BAR); when the
// riser's pull-off angle leaves the sector (-SIG1, SIG2) one leg goes slack
// and the riser, with the other leg, acts at that leg's attach point.
#pragma once

#include "paraload/case.hpp"
#include "paraload/math/constants.hpp"

namespace paraload {

// Eqs. 97-114, as SUBROUTINE BRIDLE computes them (angles in radians).
struct BridleGeometry {
    double L1, L2, DL;        // eqs. 97-99
    double BET1, BET2;        // eqs. 100-101
    double EPS1, EPS2;        // eqs. 102-103
    double ETA1, ETA2;        // eqs. 104-105: sector limits when one leg is slack
    double L0;                // eq. 106
    double LAM1, LAM2, LAM0;  // eqs. 107-109
    double SIG1, SIG2;        // eqs. 110-111: sector limits with both legs taut
    double NU;                // eq. 112
    double A0BAR, B0BAR;      // eqs. 113-114: the confluence point
};

// Geometry of the bridle with legs of the given (possibly stretched) lengths.
// Non-finite members mean the legs cannot meet (no triangle).
BridleGeometry bridle_geometry(double leg1_length, double leg2_length, const Bridle& bridle,
                               const AngleConstants& k);

// Eqs. 119-120: the bridle's transverse and longitudinal spring constants.
struct BridleStiffness {
    double transverse;    // KBT [N/m]
    double longitudinal;  // KBL [N/m]
};
BridleStiffness bridle_stiffness(double sig1, double sig2, double kh1, double kh2);
// The same from the sines and cosines of sigma1, sigma2 and their sum.
BridleStiffness bridle_stiffness(double sin_sig1, double cos_sig1, double sin_sig2, double cos_sig2,
                                 double sin_sig12, double kh1, double kh2);

// Eq. 135: the bridle's spring constant at pull-off angle phi.
double pull_off_stiffness(const BridleStiffness& s, double phi);
double pull_off_stiffness(const BridleStiffness& s, double sin_phi, double cos_phi);

// Eqs. 115-118: the stretch of each leg under riser tension `tension`
// pulling at angle phi (both legs taut).
struct LegStretch {
    double leg1;  // DL1 [m]
    double leg2;  // DL2 [m]
};
LegStretch leg_stretch(double tension, double phi, double sig1, double sig2, double kh1,
                       double kh2);
// The same from each leg's share: sin(sigma2 - phi) for leg 1,
// sin(sigma1 + phi) for leg 2, over sin(sigma1 + sigma2).
LegStretch leg_stretch_from_shares(double tension, double share1, double share2, double sin_sig12,
                                   double kh1, double kh2);

}  // namespace paraload
