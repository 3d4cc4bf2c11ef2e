// The right-hand side: the accelerations of both bodies at a state and time
// (SUBR, AERO, MATRIX), with everything the listing prints along the way.
//
// Forebody, eqs. 79, 80, 83 coupled through the c.g. offset (eq. 91, solved
// at every evaluation); decelerator, eqs. 81, 82, 84 (eq. 93). The tether
// enters through lambda = -(K (LT - LT0) + C LT'), eq. 73.
#pragma once

#include "paraload/aero/aerodynamic_coefficients.hpp"
#include "paraload/aero/generalized_forces.hpp"
#include "paraload/atmosphere/standard_atmosphere_1962.hpp"
#include "paraload/control/reaction_control.hpp"
#include "paraload/dynamics/deployment_phase.hpp"
#include "paraload/dynamics/flight_condition.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/dynamics/state.hpp"
#include "paraload/inflation/inflation_schedule.hpp"
#include "paraload/inflation/opening_phases.hpp"
#include "paraload/tether/tether_solver.hpp"

namespace paraload {

// Which tables were read outside their range (the end value was held).
enum OutOfRange : unsigned {
    kForebodyMach = 1u << 0,
    kForebodyAlpha = 1u << 1,
    kDeceleratorMach = 1u << 2,
    kDeceleratorAlpha = 1u << 3,
    kInflationTime = 1u << 4,
    kGustTime = 1u << 5,
    kTensionTable = 1u << 6,
};

struct Evaluation {
    Acceleration acceleration;
    double gravity = 0;            // G at the forebody
    double decel_gravity = 0;      // weight per unit real mass of the decelerator
    AtmosphereSample air{};        // at Z
    AtmosphereSample decel_air{};  // at ZP
    double gust = 0;               // VG
    FlightCondition forebody{};
    FlightCondition decelerator{};
    Coefficients forebody_coefficients{};
    Coefficients decel_coefficients{};
    BodyForces forebody_forces{};  // QX, QZ, QTHE (torque included)
    BodyForces decel_forces{};     // QXP, QZP, QTHEP
    double torque = 0;             // TORQ
    InflationState inflation{};
    double decel_drag_area_at_zero_incidence = 0;  // the opening's S [m^2]; 0 under the table
    // The opening's phase and stage the evaluation read (-1: none, the table).
    int opening_phase = -1;  // OpeningPhase as an int
    int opening_stage = -1;
    double opening_stage_start = 0;        // [s], when that stage started
    double opening_line_stretch_time = 0;  // [s], once past line stretch
    // -dm_a/dt (V - V_gust) on the decelerator [N] (x, z; pitch unused):
    // decelerator.opening.momentum_force, else 0.
    BodyForces decel_air_momentum_force{};
    double decel_air_mass_rate = 0;  // dm_a/dt of the opening's shape [kg/s]; 0 under tables
    double decel_mass = 0;           // MP with added mass
    TetherSolution tether{};
    // While the pack deploys (decelerator.opening.start = "pack_release"):
    // the line's payout; the tether is then not solved (deployment_phase.hpp).
    DeploymentSample deployment{};
    Attitudes attitudes{};
    bool singular = false;  // the forebody's mass matrix had no usable pivot
    unsigned out_of_range = 0;
};

// What SUBR keeps between calls under the 1973 call sequence.
struct CallMemory {
    TetherMemory tether;
    ReactionControlState reaction_control;
};

CallMemory initial_call_memory(const Model& m);

// One call of SUBR as the 1973 program makes it: reads and updates
// `memory` (the lagged bridle iteration, the reaction-control state); with
// elastic suspension lines it also moves the decelerator in `state`. Used
// when ModelOptions::lagged_bridle_iteration is on.
// `opening`: the opening's state when the model has one (Model::opening);
// null takes the inflation table.
void evaluate_listing_call(const Model& m, double t, State& state, CallMemory& memory,
                           Evaluation& out, const OpeningState* opening = nullptr);

// The pure right-hand side: a function of (t, state) and the reaction
// control's phase and the opening's state (which change only at events).
void evaluate(const Model& m, double t, const State& state,
              const ReactionControlState& reaction_control, Evaluation& out,
              const OpeningState* opening = nullptr);

// What the opening's triggers read from an evaluation (opening_trigger.hpp).
FlightSample flight_sample(const State& state, const Evaluation& e);

// The opening at the run's start: line stretch at t, the first stage
// starting with the decelerator's airspeed in `state` (no evaluation made);
// or, when the pack deploys (Model::deployment), the pack just released.
OpeningState opening_start(const Model& m, double t, const State& state);

}  // namespace paraload
