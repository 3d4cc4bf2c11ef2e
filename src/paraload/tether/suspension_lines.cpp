#include "paraload/tether/suspension_lines.hpp"

#include <cmath>

namespace paraload {

SuspensionGeometry suspension_geometry(double ls1, double ls2, double dlp,
                                       const AngleConstants& k) {
    SuspensionGeometry g;
    g.EPSP1 = std::acos((dlp * dlp + ls1 * ls1 - ls2 * ls2) / (2. * dlp * ls1));
    g.EPSP2 = std::acos((dlp * dlp + ls2 * ls2 - ls1 * ls1) / (2. * dlp * ls2));
    const double half = dlp / 2.;
    g.LOP = std::sqrt(half * half + ls1 * ls1 - dlp * ls1 * std::cos(g.EPSP1));
    g.LAMOP = std::acos((half * half + g.LOP * g.LOP - ls2 * ls2) / (dlp * g.LOP));
    g.NUP = g.LAMOP - k.half_pi;
    g.APBAR = g.LOP * std::cos(g.NUP);
    g.BPBAR = g.LOP * std::sin(g.NUP);
    return g;
}

LineStretch line_stretch(double tension, double ks, double mu, const SuspensionGeometry& g) {
    const double f = tension / (ks * std::sin(g.EPSP1 + g.EPSP2));
    const double c = std::cos(mu + g.NUP), s = std::sin(mu + g.NUP);
    return {f * (std::cos(g.EPSP2) * c - std::sin(g.EPSP2) * s),
            f * (std::cos(g.EPSP1) * c + std::sin(g.EPSP1) * s)};
}

}  // namespace paraload
