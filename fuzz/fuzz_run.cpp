// libFuzzer target: a deck, then its first run for at most ~200 steps under
// both equation sets with fixed-step RK4, and under the manual equations
// with the adaptive integrator (dopri5, when the library has it), then the
// listing and the CSV of each.
//
// A deck the reader accepts must run: a numerical failure is allowed, but it
// must be reported as a fatal Diagnostic (end_reason numerical_failure,
// final_block -1); a crash, a sanitizer report, an exception, or a run whose
// time stops advancing (a hang in the real program) is a finding. Inputs of
// odd length also switch the elastic suspension lines on, so both paths of
// the tether are explored.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "paraload/dynamics/model.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"
#include "paraload/io/output/csv_writer.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/model_options.hpp"
#include "paraload/run/run_control.hpp"

#if __has_include("paraload/integrate/integrator_settings.hpp")
#include "paraload/integrate/integrator_settings.hpp"
#define PARALOAD_FUZZ_DOPRI5 1
#endif

namespace {

constexpr double kStepBudget = 200;
// Accepted states after which a run is cut (the budget is approximate: the
// print schedule and T's accumulation add a few).
constexpr long kStateCap = 4 * static_cast<long>(kStepBudget);
// Consecutive accepted states at the same time: T no longer advances.
constexpr long kStallLimit = 50;

[[noreturn]] void finding(const char* what) {
    std::fprintf(stderr, "fuzz_run: %s\n", what);
    std::abort();
}

// Thrown from the observer to cut a run that exceeds the budget.
struct Cut {};

// TTT shortened so that the run takes about kStepBudget steps (DT1 until
// the first step ending past TDTC, DT2 after).
void shorten(paraload::RunControl& r) {
    const double t0 = r.start_time;
    const double n1 = (r.step_switch_time - t0) / r.step1;
    double end;
    if (!(n1 < kStepBudget)) {
        end = t0 + kStepBudget * r.step1;
    } else {
        const double steps1 = std::max(0.0, std::ceil(n1)) + 1;
        end = t0 + steps1 * r.step1 + (kStepBudget - steps1) * r.step2;
    }
    if (end < r.end_time) r.end_time = end;
}

// `adaptive`: the manual equations' default integrator (dopri5) instead of
// the deck's fixed steps.
void check(const paraload::Model& model, bool adaptive) {
    using paraload::Diagnostic;
    using paraload::EndReason;
    long states = 0, stalled = 0;
    double last = -INFINITY;
    paraload::StepObserver observer;
    observer.on_step = [&](double t, const paraload::State&, const paraload::Evaluation&) {
        if (t > last) {
            stalled = 0;
        } else if (++stalled > kStallLimit) {
            finding("the run's time does not advance (the run would never end)");
        }
        last = t;
        if (++states > kStateCap) throw Cut{};
    };
    paraload::RunResult r;
    try {
#ifdef PARALOAD_FUZZ_DOPRI5
        r = adaptive ? paraload::run_case(model, 1, paraload::default_integrator(model.options),
                                          &observer)
                     : paraload::run_case(model, 1, &observer);
#else
        (void)adaptive;
        r = paraload::run_case(model, 1, &observer);
#endif
    } catch (const Cut&) {
        return;  // longer than the budget, time advancing: nothing to check
    }

    if (r.blocks.empty()) finding("a run printed no block");
    long fatal = 0;
    for (const auto& d : r.diagnostics) {
        if (d.severity == Diagnostic::Severity::fatal) ++fatal;
        if (d.code.empty() || d.message.empty()) finding("a diagnostic without code or message");
        if (d.blocks_before < 0 || d.blocks_before > static_cast<int>(r.blocks.size()))
            finding("a diagnostic placed outside the printed blocks");
    }
    if (r.end_reason == EndReason::numerical_failure) {
        if (fatal != 1) finding("a numerical failure without exactly one fatal diagnostic");
        if (r.final_block != -1) finding("a numerical failure with a final block");
    } else {
        if (fatal != 0) finding("a fatal diagnostic in a run that ended normally");
        if (r.final_block != static_cast<int>(r.blocks.size()) - 1)
            finding("a normal end whose final block is not the last block");
        const auto& b = r.blocks.back();
        if (!std::isfinite(b.time) || !std::isfinite(b.range) || !std::isfinite(b.altitude))
            finding("a normal end at a non-finite time or position");
    }

    std::ostringstream listing, csv;
    paraload::write_listing(listing, model.input, r);
    paraload::write_csv_header(csv);
    paraload::write_csv_rows(csv, r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    paraload::Deck deck;
    try {
        deck = paraload::parse_deck(text, "fuzz.deck");
    } catch (const paraload::InputError&) {
        return 0;  // refused: fuzz_deck's business
    }
    paraload::Case c = deck.runs.at(0);
    shorten(c.run);
    for (auto set : {paraload::EquationSet::listing_1973, paraload::EquationSet::manual}) {
        auto options = paraload::ModelOptions::for_set(set);
        options.elastic_suspension_lines = size % 2 == 1;
        const paraload::Model model = paraload::build_model(c, options);
        check(model, false);
#ifdef PARALOAD_FUZZ_DOPRI5
        if (set == paraload::EquationSet::manual) check(model, true);
#endif
    }
    return 0;
}
