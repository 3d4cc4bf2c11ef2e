#include "paraload/input/schema.hpp"

#include "paraload/input/input_error.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

namespace paraload {

namespace {

constexpr double kTurn = 2 * std::numbers::pi;  // [rad]
constexpr double kHalfTurn = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Limits that only require a finite value (an end condition that never
// acts, a switch after the end).
constexpr double kLowest = -std::numeric_limits<double>::max();
constexpr double kLatest = std::numeric_limits<double>::max();

// obj.*First.*Rest...: the member a row's access reaches.
template <auto First, auto... Rest, typename T>
auto& member(T& obj) {
    if constexpr (sizeof...(Rest) == 0) {
        return obj.*First;
    } else {
        return member<Rest...>(obj.*First);
    }
}

template <auto... M>
InputAccess real_at() {
    InputAccess a;
    a.real = [](Case& c) -> double& { return member<M...>(c); };
    return a;
}
template <auto... M>
InputAccess integer_at() {
    InputAccess a;
    a.integer = [](Case& c) -> int& { return member<M...>(c); };
    return a;
}
template <auto... M>
InputAccess text_at() {
    InputAccess a;
    a.text = [](Case& c) -> std::string& { return member<M...>(c); };
    return a;
}
template <auto... M>
InputAccess column_at() {
    InputAccess a;
    a.column = [](Case& c) -> std::vector<double>& { return member<M...>(c); };
    return a;
}
template <auto... M>
InputAccess grid_at() {
    InputAccess a;
    a.grid = [](Case& c) -> Table2D& { return member<M...>(c); };
    return a;
}

// The keys of [decelerator.opening] that act only from the pack's release
// (start = "pack_release"): absent inputs otherwise.
const std::vector<std::string_view>& pack_release_keys() {
    static const std::vector<std::string_view> keys = {
        "ejection_speed", "initial_payout",  "brake_force",    "line_mass_per_length",
        "pack_drag_area", "pilot_drag_area", "extraction_time"};
    return keys;
}

// The opening's inputs: in [decelerator.opening] (no index) and in its
// stages (entry `i`).
OpeningModel& opening_of(Case& c) {
    return *c.decelerator.opening;
}
template <auto M>
InputAccess opening_real() {
    InputAccess a;
    a.real_in = [](Case& c, std::size_t) -> double& { return opening_of(c).*M; };
    return a;
}
template <auto M>
InputAccess opening_flag() {
    InputAccess a;
    a.flag_in = [](Case& c, std::size_t) -> bool& { return opening_of(c).*M; };
    return a;
}
template <auto M>
InputAccess stage_real() {
    InputAccess a;
    a.real_in = [](Case& c, std::size_t i) -> double& { return opening_of(c).stages[i].*M; };
    return a;
}
template <auto M>
InputAccess stage_flag() {
    InputAccess a;
    a.flag_in = [](Case& c, std::size_t i) -> bool& { return opening_of(c).stages[i].*M; };
    return a;
}
InputAccess opening_release() {
    InputAccess a;
    a.triggers_in = [](Case& c, std::size_t) -> std::vector<DisreefTrigger>& {
        return opening_of(c).release;
    };
    return a;
}
InputAccess stage_triggers() {
    InputAccess a;
    a.triggers_in = [](Case& c, std::size_t i) -> std::vector<DisreefTrigger>& {
        return opening_of(c).stages[i].disreef;
    };
    return a;
}

const InputTable kOpening{"decelerator.opening", false, [](const Case& c) -> std::size_t {
                              return c.decelerator.opening ? 1 : 0;
                          }};
const InputTable kOpeningStages{
    "decelerator.opening.stages", true, [](const Case& c) -> std::size_t {
        return c.decelerator.opening ? c.decelerator.opening->stages.size() : 0;
    }};

InputRow in_table(InputRow r, const InputTable& t, std::string_view words = {}) {
    r.table = &t;
    r.words = words;
    return r;
}

InputAccess with_after(InputAccess a, void (*after)(Case&)) {
    a.after_set = after;
    return a;
}

// The four tables of a body share the Mach and angle axes of the first.
void sync_axes(AeroTables& a) {
    for (Table2D* t : {&a.normal, &a.moment, &a.damping_moment}) {
        t->mach = a.axial.mach;
        t->alpha = a.axial.alpha;
    }
}
void sync_forebody_axes(Case& c) {
    sync_axes(c.forebody.aero);
}
void sync_decelerator_axes(Case& c) {
    sync_axes(c.decelerator.aero);
}

// A limit as people write it: 0.001, 700000, 1e7, 1e12.
std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    std::string t = buf;
    const auto e = t.find('e');
    if (e == std::string::npos) return t;
    std::string exponent = t.substr(e + 1);
    const bool negative = exponent.front() == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    return t.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

}  // namespace

const std::vector<InputRow>& input_schema() {
    using K = InputKind;
    using D = Dimension;
    using S = Sign;
    // clang-format off
    static const std::vector<InputRow> rows = {
        {"titles.atmosphere", K::text, D::dimensionless, "ATMOS", {0, 0, 0, 1}, "\"\"", S::any, 0, 0,
         "",
         "description of the atmosphere",
         "description of the atmosphere (echoed in the listing)",
         "", text_at<&Case::titles, &Titles::atmosphere>()},
        {"titles.time_title", K::text, D::dimensionless, "TIMEI", {0, 0, 0, 2}, "\"\"", S::any, 0, 0,
         "",
         "title of the inflation-time table",
         "title of the inflation-time table",
         "", text_at<&Case::titles, &Titles::time_title>()},
        {"titles.area_title", K::text, D::dimensionless, "AREAI", {0, 0, 0, 3}, "\"\"", S::any, 0, 0,
         "",
         "title of the area table",
         "title of the area table",
         "", text_at<&Case::titles, &Titles::area_title>()},
        {"titles.header", K::text, D::dimensionless, "HEADER", {10, 1, 0, 0}, "\"\"", S::any, 0, 0,
         "",
         "plot title of the run",
         "the run's plot title",
         "", text_at<&Case::titles, &Titles::header>()},
        {"titles.condition", K::text, D::dimensionless, "CONT", {11, 1, 0, 0}, "\"\"", S::any, 0, 0,
         "",
         "condition title of the run",
         "the run's condition title (title of the initial-geometry page)",
         "", text_at<&Case::titles, &Titles::condition>()},
        {"forebody.mass", K::real, D::mass, "M", {5, 3, 0, 0}, "required", S::positive, 0.001, 1e+07,
         "from a gram to 10 000 t (a Saturn V is 2900 t)",
         "mass",
         "mass",
         "", real_at<&Case::forebody, &Forebody::mass>()},
        {"forebody.pitch_inertia", K::real, D::inertia, "IY", {5, 4, 0, 0}, "required", S::positive, 0, 1e+12,
         "beyond a launch vehicle (1e12 kg·m²)",
         "pitch inertia about the body-axes origin",
         "pitch inertia about the intersection of the body axes (not the c.g.)",
         "", real_at<&Case::forebody, &Forebody::pitch_inertia>()},
        {"forebody.reference_area", K::real, D::area, "S", {5, 1, 0, 0}, "required", S::positive, 0, 100000,
         "at most 1e5 m² (a canopy 350 m across)",
         "reference area",
         "aerodynamic reference area",
         "", real_at<&Case::forebody, &Forebody::reference_area>()},
        {"forebody.reference_length", K::real, D::length, "D", {5, 2, 0, 0}, "required", S::positive, 0.001, 1000.0,
         "from a millimetre to a kilometre",
         "reference length",
         "aerodynamic reference length",
         "", real_at<&Case::forebody, &Forebody::reference_length>()},
        {"forebody.cg_offset.axial", K::real, D::length, "XBAR", {4, 2, 0, 0}, "0", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "c.g. offset along the axis, + toward the nose",
         "c.g. offset along the body axis, positive toward the nose",
         "", real_at<&Case::forebody, &Forebody::cg_axial>()},
        {"forebody.cg_offset.lateral", K::real, D::length, "ZBAR", {4, 3, 0, 0}, "0", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "c.g. offset, lateral, + up",
         "c.g. offset, lateral, positive up",
         "", real_at<&Case::forebody, &Forebody::cg_lateral>()},
        {"forebody.aero.mach", K::column, D::dimensionless, "AAM", {0, 0, 8, 10}, "required", S::non_negative, 0, 50.0,
         "Mach 0 to 50, beyond any re-entry",
         "Mach numbers of the forebody's tables",
         "Mach numbers (increasing)",
         "", with_after(column_at<&Case::forebody, &Forebody::aero, &AeroTables::axial, &Table2D::mach>(), sync_forebody_axes)},
        {"forebody.aero.alpha", K::column, D::angle, "AALPE", {0, 0, 16, 12}, "required", S::any, 0, kHalfTurn,
         "0 to 180 degrees: the tables use |angle of attack|",
         "angles of attack of the forebody's tables",
         "angles of attack (increasing)",
         "", with_after(column_at<&Case::forebody, &Forebody::aero, &AeroTables::axial, &Table2D::alpha>(), sync_forebody_axes)},
        {"forebody.aero.axial", K::grid, D::dimensionless, "CCA", {0, 0, 128, 14}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "axial-force coefficient, one row per Mach number",
         "axial-force coefficient grid",
         "", grid_at<&Case::forebody, &Forebody::aero, &AeroTables::axial>()},
        {"forebody.aero.normal", K::grid, D::dimensionless, "CCN", {0, 0, 128, 15}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "normal-force coefficient",
         "normal-force coefficient grid",
         "", grid_at<&Case::forebody, &Forebody::aero, &AeroTables::normal>()},
        {"forebody.aero.moment", K::grid, D::dimensionless, "CCM", {0, 0, 128, 16}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "pitch-moment coefficient",
         "pitch-moment coefficient grid",
         "", grid_at<&Case::forebody, &Forebody::aero, &AeroTables::moment>()},
        {"forebody.aero.damping_moment", K::grid, D::dimensionless, "CCMQ", {0, 0, 128, 17}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "pitch-damping coefficient [1/rad]",
         "pitch-damping coefficient grid (per radian)",
         "", grid_at<&Case::forebody, &Forebody::aero, &AeroTables::damping_moment>()},
        {"decelerator.mass", K::real, D::mass, "MP", {6, 2, 0, 0}, "required", S::positive, 0.001, 1e+07,
         "from a gram to 10 000 t (a Saturn V is 2900 t)",
         "mass without added mass",
         "mass without added mass",
         "", real_at<&Case::decelerator, &Decelerator::mass>()},
        {"decelerator.reference_length", K::real, D::length, "DP", {6, 1, 0, 0}, "required", S::positive, 0.001, 1000.0,
         "from a millimetre to a kilometre",
         "reference length",
         "aerodynamic reference length D₀",
         "", real_at<&Case::decelerator, &Decelerator::reference_length>()},
        {"decelerator.deck_only.pitch_inertia", K::real, D::inertia, "IYP", {6, 3, 0, 0}, "0", S::any, -1e+12, 1e+12,
         "beyond a launch vehicle (1e12 kg·m²)",
         "replaced by inflation.pitch_inertia",
         "read by the deck, replaced by `inflation.pitch_inertia`",
         "", real_at<&Case::decelerator, &Decelerator::pitch_inertia_input>()},
        {"decelerator.deck_only.confluence_offset", K::real, D::length, "APBAR", {4, 1, 0, 0}, "0", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "c.g. to confluence; recomputed (SUSPEN)",
         "read by the deck, replaced by the value SUSPEN computes",
         "", real_at<&Case::decelerator, &Decelerator::confluence_offset_input>()},
        {"decelerator.deck_only.inflation_duration", K::real, D::time, "DTI", {6, 4, 0, 0}, "0", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "inflation time; printed only",
         "printed in the initial-geometry block only",
         "", real_at<&Case::decelerator, &Decelerator::inflation_duration>()},
        {"decelerator.deck_only.inflation_start", K::real, D::time, "TI", {6, 5, 0, 0}, "0", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "time inflation begins; printed only",
         "printed in the initial-geometry block only",
         "", real_at<&Case::decelerator, &Decelerator::inflation_start>()},
        {"decelerator.inflation.time", K::column, D::time, "TTI", {0, 0, 16, 4}, "required", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "times of the inflation schedule",
         "times of the inflation schedule (increasing; the first at or before `run.start_time`)",
         "", column_at<&Case::decelerator, &Decelerator::inflation, &InflationSchedule::time>()},
        {"decelerator.inflation.area", K::column, D::area, "SSPI", {0, 0, 16, 5}, "required", S::non_negative, 0, 100000,
         "at most 1e5 m² (a canopy 350 m across)",
         "reference area of the decelerator at each time",
         "reference area at each time (reefing stages are flat stretches)",
         "decelerator.inflation.time", column_at<&Case::decelerator, &Decelerator::inflation, &InflationSchedule::area>()},
        {"decelerator.inflation.added_mass", K::column, D::mass, "MMA", {0, 0, 16, 6}, "required", S::non_negative, 0, 1e+07,
         "at most 10 000 t",
         "added mass at each time",
         "added mass at each time",
         "decelerator.inflation.time", column_at<&Case::decelerator, &Decelerator::inflation, &InflationSchedule::added_mass>()},
        {"decelerator.inflation.pitch_inertia", K::column, D::inertia, "IIYP", {0, 0, 16, 7}, "required", S::positive, 0, 1e+12,
         "beyond a launch vehicle (1e12 kg·m²)",
         "pitch inertia of the decelerator at each time",
         "pitch inertia at each time",
         "decelerator.inflation.time", column_at<&Case::decelerator, &Decelerator::inflation, &InflationSchedule::pitch_inertia>()},
        in_table({"decelerator.opening.nominal_diameter", K::real, D::length, "", {}, "required", S::positive, 0, 1000,
         "a canopy at most a kilometre across",
         "nominal diameter D0 (the fill time's length)",
         "nominal diameter D₀ of the canopy: the length of the fill time n·D₀·√Δλ/Vᵉ",
         "", opening_real<&OpeningModel::nominal_diameter>()}, kOpening),
        in_table({"decelerator.opening.initial_drag_area", K::real, D::area, "", {}, "0", S::non_negative, 0, 100000,
         "at most 1e5 m² (a canopy 350 m across)",
         "drag area out of the bag, at line stretch",
         "drag area C_D S when the first stage starts (out of the bag, at line stretch)",
         "", opening_real<&OpeningModel::initial_drag_area>()}, kOpening),
        in_table({"decelerator.opening.pitch_inertia", K::real, D::inertia, "", {}, "required", S::positive, 0, 1e+12,
         "beyond a launch vehicle (1e12 kg·m²)",
         "the canopy's own pitch inertia, without air",
         "the decelerator's own pitch inertia, without the air (the air's is added)",
         "", opening_real<&OpeningModel::pitch_inertia>()}, kOpening),
        in_table({"decelerator.opening.projected_diameter_ratio", K::real, D::dimensionless, "", {}, "0.67", S::positive, 0, 2,
         "at most twice D0",
         "inflated projected diameter / D0",
         "the inflated canopy's projected diameter over D₀ (0.6–0.7 typical)",
         "", opening_real<&OpeningModel::projected_diameter_ratio>()}, kOpening),
        in_table({"decelerator.opening.depth_ratio", K::real, D::dimensionless, "", {}, "1", S::positive, 0, 10,
         "at most ten times the projected radius",
         "canopy depth / projected radius",
         "the canopy's depth over its projected radius (1: a hemisphere)",
         "", opening_real<&OpeningModel::depth_ratio>()}, kOpening),
        in_table({"decelerator.opening.apparent_mass_coefficient", K::real, D::dimensionless, "", {}, "1", S::non_negative, 0, 10,
         "at most ten times the enclosed air",
         "apparent mass / enclosed air's mass",
         "the apparent (added) air mass over the mass of the enclosed air",
         "", opening_real<&OpeningModel::apparent_mass_coefficient>()}, kOpening),
        in_table({"decelerator.opening.include_enclosed_air", K::flag, D::dimensionless, "", {}, "true", S::any, 0, 0,
         "true or false",
         "the enclosed air in the added mass",
         "whether the enclosed air counts in the added mass (and its inertia)",
         "", opening_flag<&OpeningModel::include_enclosed_air>()}, kOpening),
        in_table({"decelerator.opening.skirt_offset", K::real, D::length, "", {}, "0", S::any, -1000, 1000,
         "within 1 km of the decelerator's pitch axis",
         "pitch axis to skirt plane",
         "a: from the decelerator's pitch axis to the skirt plane, toward the crown, for the air's pitch inertia",
         "", opening_real<&OpeningModel::skirt_offset>()}, kOpening),
        in_table({"decelerator.opening.momentum_force", K::flag, D::dimensionless, "", {}, "false", S::any, 0, 0,
         "true or false",
         "the air's momentum force",
         "whether the force -dm_a/dt V_air of bringing the air up to speed acts on the decelerator (not with [decelerator.inflation])",
         "", opening_flag<&OpeningModel::momentum_force>()}, kOpening),
        in_table({"decelerator.opening.start", K::flag, D::dimensionless, "", {}, "\"line_stretch\"", S::any, 0, 0,
         "\"line_stretch\" (the riser just taut, the 1973 start) or \"pack_release\" (the pack leaves the forebody)",
         "the run starts at line stretch or at the pack's release",
         "`\"line_stretch\"`: the run starts with the riser just taut (the 1973 start); `\"pack_release\"`: the pack leaves the forebody at the run's start and the riser and lines pay out to line stretch (docs/inflation.md §7)",
         "", opening_flag<&OpeningModel::starts_at_pack_release>()}, kOpening, "line_stretch|pack_release"),
        in_table({"decelerator.opening.ejection_speed", K::real, D::speed, "", {}, "0", S::non_negative, 0, 300,
         "at most 300 m/s (a mortar's)",
         "pack's speed from the forebody at release",
         "the pack's speed away from the attach point at release, along the decelerator's initial pitch (`start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::ejection_speed>()}, kOpening),
        in_table({"decelerator.opening.initial_payout", K::real, D::length, "", {}, "1", S::positive, 0, 1000,
         "more than 0 and at most 1 km",
         "attach point to pack at release",
         "distance from the riser's attach point to the pack at release (`start = \"pack_release\"`; less than the riser and lines)",
         "", opening_real<&OpeningModel::initial_payout>()}, kOpening),
        in_table({"decelerator.opening.brake_force", K::real, D::force, "", {}, "0", S::non_negative, 0, 1e+7,
         "at most 1e7 N",
         "force resisting the payout",
         "F_b: the force resisting the payout (line ties, bag friction) while the lines pay out (`start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::brake_force>()}, kOpening),
        in_table({"decelerator.opening.line_mass_per_length", K::real, D::mass_per_length, "", {}, "0", S::non_negative, 0, 100,
         "at most 100 kg/m",
         "riser and lines, mass per length",
         "μ: the riser's and suspension lines' mass per length, in the pack until paid out (`start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::line_mass_per_length>()}, kOpening),
        in_table({"decelerator.opening.pack_drag_area", K::real, D::area, "", {}, "0", S::non_negative, 0, 1000,
         "at most 1000 m²",
         "drag area of the pack",
         "drag area C_D S of the pack while it deploys (`start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::pack_drag_area>()}, kOpening),
        in_table({"decelerator.opening.pilot_drag_area", K::real, D::area, "", {}, "0", S::non_negative, 0, 1000,
         "at most 1000 m²",
         "drag area of a pilot chute on the pack",
         "drag area C_D S of a pilot chute pulling the pack (0: none; `start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::pilot_drag_area>()}, kOpening),
        in_table({"decelerator.opening.extraction_time", K::real, D::time, "", {}, "0", S::non_negative, 0, 100,
         "at most 100 s",
         "line stretch to the first stage (bag strip)",
         "time from line stretch to the first stage's start (the canopy leaving the bag), during which the drag area is `initial_drag_area` (`start = \"pack_release\"`)",
         "", opening_real<&OpeningModel::extraction_time>()}, kOpening),
        in_table({"decelerator.opening.release", K::triggers, D::dimensionless, "", {}, "none", S::any, 0, 0,
         "",
         "the decelerator is released at the first trigger",
         "the triggers that release the decelerator (cut it away) once its first stage has started, the first to act; the run ends there, and a sequence's next phase starts (docs/inflation.md §8): the keys of a stage's `disreef`",
         "", opening_release()}, kOpening),
        in_table({"decelerator.opening.stages[k].drag_area", K::real, D::area, "", {}, "required", S::positive, 0, 100000,
         "at most 1e5 m² (a canopy 350 m across)",
         "steady drag area of the stage",
         "steady drag area Sₖ of stage k (not below the stage before; the last is full open)",
         "", stage_real<&OpeningStage::drag_area>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].fill_constant", K::real, D::dimensionless, "", {}, "required", S::positive, 0, 1000,
         "at most 1000",
         "fill constant n: t_f = n D0 sqrt(dlambda)/V^e",
         "fill constant nₖ: the fill time is nₖ·D₀·√(λₖ − λₖ₋₁)/Vᵉ, λ = S/S_full",
         "", stage_real<&OpeningStage::fill_constant>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].fill_constant_to", K::flag, D::dimensionless, "", {}, "\"steady\"", S::any, 0, 0,
         "\"steady\" (n measured to the stage's steady drag area) or \"peak\" (to its overinflation peak)",
         "n measured to the steady or the peak area",
         "`\"steady\"`: n is measured to the stage's steady drag area; `\"peak\"`: to its overinflation peak (converted)",
         "", stage_flag<&OpeningStage::fill_to_peak>()}, kOpeningStages, "steady|peak"),
        in_table({"decelerator.opening.stages[k].velocity_exponent", K::real, D::dimensionless, "", {}, "1", S::non_negative, 0, 3,
         "at most 3",
         "velocity exponent e of the fill time",
         "velocity exponent eₖ of the fill time (V in m/s)",
         "", stage_real<&OpeningStage::velocity_exponent>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].growth_exponent", K::real, D::dimensionless, "", {}, "2", S::positive, 0, 20,
         "at most 20",
         "the drag area grows as (t/t_f)^j",
         "growth exponent jₖ: the drag area grows as (t/t_f)ʲ",
         "", stage_real<&OpeningStage::growth_exponent>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].overinflation", K::real, D::dimensionless, "", {}, "1", S::any, 1, 5,
         "from 1 (no overshoot) to 5",
         "overinflation factor C_o",
         "overinflation factor C_o: the drag area peaks at C_o·Sₖ (1: no overshoot)",
         "", stage_real<&OpeningStage::overinflation>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].deflation_time", K::real, D::time, "", {}, "0", S::non_negative, 0, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "time from the peak back to the steady area",
         "time to relax from the peak C_o·Sₖ back to Sₖ",
         "", stage_real<&OpeningStage::deflation_time>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].skipped", K::flag, D::dimensionless, "", {}, "false", S::any, 0, 0,
         "true or false",
         "the stage is skipped",
         "the stage is skipped (not the last)",
         "", stage_flag<&OpeningStage::skipped>()}, kOpeningStages),
        in_table({"decelerator.opening.stages[k].disreef", K::triggers, D::dimensionless, "", {}, "none", S::any, 0, 0,
         "",
         "the stage ends at the first trigger",
         "the triggers that end stage k, the first to act (required for every stage but the last): a table or an array of tables of one key each, `time_from_line_stretch`, `time` [s], `altitude_below`, `altitude_above` [m], `dynamic_pressure_below`, `dynamic_pressure_above` [Pa], `load_below`, `load_above` [N]",
         "", stage_triggers()}, kOpeningStages),
        {"decelerator.aero.mach", K::column, D::dimensionless, "AAMP", {0, 0, 8, 11}, "required", S::non_negative, 0, 50.0,
         "Mach 0 to 50, beyond any re-entry",
         "Mach numbers of the decelerator's tables",
         "Mach numbers (increasing)",
         "", with_after(column_at<&Case::decelerator, &Decelerator::aero, &AeroTables::axial, &Table2D::mach>(), sync_decelerator_axes)},
        {"decelerator.aero.alpha", K::column, D::angle, "AALPPE", {0, 0, 16, 13}, "required", S::any, 0, kHalfTurn,
         "0 to 180 degrees: the tables use |angle of attack|",
         "angles of attack of the decelerator's tables",
         "angles of attack (increasing)",
         "", with_after(column_at<&Case::decelerator, &Decelerator::aero, &AeroTables::axial, &Table2D::alpha>(), sync_decelerator_axes)},
        {"decelerator.aero.axial", K::grid, D::dimensionless, "CCAP", {0, 0, 128, 18}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "axial-force coefficient, one row per Mach number",
         "axial-force coefficient grid",
         "", grid_at<&Case::decelerator, &Decelerator::aero, &AeroTables::axial>()},
        {"decelerator.aero.normal", K::grid, D::dimensionless, "CCNP", {0, 0, 128, 19}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "normal-force coefficient",
         "normal-force coefficient grid",
         "", grid_at<&Case::decelerator, &Decelerator::aero, &AeroTables::normal>()},
        {"decelerator.aero.moment", K::grid, D::dimensionless, "CCMP", {0, 0, 128, 20}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "pitch-moment coefficient",
         "pitch-moment coefficient grid",
         "", grid_at<&Case::decelerator, &Decelerator::aero, &AeroTables::moment>()},
        {"decelerator.aero.damping_moment", K::grid, D::dimensionless, "CCMQP", {0, 0, 128, 21}, "required", S::any, -10000, 10000,
         "within 1e4: beyond any measured coefficient",
         "pitch-damping coefficient [1/rad]",
         "pitch-damping coefficient grid (per radian)",
         "", grid_at<&Case::decelerator, &Decelerator::aero, &AeroTables::damping_moment>()},
        {"riser.length", K::real, D::length, "LTR", {5, 5, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "unstretched riser length",
         "unstretched riser length, both bridle legs taut",
         "", real_at<&Case::riser, &Riser::length>()},
        {"riser.damping", K::real, D::damping, "C", {5, 6, 0, 0}, "0", S::non_negative, 0, 1e+09,
         "at most 1e9 N·s/m",
         "damping coefficient of the elastic system",
         "damping coefficient of the elastic system",
         "", real_at<&Case::riser, &Riser::damping>()},
        {"riser.spring_constant.tension", K::column, D::force, "TTENS", {0, 0, 8, 22}, "required", S::any, -1e+09, 1e+09,
         "within 1e9 N (100 000 t-force): beyond any riser",
         "tensions at which the spring constant is given",
         "tensions at which the spring constant is given (increasing)",
         "", column_at<&Case::riser, &Riser::spring_constant, &Table1D::x>()},
        {"riser.spring_constant.stiffness", K::column, D::stiffness, "KKS", {0, 0, 8, 23}, "required", S::positive, 0, 1e+12,
         "at most 1e12 N/m (a steel bar 1 m² in section and 20 cm long)",
         "spring constant of the suspension lines at each tension",
         "spring constant KS of the suspension lines at each tension",
         "riser.spring_constant.tension", column_at<&Case::riser, &Riser::spring_constant, &Table1D::y>()},
        {"bridle.leg1_length", K::real, D::length, "LH1", {8, 1, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "length of bridle leg 1",
         "length of leg 1",
         "", real_at<&Case::bridle, &Bridle::leg1_length>()},
        {"bridle.leg2_length", K::real, D::length, "LH2", {8, 2, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "length of bridle leg 2",
         "length of leg 2",
         "", real_at<&Case::bridle, &Bridle::leg2_length>()},
        {"bridle.attach1.axial", K::real, D::length, "A1BAR", {8, 3, 0, 0}, "required", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "attach point 1 along the axis",
         "attach point 1 (the \"negative\" one) along the forebody axis, positive toward the nose",
         "", real_at<&Case::bridle, &Bridle::attach1_axial>()},
        {"bridle.attach1.lateral", K::real, D::length, "B1BAR", {8, 5, 0, 0}, "required", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "attach point 1, lateral",
         "attach point 1, lateral, positive up",
         "", real_at<&Case::bridle, &Bridle::attach1_lateral>()},
        {"bridle.attach2.axial", K::real, D::length, "A2BAR", {8, 4, 0, 0}, "required", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "attach point 2 along the axis",
         "attach point 2 along the axis",
         "", real_at<&Case::bridle, &Bridle::attach2_axial>()},
        {"bridle.attach2.lateral", K::real, D::length, "B2BAR", {8, 6, 0, 0}, "required", S::any, -10000, 10000,
         "within 10 km of the body-axes origin",
         "attach point 2, lateral",
         "attach point 2, lateral",
         "", real_at<&Case::bridle, &Bridle::attach2_lateral>()},
        {"bridle.leg1_stiffness", K::real, D::stiffness, "KH1", {9, 4, 0, 0}, "required", S::positive, 0, 1e+12,
         "at most 1e12 N/m (a steel bar 1 m² in section and 20 cm long)",
         "spring constant of leg 1",
         "spring constant of leg 1",
         "", real_at<&Case::bridle, &Bridle::leg1_stiffness>()},
        {"bridle.leg2_stiffness", K::real, D::stiffness, "KH2", {9, 5, 0, 0}, "required", S::positive, 0, 1e+12,
         "at most 1e12 N/m (a steel bar 1 m² in section and 20 cm long)",
         "spring constant of leg 2",
         "spring constant of leg 2",
         "", real_at<&Case::bridle, &Bridle::leg2_stiffness>()},
        {"suspension_lines.line1_length", K::real, D::length, "LS1", {9, 1, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "length of suspension line 1",
         "length of suspension line 1",
         "", real_at<&Case::suspension, &SuspensionLines::line1_length>()},
        {"suspension_lines.line2_length", K::real, D::length, "LS2", {9, 2, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "length of suspension line 2",
         "length of suspension line 2",
         "", real_at<&Case::suspension, &SuspensionLines::line2_length>()},
        {"suspension_lines.skirt_span", K::real, D::length, "DLP", {9, 3, 0, 0}, "required", S::positive, 0.001, 10000,
         "within 10 km: no riser, line or body is longer",
         "distance between the line attach points",
         "distance between the two lines' attach points on the decelerator",
         "", real_at<&Case::suspension, &SuspensionLines::skirt_span>()},
        {"gust.time", K::column, D::time, "TTG", {0, 0, 8, 8}, "still air", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "times of the gust table",
         "times of the gust table (increasing)",
         "", column_at<&Case::gust, &Table1D::x>()},
        {"gust.velocity", K::column, D::speed, "VVG", {0, 0, 8, 9}, "still air", S::any, -200.0, 200.0,
         "within 200 m/s: above any wind measured (113 m/s)",
         "horizontal gust velocity at each time",
         "horizontal gust velocity at each time",
         "gust.time", column_at<&Case::gust, &Table1D::y>()},
        {"reaction_control.max_torque", K::real, D::torque, "TOR", {3, 1, 0, 0}, "0", S::non_negative, 0, 1e+09,
         "at most 1e9 N·m",
         "reaction-control torque",
         "torque of the thruster (0: no torque)",
         "", real_at<&Case::reaction_control, &ReactionControl::max_torque>()},
        {"reaction_control.rate_on", K::real, D::angular_rate, "THEDU", {3, 2, 0, 0}, "0", S::non_negative, 0, 10 * kTurn,
         "ten turns a second either way",
         "thruster on above this pitch rate",
         "pitch rate above which the thruster turns on",
         "", real_at<&Case::reaction_control, &ReactionControl::rate_on>()},
        {"reaction_control.rate_off", K::real, D::angular_rate, "THEDL", {3, 3, 0, 0}, "0", S::non_negative, 0, 10 * kTurn,
         "ten turns a second either way",
         "thruster off below this pitch rate",
         "pitch rate below which it begins to turn off (≤ `rate_on`)",
         "", real_at<&Case::reaction_control, &ReactionControl::rate_off>()},
        {"reaction_control.valve_close_time", K::real, D::time, "DTVC", {3, 4, 0, 0}, "0", S::non_negative, 0, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "valve closing time",
         "time for the valve to close (torque ramp to zero)",
         "", real_at<&Case::reaction_control, &ReactionControl::valve_close_time>()},
        {"initial.range", K::real, D::length, "X", {1, 1, 0, 0}, "0", S::any, -1e+08, 1e+08,
         "within 1e8 m (twice around the Earth)",
         "range of the forebody",
         "range of the forebody",
         "", real_at<&Case::initial, &InitialConditions::range>()},
        {"initial.altitude", K::real, D::length, "Z", {1, 2, 0, 0}, "required", S::any, -5000.0, 700000,
         "the 1962 U.S. Standard Atmosphere, from 5 km below sea level to 700 km",
         "altitude of the forebody",
         "altitude of the forebody",
         "", real_at<&Case::initial, &InitialConditions::altitude>()},
        {"initial.pitch", K::real, D::angle, "THE", {1, 3, 0, 0}, "required", S::any, -kTurn, kTurn,
         "one turn either way",
         "pitch angle of the forebody",
         "pitch angle θ of the forebody",
         "", real_at<&Case::initial, &InitialConditions::pitch>()},
        {"initial.pitch_rate", K::real, D::angular_rate, "THED", {1, 4, 0, 0}, "0", S::any, -10 * kTurn, 10 * kTurn,
         "ten turns a second either way",
         "pitch rate of the forebody",
         "pitch rate of the forebody",
         "", real_at<&Case::initial, &InitialConditions::pitch_rate>()},
        {"initial.speed", K::real, D::speed, "V", {1, 5, 0, 0}, "required", S::non_negative, 0, 12000,
         "at most 12 km/s, above the Earth's escape speed",
         "inertial speed of the forebody",
         "inertial speed of the forebody",
         "", real_at<&Case::initial, &InitialConditions::speed>()},
        {"initial.flight_path", K::real, D::angle, "GAM", {1, 6, 0, 0}, "required", S::any, -kTurn, kTurn,
         "one turn either way",
         "flight-path angle of the forebody",
         "flight-path angle of the forebody",
         "", real_at<&Case::initial, &InitialConditions::flight_path>()},
        {"initial.decelerator.pitch", K::real, D::angle, "THEP", {2, 1, 0, 0}, "required", S::any, -kTurn, kTurn,
         "one turn either way",
         "pitch angle of the decelerator",
         "pitch angle θ_p of the decelerator",
         "", real_at<&Case::initial, &InitialConditions::decel_pitch>()},
        {"initial.decelerator.flight_path", K::real, D::angle, "GAMP", {2, 2, 0, 0}, "required", S::any, -kTurn, kTurn,
         "one turn either way",
         "flight-path angle of the decelerator",
         "flight-path angle of the decelerator",
         "", real_at<&Case::initial, &InitialConditions::decel_flight_path>()},
        {"initial.decelerator.speed", K::real, D::speed, "VP", {2, 3, 0, 0}, "required", S::non_negative, 0, 12000,
         "at most 12 km/s, above the Earth's escape speed",
         "inertial speed of the decelerator",
         "inertial speed of the decelerator",
         "", real_at<&Case::initial, &InitialConditions::decel_speed>()},
        {"initial.decelerator.pitch_rate", K::real, D::angular_rate, "THEPD", {2, 4, 0, 0}, "0", S::any, -10 * kTurn, 10 * kTurn,
         "ten turns a second either way",
         "pitch rate of the decelerator",
         "pitch rate of the decelerator",
         "", real_at<&Case::initial, &InitialConditions::decel_pitch_rate>()},
        {"run.start_time", K::real, D::time, "T", {7, 1, 0, 0}, "0", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "initial time",
         "initial time",
         "", real_at<&Case::run, &RunControl::start_time>()},
        {"run.step", K::real, D::time, "DT1", {7, 2, 0, 0}, "required", S::positive, 0, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "integration step",
         "rk4: the integration step; dopri5, ros34pw2: the print spacing (times of the printed blocks are multiples of `step` × `print_every`); at most `end_time` − `start_time`",
         "", real_at<&Case::run, &RunControl::step1>()},
        {"run.step_after_switch", K::real, D::time, "DT2", {7, 3, 0, 0}, "run.step", S::positive, 0, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "integration step after TDTC",
         "as `run.step`, after `step_switch_time`",
         "", real_at<&Case::run, &RunControl::step2>()},
        {"run.print_every", K::integer, D::dimensionless, "DTP1", {7, 4, 0, 0}, "1", S::positive, 1.0, kLatest,
         "any whole number of steps from 1 (a large one: no printed block after the first)",
         "steps between printed blocks",
         "steps between printed blocks",
         "", integer_at<&Case::run, &RunControl::print_every1>()},
        {"run.print_every_after_switch", K::integer, D::dimensionless, "DTP2", {7, 5, 0, 0}, "run.print_every", S::positive, 1.0, kLatest,
         "any whole number of steps from 1 (a large one: no printed block after the first)",
         "steps between printed blocks after TDTC",
         "steps between printed blocks after the switch",
         "", integer_at<&Case::run, &RunControl::print_every2>()},
        {"run.step_switch_time", K::real, D::time, "TDTC", {7, 6, 0, 0}, "run.end_time", S::non_negative, 0, kLatest,
         "any time from 0 (at or after end_time: no switch)",
         "time of the step switch",
         "time at which DT1 → DT2 and DTP1 → DTP2 (≥ 0)",
         "", real_at<&Case::run, &RunControl::step_switch_time>()},
        {"run.end_time", K::real, D::time, "TTT", {7, 7, 0, 0}, "required", S::any, -100000, 100000,
         "a day and more (1e5 s): no descent lasts longer",
         "the run ends after",
         "the run ends when T > TTT (after `start_time`)",
         "", real_at<&Case::run, &RunControl::end_time>()},
        {"run.end_altitude", K::real, D::length, "HHH", {1, 7, 0, 0}, "0", S::any, kLowest, 700000,
         "up to the top of the 1962 U.S. Standard Atmosphere (700 km); any altitude below (a very low one: no end by altitude)",
         "the run ends when the altitude is below",
         "the run ends when Z < HHH (below `initial.altitude`)",
         "", real_at<&Case::run, &RunControl::end_altitude>()},
    };
    // clang-format on
    return rows;
}

const std::vector<const InputRow*>& deck_order() {
    static const std::vector<const InputRow*> order = [] {
        std::vector<const InputRow*> v;
        for (const auto& r : input_schema())
            if (r.table == nullptr) v.push_back(&r);
        const auto key = [](const InputRow* r) {
            return r->deck.run_card == 0 ? std::pair{0, r->deck.order}
                                         : std::pair{r->deck.run_card, r->deck.field};
        };
        std::stable_sort(v.begin(), v.end(),
                         [&](const InputRow* a, const InputRow* b) { return key(a) < key(b); });
        return v;
    }();
    return order;
}

namespace {

// The first trigger of stage i that key K of disreef_trigger_keys() names,
// or nullptr.
DisreefTrigger* trigger_of(Case& c, std::size_t i, std::size_t key) {
    const TriggerKey& k = disreef_trigger_keys()[key];
    for (DisreefTrigger& t : c.decelerator.opening->stages[i].disreef)
        if (trigger_key_of(t) == &k) return &t;
    return nullptr;
}
template <std::size_t K>
double& trigger_value(Case& c, std::size_t i) {
    return trigger_of(c, i, K)->value;  // input_absent() has checked it is there
}
template <std::size_t... K>
std::array<double& (*)(Case&, std::size_t), sizeof...(K)> trigger_values(
    std::index_sequence<K...>) {
    return {&trigger_value<K>...};
}

// A disreef trigger's value by path, `decelerator.opening.stages[k].disreef.
// KEY` (the stage's first trigger of that key), so that a study or Python
// can set a cutter time. Not rows of the schema's list: the triggers are
// read, written and listed as the stage's `disreef` row.
const std::vector<InputRow>& trigger_value_rows() {
    static const std::vector<std::string> paths = [] {
        std::vector<std::string> out;
        for (const TriggerKey& k : disreef_trigger_keys())
            out.push_back("decelerator.opening.stages[k].disreef." + std::string(k.key));
        return out;
    }();
    static const std::vector<InputRow> rows = [] {
        constexpr std::size_t n = 8;
        const auto access = trigger_values(std::make_index_sequence<n>());
        std::vector<InputRow> out;
        for (std::size_t i = 0; i < n && i < disreef_trigger_keys().size(); ++i) {
            const TriggerKey& k = disreef_trigger_keys()[i];
            InputRow r{};
            r.path = paths[i];
            r.kind = InputKind::real;
            r.dimension = k.dimension;
            r.default_value = "none";
            r.sign = k.low >= 0 ? Sign::non_negative : Sign::any;
            r.low = k.low;
            r.high = k.high;
            r.range_reason = "the range of the trigger in a case file";
            r.comment = "a disreef trigger's value";
            r.doc = "the value of the stage's first disreef trigger of this key";
            r.access.real_in = access[i];
            r.table = &kOpeningStages;
            out.push_back(r);
        }
        return out;
    }();
    return rows;
}

const InputRow* exact_row(std::string_view path) {
    for (const auto& r : input_schema())
        if (r.path == path) return &r;
    for (const auto& r : trigger_value_rows())
        if (r.path == path) return &r;
    return nullptr;
}

}  // namespace

ResolvedInput resolve_input(std::string_view path) {
    if (const InputRow* r = exact_row(path)) {
        if (r->table == nullptr || !r->table->repeated) return {r, 0, {}};
        return {r, 0,
                "expected the number of an entry of " + std::string(r->table->path) +
                    " (from 1) in place of k, found \"" + clip(path) + "\""};
    }
    // TABLE[N].KEY: the row TABLE[k].KEY, entry N - 1.
    const auto open = path.find('[');
    const auto close = path.find(']', open);
    if (open == std::string_view::npos || close == std::string_view::npos) return {};
    const std::string pattern =
        std::string(path.substr(0, open)) + "[k]" + std::string(path.substr(close + 1));
    const InputRow* r = exact_row(pattern);
    if (r == nullptr || r->table == nullptr || !r->table->repeated) return {};
    const std::string_view digits = path.substr(open + 1, close - open - 1);
    std::size_t n = 0;
    const auto parsed = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (parsed.ec != std::errc() || parsed.ptr != digits.data() + digits.size() || n == 0)
        return {r, 0,
                "expected the number of an entry of " + std::string(r->table->path) +
                    " (from 1), found \"" + clip(digits) + "\" in \"" + clip(path) + "\""};
    return {r, n - 1, {}};
}

const InputRow* find_input(std::string_view path) {
    return resolve_input(path).row;
}

const InputRow* find_input_by_fortran(std::string_view name) {
    if (name.empty()) return nullptr;
    for (const auto& r : input_schema())
        if (r.fortran == name) return &r;
    return nullptr;
}

std::string input_absent(const Case& c, const InputRow& row, std::size_t index) {
    if (row.table == nullptr) return {};
    // An entry of a repeated table needs its enclosing tables: the stages
    // need [decelerator.opening].
    if (row.table != &kOpening && kOpening.count(c) == 0 && row.path.starts_with(kOpening.path))
        return "expected a case with a [" + std::string(kOpening.path) +
               "] table (inflation by stages), found none";
    const std::size_t n = row.table->count(c);
    if (index < n) {
        if (row.table == &kOpening && !c.decelerator.opening->starts_at_pack_release) {
            // The deployment's keys act only from the pack's release.
            const auto key = row.path.substr(row.path.rfind('.') + 1);
            const auto& keys = pack_release_keys();
            if (std::find(keys.begin(), keys.end(), key) != keys.end())
                return "expected a case whose opening starts at the pack's release "
                       "(decelerator.opening.start = \"pack_release\"), found one that "
                       "starts at line stretch";
        }
        for (std::size_t k = 0; k < trigger_value_rows().size(); ++k) {
            if (&row != &trigger_value_rows()[k]) continue;
            if (trigger_of(const_cast<Case&>(c), index, k) == nullptr)
                return "expected a stage with a disreef trigger " +
                       std::string(disreef_trigger_keys()[k].key) + " (stage " +
                       std::to_string(index + 1) +
                       "'s: " + disreef_text(c.decelerator.opening->stages[index].disreef) + ")";
        }
        return {};
    }
    if (!row.table->repeated)
        return "expected a case with a [" + std::string(row.table->path) + "] table, found none";
    return "expected an entry of " + std::string(row.table->path) + " from 1 to " +
           std::to_string(n) + " (the case's [[" + std::string(row.table->path) +
           "]] entries), found " + std::to_string(index + 1);
}

std::vector<const InputRow*> rows_of(const InputTable& t) {
    std::vector<const InputRow*> out;
    for (const auto& r : input_schema())
        if (r.table == &t) out.push_back(&r);
    return out;
}

const InputTable& opening_table() {
    return kOpening;
}
const InputTable& opening_stage_table() {
    return kOpeningStages;
}

std::string entry_path(const InputRow& row, std::size_t index) {
    if (row.table == nullptr || !row.table->repeated) return std::string(row.path);
    const std::string p(row.path);
    const auto at = p.find("[k]");
    return p.substr(0, at) + "[" + std::to_string(index + 1) + "]" + p.substr(at + 3);
}

const std::vector<std::string_view>& input_sections() {
    static const std::vector<std::string_view> s = {
        "titles",
        "forebody",
        "forebody.aero",
        "decelerator",
        "decelerator.inflation",
        "decelerator.opening",
        "decelerator.opening.stages[k]",
        "decelerator.aero",
        "riser",
        "riser.spring_constant",
        "bridle",
        "suspension_lines",
        "gust",
        "reaction_control",
        "initial",
        "initial.decelerator",
        "run",
    };
    return s;
}

std::string_view section_of(const InputRow& row) {
    std::string_view best;
    for (const auto s : input_sections()) {
        if (row.path.size() > s.size() && row.path.starts_with(s) && row.path[s.size()] == '.' &&
            s.size() > best.size())
            best = s;
    }
    return best;
}

const std::vector<TriggerKey>& disreef_trigger_keys() {
    using Q = DisreefTrigger::Quantity;
    using D = Dimension;
    static const std::vector<TriggerKey> keys = {
        {"time_from_line_stretch", Q::time_from_line_stretch, false, D::time, false, 0, 1e5},
        {"time", Q::time, false, D::time, false, -1e5, 1e5},
        {"altitude_below", Q::altitude, true, D::length, false, -5000, 700000},
        {"altitude_above", Q::altitude, false, D::length, false, -5000, 700000},
        {"dynamic_pressure_below", Q::dynamic_pressure, true, D::dimensionless, true, 0, 1e8},
        {"dynamic_pressure_above", Q::dynamic_pressure, false, D::dimensionless, true, 0, 1e8},
        {"load_below", Q::load, true, D::force, false, 0, 1e9},
        {"load_above", Q::load, false, D::force, false, 0, 1e9},
    };
    return keys;
}

const TriggerKey* trigger_key_of(const DisreefTrigger& t) {
    using Q = DisreefTrigger::Quantity;
    for (const TriggerKey& k : disreef_trigger_keys()) {
        // Time triggers have one sense: rising.
        const bool sensed = t.quantity != Q::time && t.quantity != Q::time_from_line_stretch;
        if (k.quantity == t.quantity && (!sensed || k.falls_below == t.falls_below)) return &k;
    }
    return nullptr;
}

std::string disreef_text(const std::vector<DisreefTrigger>& triggers) {
    std::string out;
    for (const DisreefTrigger& t : triggers) {
        const TriggerKey* k = trigger_key_of(t);
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, t.value);
        out += std::string(out.empty() ? "" : ", ") + "{ " + std::string(k ? k->key : "unknown") +
               " = " + std::string(buf, r.ptr) + " }";
    }
    return triggers.size() == 1 ? out : "[" + out + "]";
}

std::string_view kind_name(InputKind k) {
    switch (k) {
        case InputKind::text:
            return "text";
        case InputKind::real:
            return "real";
        case InputKind::integer:
            return "integer";
        case InputKind::column:
            return "column";
        case InputKind::grid:
            return "table";
        case InputKind::flag:
            return "flag";
        case InputKind::triggers:
            return "triggers";
    }
    return {};
}

namespace {

// The unit a message gives values of `row` in: degrees for angles, SI else.
std::string_view message_unit(const InputRow& row) {
    if (row.dimension == Dimension::angle) return "deg";
    if (row.dimension == Dimension::angular_rate) return "deg/s";
    if (row.kind == InputKind::integer) return "steps";
    return si_unit(row.dimension);
}

double message_scale(const InputRow& row) {
    return row.angular() ? kDegPerRad : 1.0;
}

std::string with_unit(std::string text, std::string_view unit) {
    return unit.empty() ? text : text + " " + std::string(unit);
}

}  // namespace

std::string range_text(const InputRow& row) {
    if (row.kind == InputKind::text || row.kind == InputKind::triggers) return {};
    if (row.kind == InputKind::flag) {
        if (row.words.empty()) return "true or false";
        const auto bar = row.words.find('|');
        return "\"" + std::string(row.words.substr(0, bar)) + "\" or \"" +
               std::string(row.words.substr(bar + 1)) + "\"";
    }
    const double f = message_scale(row);
    const auto unit = message_unit(row);
    if (row.high == kLatest) return with_unit("≥ " + number(row.low * f), unit);
    if (row.low == kLowest) return with_unit("≤ " + number(row.high * f), unit);
    if (row.sign == Sign::positive && row.low == 0)
        return with_unit("> 0, ≤ " + number(row.high * f), unit);
    return with_unit("[" + number(row.low * f) + ", " + number(row.high * f) + "]", unit);
}

std::string value_text(const InputRow& row, double si) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", si * message_scale(row));
    return with_unit(buf, message_unit(row));
}

std::string schema_markdown() {
    struct Group {
        std::string_view title;
        std::vector<std::string_view> sections;
        std::string_view note;
    };
    static const std::vector<Group> groups = {
        {"`titles` (text; all optional, default `\"\"`)", {"titles"}, ""},
        {"`forebody`", {"forebody"}, ""},
        {"`forebody.aero` and `decelerator.aero`: coefficient tables (all required)",
         {"forebody.aero", "decelerator.aero"},
         "The deck's angles are degrees; a converted file writes `alpha_unit = \"deg\"` and the "
         "deck's numbers. The pitch-damping coefficients are per radian."},
        {"`decelerator`",
         {"decelerator", "decelerator.inflation"},
         "`deck_only` holds what the 1973 program reads but does not use, so that a converted "
         "deck carries every card; hand-written cases leave it out."},
        {"`decelerator.opening`: inflation by stages (optional; docs/inflation.md)",
         {"decelerator.opening", "decelerator.opening.stages[k]"},
         "Given, it replaces the inflation table in the dynamics, from line stretch at "
         "`run.start_time`, or from the pack's release there (`start = \"pack_release\"`: the "
         "deployment's keys, refused otherwise); the table is then optional. `stages` is an array "
         "of tables "
         "(`[[decelerator.opening.stages]]`, the last full open); an input of stage k is named "
         "`decelerator.opening.stages[k].KEY`, stages from 1 "
         "(`decelerator.opening.stages[2].fill_constant`), in messages, in `[dispersions]` and "
         "from Python. These inputs are not in a deck."},
        {"`riser`", {"riser", "riser.spring_constant"}, ""},
        {"`bridle` (all required)", {"bridle"}, ""},
        {"`suspension_lines` (all required)", {"suspension_lines"}, ""},
        {"`gust` (optional: still air)",
         {"gust"},
         "Without a `gust` group the air is still (one point, 0 m/s at t = 0). Given one key, the "
         "other is required."},
        {"`reaction_control` (all optional, default 0)",
         {"reaction_control"},
         "Whether reaction control acts at all is `model.rcs` (off under `\"1973\"`, as listed)."},
        {"`initial`: initial conditions", {"initial", "initial.decelerator"}, ""},
        {"`run`: run control",
         {"run"},
         "A default that names another key takes that key's value in the same run."},
    };
    std::string out;
    for (const auto& g : groups) {
        out += "### " + std::string(g.title) + "\n\n";
        out += "| key | manual | kind | dimension | default | plausible range | meaning |\n";
        out += "|---|---|---|---|---|---|---|\n";
        for (const auto& r : input_schema()) {
            if (std::find(g.sections.begin(), g.sections.end(), section_of(r)) == g.sections.end())
                continue;
            std::string dflt(r.default_value);
            if (dflt != "required" && dflt != "still air" && dflt != "none" && !dflt.empty() &&
                (dflt.front() < '0' || dflt.front() > '9'))
                dflt = "`" + dflt + "`";
            std::string range = range_text(r);
            if (!r.range_reason.empty() && r.kind != InputKind::flag)
                range += " (" + std::string(r.range_reason) + ")";
            const std::string fortran = r.fortran.empty() ? "—" : std::string(r.fortran);
            out += "| `" + std::string(r.path) + "` | " + fortran + " | " +
                   std::string(kind_name(r.kind)) + " | " +
                   (r.dimension == Dimension::dimensionless
                        ? std::string("none")
                        : std::string(dimension_name(r.dimension))
                              .substr(dimension_name(r.dimension).find(' ') + 1)) +
                   " | " + dflt + " | " + range + " | " + std::string(r.doc) + " |\n";
        }
        out += "\n";
        if (!g.note.empty()) out += std::string(g.note) + "\n\n";
    }
    return out;
}

}  // namespace paraload
