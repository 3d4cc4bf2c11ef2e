// The [dispersions] table of a case file: which inputs a study draws, from
// what, and how they are correlated.
//
//   [dispersions]
//   seed = 42                      # optional; the command line's --seed wins
//   sampling = "lhs"               # "mc" or "lhs", optional
//
//   [dispersions."initial.velocity"]       # an input by its schema path
//   distribution = "normal"
//   sigma = "2 m/s"                        # mean defaults to the nominal
//
//   [dispersions."decelerator.mass"]
//   distribution = "uniform"
//   apply = "relative"                     # value = nominal * (1 + q)
//   lower = "-3 %"
//   upper = "3 %"
//
//   [dispersions."decelerator.inflation.area"]   # a whole table
//   apply = "factor"                       # every value times q
//   distribution = "truncated_normal"
//   sigma = 0.02                           # mean defaults to 1
//   lower = 0.95
//   upper = 1.05
//
//   [dispersions."initial.speed"]          # one draw moving several inputs
//   distribution = "normal"
//   sigma = "3 m/s"
//   also = ["initial.decelerator.speed"]   # by the same amount (absolute),
//                                          # fraction (relative) or factor
//
//   [dispersions."decelerator.opening.stages[2].skipped"]   # a flag
//   distribution = "bernoulli"             # true (or its second word,
//   probability = 0.05                     # "peak") in 5 % of the cases
//
//   [dispersions.correlation]              # Spearman rank correlations
//   inputs = ["initial.velocity", "decelerator.mass"]
//   matrix = [[1, 0.3], [0.3, 1]]
//
// A path may be written quoted or as nested tables ([dispersions.initial.
// velocity] is the same input). Parameters of an absolute dispersion carry
// the input's units as everywhere in the case file; relative ones are
// fractions or "N %"; factors and log_sigma are pure numbers. docs/
// dispersion.md lists each distribution's keys.
//
// The schema is not this library's: the study sees it through CaseInputs,
// which the schema's get_input / set_input / scale_input implement.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "paraload/io/input_error.hpp"
#include "paraload/io/units.hpp"
#include "paraload/study/distribution.hpp"
#include "paraload/study/sampling.hpp"

namespace paraload::study {

struct InputInfo {
    Dimension dimension = Dimension::dimensionless;
    double nominal = 0;                      // SI; unused for a table; a flag's 0 or 1
    bool is_table = false;                   // a table can only be dispersed by a factor
    std::optional<double> minimum, maximum;  // the plausible range, SI
    // A flag is drawn by a bernoulli alone; its values as a case file
    // writes them (0, 1): "false", "true" or its two words ("steady", "peak").
    bool is_flag = false;
    std::string off_word = "false", on_word = "true";
};

// What a study needs of the input schema, for one case.
class CaseInputs {
  public:
    virtual ~CaseInputs() = default;
    // The input at `path`, or nullopt when the schema has none.
    virtual std::optional<InputInfo> describe(std::string_view path) const = 0;
    // Why `path`, a row of the schema, names no input of this case ("expected
    // an entry of decelerator.opening.stages from 1 to 3 ..."); empty when it
    // does or is no row at all.
    virtual std::string why_none(std::string_view) const { return {}; }
    // Why this case cannot run with the flag at `path` set to `on` (the
    // case's own checks: the last stage may not be skipped, ...); empty when
    // it can.
    virtual std::string why_refused(std::string_view, bool) const { return {}; }
    // Sets a scalar input to `si`.
    virtual void set(std::string_view path, double si) = 0;
    // Sets a flag (true: its second word).
    virtual void set_flag(std::string_view path, bool on) = 0;
    // Multiplies every value of a table by `factor`.
    virtual void scale(std::string_view path, double factor) = 0;
};

// An input that moves with another's draw (its `also`).
struct LinkedInput {
    std::string path;
    double nominal = 0;  // SI; 1 for a factor
};

struct DispersedInput {
    std::string path;
    std::vector<LinkedInput> also;  // set from the same draw, in the file's order
    Application application = Application::absolute;
    Distribution distribution;  // of q, in SI, fractions or factors
    double nominal = 0;         // SI; 1 for a factor; a flag's 0 or 1
    bool is_flag = false;       // drawn 0 or 1 (bernoulli), set as false or true
    int line = 0;
};

struct Dispersions {
    std::vector<DispersedInput> inputs;  // in the file's order
    std::optional<Correlation> correlation;
    std::optional<std::uint64_t> seed;
    std::optional<Sampling> sampling;
};

// Reads the [dispersions] table of the case file's TOML text (none: no
// inputs). Throws InputError with every problem found, each as
// `FILE:line N:field dispersions.PATH.KEY: expected ..., found ...`.
Dispersions read_dispersions(std::string_view toml_text, const std::string& file,
                             const CaseInputs& schema);

// Case i's input values (SI, or the factor), in Dispersions::inputs' order.
class DispersionSampler {
  public:
    DispersionSampler(const Dispersions& dispersions, std::uint64_t seed, std::uint64_t case_count,
                      Sampling sampling);
    std::vector<double> values(std::uint64_t case_index) const;
    const Dispersions& dispersions() const { return dispersions_; }

  private:
    Dispersions dispersions_;
    Sampler sampler_;
};

// The value of a linked input for its dispersion's drawn `value`: the same
// deviation from the nominal (absolute), fraction (relative) or factor; a
// flag's own value.
double linked_value(const DispersedInput& in, const LinkedInput& linked, double value);

// Applies case values to a case: set() for scalars, scale() for factors,
// set_flag() for flags (0 false, else true), each input's `also` from the
// same value.
void apply_values(const Dispersions& dispersions, std::span<const double> values,
                  CaseInputs& target);

}  // namespace paraload::study
