// Idealised cases for the invariant tests, built in code: no aerodynamics,
// no damping, no reaction control, constant spring, decelerator inertia and
// added mass, no gust. What is left is two rigid bodies, gravity and a
// spring, whose energy, momentum and oscillation are known in closed form.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/dynamics/initial_state.hpp"
#include "paraload/dynamics/model.hpp"
#include "paraload/math/constants.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload::test {

// One Mach point, one alpha point, value 0: a coefficient that is zero everywhere.
inline Table2D zero_coefficient() {
    return {{0.}, {0.}, {0.}};
}

inline AeroTables no_aerodynamics() {
    return {zero_coefficient(), zero_coefficient(), zero_coefficient(), zero_coefficient()};
}

struct SpringMassSpec {
    double mass = 1000.;                // M   [kg]
    double pitch_inertia = 2.0e4;       // IY  [kg m^2], about the body-axes origin
    double cg_axial = 0.;               // XBAR [m]
    double cg_lateral = 0.;             // ZBAR [m]
    double decel_mass = 100.;           // MP  [kg]
    double decel_added_mass = 0.;       // MMA [kg], constant
    double decel_pitch_inertia = 200.;  // IIYP [kg m^2], constant
    double line_stiffness = 8000.;      // KS  [N/m]: K = 2 KS with rigid legs
    double leg_stiffness = 1.0e6;       // KH1 = KH2 [N/m], used by elastic legs only
    double riser_length = 20.;          // LTR [m]
    double altitude = 1000.;            // Z   [m] at the start
    double step = 1. / 512.;            // DT1 = DT2 [s]
    double end_time = 2.;               // TTT [s]
};

// The bridle of the tests: attach points (10, +2) and (10, -2) m, legs 3 m.
// Point 1 is the one at B = +2: walking from it to point 2 (towards -B) the
// confluence point (A = 10 + sqrt(5), B = 0) lies on the left and the
// body-axes origin on the right, the manual's Figure-6 convention. The
// riser then pulls along the forebody's +X axis (phi = 0) and both legs
// stay taut while |phi| < sigma = atan(2 / sqrt 5) = 41.8 deg.
inline constexpr double kAttachAxial = 10., kAttachLateral = 2., kLegLength = 3.;
// Suspension lines 5 m from skirt points 6 m apart: APBAR = 4 m, BPBAR = 0.
inline constexpr double kLineLength = 5., kSkirtSpan = 6.;

inline Case spring_mass_case(const SpringMassSpec& s) {
    Case c;
    c.titles.header = "invariant test case";
    Forebody& f = c.forebody;
    f.mass = s.mass;
    f.pitch_inertia = s.pitch_inertia;
    f.reference_area = 1.;
    f.reference_length = 1.;
    f.cg_axial = s.cg_axial;
    f.cg_lateral = s.cg_lateral;
    f.aero = no_aerodynamics();

    Decelerator& d = c.decelerator;
    d.mass = s.decel_mass;
    d.reference_length = 1.;
    d.pitch_inertia_input = s.decel_pitch_inertia;
    d.inflation = {{0.}, {1.}, {s.decel_added_mass}, {s.decel_pitch_inertia}};
    d.aero = no_aerodynamics();

    Bridle& b = c.bridle;
    b.leg1_length = b.leg2_length = kLegLength;
    b.attach1_axial = b.attach2_axial = kAttachAxial;
    b.attach1_lateral = +kAttachLateral;
    b.attach2_lateral = -kAttachLateral;
    b.leg1_stiffness = b.leg2_stiffness = s.leg_stiffness;

    c.suspension = {kLineLength, kLineLength, kSkirtSpan};
    c.riser.length = s.riser_length;
    c.riser.damping = 0.;
    c.riser.spring_constant = {{0.}, {s.line_stiffness}};
    c.gust = {{0.}, {0.}};
    c.reaction_control = {0., 1., 0.5, 0.};

    c.initial.altitude = s.altitude;
    c.run.start_time = 0.;
    c.run.step1 = c.run.step2 = s.step;
    c.run.print_every1 = c.run.print_every2 = 1 << 30;
    c.run.step_switch_time = 1.e9;
    c.run.end_time = s.end_time;
    c.run.end_altitude = -1.e9;
    return c;
}

// The idealisations every invariant test runs with: legs that do not
// stretch (so K = 2 KS and the confluence point is fixed in the body) and
// uniform gravity GR (so the weight has a potential m g Z).
inline ModelOptions idealised(ModelOptions o) {
    o.rigid_bridle_legs = true;
    o.uniform_gravity = true;
    return o;
}

// How the bodies start moving (set_motion): the pair spins at `spin` about
// its centre of mass, which drifts at `drift`; on top of that the bodies
// separate along the riser at `separation_rate` and each pitches
// `extra_rate` faster than the spin.
//
// Aligned means: the forebody's +X axis along the riser (towards its
// confluence point, which is ahead of the attach points) and the
// decelerator's +X axis pointing back at the forebody (APBAR > 0 puts its
// confluence point ahead of its c.g.; initial_state() places the
// decelerator at -(cos theta_p, sin theta_p) from the riser's end). So an
// aligned pair has theta = psi and theta_p = psi + pi.
struct Motion {
    double riser_direction = std::numbers::pi / 2;  // psi: forebody -> decelerator [rad]
    double forebody_misalignment = 0.;              // theta - psi [rad] (= -phi at the start)
    double decel_misalignment = 0.;                 // theta_p - (psi + pi) [rad]
    double spin = 0.;                               // [rad/s]
    double forebody_extra_rate = 0.;                // [rad/s]
    double decel_extra_rate = 0.;                   // [rad/s]
    double separation_rate = 0.;                    // [m/s]
    double drift_x = 10., drift_z = 0.;             // [m/s]
};

