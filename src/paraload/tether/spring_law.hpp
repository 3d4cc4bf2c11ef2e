// The tether as a spring and dashpot in parallel (eqs. 72-73), carrying
// tension only while stretched, and the effective spring constant of the
// elastic system: suspension lines in series with the bridle (eqs. 136-138).
#pragma once

namespace paraload {

struct RiserForce {
    double tension;  // TENS = K (LT - LT0) [N], zero while slack
    double damping;  // DAMP = C dLT/dt     [N], zero while slack; may be negative
};
RiserForce riser_force(double length, double unstretched_length, double length_rate,
                       double stiffness, double damping_coefficient);

// Eq. 136 (both legs taut, bridle stiffness K_phi) and eqs. 137-138 (one leg
// slack, that leg's KH1 or KH2): 2 KS Kb / (2 KS + Kb). An infinite bridle
// stiffness (rigid legs) gives 2 KS.
double system_stiffness(double line_stiffness, double bridle_stiffness);

}  // namespace paraload
