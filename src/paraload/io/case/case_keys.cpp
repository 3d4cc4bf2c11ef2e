#include "paraload/io/case/case_keys.hpp"

namespace paraload {

const std::vector<CaseKey>& case_keys() {
    using D = Dimension;
    using K = KeyKind;
    static const std::vector<CaseKey> keys = {
        // Text cards.
        {"titles.atmosphere", "ATMOS", K::text, D::dimensionless},
        {"titles.time_title", "TIMEI", K::text, D::dimensionless},
        {"titles.area_title", "AREAI", K::text, D::dimensionless},
        {"titles.header", "HEADER", K::text, D::dimensionless},
        {"titles.condition", "CONT", K::text, D::dimensionless},
        // Tables of the common part.
        {"decelerator.inflation.time", "TTI", K::series, D::time},
        {"decelerator.inflation.area", "SSPI", K::series, D::area},
        {"decelerator.inflation.added_mass", "MMA", K::series, D::mass},
        {"decelerator.inflation.pitch_inertia", "IIYP", K::series, D::inertia},
        {"gust.time", "TTG", K::series, D::time},
        {"gust.velocity", "VVG", K::series, D::speed},
        {"forebody.aero.mach", "AAM", K::series, D::dimensionless},
        {"decelerator.aero.mach", "AAMP", K::series, D::dimensionless},
        {"forebody.aero.alpha", "AALPE", K::series, D::angle},
        {"decelerator.aero.alpha", "AALPPE", K::series, D::angle},
        {"forebody.aero.axial", "CCA", K::grid, D::dimensionless},
        {"forebody.aero.normal", "CCN", K::grid, D::dimensionless},
        {"forebody.aero.moment", "CCM", K::grid, D::dimensionless},
        {"forebody.aero.damping_moment", "CCMQ", K::grid, D::dimensionless},
        {"decelerator.aero.axial", "CCAP", K::grid, D::dimensionless},
        {"decelerator.aero.normal", "CCNP", K::grid, D::dimensionless},
        {"decelerator.aero.moment", "CCMP", K::grid, D::dimensionless},
        {"decelerator.aero.damping_moment", "CCMQP", K::grid, D::dimensionless},
        {"riser.spring_constant.tension", "TTENS", K::series, D::force},
        {"riser.spring_constant.stiffness", "KKS", K::series, D::stiffness},
        // The run's cards.
        {"initial.range", "X", K::quantity, D::length},
        {"initial.altitude", "Z", K::quantity, D::length},
        {"initial.pitch", "THE", K::quantity, D::angle},
        {"initial.pitch_rate", "THED", K::quantity, D::angular_rate},
        {"initial.speed", "V", K::quantity, D::speed},
        {"initial.flight_path", "GAM", K::quantity, D::angle},
        {"run.end_altitude", "HHH", K::quantity, D::length},
        {"initial.decelerator.pitch", "THEP", K::quantity, D::angle},
        {"initial.decelerator.flight_path", "GAMP", K::quantity, D::angle},
        {"initial.decelerator.speed", "VP", K::quantity, D::speed},
        {"initial.decelerator.pitch_rate", "THEPD", K::quantity, D::angular_rate},
        {"reaction_control.max_torque", "TOR", K::quantity, D::torque},
        {"reaction_control.rate_on", "THEDU", K::quantity, D::angular_rate},
        {"reaction_control.rate_off", "THEDL", K::quantity, D::angular_rate},
        {"reaction_control.valve_close_time", "DTVC", K::quantity, D::time},
        {"decelerator.deck_only.confluence_offset", "APBAR", K::quantity, D::length},
        {"forebody.cg_offset.axial", "XBAR", K::quantity, D::length},
        {"forebody.cg_offset.lateral", "ZBAR", K::quantity, D::length},
        {"forebody.reference_area", "S", K::quantity, D::area},
        {"forebody.reference_length", "D", K::quantity, D::length},
        {"forebody.mass", "M", K::quantity, D::mass},
        {"forebody.pitch_inertia", "IY", K::quantity, D::inertia},
        {"riser.length", "LTR", K::quantity, D::length},
        {"riser.damping", "C", K::quantity, D::damping},
        {"decelerator.reference_length", "DP", K::quantity, D::length},
        {"decelerator.mass", "MP", K::quantity, D::mass},
        {"decelerator.deck_only.pitch_inertia", "IYP", K::quantity, D::inertia},
        {"decelerator.deck_only.inflation_duration", "DTI", K::quantity, D::time},
        {"decelerator.deck_only.inflation_start", "TI", K::quantity, D::time},
        {"run.start_time", "T", K::quantity, D::time},
        {"run.step", "DT1", K::quantity, D::time},
        {"run.step_after_switch", "DT2", K::quantity, D::time},
        {"run.print_every", "DTP1", K::count, D::dimensionless},
        {"run.print_every_after_switch", "DTP2", K::count, D::dimensionless},
        {"run.step_switch_time", "TDTC", K::quantity, D::time},
        {"run.end_time", "TTT", K::quantity, D::time},
        {"bridle.leg1_length", "LH1", K::quantity, D::length},
        {"bridle.leg2_length", "LH2", K::quantity, D::length},
        {"bridle.attach1.axial", "A1BAR", K::quantity, D::length},
        {"bridle.attach2.axial", "A2BAR", K::quantity, D::length},
        {"bridle.attach1.lateral", "B1BAR", K::quantity, D::length},
        {"bridle.attach2.lateral", "B2BAR", K::quantity, D::length},
        {"suspension_lines.line1_length", "LS1", K::quantity, D::length},
        {"suspension_lines.line2_length", "LS2", K::quantity, D::length},
        {"suspension_lines.skirt_span", "DLP", K::quantity, D::length},
        {"bridle.leg1_stiffness", "KH1", K::quantity, D::stiffness},
        {"bridle.leg2_stiffness", "KH2", K::quantity, D::stiffness},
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
