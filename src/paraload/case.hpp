// The in-memory case: every input of one ZK886 run, in SI units and radians.
//
// A case is what the readers (1973 card decks, later TOML case files) produce
// and what the model is built from. It holds inputs only: nothing here is
// derived, and nothing here knows which set of equations will run it.
// The manual's FORTRAN names are given beside each field; docs/names.md has
// the full map.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace paraload {

// y(x) at strictly increasing breakpoints x (at least one point; a single
// point is a constant).
struct Table1D {
    std::vector<double> x;
    std::vector<double> y;
};

// A coefficient against Mach number (rows) and |angle of attack| (columns,
// radians), stored row-major: value(i, j) = values[i * alpha.size() + j].
struct Table2D {
    std::vector<double> mach;
    std::vector<double> alpha;
    std::vector<double> values;
};

// Aerodynamic coefficient tables of one body (CCA, CCN, CCM, CCMQ for the
// forebody; CCAP, CCNP, CCMP, CCMQP for the decelerator), sharing one Mach
// (AAM / AAMP) and one angle-of-attack (AALP / AALPP) grid.
struct AeroTables {
    Table2D axial;           // CA
    Table2D normal;          // CN
    Table2D moment;          // Cm
    Table2D damping_moment;  // Cmq  [1/rad]
};

struct Forebody {
    double mass = 0;              // M   [kg]
    double pitch_inertia = 0;     // IY  [kg m^2] about the intersection of the body axes
    double reference_area = 0;    // S   [m^2]
    double reference_length = 0;  // D   [m]
    // c.g. offset from the intersection of the body axes (the deck's card
    // order is XBAR then ZBAR; the manual's input list swaps their descriptions).
    double cg_axial = 0;    // XBAR [m], positive toward the nose
    double cg_lateral = 0;  // ZBAR [m], positive up
    AeroTables aero;
};

// Inflation schedule against time (TTI): reference area SSPI, added mass MMA,
// pitch inertia IIYP. Reefing stages are steps in this table.
struct InflationSchedule {
    std::vector<double> time;           // TTI  [s]
    std::vector<double> area;           // SSPI [m^2]
    std::vector<double> added_mass;     // MMA  [kg]
    std::vector<double> pitch_inertia;  // IIYP [kg m^2]
};

// Inflation by reefing stages (docs/inflation.md), the case file's
// [decelerator.opening]: when given, it replaces the inflation table in the
// dynamics (reference area, added mass and pitch inertia), starting at line
// stretch at run.start_time. Read by inflation/opening_input.hpp.
struct DisreefTrigger {
    enum class Quantity { time_from_line_stretch, time, altitude, dynamic_pressure, load };
    Quantity quantity = Quantity::time_from_line_stretch;
    bool falls_below = false;  // altitude, q, load: fires falling through `value` (else rising)
    double value = 0;          // [s], [m], [Pa] or [N] as the quantity
};

struct OpeningStage {
    double drag_area = 0;          // S_i [m^2], steady C_D S of the stage
    double fill_constant = 0;      // n_i: t_f = n D0 sqrt(dlambda) / V^e
    bool fill_to_peak = false;     // n measured to the overinflation peak (else to S_i)
    double velocity_exponent = 1;  // e_i [-]
    double growth_exponent = 2;    // j_i [-]
    double overinflation = 1;      // C_o,i [-]
    double deflation_time = 0;     // t_d,i [s]
    bool skipped = false;
    std::vector<DisreefTrigger> disreef;  // any ends the stage (not read for the last)
};

struct OpeningModel {
    double nominal_diameter = 0;   // D0 [m]
    double initial_drag_area = 0;  // S when the first stage starts [m^2]
    double pitch_inertia = 0;      // the decelerator's own, without air [kg m^2]
    // The canopy's air (inflation/canopy_air_mass.hpp): added mass and its inertia.
    double projected_diameter_ratio = 0.67;
    double depth_ratio = 1;
    double apparent_mass_coefficient = 1;
    bool include_enclosed_air = true;
    double skirt_offset = 0;  // pitch axis to the skirt plane, toward the crown [m]
    // Add -dm_a/dt V_air to the decelerator's forces (the air's mass from the shape).
    bool momentum_force = false;
    // The case also gives [decelerator.inflation]: its added mass and pitch
    // inertia columns (against time) then stand for the shape's air mass and
    // the decelerator's inertia; the stages still give the drag area.
    bool air_mass_from_table = false;
    // Where the run starts (docs/inflation.md §7): at line stretch, the riser
    // just taut (the 1973 start), or at the pack's release from the
    // forebody, the riser and lines paying out to line stretch.
    bool starts_at_pack_release = false;
    double ejection_speed = 0;        // pack from the attach point at release [m/s]
    double initial_payout = 1;        // attach point to pack at release [m]
    double brake_force = 0;           // resisting the payout (ties, bag friction) [N]
    double line_mass_per_length = 0;  // riser and suspension lines [kg/m]
    double pack_drag_area = 0;        // of the pack [m^2]
    double pilot_drag_area = 0;       // of a pilot chute pulling the pack [m^2]
    double extraction_time = 0;       // line stretch to the first stage (bag strip) [s]
    // Any ends the run: the decelerator is released (cut away) once it has
    // started to inflate; a sequence's next phase starts there.
    std::vector<DisreefTrigger> release;
    std::vector<OpeningStage> stages;  // the last is full open
};

