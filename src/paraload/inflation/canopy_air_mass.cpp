#include "paraload/inflation/canopy_air_mass.hpp"

#include <cmath>
#include <numbers>

namespace paraload {

CanopyAirMass canopy_air_mass(const CanopyShape& sh, double d, double d_rate, double rho) {
    CanopyAirMass out;
    const double radius = 0.5 * sh.projected_diameter_ratio * d;
    const double depth = sh.depth_ratio * radius;
    out.volume = 2. / 3. * std::numbers::pi * depth * radius * radius;
    const double air = rho * out.volume;
    out.enclosed_mass = sh.include_enclosed_air ? air : 0.;
    out.apparent_mass = sh.apparent_mass_coefficient * air;
    out.total = out.enclosed_mass + out.apparent_mass;
    // V ~ D^3 at a fixed shape.
    out.mass_rate = d > 0. ? 3. * out.total * d_rate / d : 0.;
    // A solid semi-ellipsoid: about the base's transverse diameter m (R^2 +
    // h^2) / 5, centroid 3h/8 above the base; moved to the pitch axis a
    // below the skirt.
    const double centroid = 3. / 8. * depth;
    const double about_centroid = (radius * radius + depth * depth) / 5. - centroid * centroid;
    const double arm = sh.skirt_offset + centroid;
    out.pitch_inertia = out.total * (about_centroid + arm * arm);
    return out;
}

PlaneForce air_momentum_force(double rate, double vx, double vz) {
    return {-rate * vx, -rate * vz};
}

std::vector<std::string> check_canopy_shape(const CanopyShape& sh) {
    std::vector<std::string> p;
    auto positive = [](double v) { return std::isfinite(v) && v > 0.; };
    if (!positive(sh.projected_diameter_ratio))
        p.push_back("projected_diameter_ratio: a ratio > 0 is expected (0.6-0.7 typical)");
    if (!positive(sh.depth_ratio))
        p.push_back("depth_ratio: a ratio > 0 is expected (1: hemisphere)");
    if (!(std::isfinite(sh.apparent_mass_coefficient) && sh.apparent_mass_coefficient >= 0.))
        p.push_back("apparent_mass_coefficient: a coefficient >= 0 is expected");
    if (!std::isfinite(sh.skirt_offset))
        p.push_back("skirt_offset: a finite length in m is expected");
    return p;
}

}  // namespace paraload
