#include "paraload/dynamics/equations_of_motion.hpp"

#include <cmath>

#include "paraload/atmosphere/gravity.hpp"
#include "paraload/dynamics/body_coupling.hpp"
#include "paraload/dynamics/deployment_phase.hpp"
#include "paraload/inflation/opening_inflation.hpp"
#include "paraload/math/constants.hpp"
#include "paraload/wind/gust.hpp"

namespace paraload {
namespace {

AtmosphereSample air_at(const Model& m, double z) {
    return m.options.single_precision_atmosphere ? densm_single_precision(z)
                                                 : standard_atmosphere_1962(z);
}

struct CallSetup {
    double torque;
    TetherMemory* memory;  // lagged: SUBR's memory; converged: a scratch copy
    IterationPolicy policy;
    BodyState* movable;  // the decelerator the listing's SUSPEN may move
    const OpeningState* opening;
};

void evaluate_with(const Model& m, double t, const State& s, const CallSetup& call,
                   Evaluation& out) {
    const ModelOptions& o = m.options;
    const Case& c = m.input;
    const bool listing_angles = o.legacy_constants;
    out.out_of_range = 0;
    out.decel_air_momentum_force = {0., 0., 0.};
    out.decel_air_mass_rate = 0;

    // 1) gravity at Z; the decelerator's weight at ZP or the listing's GR
    out.gravity = o.uniform_gravity ? kSeaLevelGravity : gravity_at(s.forebody.z);
    out.decel_gravity = (o.uniform_gravity || !o.decelerator_weight_local_gravity)
                            ? kSeaLevelGravity
                            : gravity_at(s.decelerator.z);
    // 2) reaction control
    out.torque = call.torque;
    // 3) gust, density and speed of sound
    const Lookup1D gust = gust_at(c.gust, t);
    out.gust = gust.value;
    if (gust.out_of_range) out.out_of_range |= kGustTime;
    out.decel_air = air_at(m, s.decelerator.z);
    out.air = air_at(m, s.forebody.z);
    // 4-5) speeds, Mach numbers, dynamic pressures, angles (alpha from the
    // pitches' sines and cosines, formed first)
    Attitudes& att = out.attitudes;
    att = {std::sin(s.forebody.pitch), std::cos(s.forebody.pitch), std::sin(s.decelerator.pitch),
           std::cos(s.decelerator.pitch)};
    out.forebody = flight_condition(s.forebody, att.sin_pitch, att.cos_pitch, out.gust,
                                    out.air.density, out.air.speed_of_sound, m.k, listing_angles);
    const double decel_density =
        o.decelerator_density_local ? out.decel_air.density : out.air.density;
    out.decelerator =
        flight_condition(s.decelerator, att.sin_decel_pitch, att.cos_decel_pitch, out.gust,
                         decel_density, out.decel_air.speed_of_sound, m.k, listing_angles);

    // 7) riser, bridle and suspension geometry under tension. AERO runs
    // before it in the listing and so sees the previous call's APBAR.
    // (With the listing's SUSPEN, `s` aliases the state being moved.)
    const double apbar_before = call.memory->ends.APBAR;
    const bool deploying =
        m.deployment && call.opening && call.opening->phase == OpeningPhase::deploying;
    out.deployment = {};
    if (deploying)
        deployment_tether(m, s, att, decel_density, out);
    else
        solve_tether(m.tether, s, att, *call.memory, call.policy, call.movable, out.tether);
    const TetherSolution& w = out.tether;
    if (w.tension_out_of_table) out.out_of_range |= kTensionTable;

    // 6) aerodynamics (AERO)
    const double apbar = o.lagged_bridle_iteration ? apbar_before : w.ends.APBAR;
    out.forebody_coefficients = aerodynamic_coefficients(
        c.forebody.aero, m.forebody_tables_share_grid, out.forebody.mach, out.forebody.alpha, 0.);
    out.decel_coefficients = aerodynamic_coefficients(
        c.decelerator.aero, m.decelerator_tables_share_grid, out.decelerator.mach,
        out.decelerator.alpha, apbar / c.decelerator.reference_length);
    if (out.forebody_coefficients.mach_out_of_range) out.out_of_range |= kForebodyMach;
    if (out.forebody_coefficients.alpha_out_of_range) out.out_of_range |= kForebodyAlpha;
    if (out.decel_coefficients.mach_out_of_range) out.out_of_range |= kDeceleratorMach;
    if (out.decel_coefficients.alpha_out_of_range) out.out_of_range |= kDeceleratorAlpha;
    if (m.opening && call.opening) {
        // Stages: SPI = S / C_A0 so that the drag at zero incidence is q S.
        const double ca0 =
            aerodynamic_coefficients(c.decelerator.aero, m.decelerator_tables_share_grid,
                                     out.decelerator.mach, 0., 0.)
                .axial;
        const OpeningInflation o =
            opening_inflation(*m.opening, m.opening_shape, *call.opening, t, decel_density,
                              c.decelerator.opening->pitch_inertia, ca0);
        out.inflation = o.state;
        if (c.decelerator.opening->air_mass_from_table) {
            // The case's table gives the added mass and inertia against time.
            const InflationState table = inflation_at(c.decelerator.inflation, t);
            out.inflation.added_mass = table.added_mass;
            out.inflation.pitch_inertia = table.pitch_inertia;
            if (table.out_of_range) out.out_of_range |= kInflationTime;
        }
        out.decel_drag_area_at_zero_incidence = o.drag_area;
        if (!c.decelerator.opening->air_mass_from_table) out.decel_air_mass_rate = o.air_mass_rate;
        if (o.momentum_force) {
            // The air brought up to the decelerator's speed relative to the
            // air: d(m_a V)/dt's part -dm_a/dt (V - V_gust); 0 once steady.
            const PlaneForce f = air_momentum_force(
                o.air_mass_rate, s.decelerator.x_rate - out.gust, s.decelerator.z_rate);
            out.decel_air_momentum_force = {f.x, f.z, 0.};
        }
        out.opening_phase = static_cast<int>(call.opening->phase);
        out.opening_stage = call.opening->stage;
        out.opening_line_stretch_time = call.opening->line_stretch_time;
        out.opening_stage_start =
            call.opening->phase == OpeningPhase::steady
                ? call.opening->stage_start.time + call.opening->timing.end_time
                : call.opening->stage_start.time;
    } else {
        out.inflation = inflation_at(c.decelerator.inflation, t);
        if (out.inflation.out_of_range) out.out_of_range |= kInflationTime;
    }
    out.decel_mass = c.decelerator.mass + out.inflation.added_mass;

    const double fb_rate_speed =
        o.damping_uses_airspeed ? out.forebody.airspeed : out.forebody.speed;
    const double dp_rate_speed =
        o.damping_uses_airspeed ? out.decelerator.airspeed : out.decelerator.speed;
    const Forebody& fb = c.forebody;
    out.forebody_forces =
        aerodynamic_forces(out.forebody_coefficients, out.forebody.dynamic_pressure,
                           fb.reference_area, fb.reference_area, fb.reference_length, att.sin_pitch,
                           att.cos_pitch, s.forebody.pitch_rate, fb_rate_speed);
    out.forebody_forces.pitch = out.forebody_forces.pitch + out.torque;
    const double spi = out.inflation.area;
    out.decel_forces = aerodynamic_forces(
        out.decel_coefficients, out.decelerator.dynamic_pressure, spi,
        o.decelerator_normal_force_in_x ? spi : 0.0, c.decelerator.reference_length,
        att.sin_decel_pitch, att.cos_decel_pitch, s.decelerator.pitch_rate, dp_rate_speed);

    if (deploying) {
        // The pack, and the forebody pulled by the paying-out line.
        out.decel_mass = out.deployment.pack_mass;
        deployment_accelerations(m, s, out);
        return;
    }

    // 8) MATRIX: the forebody, eq. 91
    const RiserArms arms = riser_arms(w.riser, riser_lever(att, w.ends));
    const RiserKinematics& r = w.riser;
    const double pull = w.tension + w.damping_force;
    const ForebodyMassMatrix fm = forebody_mass_matrix(fb, att);
    const double rate2 = s.forebody.pitch_rate * s.forebody.pitch_rate;
    const double e[3] = {
        fm.d23 * rate2 + pull * r.A / r.LT + out.forebody_forces.x,
        -fm.d13 * rate2 + pull * r.B / r.LT - fm.mass * out.gravity + out.forebody_forces.z,
        -out.gravity * fm.d23 - pull * arms.forebody / r.LT + out.forebody_forces.pitch};
    out.singular =
        !solve_forebody(fm.mass, fm.d13, fm.d23, fb.pitch_inertia, e, out.acceleration.forebody);

    // 9) the decelerator, eq. 93; its added mass is in the inertia, not the weight
    const double mp = out.decel_mass;
    BodyAcceleration& d = out.acceleration.decelerator;
    d.x = -(pull * r.A / r.LT - out.decel_forces.x) / mp;
    d.z = -(pull * r.B / r.LT - out.decel_forces.z) / mp -
          out.decel_gravity * ((mp - out.inflation.added_mass) / mp);
    if (out.decel_air_momentum_force.x != 0. || out.decel_air_momentum_force.z != 0.) {
        // Separate terms, so that without the force the sums are the 1973 ones.
        d.x += out.decel_air_momentum_force.x / mp;
        d.z += out.decel_air_momentum_force.z / mp;
    }
    d.pitch =
        -(pull * arms.decelerator / r.LT - out.decel_forces.pitch) / out.inflation.pitch_inertia;
}

}  // namespace

CallMemory initial_call_memory(const Model& m) {
    return {m.reference, {}};
}

void evaluate_listing_call(const Model& m, double t, State& state, CallMemory& memory,
                           Evaluation& out, const OpeningState* opening) {
    const ReactionControl& rc = m.input.reaction_control;
    memory.reaction_control =
        update_reaction_control(memory.reaction_control, state.forebody.pitch_rate, t, rc, true);
    // The listing sets TORQ=0.0 right after its logic.
    if (!m.options.reaction_control) memory.reaction_control = {};
    const CallSetup call{memory.reaction_control.torque, &memory.tether,
                         IterationPolicy::listing_1973(), &state.decelerator, opening};
    evaluate_with(m, t, state, call, out);
}

void evaluate(const Model& m, double t, const State& state, const ReactionControlState& rcs,
              Evaluation& out, const OpeningState* opening) {
    TetherMemory scratch = m.reference;
    const double torque =
        m.options.reaction_control ? reaction_torque_at(rcs, t, m.input.reaction_control) : 0.;
    const CallSetup call{torque, &scratch, IterationPolicy::converged(), nullptr, opening};
    evaluate_with(m, t, state, call, out);
}

FlightSample flight_sample(const State& state, const Evaluation& e) {
    FlightSample f;
    f.altitude = state.decelerator.z;
    f.airspeed = e.decelerator.airspeed;
    f.dynamic_pressure = e.decelerator.dynamic_pressure;
    f.tension = e.tether.tension;
    f.payout_length = e.deployment.payout_length;
    return f;
}

OpeningState opening_start(const Model& m, double t, const State& s) {
    if (m.deployment) return start_at_pack_release();
    const double pitch = s.decelerator.pitch;
    const AtmosphereSample air = air_at(m, s.decelerator.z);
    const FlightCondition fc = flight_condition(
        s.decelerator, std::sin(pitch), std::cos(pitch), gust_at(m.input.gust, t).value,
        air.density, air.speed_of_sound, m.k, m.options.legacy_constants);
    FlightSample f;
    f.altitude = s.decelerator.z;
    f.airspeed = fc.airspeed;
    f.dynamic_pressure = fc.dynamic_pressure;
    return start_at_line_stretch(*m.opening, t, f);
}

}  // namespace paraload
