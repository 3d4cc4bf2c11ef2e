// Where the riser runs and how fast it stretches: eqs. 24-25 and 74-78 (the
// riser's components A, B, its length LT and rate), eqs. 94-96 (the angles
// chi, mu, phi) and their rates, eqs. 29-32 (dA/dtheta ...).
#pragma once

#include "paraload/dynamics/state.hpp"
#include "paraload/math/constants.hpp"

namespace paraload {

// The riser's two ends in each body's axes.
struct RiserEnds {
    double ABAR, BBAR;    // forebody confluence point (or attach point in use)
    double LAM;           // its angle from the forebody axis [rad]
    double APBAR, BPBAR;  // decelerator confluence point
    double NUP;           // its angle [rad]
};

struct Attitudes {
    double sin_pitch, cos_pitch;              // STHE, CTHE
    double sin_decel_pitch, cos_decel_pitch;  // STHEP, CTHEP
};

struct RiserKinematics {
    double A, B;       // riser components, decelerator end minus forebody end [m]
    double AD, BD;     // their rates [m/s]
    double LT, LTD;    // length and rate
    double CHI, CHID;  // eq. 94: tan^-1 (A/B)
    double MU, MUD;    // eq. 95: pull-off angle at the decelerator
    double PHI, PHID;  // eq. 96: pull-off angle at the forebody
};

// `listing_angles`: chi = atan(A/B) with the listing's B < 0 branches
// (phi, mu unwrapped); otherwise chi = atan2(A, B) and phi, mu are wrapped
// to (-pi, pi].
RiserKinematics riser_kinematics(const State& s, const Attitudes& att, const RiserEnds& ends,
                                 const AngleConstants& k, bool listing_angles);

// The parts: the riser's components, length and their rates only (no
// angles; what the converged bridle solve iterates on), and the angles.
RiserKinematics riser_vector(const State& s, const Attitudes& att, const RiserEnds& ends);
// riser_vector() in two: A, B, LT only (the bridle's fixed point needs no
// rates), then AD, BD, LTD for the riser found.
RiserKinematics riser_position(const State& s, const Attitudes& att, const RiserEnds& ends);

// riser_position() in two, for the bridle's passes, where only the
// forebody's end moves: the decelerator's end less the forebody's c.g.
// (earth axes), then A, B, LT from a forebody end (ABAR, BBAR). The same
// operations in the same order, so the same roundings.
struct DeceleratorEnd {
    double x, z;
};
DeceleratorEnd decelerator_end(const State& s, const Attitudes& att, const RiserEnds& ends);
void riser_from(RiserKinematics& r, const DeceleratorEnd& end, const Attitudes& att, double abar,
                double bbar);
void riser_rates(RiserKinematics& r, const State& s, const Attitudes& att, const RiserEnds& ends);
void riser_angles(RiserKinematics& r, const State& s, const RiserEnds& ends,
                  const AngleConstants& k, bool listing_angles);
// The rates alone (riser_angles() forms them too): CHID, MUD, PHID.
void riser_angle_rates(RiserKinematics& r, const State& s);

// Eqs. 29-32.
struct RiserLever {
    double DADTHE, DBDTHE, DADTHP, DBDTHP;
};
RiserLever riser_lever(const Attitudes& att, const RiserEnds& ends);

}  // namespace paraload
