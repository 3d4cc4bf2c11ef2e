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

// Whether the four tables share one Mach and one alpha grid (the deck's
// format makes them; the case validation requires it).
bool tables_share_grid(const AeroTables& t);

// The same with tables_share_grid(t) known (the model forms it once): a
// shared grid is located once and its cell serves the four tables; other
// tables are each looked up on their own grid.
Coefficients aerodynamic_coefficients(const AeroTables& t, bool shared_grid, double mach,
                                      double alpha, double moment_transfer);

}  // namespace paraload
