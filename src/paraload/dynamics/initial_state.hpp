// The state at the start of a run: the forebody from the initial-conditions
// cards; the decelerator on its own axis behind the forebody's confluence
// point with the riser stretched 0.01 m (BRIDLE's last lines), or, when the
// pack deploys, the pack just released (dynamics/deployment_phase.hpp).
#pragma once

#include "paraload/dynamics/model.hpp"
#include "paraload/dynamics/state.hpp"

namespace paraload {

// The riser's initial stretch [m] (the listing's APBAR+LTR+.01).
inline constexpr double kInitialRiserStretch = 0.01;

State initial_state(const Model& m);

}  // namespace paraload
