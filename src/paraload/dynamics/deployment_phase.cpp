#include "paraload/dynamics/deployment_phase.hpp"

#include <cmath>

#include "paraload/dynamics/body_coupling.hpp"
#include "paraload/dynamics/equations_of_motion.hpp"

namespace paraload {

AttachKinematics attach_kinematics(const Model& m, const BodyState& f) {
    const double a = m.bridle.A0BAR, b = m.bridle.B0BAR;
    const double st = std::sin(f.pitch), ct = std::cos(f.pitch);
    AttachKinematics k;
    k.dx_dpitch = -a * st - b * ct;
    k.dz_dpitch = a * ct - b * st;
    k.point = {f.x + a * ct - b * st, f.z + a * st + b * ct, f.x_rate + k.dx_dpitch * f.pitch_rate,
               f.z_rate + k.dz_dpitch * f.pitch_rate};
    return k;
}

void place_released_pack(const Model& m, State& s) {
    const Deployment& d = *m.deployment;
    const AttachPoint a = attach_kinematics(m, s.forebody).point;
    // The line runs from the pack to the attach point at the angle
    // phi = pitch - offset (the confluence point's angle off the axis).
    const double phi = s.decelerator.pitch - m.deployment_pitch_offset;
    const PackState p = released_pack(d, a, -std::cos(phi), -std::sin(phi));
    s.decelerator.x = p.x;
    s.decelerator.z = p.z;
    s.decelerator.x_rate = p.x_rate;
    s.decelerator.z_rate = p.z_rate;
    // The pack leaves along the line: the line does not turn at release.
    s.decelerator.pitch_rate = 0;
}

void deployment_tether(const Model& m, const State& s, const Attitudes& att, double density,
                       Evaluation& out) {
    const Deployment& d = *m.deployment;
    const AttachKinematics k = attach_kinematics(m, s.forebody);
    const BodyState& p = s.decelerator;
    const DeploymentRates r = deployment_rates(d, {p.x, p.z, p.x_rate, p.z_rate}, k.point, density,
                                               out.decel_gravity, out.gust);
    TetherSolution& w = out.tether;
    w = TetherSolution{};
    w.ends = m.reference.ends;
    w.riser = riser_vector(s, att, w.ends);
    riser_angles(w.riser, s, w.ends, m.k, m.options.legacy_constants);
    // LT the riser's share of the payout (negative while the suspension
    // lines pay out), which reaches LT0 at line stretch; LTD the payout rate.
    w.riser.LT = r.payout_length - (d.line_length - m.tether.riser_length);
    w.riser.LTD = r.payout_rate;
    w.tension = r.line_tension;
    w.stiffness = m.reference.stiffness;
    w.unstretched_length = m.tether.riser_length;
    w.sector1 = m.reference.sector1;
    w.sector2 = m.reference.sector2;
    w.configuration = m.reference.configuration;
    DeploymentSample& o = out.deployment;
    o.active = true;
    o.payout_length = r.payout_length;
    o.payout_rate = r.payout_rate;
    o.pack_mass = r.pack_mass;
    o.line_tension = r.line_tension;
    o.pull_x = r.on_forebody.x;
    o.pull_z = r.on_forebody.z;
    o.attach = k;
    // The pack's accelerations, until the forebody's are known.
    out.acceleration.decelerator = {r.derivative.x_rate, r.derivative.z_rate, 0.};
}

void deployment_accelerations(const Model& m, const State& s, Evaluation& out) {
    const Forebody& fb = m.input.forebody;
    const AttachKinematics& k = out.deployment.attach;
    const double fx = out.deployment.pull_x, fz = out.deployment.pull_z;
    // The forebody, eq. 91, with the line's pull at the attach point in
    // place of the riser's: its generalized moment is F . d(attach)/d(theta).
    const ForebodyMassMatrix fm = forebody_mass_matrix(fb, out.attitudes);
    const double rate2 = s.forebody.pitch_rate * s.forebody.pitch_rate;
    const double e[3] = {
        fm.d23 * rate2 + fx + out.forebody_forces.x,
        -fm.d13 * rate2 + fz - fm.mass * out.gravity + out.forebody_forces.z,
        -out.gravity * fm.d23 + fx * k.dx_dpitch + fz * k.dz_dpitch + out.forebody_forces.pitch};
    BodyAcceleration& af = out.acceleration.forebody;
    out.singular = !solve_forebody(fm.mass, fm.d13, fm.d23, fb.pitch_inertia, e, af);

    // The line's direction u = attach - pack and its turn rate: the
    // decelerator's pitch follows it (phi'' from u'' = a_attach - a_pack).
    const BodyState& f = s.forebody;
    const BodyState& p = s.decelerator;
    const double ax = af.x + k.dx_dpitch * af.pitch - (k.point.x - f.x) * rate2;
    const double az = af.z + k.dz_dpitch * af.pitch - (k.point.z - f.z) * rate2;
    BodyAcceleration& ap = out.acceleration.decelerator;
    const double ux = k.point.x - p.x, uz = k.point.z - p.z;
    const double vx = k.point.x_rate - p.x_rate, vz = k.point.z_rate - p.z_rate;
    const double wx = ax - ap.x, wz = az - ap.z;
    const double u2 = ux * ux + uz * uz;
    const double turn = (ux * vz - uz * vx) / u2;
    ap.pitch = (ux * wz - uz * wx) / u2 - 2. * (ux * vx + uz * vz) * turn / u2;
}

}  // namespace paraload
