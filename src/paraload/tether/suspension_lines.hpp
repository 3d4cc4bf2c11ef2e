// Suspension-line geometry of the decelerator, manual section III-3
// (Figure 9): the canopy's many lines as two lines LS1, LS2 from the skirt
// points (DLP apart) to the confluence point where the riser ends.
#pragma once

#include "paraload/case.hpp"
#include "paraload/math/constants.hpp"

namespace paraload {

// Eqs. 123-128, as SUBROUTINE SUSPEN computes them.
struct SuspensionGeometry {
    double EPSP1, EPSP2;  // eqs. 123-124
    double LOP;           // eq. 125: c.g. to confluence point
    double LAMOP;         // the angle at the c.g. (printed LAMOP)
    double NUP;           // eq. 126
    double APBAR, BPBAR;  // eqs. 127-128: the confluence point in body axes
};
SuspensionGeometry suspension_geometry(double line1_length, double line2_length, double skirt_span,
                                       const AngleConstants& k);

// Eq. 132: the stretch of each line under riser tension at pull-off angle mu.
struct LineStretch {
    double line1;  // DLS1 [m]
    double line2;  // DLS2 [m]
};
LineStretch line_stretch(double tension, double line_stiffness, double mu,
                         const SuspensionGeometry& g);

}  // namespace paraload
