// Inflation by reefing stages (the CPAS/DCLDYN drag-area model, restated;
// docs/inflation.md): each stage fills from the drag area actually reached
// when it starts, as a power of the time since, on to an overinflation peak
// C_o S_i, and relaxes geometrically back to its steady S_i. The drag area
// is a pure function of the stage's start conditions and the time since.
#pragma once

#include <string>
#include <vector>

#include "paraload/inflation/opening_trigger.hpp"

namespace paraload {

// Sources measure the fill constant to different instants: CML's input and
// Knacke's t_f = n D0 / V to the steady area S_i (the power law's t_f), the
// CPAS memo's n_p to the overinflation peak (t_p = t_f X^(1/j)).
enum class FillConstantReference { steady, peak };

struct ReefStage {
    double drag_area = 0;  // S_i [m^2], the stage's steady drag area (C_D S)
    // n_i [s (m/s)^e / m]: t_f = n D0 sqrt(dlambda) / V^e; with e = 1 a
    // number of canopy diameters travelled (Knacke: 8 flat circular, 10-12
    // extended skirt, 5-12 others; docs/inflation.md).
    double fill_constant = 0;
    FillConstantReference fill_constant_to = FillConstantReference::steady;
    double velocity_exponent = 1;  // e_i [-], 1 in Knacke's form
    double growth_exponent = 2;    // j_i [-], S - S_start ~ t^j; 2 typical, 1 to 6
    double overinflation = 1;      // C_o,i [-], >= 1: the peak is C_o S_i (1: no overshoot)
    double deflation_time = 0;     // t_d,i [s], from the peak back to S_i
    bool skipped = false;          // the stage is passed over: its successor starts at once
    // Any of these ends the stage (disreef); not read for the last (full-open) stage.
    std::vector<Trigger> disreef;
};

struct CanopyInflation {
    double nominal_diameter = 0;  // D0 [m]
    // At least one stage; the last is full open, its S the full drag area.
    std::vector<ReefStage> stages;
    double initial_drag_area = 0;  // [m^2] when the first stage starts (canopy out of the bag)
};

// Where a stage starts: taken once, at the stage's first instant.
struct StageStart {
    double time = 0;       // [s]
    double drag_area = 0;  // the drag area actually reached then [m^2]
    double airspeed = 0;   // of the decelerator then [m/s]
};

// The stage's instants, relative to its start.
struct StageTiming {
    double delta_lambda = 0;  // lambda_i - S_start / S_full [-]
    double overfill = 1;      // X = (C_o lambda_i - lambda_start) / (lambda_i - lambda_start)
    double fill_time = 0;     // t_f: the power law reaches S_i [s]
    double peak_time = 0;     // t_p = t_f X^(1/j): it reaches C_o S_i [s]
    double end_time = 0;      // t_p + t_d: S = S_i from here on [s]
};

double full_drag_area(const CanopyInflation& canopy);

// n to the steady area from n to the peak: n = n_p X^(-1/j).
double fill_constant_to_steady(double peak_fill_constant, double overfill, double growth_exponent);

StageTiming stage_timing(const CanopyInflation& canopy, int stage, const StageStart& start);

struct DragAreaSample {
    double drag_area = 0;  // [m^2]
    double rate = 0;       // d/dt [m^2/s]
};

// S(tau) of `stage` a time `since_start` >= 0 after `start`:
//   0 <= tau < t_p:        S_start + (S_i - S_start) (tau / t_f)^j
//   t_p <= tau < t_p + t_d: C_o S_i C_o^(-(tau - t_p) / t_d)
//   later:                 S_i
// A stage that starts at or above S_i relaxes geometrically from S_start to
// S_i over t_d instead; one that starts with no airspeed holds S_start.
DragAreaSample stage_drag_area(const CanopyInflation& canopy, int stage, const StageStart& start,
                               const StageTiming& timing, double since_start);

// The nominal diameter the drag area corresponds to: D0 sqrt(S / S_full).
double canopy_diameter(const CanopyInflation& canopy, double drag_area);
// Its rate: D dS/dt / (2 S).
double canopy_diameter_rate(const CanopyInflation& canopy, double drag_area, double rate);

// Problems with the inputs, each naming its field ("stages[1].overinflation:
// must be >= 1"); empty when the canopy can be used.
std::vector<std::string> check_canopy_inflation(const CanopyInflation& canopy);

}  // namespace paraload
