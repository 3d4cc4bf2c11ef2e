// Aerodynamic coefficients of a body against Mach number and |angle of
// attack| (SUBROUTINE AERO): bilinear in the tables, CN and Cm taking the
// sign of alpha.
#pragma once

#include "paraload/case.hpp"

namespace paraload {

struct Coefficients {
    double axial;           // CA
    double normal;          // CN
    double moment;          // Cm
    double damping_moment;  // Cmq [1/rad]
    bool mach_out_of_range;
    bool alpha_out_of_range;
};

// `moment_transfer` is added to Cm before the sign of alpha is applied, as a
// multiple of CN: the decelerator's APBAR / DP (its tables are about the
// confluence point); zero for the forebody.
Coefficients aerodynamic_coefficients(const AeroTables& t, double mach, double alpha,
                                      double moment_transfer);

}  // namespace paraload
