#include "paraload/inflation/opening_input.hpp"

#include <cctype>
#include <cstdlib>

namespace paraload {

namespace {

Trigger trigger_of(const DisreefTrigger& d) {
    using Q = DisreefTrigger::Quantity;
    Trigger t;
    switch (d.quantity) {
        case Q::time_from_line_stretch:
            t.quantity = TriggerQuantity::time_from_line_stretch;
            break;
        case Q::time:
            t.quantity = TriggerQuantity::time;
            break;
        case Q::altitude:
            t.quantity = TriggerQuantity::altitude;
            break;
        case Q::dynamic_pressure:
            t.quantity = TriggerQuantity::dynamic_pressure;
            break;
        case Q::load:
            t.quantity = TriggerQuantity::load;
            break;
    }
    t.sense = d.falls_below ? TriggerSense::falls_below : TriggerSense::rises_above;
    t.value = d.value;
    return t;
}

// The component counts stages from 0 ("stages[0].x"); the case file from 1.
std::string from_one(const std::string& message) {
    const auto open = message.find('[');
    const auto close = message.find(']', open);
    if (open == std::string::npos || close == std::string::npos) return message;
    const std::string digits = message.substr(open + 1, close - open - 1);
    if (digits.empty() || !std::isdigit(static_cast<unsigned char>(digits[0]))) return message;
    const long i = std::strtol(digits.c_str(), nullptr, 10);
    return from_one(message.substr(0, open)) + "[" + std::to_string(i + 1) + "]" +
           from_one(message.substr(close + 1));
}

}  // namespace

OpeningSequence opening_sequence(const OpeningModel& in) {
    OpeningSequence seq;
    seq.canopy.nominal_diameter = in.nominal_diameter;
    seq.canopy.initial_drag_area = in.initial_drag_area;
    for (const OpeningStage& s : in.stages) {
        ReefStage r;
        r.drag_area = s.drag_area;
        r.fill_constant = s.fill_constant;
        r.fill_constant_to =
            s.fill_to_peak ? FillConstantReference::peak : FillConstantReference::steady;
        r.velocity_exponent = s.velocity_exponent;
        r.growth_exponent = s.growth_exponent;
        r.overinflation = s.overinflation;
        r.deflation_time = s.deflation_time;
        r.skipped = s.skipped;
        for (const DisreefTrigger& d : s.disreef) r.disreef.push_back(trigger_of(d));
        seq.canopy.stages.push_back(std::move(r));
    }
    for (const DisreefTrigger& d : in.release) seq.release.push_back(trigger_of(d));
    return seq;
}

CanopyShape opening_canopy_shape(const OpeningModel& in) {
    CanopyShape shape;
    shape.projected_diameter_ratio = in.projected_diameter_ratio;
    shape.depth_ratio = in.depth_ratio;
    shape.apparent_mass_coefficient = in.apparent_mass_coefficient;
    shape.include_enclosed_air = in.include_enclosed_air;
    shape.skirt_offset = in.skirt_offset;
    shape.include_momentum_force = in.momentum_force;
    return shape;
}

std::vector<OpeningProblem> check_opening_input(const OpeningModel& in) {
    std::vector<OpeningProblem> out;
    // The component's messages are "field: what is expected".
    const auto split = [&](const std::string& m) {
        const auto colon = m.find(": ");
        if (colon == std::string::npos) {
            out.push_back({{}, m});
        } else {
            out.push_back({m.substr(0, colon), m.substr(colon + 2)});
        }
    };
    for (const std::string& m : check_canopy_inflation(opening_sequence(in).canopy))
        split(from_one(m));
    for (const std::string& m : check_canopy_shape(opening_canopy_shape(in))) split(m);
    // The force's rate is the shape's, from the stage law; a table's added
    // mass has only the slopes between its points.
    if (in.momentum_force && in.air_mass_from_table)
        out.push_back({"momentum_force",
                       "false when [decelerator.inflation] gives the added mass (the momentum "
                       "force needs the air mass from the canopy's shape: leave the table out)"});
    return out;
}

}  // namespace paraload
