#include "paraload/atmosphere/standard_atmosphere_1962.hpp"

#include <cmath>

namespace paraload {
namespace {

// DENSM's DATA statements: layer base geopotential altitude [ft], base
// pressure [lbf/ft^2], base temperature [K], A = lapse/T_base [1/ft] and
// B = exponent (or, where A = 0, -g/(R T) per ft). Five numbers of the OCR
// are read as the 1962 standard and continuity across the layers require:
// B(7) 8.540804, TB(12) 360.65, A(14) .28886537E-5, A(15) .18635746E-5,
// PB(19) .84176667E-7. A(1) is kept as printed, -.68755356E-5, for DENSM:
// the sample output favours it (436 printed values identical against 434
// with the consistent -.68755856E-5, which the double-precision standard
// atmosphere uses). See docs/deviations.md.
constexpr int kLayers = 22;
template <typename Real>
struct Layers {
    explicit Layers(Real first_lapse) { a[0] = first_lapse; }
    Real hb[kLayers] = {0.,        36089.239, 65616.798, 104986.88, 154199.48, 170603.67,
                        200131.23, 259186.35, 291153.40, 323002.75, 354753.59, 386406.39,
                        480781.04, 512046.16, 543215.48, 605263.45, 728243.91, 939894.75,
                        1234619.4, 1520799.4, 1798726.4, 2068776.5};
    Real pb[kLayers] = {
        2116.217,      472.67922,      114.34505,      18.128852,      2.3162994,    1.2322512,
        .38032173,     .021672818,     .0034331482,    .00062812953,   .00015359936, .000052668807,
        .000010571582, .0000077157071, .0000058324672, .0000035196139, .00000145371, .39343987E-6,
        .84176667E-7,  .22884174E-7,   .72058936E-8,   .24891264E-8};
    Real tb[kLayers] = {288.15,  216.65,  216.65,  228.65,  270.65,  270.65,  252.65,  180.65,
                        180.65,  210.65,  260.65,  360.65,  960.65,  1110.65, 1210.65, 1350.65,
                        1550.65, 1830.65, 2160.65, 2420.65, 2590.65, 2700.65};
    Real a[kLayers] = {0.,
                       0.,
                       .14068775E-5,
                       .37325169E-5,
                       0.,
                       -.22523554E-5,
                       -.48256441E-5,
                       0.,
                       .52141408E-5,
                       .74757236E-5,
                       .12120769E-4,
                       .17628281E-4,
                       .49941997E-5,
                       .28886537E-5,
                       .18635746E-5,
                       .12041172E-5,
                       .85314774E-6,
                       .6116347E-6,
                       .42048419E-6,
                       .25268689E-6,
                       .1572315E-6,
                       .1572315E-6};
    Real b[kLayers] = {5.255886,   -.48063102E-4, -34.163232, -12.20117,  -.38473567E-4, 17.081527,
                       8.540804,   -.57641135E-4, -11.055226, -6.6127901, -3.2961763,    -1.6390858,
                       -2.1704464, -3.2456979,    -4.6155949, -6.4033868, -7.8733154,    -9.3039039,
                       -11.4627,   -17.025198,    -25.562133, -25.562133};
};

// DO 1 I=2,22 / IF(H-HB(I)) 2,1,1: the layer whose base is the last one
// not above H (layer 0 below sea level, the top layer above its base).
template <typename Real>
int layer_of(const Layers<Real>& t, Real h) {
    for (int i = 1; i < kLayers; ++i)
        if (h - t.hb[i] < 0) return i - 1;
    return kLayers - 1;
}

}  // namespace

AtmosphereSample densm_single_precision(double z1) {
    static const Layers<float> t(-.68755356E-5f);
    // Z is REAL: the product is formed in double (Z1 is DOUBLE PRECISION)
    // and rounded to single.
    const float z = static_cast<float>(z1 * static_cast<double>(3.28084f));
    const float h = 20855531.E0f * z / (20855531.E0f + z);
    const int i = layer_of(t, h);
    const float dh = h - t.hb[i];
    float temp = 1.f + t.a[i] * dh;
    const float temperature = t.tb[i] * temp;
    if (t.a[i] != 0.f)
        temp = std::pow(temp, t.b[i]);
    else
        temp = std::exp(t.b[i] * dh);
    AtmosphereSample s;
    s.pressure = static_cast<double>(t.pb[i] * temp * 47.88025f);
    // RHO = .003483647*P/T with P DOUBLE PRECISION: mixed mode, in double.
    s.density = static_cast<double>(.003483647f) * s.pressure / static_cast<double>(temperature);
    s.speed_of_sound = static_cast<double>(20.04679f * std::sqrt(temperature));
    s.temperature = temperature;
    return s;
}

AtmosphereSample standard_atmosphere_1962(double z_m) {
    // -0.0065 K/m * 0.3048 m/ft / 288.15 K
    static const Layers<double> t(-.68755856E-5);
    constexpr double foot = 0.3048;                          // [m]
    constexpr double psf = 4.4482216152605 / (foot * foot);  // lbf/ft^2 -> N/m^2
    constexpr double r0 = 6356766.0 / foot;                  // geopotential radius [ft]
    constexpr double gas_constant = 8314.32 / 28.9644;       // [J/(kg K)]
    const double z = z_m / foot;
    const double h = r0 * z / (r0 + z);
    const int i = layer_of(t, h);
    const double dh = h - t.hb[i];
    const double ratio = 1.0 + t.a[i] * dh;
    const double temperature = t.tb[i] * ratio;
    const double pressure_ratio = t.a[i] != 0.0 ? std::pow(ratio, t.b[i]) : std::exp(t.b[i] * dh);
    AtmosphereSample s;
    s.pressure = t.pb[i] * pressure_ratio * psf;
    s.density = s.pressure / (gas_constant * temperature);
    s.speed_of_sound = std::sqrt(1.4 * gas_constant * temperature);
    s.temperature = temperature;
    return s;
}

}  // namespace paraload