struct Decelerator {
    double mass = 0;              // MP  [kg] without added mass
    double reference_length = 0;  // DP  [m]
    // IYP [kg m^2]: read by the deck but overwritten from IIYP at every call.
    double pitch_inertia_input = 0;
    // APBAR [m]: read by the deck but recomputed from the suspension geometry.
    double confluence_offset_input = 0;
    double inflation_duration = 0;  // DTI [s]: printed only (its uses are commented out)
    double inflation_start = 0;     // TI  [s]: printed only
    InflationSchedule inflation;
    AeroTables aero;
    std::optional<OpeningModel> opening;  // absent: the table above drives the inflation
};

// Two-leg bridle on the forebody (section III-2, Figure 6). Attach point 1 is
// the "negative" one: the confluence point lies to the left of the line from
// attach point 1 to attach point 2, the body-axes origin to its right.
struct Bridle {
    double leg1_length = 0;      // LH1   [m]
    double leg2_length = 0;      // LH2   [m]
    double attach1_axial = 0;    // A1BAR [m]
    double attach2_axial = 0;    // A2BAR [m]
    double attach1_lateral = 0;  // B1BAR [m]
    double attach2_lateral = 0;  // B2BAR [m]
    double leg1_stiffness = 0;   // KH1   [N/m]
    double leg2_stiffness = 0;   // KH2   [N/m]
    friend bool operator==(const Bridle&, const Bridle&) = default;
};

// Two equivalent suspension lines of the decelerator (section III-3, Figure 9).
struct SuspensionLines {
    double line1_length = 0;  // LS1 [m]
    double line2_length = 0;  // LS2 [m]
    double skirt_span = 0;    // DLP [m]
};

struct Riser {
    double length = 0;   // LTR [m] unstretched, bridle legs taut
    double damping = 0;  // C   [N s/m]
    // Spring constant KS of the suspension lines against tension: TTENS -> KKS.
    Table1D spring_constant;  // x: TTENS [N], y: KKS [N/m]
};

struct ReactionControl {
    double max_torque = 0;        // TOR   [N m]
    double rate_on = 0;           // THEDU [rad/s]
    double rate_off = 0;          // THEDL [rad/s]
    double valve_close_time = 0;  // DTVC  [s]
};

struct InitialConditions {
    double range = 0;              // X     [m]
    double altitude = 0;           // Z     [m]
    double pitch = 0;              // THE   [rad]
    double pitch_rate = 0;         // THED  [rad/s]
    double speed = 0;              // V     [m/s]
    double flight_path = 0;        // GAM   [rad]
    double decel_pitch = 0;        // THEP  [rad]
    double decel_flight_path = 0;  // GAMP  [rad]
    double decel_speed = 0;        // VP    [m/s]
    double decel_pitch_rate = 0;   // THEPD [rad/s]
};

struct RunControl {
    double start_time = 0;        // T    [s]
    double step1 = 0;             // DT1  [s]
    double step2 = 0;             // DT2  [s]
    int print_every1 = 1;         // DTP1 steps between printed blocks while DT = DT1
    int print_every2 = 1;         // DTP2 steps between printed blocks while DT = DT2
    double step_switch_time = 0;  // TDTC [s]
    double end_time = 0;          // TTT  [s]
    double end_altitude = 0;      // HHH  [m]
};

// Text cards: echoed in the listing, used as plot titles.
struct Titles {
    std::string atmosphere;  // ATMOS
    std::string time_title;  // TIMEI
    std::string area_title;  // AREAI
    std::string header;      // HEADER (plot title)
    std::string condition;   // CONT
};

// Where a case came from, for messages.
struct CaseOrigin {
    std::string file;
    int run_number = 1;  // 1, 2, ... within the file
    int first_card = 0;  // card number (from 1) of the run's initial-conditions card
};

struct Case {
    Titles titles;
    Forebody forebody;
    Decelerator decelerator;
    Bridle bridle;
    SuspensionLines suspension;
    Riser riser;
    Table1D gust;  // TTG [s] -> VVG [m/s], horizontal gust
    ReactionControl reaction_control;
    InitialConditions initial;
    RunControl run;
    CaseOrigin origin;
};

}  // namespace paraload
