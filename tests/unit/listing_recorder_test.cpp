// The streamed listing (ListingRecorder) against the listing written after
// the run (write_listing): one run keeps its blocks and streams its listing
// at once, and the two texts must be the same byte for byte, for the
// examples under rk4, dopri5 and ros34pw2, and for runs that stop on a
// numerical failure (their FATAL line last, no final block).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "paraload/dynamics/model.hpp"
#include "paraload/integrate/integrator_settings.hpp"
#include "paraload/io/case/case_file.hpp"
#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/output/listing_writer.hpp"
#include "paraload/run/run_control.hpp"

namespace paraload {
namespace {

const std::string kData = PARALOAD_TEST_DATA;
const std::string kExamples = kData + "/../examples/";

struct Listings {
    RunResult result;
    std::string streamed;
    std::string written;
};

Listings both_listings(const Model& m, const IntegratorSettings& settings) {
    Listings l;
    std::ostringstream streamed;
    ListingRecorder recorder(m, streamed);
    RunOutputs outputs;
    outputs.recorders = {&recorder};
    outputs.keep_blocks = true;
    l.result = run_case(m, 1, settings, outputs);
    l.streamed = streamed.str();
    std::ostringstream written;
    write_listing(written, m.input, l.result, m.options.equations);
    l.written = written.str();
    return l;
}

// The first line where the two differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
    std::istringstream ia(a), ib(b);
    std::string la, lb;
    for (int n = 1;; ++n) {
        const bool ha = static_cast<bool>(std::getline(ia, la));
        const bool hb = static_cast<bool>(std::getline(ib, lb));
        if (!ha && !hb) return "none";
        if (!ha || !hb || la != lb)
            return "line " + std::to_string(n) + ": streamed '" + (ha ? la : "<end>") +
                   "', written '" + (hb ? lb : "<end>") + "'";
    }
}

void expect_same(const Listings& l, const std::string& what, std::size_t min_blocks = 2) {
    EXPECT_GE(l.result.blocks.size(), min_blocks) << what;
    EXPECT_EQ(l.streamed.size(), l.written.size()) << what;
    EXPECT_TRUE(l.streamed == l.written) << what << ": " << first_difference(l.streamed, l.written);
}

std::vector<Case> example_cases() {
    std::vector<Case> cases;
    for (const Case& c : read_deck_file(kExamples + "sample.deck").runs) cases.push_back(c);
    for (const char* file : {"sample.toml", "sample_manual.toml", "gusty_reefed.toml"})
        for (const CaseRun& r : read_case_file(kExamples + file).runs) cases.push_back(r.input);
    return cases;
}

TEST(ListingRecorder, StreamsTheListingOfEveryExampleUnderEachIntegrator) {
    const std::vector<Case> cases = example_cases();
    ASSERT_GE(cases.size(), 4u);
    int events = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string name = "example case " + std::to_string(i);
        for (const EquationSet set : {EquationSet::listing_1973, EquationSet::manual}) {
            const Model m = build_model(cases[i], ModelOptions::for_set(set));
            const Listings l = both_listings(m, IntegratorSettings::rk4());
            expect_same(l, name + " rk4");
            events += static_cast<int>(l.result.events.size());
        }
        const Model m = build_model(cases[i], ModelOptions::manual());
        for (const IntegratorSettings& s :
             {IntegratorSettings::dopri5(1e-6, 1e-6), IntegratorSettings::ros34pw2(1e-6, 1e-6)}) {
            const Listings l = both_listings(m, s);
            expect_same(l,
                        name + (s.method == IntegrationMethod::dopri5 ? " dopri5" : " ros34pw2"));
            events += static_cast<int>(l.result.events.size());
        }
    }
    // The interleaving of event lines with the blocks is exercised.
    EXPECT_GT(events, 0);
}

// A run that stops: RK4 at DT = 0.5 s diverges; the stability check stops it
// (rk4-unstable), or without it the state overflows (non-finite).
TEST(ListingRecorder, StreamsTheListingOfAFailingRun) {
    Case c = read_deck_file(kData + "/validation/data/sample_dt_0.5.deck").runs.at(0);
    c.run.end_altitude = -1e300;
    for (const auto stability :
         {IntegratorSettings::Rk4Stability::stop, IntegratorSettings::Rk4Stability::off}) {
        const Model m = build_model(c, ModelOptions::listing_1973());
        const Listings l = both_listings(m, IntegratorSettings::rk4(stability));
        ASSERT_EQ(l.result.end_reason, EndReason::numerical_failure);
        EXPECT_NE(l.streamed.find("  FATAL: "), std::string::npos);
        expect_same(l, "failing run", 1);
    }
}

// Without kept blocks the recorder still writes every block.
TEST(ListingRecorder, NeedsNoKeptBlocks) {
    const Case c = read_deck_file(kExamples + "sample.deck").runs.at(0);
    const Model m = build_model(c, ModelOptions::listing_1973());
    const Listings kept = both_listings(m, IntegratorSettings::rk4());
    std::ostringstream streamed;
    ListingRecorder recorder(m, streamed);
    RunOutputs outputs;
    outputs.recorders = {&recorder};
    outputs.keep_blocks = false;
    const RunResult r = run_case(m, 1, IntegratorSettings::rk4(), outputs);
    EXPECT_TRUE(r.blocks.empty());
    EXPECT_EQ(static_cast<std::size_t>(r.rows), kept.result.blocks.size());
    EXPECT_TRUE(streamed.str() == kept.written) << first_difference(streamed.str(), kept.written);
}

}  // namespace
}  // namespace paraload
