#include "paraload/tether/riser_kinematics.hpp"

#include <cmath>

namespace paraload {

DeceleratorEnd decelerator_end(const State& s, const Attitudes& a, const RiserEnds& e) {
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    const double sthp = a.sin_decel_pitch, cthp = a.cos_decel_pitch;
    return {d.x + e.APBAR * cthp - e.BPBAR * sthp - f.x,
            d.z + e.APBAR * sthp + e.BPBAR * cthp - f.z};
}

void riser_from(RiserKinematics& r, const DeceleratorEnd& end, const Attitudes& a, double abar,
                double bbar) {
    const double sth = a.sin_pitch, cth = a.cos_pitch;
    r.A = end.x - abar * cth + bbar * sth;
    r.B = end.z - abar * sth - bbar * cth;
    r.LT = std::sqrt(r.A * r.A + r.B * r.B);
}

RiserKinematics riser_position(const State& s, const Attitudes& a, const RiserEnds& e) {
    RiserKinematics r{};
    riser_from(r, decelerator_end(s, a, e), a, e.ABAR, e.BBAR);
    return r;
}

void riser_rates(RiserKinematics& r, const State& s, const Attitudes& a, const RiserEnds& e) {
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    const double sth = a.sin_pitch, cth = a.cos_pitch;
    const double sthp = a.sin_decel_pitch, cthp = a.cos_decel_pitch;
    r.AD = d.x_rate - e.APBAR * d.pitch_rate * sthp - e.BPBAR * d.pitch_rate * cthp - f.x_rate +
           e.ABAR * f.pitch_rate * sth + e.BBAR * f.pitch_rate * cth;
    r.BD = d.z_rate + e.APBAR * d.pitch_rate * cthp - e.BPBAR * d.pitch_rate * sthp - f.z_rate -
           e.ABAR * f.pitch_rate * cth + e.BBAR * f.pitch_rate * sth;
    r.LTD = (r.A * r.AD + r.B * r.BD) / r.LT;
}

RiserKinematics riser_vector(const State& s, const Attitudes& a, const RiserEnds& e) {
    RiserKinematics r = riser_position(s, a, e);
    riser_rates(r, s, a, e);
    return r;
}

void riser_angles(RiserKinematics& r, const State& s, const RiserEnds& e, const AngleConstants& k,
                  bool listing_angles) {
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    if (listing_angles) {
        r.CHI = std::atan(r.A / r.B);
        if (r.B < 0.) {
            r.MU = k.half_pi - d.pitch - e.NUP - r.CHI;
            r.PHI = k.three_half_pi - f.pitch - e.LAM - r.CHI;
        } else {
            r.MU = -k.half_pi - d.pitch - e.NUP - r.CHI;
            r.PHI = k.half_pi - f.pitch - e.LAM - r.CHI;
        }
    } else {
        r.CHI = std::atan2(r.A, r.B);
        r.MU = std::remainder(-k.half_pi - d.pitch - e.NUP - r.CHI, 2 * k.pi);
        r.PHI = std::remainder(k.half_pi - f.pitch - e.LAM - r.CHI, 2 * k.pi);
    }
    riser_angle_rates(r, s);
}

void riser_angle_rates(RiserKinematics& r, const State& s) {
    r.CHID = (r.B * r.AD - r.A * r.BD) / (r.LT * r.LT);
    r.MUD = -s.decelerator.pitch_rate - r.CHID;
    r.PHID = -s.forebody.pitch_rate - r.CHID;
}

RiserKinematics riser_kinematics(const State& s, const Attitudes& a, const RiserEnds& e,
                                 const AngleConstants& k, bool listing_angles) {
    RiserKinematics r = riser_vector(s, a, e);
    riser_angles(r, s, e, k, listing_angles);
    return r;
}

RiserLever riser_lever(const Attitudes& a, const RiserEnds& e) {
    return {e.ABAR * a.sin_pitch + e.BBAR * a.cos_pitch,
            -e.ABAR * a.cos_pitch + e.BBAR * a.sin_pitch,
            -e.APBAR * a.sin_decel_pitch - e.BPBAR * a.cos_decel_pitch,
            e.APBAR * a.cos_decel_pitch - e.BPBAR * a.sin_decel_pitch};
}

}  // namespace paraload
