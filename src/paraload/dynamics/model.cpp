#include "paraload/dynamics/model.hpp"

#include "paraload/aero/aerodynamic_coefficients.hpp"
#include "paraload/inflation/opening_input.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/tether/spring_law.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

namespace paraload {
namespace {

// The listing converts its degree inputs with /57.2958; the case holds
// radians from the exact factor, so re-express them the listing's way.
void use_listing_degrees(Case& c) {
    const double f = (180.0 / std::numbers::pi) / 57.2958;
    InitialConditions& i = c.initial;
    for (double* a :
         {&i.pitch, &i.pitch_rate, &i.flight_path, &i.decel_pitch, &i.decel_flight_path,
          &i.decel_pitch_rate, &c.reaction_control.rate_on, &c.reaction_control.rate_off})
        *a *= f;
    for (AeroTables* t : {&c.forebody.aero, &c.decelerator.aero})
        for (Table2D* tab : {&t->axial, &t->normal, &t->moment, &t->damping_moment})
            for (double& a : tab->alpha) a *= f;
}

// "83.3551": a length in a message.
std::string metres(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

// The pack's deployment from the case's opening and the model's geometry;
// throws InputError when the pack starts beyond line stretch.
void add_deployment(Model& m) {
    const OpeningModel& o = *m.input.decelerator.opening;
    Deployment d;
    d.canopy_mass = m.input.decelerator.mass;
    d.line_mass_per_length = o.line_mass_per_length;
    const double reach = m.suspension.APBAR + m.input.riser.length;
    d.line_length = std::hypot(reach, m.suspension.BPBAR);
    d.initial_payout = o.initial_payout;
    d.ejection_speed = o.ejection_speed;
    d.brake_force = o.brake_force;
    d.pack_drag_area = o.pack_drag_area;
    d.pilot_drag_area = o.pilot_drag_area;
    if (!(d.initial_payout < d.line_length))
        throw InputError(
            {{m.input.origin.file, "", "decelerator.opening.initial_payout",
              "expected less than the payout at line stretch, " + metres(d.line_length) +
                  " m (the riser's length and the confluence point's distance "
                  "from the decelerator's c.g.)"}});
    m.opening->line_length = d.line_length;
    m.deployment_pitch_offset = std::atan2(m.suspension.BPBAR, reach);
    m.deployment = d;
}

}  // namespace

Model build_model(const Case& c, const ModelOptions& options) {
    // A case that would not validate is never built (the geometry below
    // assumes its triangles, the spring law a first tension point, ...).
    if (auto problems = validate_case(c); !problems.empty()) {
        for (auto& p : problems) p.file = c.origin.file;
        throw InputError(std::move(problems));
    }
    if (c.decelerator.opening) {
        std::vector<InputProblem> problems;
        for (const OpeningProblem& p : check_opening_input(*c.decelerator.opening))
            problems.push_back({c.origin.file, "", "decelerator.opening." + p.field, p.message});
        // S / C_A0 is the model's reference area: C_A0 > 0 at every Mach number.
        const AeroTables& aero = c.decelerator.aero;
        for (const double mach : aero.axial.mach)
            if (!(aerodynamic_coefficients(aero, mach, 0., 0.).axial > 0.))
                problems.push_back(
                    {c.origin.file, "", "decelerator.aero.axial",
                     "expected an axial coefficient > 0 at zero incidence at every Mach number "
                     "(the opening's drag area S is q S of drag there: the reference area is "
                     "S / C_A0), found none at Mach " +
                         std::to_string(mach)});
        if (!problems.empty()) throw InputError(std::move(problems));
    }
    Model m;
    m.input = c;
    if (c.decelerator.opening) {
        m.opening = opening_sequence(*c.decelerator.opening);
        m.opening_shape = opening_canopy_shape(*c.decelerator.opening);
    }
    m.options = options;
    m.k = options.legacy_constants ? AngleConstants::listing_1973() : AngleConstants::exact();
    if (options.legacy_constants) use_listing_degrees(m.input);

    const Bridle& b = m.input.bridle;
    m.bridle = bridle_geometry(b.leg1_length, b.leg2_length, b, m.k);
    const SuspensionLines& s = m.input.suspension;
    m.suspension = suspension_geometry(s.line1_length, s.line2_length, s.skirt_span, m.k);
    m.bridle_stiffness =
        bridle_stiffness(m.bridle.SIG1, m.bridle.SIG2, b.leg1_stiffness, b.leg2_stiffness);
    const double ks1 = m.input.riser.spring_constant.y.front();
    m.kspkb =
        system_stiffness(ks1, options.rigid_bridle_legs ? std::numeric_limits<double>::infinity()
                                                        : m.bridle_stiffness.longitudinal);
    m.kspkh1 = system_stiffness(ks1, b.leg1_stiffness);
    m.kspkh2 = system_stiffness(ks1, b.leg2_stiffness);

    TetherParams& t = m.tether;
    t.bridle = b;
    t.suspension = s;
    t.riser_length = m.input.riser.length;
    t.damping = m.input.riser.damping;
    t.line_stiffness = m.input.riser.spring_constant;
    t.unstretched_stiffness = m.bridle_stiffness;
    t.stiffness_follows_stretch = options.bridle_stiffness_follows_stretch;
    t.rigid_legs = options.rigid_bridle_legs;
    t.elastic_suspension = options.elastic_suspension_lines;
    t.listing_angles = options.legacy_constants;
    t.k = m.k;
    t.unstretched = unstretched_bridle(b);
    m.reference = initial_tether_memory(t, m.bridle, m.suspension, m.kspkb);
    if (m.opening) m.opening->extraction_time = c.decelerator.opening->extraction_time;
    if (m.opening && c.decelerator.opening->starts_at_pack_release) add_deployment(m);
    m.forebody_tables_share_grid = tables_share_grid(m.input.forebody.aero);
    m.decelerator_tables_share_grid = tables_share_grid(m.input.decelerator.aero);
    return m;
}

InitialGeometryReport initial_geometry_report(const Model& m) {
    const double deg = m.k.degrees_per_radian;
    const Case& c = m.input;
    const Bridle& b = c.bridle;
    const BridleGeometry& g = m.bridle;
    const SuspensionGeometry& s = m.suspension;
    InitialGeometryReport r{};
    r.LH1 = b.leg1_length;
    r.LH2 = b.leg2_length;
    r.A1BAR = b.attach1_axial;
    r.A2BAR = b.attach2_axial;
    r.B1BAR = b.attach1_lateral;
    r.B2BAR = b.attach2_lateral;
    r.L1 = g.L1;
    r.L2 = g.L2;
    r.DL = g.DL;
    r.L0 = g.L0;
    r.BET1 = g.BET1 * deg;
    r.BET2 = g.BET2 * deg;
    r.EPS1 = g.EPS1 * deg;
    r.EPS2 = g.EPS2 * deg;
    r.ETA1 = g.ETA1 * deg;
    r.ETA2 = g.ETA2 * deg;
    r.SIG1 = g.SIG1 * deg;
    r.SIG2 = g.SIG2 * deg;
    r.LAM1 = g.LAM1 * deg;
    r.LAM2 = g.LAM2 * deg;
    r.LAM0 = g.LAM0 * deg;
    r.NU = g.NU * deg;
    r.A0BAR = g.A0BAR;
    r.B0BAR = g.B0BAR;
    r.KSPKB = m.kspkb;
    r.KSPKH1 = m.kspkh1;
    r.KSPKH2 = m.kspkh2;
    r.T_INF = c.decelerator.inflation_start;
    r.DT_INF = c.decelerator.inflation_duration;
    // BRIDLE prints THEDU, THEDL before the main program converts them.
    r.THEDU = c.reaction_control.rate_on * deg;
    r.THEDL = c.reaction_control.rate_off * deg;
    r.TORQUE = c.reaction_control.max_torque;
    r.DT_VALVE = c.reaction_control.valve_close_time;
    r.LS1 = c.suspension.line1_length;
    r.LS2 = c.suspension.line2_length;
    r.DLP = c.suspension.skirt_span;
    r.LOP = s.LOP;
    r.LAMOP = s.LAMOP * deg;
    r.NUP = s.NUP * deg;
    r.APBAR = s.APBAR;
    r.BPBAR = s.BPBAR;
    r.EPS1P = s.EPSP1 * deg;
    r.EPS2P = s.EPSP2 * deg;
    r.DT = c.run.step1;
    r.KH1 = b.leg1_stiffness;
    r.KH2 = b.leg2_stiffness;
    return r;
}

}  // namespace paraload
