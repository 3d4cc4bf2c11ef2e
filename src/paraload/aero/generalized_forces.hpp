// The non-conservative generalized forces of the aerodynamics, eqs. 85-90.
#pragma once

#include "paraload/aero/aerodynamic_coefficients.hpp"

namespace paraload {

struct BodyForces {
    double x;      // Q_X  [N]
    double z;      // Q_Z  [N]
    double pitch;  // Q_theta [N m]
};

// Eqs. 85, 86, 90 for the forebody (without the reaction-control torque),
// eqs. 87-89 for the decelerator: q S (CA, CN) resolved on the inertial axes
// and q S d (Cm + Cmq theta' d / V). `rate_speed` is the speed that
// non-dimensionalises the pitch rate (zero gives no damping term).
// `normal_area` is the area multiplying CN in the X force: S for the
// forebody; S_p (eq. 87) or the listing's unset SP = 0 for the decelerator.
BodyForces aerodynamic_forces(const Coefficients& c, double dynamic_pressure, double area,
                              double normal_area, double length, double sin_pitch, double cos_pitch,
                              double pitch_rate, double rate_speed);

}  // namespace paraload
