#include "paraload/io/case/case_keys.hpp"

namespace paraload {

const std::vector<CaseKey>& case_keys() {
    using D = Dimension;
    using K = KeyKind;
    static const std::vector<CaseKey> keys = {
        // Text cards.
        {"titles.atmosphere", "ATMOS", K::text, D::dimensionless, "description of the atmosphere"},
        {"titles.time_title", "TIMEI", K::text, D::dimensionless,
         "title of the inflation-time table"},
        {"titles.area_title", "AREAI", K::text, D::dimensionless, "title of the area table"},
        {"titles.header", "HEADER", K::text, D::dimensionless, "plot title of the run"},
        {"titles.condition", "CONT", K::text, D::dimensionless, "condition title of the run"},
        // Tables of the common part.
        {"decelerator.inflation.time", "TTI", K::series, D::time,
         "times of the inflation schedule"},
        {"decelerator.inflation.area", "SSPI", K::series, D::area,
         "reference area of the decelerator at each time"},
        {"decelerator.inflation.added_mass", "MMA", K::series, D::mass, "added mass at each time"},
        {"decelerator.inflation.pitch_inertia", "IIYP", K::series, D::inertia,
         "pitch inertia of the decelerator at each time"},
        {"gust.time", "TTG", K::series, D::time, "times of the gust table"},
        {"gust.velocity", "VVG", K::series, D::speed, "horizontal gust velocity at each time"},
        {"forebody.aero.mach", "AAM", K::series, D::dimensionless,
         "Mach numbers of the forebody's tables"},
        {"decelerator.aero.mach", "AAMP", K::series, D::dimensionless,
         "Mach numbers of the decelerator's tables"},
        {"forebody.aero.alpha", "AALPE", K::series, D::angle,
         "angles of attack of the forebody's tables"},
        {"decelerator.aero.alpha", "AALPPE", K::series, D::angle,
         "angles of attack of the decelerator's tables"},
        {"forebody.aero.axial", "CCA", K::grid, D::dimensionless,
         "axial-force coefficient, one row per Mach number"},
        {"forebody.aero.normal", "CCN", K::grid, D::dimensionless, "normal-force coefficient"},
        {"forebody.aero.moment", "CCM", K::grid, D::dimensionless, "pitch-moment coefficient"},
        {"forebody.aero.damping_moment", "CCMQ", K::grid, D::dimensionless,
         "pitch-damping coefficient [1/rad]"},
        {"decelerator.aero.axial", "CCAP", K::grid, D::dimensionless,
         "axial-force coefficient, one row per Mach number"},
        {"decelerator.aero.normal", "CCNP", K::grid, D::dimensionless, "normal-force coefficient"},
        {"decelerator.aero.moment", "CCMP", K::grid, D::dimensionless, "pitch-moment coefficient"},
        {"decelerator.aero.damping_moment", "CCMQP", K::grid, D::dimensionless,
         "pitch-damping coefficient [1/rad]"},
        {"riser.spring_constant.tension", "TTENS", K::series, D::force,
         "tensions at which the spring constant is given"},
        {"riser.spring_constant.stiffness", "KKS", K::series, D::stiffness,
         "spring constant of the suspension lines at each tension"},
        // The run's cards.
        {"initial.range", "X", K::quantity, D::length, "range of the forebody"},
        {"initial.altitude", "Z", K::quantity, D::length, "altitude of the forebody"},
        {"initial.pitch", "THE", K::quantity, D::angle, "pitch angle of the forebody"},
        {"initial.pitch_rate", "THED", K::quantity, D::angular_rate, "pitch rate of the forebody"},
        {"initial.speed", "V", K::quantity, D::speed, "inertial speed of the forebody"},
        {"initial.flight_path", "GAM", K::quantity, D::angle, "flight-path angle of the forebody"},
        {"run.end_altitude", "HHH", K::quantity, D::length,
         "the run ends when the altitude is below"},
        {"initial.decelerator.pitch", "THEP", K::quantity, D::angle,
         "pitch angle of the decelerator"},
        {"initial.decelerator.flight_path", "GAMP", K::quantity, D::angle,
         "flight-path angle of the decelerator"},
        {"initial.decelerator.speed", "VP", K::quantity, D::speed,
         "inertial speed of the decelerator"},
        {"initial.decelerator.pitch_rate", "THEPD", K::quantity, D::angular_rate,
         "pitch rate of the decelerator"},
        {"reaction_control.max_torque", "TOR", K::quantity, D::torque, "reaction-control torque"},
        {"reaction_control.rate_on", "THEDU", K::quantity, D::angular_rate,
         "thruster on above this pitch rate"},
        {"reaction_control.rate_off", "THEDL", K::quantity, D::angular_rate,
         "thruster off below this pitch rate"},
        {"reaction_control.valve_close_time", "DTVC", K::quantity, D::time, "valve closing time"},
        {"decelerator.deck_only.confluence_offset", "APBAR", K::quantity, D::length,
         "c.g. to confluence; recomputed (SUSPEN)"},
        {"forebody.cg_offset.axial", "XBAR", K::quantity, D::length,
         "c.g. offset along the axis, + toward the nose"},
        {"forebody.cg_offset.lateral", "ZBAR", K::quantity, D::length,
         "c.g. offset, lateral, + up"},
        {"forebody.reference_area", "S", K::quantity, D::area, "reference area"},
        {"forebody.reference_length", "D", K::quantity, D::length, "reference length"},
        {"forebody.mass", "M", K::quantity, D::mass, "mass"},
        {"forebody.pitch_inertia", "IY", K::quantity, D::inertia,
         "pitch inertia about the body-axes origin"},
        {"riser.length", "LTR", K::quantity, D::length, "unstretched riser length"},
        {"riser.damping", "C", K::quantity, D::damping,
         "damping coefficient of the elastic system"},
        {"decelerator.reference_length", "DP", K::quantity, D::length, "reference length"},
        {"decelerator.mass", "MP", K::quantity, D::mass, "mass without added mass"},
        {"decelerator.deck_only.pitch_inertia", "IYP", K::quantity, D::inertia,
         "replaced by inflation.pitch_inertia"},
        {"decelerator.deck_only.inflation_duration", "DTI", K::quantity, D::time,
         "inflation time; printed only"},
        {"decelerator.deck_only.inflation_start", "TI", K::quantity, D::time,
         "time inflation begins; printed only"},
        {"run.start_time", "T", K::quantity, D::time, "initial time"},
        {"run.step", "DT1", K::quantity, D::time, "integration step"},
        {"run.step_after_switch", "DT2", K::quantity, D::time, "integration step after TDTC"},
        {"run.print_every", "DTP1", K::count, D::dimensionless, "steps between printed blocks"},
        {"run.print_every_after_switch", "DTP2", K::count, D::dimensionless,
         "steps between printed blocks after TDTC"},
        {"run.step_switch_time", "TDTC", K::quantity, D::time, "time of the step switch"},
        {"run.end_time", "TTT", K::quantity, D::time, "the run ends after"},
        {"bridle.leg1_length", "LH1", K::quantity, D::length, "length of bridle leg 1"},
        {"bridle.leg2_length", "LH2", K::quantity, D::length, "length of bridle leg 2"},
        {"bridle.attach1.axial", "A1BAR", K::quantity, D::length, "attach point 1 along the axis"},
        {"bridle.attach2.axial", "A2BAR", K::quantity, D::length, "attach point 2 along the axis"},
        {"bridle.attach1.lateral", "B1BAR", K::quantity, D::length, "attach point 1, lateral"},
        {"bridle.attach2.lateral", "B2BAR", K::quantity, D::length, "attach point 2, lateral"},
        {"suspension_lines.line1_length", "LS1", K::quantity, D::length,
         "length of suspension line 1"},
        {"suspension_lines.line2_length", "LS2", K::quantity, D::length,
         "length of suspension line 2"},
        {"suspension_lines.skirt_span", "DLP", K::quantity, D::length,
         "distance between the line attach points"},
        {"bridle.leg1_stiffness", "KH1", K::quantity, D::stiffness, "spring constant of leg 1"},
        {"bridle.leg2_stiffness", "KH2", K::quantity, D::stiffness, "spring constant of leg 2"},
    };
    return keys;
}

const CaseKey* case_key_at(std::string_view path) {
    for (const auto& k : case_keys())
        if (k.path == path) return &k;
    return nullptr;
}

const CaseKey* case_key_of(std::string_view fortran_name) {
    for (const auto& k : case_keys())
        if (k.fortran == fortran_name) return &k;
    return nullptr;
}

}  // namespace paraload
