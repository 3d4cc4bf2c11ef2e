#include "paraload/tether/bridle_geometry.hpp"

#include <cmath>

namespace paraload {

BridleGeometry bridle_geometry(double lh1, double lh2, const Bridle& b, const AngleConstants& k) {
    const double a1 = b.attach1_axial, a2 = b.attach2_axial;
    const double b1 = b.attach1_lateral, b2 = b.attach2_lateral;
    BridleGeometry g;
    g.L1 = std::sqrt(a1 * a1 + b1 * b1);
    g.L2 = std::sqrt(a2 * a2 + b2 * b2);
    g.DL = std::sqrt((b2 - b1) * (b2 - b1) + (a2 - a1) * (a2 - a1));
    g.BET1 = std::acos((g.L1 * g.L1 + g.DL * g.DL - g.L2 * g.L2) / (2. * g.L1 * g.DL));
    g.BET2 = std::acos((g.L2 * g.L2 + g.DL * g.DL - g.L1 * g.L1) / (2. * g.L2 * g.DL));
    g.EPS1 = std::acos((lh1 * lh1 + g.DL * g.DL - lh2 * lh2) / (2. * lh1 * g.DL));
    g.EPS2 = std::acos((lh2 * lh2 + g.DL * g.DL - lh1 * lh1) / (2. * lh2 * g.DL));
    g.ETA1 = k.pi - g.BET1 - g.EPS1;
    g.ETA2 = k.pi - g.BET2 - g.EPS2;
    g.L0 = std::sqrt(g.L1 * g.L1 + lh1 * lh1 - 2. * lh1 * g.L1 * std::cos(g.BET1 + g.EPS1));
    g.LAM1 = std::atan2(b1, a1);
    if (g.LAM1 < 0.0) g.LAM1 = k.two_pi_bridle + g.LAM1;
    g.LAM2 = std::atan2(b2, a2);
    if (g.LAM2 < 0.0) g.LAM2 = k.two_pi_bridle + g.LAM2;
    g.LAM0 = g.LAM2 + std::acos((g.L2 * g.L2 + g.L0 * g.L0 - lh2 * lh2) / (2. * g.L2 * g.L0));
    // Eq. 110; the listing keeps LAM0 in (-pi, pi] and corrects SIG1 with it.
    g.SIG1 = k.pi - g.BET1 - g.EPS1 - g.LAM1 + g.LAM0;
    if (g.LAM0 >= k.pi) g.SIG1 = g.SIG1 - k.two_pi_bridle;
    // Eq. 111: sigma2 = pi - beta2 - eps2 - (lambda0 - lambda2); the OCR's
    // "-LAM2+LAMO" gives the printed 76.135 only as "+LAM2-LAMO".
    g.SIG2 = k.pi - g.BET2 - g.EPS2 + g.LAM2 - g.LAM0;
    if (g.LAM0 >= k.pi) g.LAM0 = g.LAM0 - k.two_pi_bridle;
    g.NU = g.LAM0;
    g.A0BAR = g.L0 * std::cos(g.NU);
    g.B0BAR = g.L0 * std::sin(g.NU);
    return g;
}

BridleStiffness bridle_stiffness(double sig1, double sig2, double kh1, double kh2) {
    return bridle_stiffness(std::sin(sig1), std::cos(sig1), std::sin(sig2), std::cos(sig2),
                            std::sin(sig1 + sig2), kh1, kh2);
}

BridleStiffness bridle_stiffness(double sin_sig1, double cos_sig1, double sin_sig2, double cos_sig2,
                                 double sin_sig12, double kh1, double kh2) {
    const double c2s12 = cos_sig2 / sin_sig12;
    const double c1s12 = cos_sig1 / sin_sig12;
    const double s2s12 = sin_sig2 / sin_sig12;
    const double s1s12 = sin_sig1 / sin_sig12;
    BridleStiffness s;
    s.transverse = 1. / ((c2s12 * c2s12 / kh1) + (c1s12 * c1s12 / kh2));
    s.longitudinal = 1. / ((s2s12 * s2s12 / kh1) + (s1s12 * s1s12 / kh2));
    return s;
}

double pull_off_stiffness(const BridleStiffness& s, double phi) {
    return pull_off_stiffness(s, std::sin(phi), std::cos(phi));
}

double pull_off_stiffness(const BridleStiffness& s, double sin_phi, double cos_phi) {
    return s.longitudinal * s.transverse /
           (s.transverse * (cos_phi * cos_phi) + s.longitudinal * (sin_phi * sin_phi));
}

LegStretch leg_stretch(double tension, double phi, double sig1, double sig2, double kh1,
                       double kh2) {
    const double sp = std::sin(phi), cp = std::cos(phi);
    return leg_stretch_from_shares(tension, -sp * std::cos(sig2) + cp * std::sin(sig2),
                                   sp * std::cos(sig1) + cp * std::sin(sig1), std::sin(sig1 + sig2),
                                   kh1, kh2);
}

LegStretch leg_stretch_from_shares(double tension, double share1, double share2, double sin_sig12,
                                   double kh1, double kh2) {
    return {(tension / (kh1 * sin_sig12)) * share1, (tension / (kh2 * sin_sig12)) * share2};
}

}  // namespace paraload
