#include "paraload/model_options.hpp"

namespace paraload {

ModelOptions ModelOptions::listing_1973() {
    ModelOptions o;
    o.equations = EquationSet::listing_1973;
    o.lagged_bridle_iteration = true;
    o.reaction_control = false;
    o.decelerator_normal_force_in_x = false;
    o.decelerator_weight_local_gravity = false;
    o.decelerator_density_local = false;
    o.single_precision_atmosphere = true;
    o.legacy_constants = true;
    o.bridle_stiffness_follows_stretch = false;
    o.damping_uses_airspeed = false;
    return o;
}

ModelOptions ModelOptions::manual() {
    ModelOptions o;
    o.equations = EquationSet::manual;
    return o;
}

ModelOptions ModelOptions::for_set(EquationSet set) {
    return set == EquationSet::listing_1973 ? listing_1973() : manual();
}

const std::vector<SwitchInfo>& model_switches() {
    static const std::vector<SwitchInfo> switches{
        {"lagged-bridle", &ModelOptions::lagged_bridle_iteration,
         "one bridle pass per call from the previous call's geometry (1973)"},
        {"rcs", &ModelOptions::reaction_control, "reaction control acts"},
        {"decel-normal-force-in-x", &ModelOptions::decelerator_normal_force_in_x,
         "eq. 87 with S_p in the normal-force term (off: the listing's SP = 0)"},
        {"decel-local-gravity", &ModelOptions::decelerator_weight_local_gravity,
         "decelerator weight at G(ZP) (off: sea-level GR)"},
        {"decel-local-density", &ModelOptions::decelerator_density_local,
         "decelerator dynamic pressure at rho(ZP) (off: rho(Z))"},
        {"single-precision-atmosphere", &ModelOptions::single_precision_atmosphere,
         "DENSM in single precision"},
        {"legacy-constants", &ModelOptions::legacy_constants,
         "57.2958 deg/rad, pi = 3.1415927 and the listing's other rounded constants"},
        {"bridle-stiffness-follows-stretch", &ModelOptions::bridle_stiffness_follows_stretch,
         "KBL, KBT from the stretched bridle (off: once, unstretched)"},
        {"damping-uses-airspeed", &ModelOptions::damping_uses_airspeed,
         "pitch damping scaled by airspeed (off: by inertial V)"},
        {"elastic-suspension", &ModelOptions::elastic_suspension_lines,
         "suspension lines stretch (the manual's CALL SUSPEN)"},
    };
    return switches;
}

std::optional<std::string> set_switch(ModelOptions& options, std::string_view name, bool value) {
    for (const auto& s : model_switches()) {
        if (s.name == name) {
            options.*(s.member) = value;
            return std::nullopt;
        }
    }
    std::string known;
    for (const auto& s : model_switches())
        known += (known.empty() ? "" : ", ") + std::string(s.name);
    return "unknown model switch '" + std::string(name) + "' (known: " + known + ")";
}

std::string_view equation_set_name(EquationSet set) {
    return set == EquationSet::listing_1973 ? "1973" : "manual";
}

}  // namespace paraload
