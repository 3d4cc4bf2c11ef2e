// The riser's axial mode: the riser is a spring K and dashpot C along LT.
// Linearised about a taut state, its mode is  x'' + C w x' + K w x = 0
// with w = J M^-1 J^T the inverse of the mass the riser sees (J = dLT/dq
// over the six coordinates, M the mass matrix of eqs. 91 and 93: the
// forebody's c.g. offset couples X, Z and theta; the decelerator carries
// its added mass). Built from the same pieces as the equations of motion
// (dynamics/body_coupling.hpp); integrate/rk4_stability.hpp asks what a
// fixed step does to it.
#pragma once

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/model.hpp"

namespace paraload {

struct RiserMode {
    double stiffness = 0;     // K [N/m]
    double damping = 0;       // C [N s/m]
    double inverse_mass = 0;  // J M^-1 J^T [1/kg]
    double omega() const;     // undamped angular frequency sqrt(K w) [rad/s]
};

// The riser's mode at an evaluated state (K of the bridle configuration in
// use, the decelerator's mass and inertia at that time). Meaningful while
// the riser is taut.
RiserMode riser_mode(const Model& m, const Evaluation& e);

// The stiffest mode the case can reach, for a check before the run: the
// largest line spring constant of the KKS table with the stiffest bridle
// (the larger of KBL, KBT, KH1, KH2; 2 KS with rigid legs), against the
// forebody's mass and the lightest decelerator (MP + the least MMA), both
// as point masses (the brief's sqrt(K_max (1/m + 1/m_p,min))).
RiserMode stiffest_riser_mode(const Model& m);

}  // namespace paraload
