// The air the decelerator carries along: the air enclosed by the canopy and
// its apparent (added) mass, both from the inflated volume of a
// semi-ellipsoidal canopy, the pitch inertia that air adds, and the
// momentum force -d(m_a)/dt V_air of the air being brought up to speed.
#pragma once

#include <string>
#include <vector>

namespace paraload {

struct CanopyShape {
    // D_p / D [-]: the inflated canopy's projected diameter over the nominal
    // diameter its drag area corresponds to (about 0.6-0.7 for flat and
    // conical canopies).
    double projected_diameter_ratio = 0.67;
    double depth_ratio = 1.0;  // h / R_p [-], crown depth over projected radius; 1 = hemisphere
    // k_a [-]: apparent mass over the mass of air filling the inflated
    // volume (rho V). Of order 1 for cup shapes; CML's k rho pi D^3 / 8 is
    // k_a = 1.5 k on a hemisphere of diameter D.
    double apparent_mass_coefficient = 1.0;
    bool include_enclosed_air = true;  // add rho V, the air inside, to the moving mass
    // a [m]: from the decelerator's pitch axis to the skirt plane, toward the crown.
    double skirt_offset = 0;
    // The model adds air_momentum_force to the decelerator's forces (off:
    // the air mass is inertia only, as the 1973 model's MA).
    bool include_momentum_force = false;
};

struct CanopyAirMass {
    double volume = 0;         // V = (2/3) pi h R_p^2 [m^3]
    double enclosed_mass = 0;  // rho V, or 0 when not included [kg]
    double apparent_mass = 0;  // k_a rho V [kg]
    double total = 0;          // enclosed + apparent [kg]
    double mass_rate = 0;      // d(total)/dt at constant density [kg/s]
    double pitch_inertia = 0;  // of the air about the pitch axis [kg m^2]
};

// `diameter` is the nominal diameter D the drag area corresponds to
// (canopy_diameter in reef_stages.hpp), `diameter_rate` its rate.
CanopyAirMass canopy_air_mass(const CanopyShape& shape, double diameter, double diameter_rate,
                              double air_density);

struct PlaneForce {
    double x = 0;  // [N]
    double z = 0;  // [N]
};

// -dm_a/dt (V - V_wind): the force on the decelerator when its air mass
// grows while it moves through the air at (air_velocity_x, air_velocity_z).
PlaneForce air_momentum_force(double air_mass_rate, double air_velocity_x, double air_velocity_z);

// Problems with the inputs, each naming its field; empty when usable.
std::vector<std::string> check_canopy_shape(const CanopyShape& shape);

}  // namespace paraload