struct Vec2 {
    double x, z;
};

// The forebody's c.g. in inertial axes and its velocity (the c.g. offset
// rotates with the body).
inline Vec2 forebody_cg(const Case& c, const BodyState& f) {
    const double xb = c.forebody.cg_axial, zb = c.forebody.cg_lateral;
    const double s = std::sin(f.pitch), co = std::cos(f.pitch);
    return {f.x + xb * co - zb * s, f.z + xb * s + zb * co};
}
inline Vec2 forebody_cg_velocity(const Case& c, const BodyState& f) {
    const double xb = c.forebody.cg_axial, zb = c.forebody.cg_lateral;
    const double s = std::sin(f.pitch), co = std::cos(f.pitch);
    return {f.x_rate - f.pitch_rate * (xb * s + zb * co),
            f.z_rate + f.pitch_rate * (xb * co - zb * s)};
}

// Sets the pitches and velocities of the initial-condition cards for
// `motion`. The decelerator's position follows from the pitches (the
// program places it behind the confluence point), so it is taken from
// initial_state() of the case with exact angles.
inline void set_motion(Case& c, const Motion& mo) {
    const double pi = std::numbers::pi;
    InitialConditions& ic = c.initial;
    ic.pitch = mo.riser_direction + mo.forebody_misalignment;
    ic.decel_pitch = mo.riser_direction + pi + mo.decel_misalignment;
    ic.pitch_rate = mo.spin + mo.forebody_extra_rate;
    ic.decel_pitch_rate = mo.spin + mo.decel_extra_rate;
    ic.speed = ic.decel_speed = 0.;
    const State s0 = initial_state(build_model(c, idealised(ModelOptions::manual())));

    const double m = c.forebody.mass;
    const double mp = c.decelerator.mass + c.decelerator.inflation.added_mass.front();
    const Vec2 g = forebody_cg(c, s0.forebody);
    const Vec2 p{s0.decelerator.x, s0.decelerator.z};
    const Vec2 cm{(m * g.x + mp * p.x) / (m + mp), (m * g.z + mp * p.z) / (m + mp)};
    // Rigid spin about cm, then the separation shared so that cm keeps its velocity.
    auto spun = [&](double x, double z) {
        return Vec2{mo.drift_x - mo.spin * (z - cm.z), mo.drift_z + mo.spin * (x - cm.x)};
    };
    const double ux = std::cos(mo.riser_direction), uz = std::sin(mo.riser_direction);
    Vec2 vf = spun(s0.forebody.x, s0.forebody.z);
    Vec2 vp = spun(p.x, p.z);
    vf.x -= mo.separation_rate * ux * mp / (m + mp);
    vf.z -= mo.separation_rate * uz * mp / (m + mp);
    vp.x += mo.separation_rate * ux * m / (m + mp);
    vp.z += mo.separation_rate * uz * m / (m + mp);
    ic.speed = std::hypot(vf.x, vf.z);
    ic.flight_path = std::atan2(vf.z, vf.x);
    ic.decel_speed = std::hypot(vp.x, vp.z);
    ic.decel_flight_path = std::atan2(vp.z, vp.x);
}

// One step of a run as the observer sees it.
struct Sample {
    double t;
    State state;
    Evaluation evaluation;
};

struct Recording {
    RunResult result;
    std::vector<Sample> samples;
};

// Runs the model and keeps every step up to `until` (the run itself may
// take one step past its end time).
inline Recording record_run(const Model& m, double until) {
    Recording r;
    StepObserver observer;
    observer.on_step = [&](double t, const State& s, const Evaluation& e) {
        if (t <= until + 1e-9) r.samples.push_back({t, s, e});
    };
    r.result = run_case(m, 1, &observer);
    return r;
}

inline double stretch(const Evaluation& e) {
    return e.tether.riser.LT - e.tether.unstretched_length;
}

// Eq. 11's spring term while the riser is stretched.
inline double stretch_energy(const Evaluation& e) {
    const double d = stretch(e);
    return d > 0. ? .5 * e.tether.stiffness * d * d : 0.;
}

// Eqs. 10 + 11 under uniform gravity GR: I_Y about the body-axes origin;
// the decelerator's added mass in its kinetic energy, not in its weight.
inline double total_energy(const Model& model, const State& s, const Evaluation& e) {
    const Forebody& fb = model.input.forebody;
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    const double m = fb.mass, xb = fb.cg_axial, zb = fb.cg_lateral;
    const double sn = std::sin(f.pitch), cs = std::cos(f.pitch);
    const double g = kSeaLevelGravity;
    const double kinetic =
        .5 * m * (f.x_rate * f.x_rate + f.z_rate * f.z_rate) +
        .5 * e.decel_mass * (d.x_rate * d.x_rate + d.z_rate * d.z_rate) +
        .5 * fb.pitch_inertia * f.pitch_rate * f.pitch_rate +
        .5 * e.inflation.pitch_inertia * d.pitch_rate * d.pitch_rate +
        m * f.pitch_rate * (-f.x_rate * (zb * cs + xb * sn) - f.z_rate * (zb * sn - xb * cs));
    const double potential = m * g * (f.z + xb * sn + zb * cs) +
                             model.input.decelerator.mass * g * d.z + stretch_energy(e);
    return kinetic + potential;
}

// m v_cg + m_p v_p, with m_p the decelerator's inertial mass (added mass included).
inline Vec2 linear_momentum(const Model& model, const State& s, const Evaluation& e) {
    const Vec2 v = forebody_cg_velocity(model.input, s.forebody);
    const double m = model.input.forebody.mass;
    return {m * v.x + e.decel_mass * s.decelerator.x_rate,
            m * v.z + e.decel_mass * s.decelerator.z_rate};
}

}  // namespace paraload::test
