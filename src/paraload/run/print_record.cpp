#include "paraload/run/print_record.hpp"

#include <cmath>

#include "paraload/dynamics/flight_condition.hpp"
#include "paraload/math/constants.hpp"
#include "paraload/run/print_record_builder.hpp"

namespace paraload {

PrintRecord build_print_record(const Model& m, double t, const State& s, const Evaluation& e) {
    const double deg = m.k.degrees_per_radian;
    const Case& c = m.input;
    const BodyState& f = s.forebody;
    const BodyState& d = s.decelerator;
    const Acceleration& a = e.acceleration;
    TetherSolution w = e.tether;
    complete_angles(m.tether, s, w);
    const RiserKinematics& r = w.riser;
    const Attitudes& att = e.attitudes;
    // Load factors in earth g's of the listing's GR.
    const double g = kSeaLevelGravity;
    PrintRecord p{};
    p.time = t;
    p.range = f.x;
    p.horizontal_velocity = f.x_rate;
    p.horizontal_accel = a.forebody.x;
    p.total_accel = std::sqrt(a.forebody.x * a.forebody.x + a.forebody.z * a.forebody.z);
    p.flight_path_deg = flight_path_angle(f) * deg;
    p.mach = e.forebody.mach;
    p.riser_tension = w.tension;
    p.pull_off_angle_deg = r.PHI * deg;
    p.force_x = e.forebody_forces.x;
    p.axial_coefficient = e.forebody_coefficients.axial;
    p.decel_axial_coefficient = e.decel_coefficients.axial;

    p.rcs_torque = e.torque;
    p.altitude = f.z;
    p.vertical_velocity = f.z_rate;
    p.vertical_accel = a.forebody.z;
    p.decel_total_accel =
        std::sqrt(a.decelerator.x * a.decelerator.x + a.decelerator.z * a.decelerator.z);
    p.decel_flight_path_deg = flight_path_angle(d) * deg;
    p.decel_mach = e.decelerator.mach;
    p.riser_damping_force = w.damping_force;
    p.pull_off_rate_deg = r.PHID * deg;
    p.force_z = e.forebody_forces.z;
    p.normal_coefficient = e.forebody_coefficients.normal;
    p.decel_normal_coefficient = e.decel_coefficients.normal;

    p.mass = c.forebody.mass;
    p.pitch_deg = f.pitch * deg;
    p.pitch_rate_deg = f.pitch_rate * deg;
    p.pitch_accel_deg = a.forebody.pitch * deg;
    p.axial_load_g = (a.forebody.x * att.cos_pitch + a.forebody.z * att.sin_pitch) / g;
    p.angle_of_attack_deg = e.forebody.alpha * deg;
    p.dynamic_pressure = e.forebody.dynamic_pressure;
    p.riser_unstretched_length = w.unstretched_length;
    p.riser_angle_deg = r.MU * deg;
    p.moment_theta = e.forebody_forces.pitch;
    p.moment_coefficient = e.forebody_coefficients.moment;
    p.decel_moment_coefficient = e.decel_coefficients.moment;

    p.decel_mass = e.decel_mass;
    p.decel_range = d.x;
    p.decel_horizontal_velocity = d.x_rate;
    p.decel_horizontal_accel = a.decelerator.x;
    p.normal_load_g = (a.forebody.z * att.cos_pitch - a.forebody.x * att.sin_pitch) / g;
    p.decel_angle_of_attack_deg = e.decelerator.alpha * deg;
    p.decel_dynamic_pressure = e.decelerator.dynamic_pressure;
    p.riser_length = r.LT;
    p.riser_angle_rate_deg = r.MUD * deg;
    p.decel_force_x = e.decel_forces.x;
    p.damping_coefficient = e.forebody_coefficients.damping_moment;
    p.decel_damping_coefficient = e.decel_coefficients.damping_moment;

    p.pitch_inertia = c.forebody.pitch_inertia;
    p.decel_altitude = d.z;
    p.decel_vertical_velocity = d.z_rate;
    p.decel_vertical_accel = a.decelerator.z;
    p.decel_axial_load_g =
        (a.decelerator.x * att.cos_decel_pitch + a.decelerator.z * att.sin_decel_pitch) / g;
    p.speed = e.forebody.speed;
    p.decel_reference_length = c.decelerator.reference_length;
    p.riser_length_rate = r.LTD;
    p.riser_direction_deg = r.CHI * deg;
    p.decel_force_z = e.decel_forces.z;
    p.system_stiffness = w.stiffness;
    p.decel_drag_area = e.decel_coefficients.axial * e.inflation.area;

    p.decel_pitch_inertia = e.inflation.pitch_inertia;
    p.decel_pitch_deg = d.pitch * deg;
    p.decel_pitch_rate_deg = d.pitch_rate * deg;
    p.decel_pitch_accel_deg = a.decelerator.pitch * deg;
    p.decel_normal_load_g =
        (a.decelerator.z * att.cos_decel_pitch - a.decelerator.x * att.sin_decel_pitch) / g;
    p.decel_speed = e.decelerator.speed;
    p.density = e.air.density;
    p.body_separation = std::sqrt((f.x - d.x) * (f.x - d.x) + (f.z - d.z) * (f.z - d.z));
    p.riser_direction_rate_deg = r.CHID * deg;
    p.decel_moment_theta = e.decel_forces.pitch;
    p.riser_damping = c.riser.damping;
    p.decel_reference_area = e.inflation.area;

    p.confluence_angle_deg = w.ends.LAM * deg;
    p.riser_dx = r.A;
    p.riser_dz = r.B;
    p.sector_limit1_deg = w.sector1 * deg;
    p.sector_limit2_deg = w.sector2 * deg;
    p.confluence_axial = w.ends.ABAR;
    p.confluence_lateral = w.ends.BBAR;
    p.decel_confluence_angle_deg = w.ends.NUP * deg;
    p.decel_confluence_axial = w.ends.APBAR;
    p.decel_confluence_lateral = w.ends.BPBAR;
    p.decel_confluence_distance =
        std::sqrt(w.ends.APBAR * w.ends.APBAR + w.ends.BPBAR * w.ends.BPBAR);
    p.gust_velocity = e.gust;
    return p;
}

}  // namespace paraload
