#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "paraload/study/dispersions.hpp"
#include "paraload/study/statistics.hpp"

using namespace paraload;
using namespace paraload::study;

namespace {

// A stand-in for the input schema (src/paraload/input/ after the library
// redesign): a few inputs with dimensions, nominals and plausible ranges.
class FakeSchema : public CaseInputs {
  public:
    FakeSchema() {
        inputs_["initial.velocity"] = {Dimension::speed, 187.5, false, 0.0, 3000.0};
        inputs_["initial.altitude"] = {Dimension::length, 3048, false, -500.0, 1e5};
        inputs_["decelerator.mass"] = {Dimension::mass, 50, false, 0.0, std::nullopt};
        inputs_["riser.damping"] = {Dimension::damping, 200, false, std::nullopt, std::nullopt};
        inputs_["decelerator.inflation.area"] = {Dimension::area, 0, true, std::nullopt,
                                                 std::nullopt};
        inputs_["decelerator.reefing_stages"] = {Dimension::dimensionless, 2, false, 1.0, 3.0};
        inputs_["initial.decelerator.velocity"] = {Dimension::speed, 180, false, 0.0, 3000.0};
        inputs_["forebody.mass"] = {Dimension::mass, 1000, false, 0.0, std::nullopt};
        inputs_["decelerator.inflation.time"] = {Dimension::time, 0, true, std::nullopt,
                                                 std::nullopt};
        InputInfo flag;
        flag.is_flag = true;
        inputs_[kSkipped] = flag;
        inputs_["decelerator.opening.stages[1].skipped"] = flag;
        inputs_[kLastSkipped] = flag;
        flag.off_word = "steady";
        flag.on_word = "peak";
        flag.nominal = 1;
        inputs_[kFillTo] = flag;
    }
    static constexpr const char* kSkipped = "decelerator.opening.stages[2].skipped";
    static constexpr const char* kLastSkipped = "decelerator.opening.stages[3].skipped";
    static constexpr const char* kFillTo = "decelerator.opening.stages[1].fill_constant_to";
    // As the case's checks word it: the last stage cannot be skipped.
    std::string why_refused(std::string_view path, bool on) const override {
        return path == kLastSkipped && on ? "expected the last stage (full open) not skipped" : "";
    }
    std::optional<InputInfo> describe(std::string_view path) const override {
        const auto it = inputs_.find(std::string(path));
        if (it == inputs_.end()) return std::nullopt;
        return it->second;
    }
    void set(std::string_view path, double si) override { set_[std::string(path)] = si; }
    void set_flag(std::string_view path, bool on) override { flags_[std::string(path)] = on; }
    void scale(std::string_view path, double f) override { scaled_[std::string(path)] = f; }
    std::map<std::string, double> set_, scaled_;
    std::map<std::string, bool> flags_;

  private:
    std::map<std::string, InputInfo> inputs_;
};

const char* const good = R"(
[initial]
altitude = "10000 ft"

[dispersions]
seed = 42
sampling = "lhs"

[dispersions."initial.velocity"]
distribution = "normal"
sigma = "10 kt"

[dispersions.initial.altitude]
distribution = "truncated_normal"
mean = "10000 ft"
sigma = "100 ft"
lower = "9700 ft"
upper = "10300 ft"

[dispersions."decelerator.mass"]
distribution = "uniform"
apply = "relative"
lower = "-3 %"
upper = 0.03

[dispersions."decelerator.inflation.area"]
distribution = "lognormal"
apply = "factor"
log_sigma = 0.02

[dispersions."riser.damping"]
distribution = "triangular"
lower = "150 N s/m"
upper = "300 N*s/m"

[dispersions."decelerator.reefing_stages"]
distribution = "choice"
values = [1, 2, 3]
weights = [1, 2, 1]

[dispersions.correlation]
inputs = ["initial.velocity", "decelerator.mass"]
matrix = [[1, 0.4], [0.4, 1]]
)";

// The problems of a file, as the reader words them.
std::vector<std::string> problems(const std::string& text) {
    FakeSchema schema;
    try {
        read_dispersions(text, "case.toml", schema);
    } catch (const InputError& e) {
        std::vector<std::string> out;
        for (const auto& p : e.problems()) out.push_back(p.to_string());
        return out;
    }
    return {};
}

std::string one_problem(const std::string& text) {
    const auto p = problems(text);
    EXPECT_EQ(p.size(), 1u) << (p.empty() ? "none" : p.front());
    return p.empty() ? "" : p.front();
}

}  // namespace

TEST(StudyDispersions, ReadsEveryDistributionWithUnits) {
    FakeSchema schema;
    const Dispersions d = read_dispersions(good, "case.toml", schema);
    EXPECT_EQ(d.seed, 42u);
    EXPECT_EQ(d.sampling, Sampling::latin_hypercube);
    ASSERT_EQ(d.inputs.size(), 6u);
    const auto& v = d.inputs[0];
    EXPECT_EQ(v.path, "initial.velocity");
    EXPECT_EQ(v.line, 9);
    EXPECT_EQ(v.distribution.kind, DistributionKind::normal);
    EXPECT_EQ(v.distribution.mean, 187.5);                  // the nominal
    EXPECT_EQ(v.distribution.sigma, 10 * (1852.0 / 3600));  // kt converted as units.hpp does
    const auto& h = d.inputs[1];
    EXPECT_EQ(h.path, "initial.altitude");  // nested tables join into the path
    EXPECT_EQ(h.distribution.lower, 9700 * 0.3048);
    const auto& m = d.inputs[2];
    EXPECT_EQ(m.application, Application::relative);
    EXPECT_EQ(m.distribution.lower, -0.03);
    EXPECT_EQ(m.distribution.upper, 0.03);
    const auto& a = d.inputs[3];
    EXPECT_EQ(a.application, Application::factor);
    EXPECT_EQ(a.distribution.median, 1);
    EXPECT_EQ(a.nominal, 1);
    const auto& c = d.inputs[4];
    EXPECT_EQ(c.distribution.mode, 200);  // the nominal as the mode
    EXPECT_EQ(c.distribution.upper, 300);
    EXPECT_EQ(d.inputs[5].distribution.weights, (std::vector<double>{1, 2, 1}));
    ASSERT_TRUE(d.correlation);
    EXPECT_EQ(d.correlation->inputs, (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(d.correlation->rank_correlation(0, 1), 0.4);
}

TEST(StudyDispersions, NoTableNoInputs) {
    FakeSchema schema;
    EXPECT_TRUE(read_dispersions("[initial]\naltitude = 1\n", "c.toml", schema).inputs.empty());
}

TEST(StudyDispersions, DrawsAppliedToTheCase) {
    FakeSchema schema;
    const Dispersions d = read_dispersions(good, "case.toml", schema);
    const std::uint64_t n = 4000;
    const DispersionSampler sampler(d, 42, n, Sampling::latin_hypercube);
    std::vector<double> velocity, mass;
    for (std::uint64_t i = 0; i < n; ++i) {
        const auto v = sampler.values(i);
        ASSERT_EQ(v.size(), 6u);
        EXPECT_GE(v[1], 9700 * 0.3048);
        EXPECT_LE(v[1], 10300 * 0.3048);
        EXPECT_GE(v[2], 50 * 0.97 - 1e-12);
        EXPECT_LE(v[2], 50 * 1.03 + 1e-12);
        EXPECT_TRUE(v[5] == 1 || v[5] == 2 || v[5] == 3);
        velocity.push_back(v[0]);
        mass.push_back(v[2]);
    }
    // 4 standard errors (1 / sqrt(n - 1) = 0.016) of the requested 0.4.
    EXPECT_NEAR(spearman(velocity, mass), 0.4, 4 / std::sqrt(n - 1.0));
    const auto s = summarize(velocity);
    EXPECT_NEAR(s.mean, 187.5, 4 * 10 * (1852.0 / 3600) / std::sqrt(n));
    // The same case drawn again, alone: the same values.
    EXPECT_EQ(sampler.values(17), sampler.values(17));
    apply_values(d, sampler.values(17), schema);
    EXPECT_EQ(schema.set_.at("initial.velocity"), sampler.values(17)[0]);
    EXPECT_EQ(schema.scaled_.at("decelerator.inflation.area"), sampler.values(17)[3]);
    EXPECT_EQ(schema.set_.count("decelerator.inflation.area"), 0u);
}

TEST(StudyDispersions, UnknownPathNamedWithItsLine) {
    EXPECT_EQ(
        one_problem("[dispersions.\"initial.speed\"]\ndistribution = \"normal\"\nsigma = 1\n"),
        "case.toml:line 1:field dispersions.initial.speed: expected the path of an input, "
        "found \"initial.speed\", which is none (paraload schema lists them)");
}

TEST(StudyDispersions, NegativeSigmaRefused) {
    EXPECT_EQ(one_problem("\n[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\n"
                          "sigma = \"-2 m/s\"\n"),
              "case.toml:line 2:field dispersions.initial.velocity: expected sigma > 0, found -2");
}

TEST(StudyDispersions, BoundsOutOfOrderRefused) {
    EXPECT_EQ(one_problem("[dispersions.\"decelerator.mass\"]\ndistribution = \"uniform\"\n"
                          "lower = \"60 kg\"\nupper = \"40 kg\"\n"),
              "case.toml:line 1:field dispersions.decelerator.mass: expected lower < upper, found "
              "lower 60 and upper 40");
}

TEST(StudyDispersions, BoundOutsideThePlausibleRangeRefused) {
    EXPECT_EQ(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"uniform\"\n"
                          "lower = \"-10 m/s\"\nupper = \"200 m/s\"\n"),
              "case.toml:line 1:field dispersions.initial.velocity.lower: expected a value within "
              "the input's plausible range [0, 3000] m/s, found -10 m/s");
    EXPECT_NE(one_problem("[dispersions.\"decelerator.reefing_stages\"]\ndistribution = "
                          "\"choice\"\nvalues = [1, 4]\n")
                  .find("plausible range [1, 3]"),
              std::string::npos);
}

TEST(StudyDispersions, NonPositiveDefiniteCorrelationRefused) {
    const std::string text = R"([dispersions."initial.velocity"]
distribution = "normal"
sigma = 1
[dispersions."decelerator.mass"]
distribution = "normal"
sigma = 1
[dispersions."riser.damping"]
distribution = "normal"
sigma = 1
[dispersions.correlation]
inputs = ["initial.velocity", "decelerator.mass", "riser.damping"]
matrix = [[1, 0.9, -0.9],
          [0.9, 1, 0.9],
          [-0.9, 0.9, 1]]
)";
    EXPECT_EQ(one_problem(text),
              "case.toml:line 12:field dispersions.correlation.matrix: expected a positive "
              "definite correlation matrix, found one that is not (no joint distribution has "
              "these correlations)");
}

TEST(StudyDispersions, OtherMistakesNamed) {
    // Units of the wrong dimension, as the case file reader words them.
    EXPECT_NE(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\n"
                          "sigma = \"2 kg\"\n")
                  .find("line 3:field dispersions.initial.velocity.sigma: expected a speed"),
              std::string::npos);
    EXPECT_NE(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"gauss\"\n")
                  .find("line 2:field dispersions.initial.velocity.distribution: expected normal, "
                        "truncated_normal, uniform, lognormal, triangular, choice or bernoulli, "
                        "found the string \"gauss\""),
              std::string::npos);
    EXPECT_NE(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\n")
                  .find("sigma: expected sigma for a normal distribution, found no value"),
              std::string::npos);
    EXPECT_NE(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\nsigma = "
                          "1\nlower = 3\n")
                  .find("line 4:field dispersions.initial.velocity.lower: unknown key for a "
                        "normal distribution, expected mean or sigma"),
              std::string::npos);
    EXPECT_NE(one_problem("[dispersions.\"decelerator.inflation.area\"]\ndistribution = "
                          "\"normal\"\nsigma = 0.1\n")
                  .find("expected apply = \"factor\" for a table"),
              std::string::npos);
    EXPECT_NE(one_problem("[dispersions.\"decelerator.mass\"]\ndistribution = \"normal\"\napply = "
                          "\"relative\"\nsigma = \"two %\"\n")
                  .find("expected a fraction of the nominal"),
              std::string::npos);
    EXPECT_NE(
        one_problem("[dispersions]\nsampling = \"sobol\"\n").find("expected \"mc\" or \"lhs\""),
        std::string::npos);
    EXPECT_NE(one_problem("[dispersions\n").find("case.toml:line 1: expected TOML"),
              std::string::npos);
    // Every problem of a file at once, in line order.
    const auto all = problems(
        "[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\nsigma = -1\n"
        "[dispersions.\"nothing.here\"]\ndistribution = \"normal\"\nsigma = 1\n");
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NE(all[0].find("line 1:"), std::string::npos);
    EXPECT_NE(all[1].find("line 4:"), std::string::npos);
}

// One draw moving several inputs: the same deviation (absolute), fraction
// (relative) or factor, each linked input set from the case's one value.
TEST(StudyDispersions, AlsoMovesLinkedInputsWithTheSameDraw) {
    FakeSchema schema;
    const Dispersions d = read_dispersions(R"(
[dispersions."initial.velocity"]
distribution = "normal"
sigma = "2 m/s"
also = ["initial.decelerator.velocity"]
[dispersions."decelerator.mass"]
distribution = "uniform"
apply = "relative"
lower = "-3 %"
upper = "3 %"
also = ["forebody.mass"]
[dispersions."decelerator.inflation.area"]
apply = "factor"
distribution = "uniform"
lower = 0.9
upper = 1.1
also = ["decelerator.inflation.time"]
)",
                                           "case.toml", schema);
    ASSERT_EQ(d.inputs.size(), 3u);
    const DispersionSampler sampler(d, 7, 10, Sampling::monte_carlo);
    for (std::uint64_t i = 0; i < 10; ++i) {
        const auto v = sampler.values(i);
        ASSERT_EQ(v.size(), 3u);  // one column a dispersion, not a linked input
        apply_values(d, v, schema);
        EXPECT_DOUBLE_EQ(schema.set_.at("initial.decelerator.velocity") - 180, v[0] - 187.5);
        EXPECT_DOUBLE_EQ(schema.set_.at("forebody.mass") / 1000, v[1] / 50);
        EXPECT_NE(schema.set_.at("forebody.mass"), 1000.);
        EXPECT_EQ(schema.scaled_.at("decelerator.inflation.time"), v[2]);
        EXPECT_EQ(schema.scaled_.at("decelerator.inflation.area"), v[2]);
    }
}

TEST(StudyDispersions, AlsoRefusesWhatItCannotMove) {
    const std::string head =
        "[dispersions.\"initial.velocity\"]\ndistribution = \"uniform\"\nlower = \"150 "
        "m/s\"\nupper = \"200 m/s\"\n";
    EXPECT_NE(one_problem(head + "also = [\"initial.nothing\"]\n")
                  .find("line 5:field dispersions.initial.velocity.also: expected the path of an "
                        "input, found \"initial.nothing\""),
              std::string::npos);
    EXPECT_NE(one_problem(head + "also = [\"decelerator.mass\"]\n")
                  .find("expected an input of the same kind and dimension as initial.velocity "
                        "(m/s), found decelerator.mass (kg)"),
              std::string::npos);
    EXPECT_NE(one_problem(head + "also = \"initial.decelerator.velocity\"\n")
                  .find("expected a non-empty array of input paths"),
              std::string::npos);
    EXPECT_NE(one_problem(head + "also = [\"initial.velocity\"]\n")
                  .find("expected an input not dispersed otherwise, found initial.velocity"),
              std::string::npos);
    // Linked to an input dispersed on its own, in either order of the file.
    const std::string own =
        "[dispersions.\"initial.decelerator.velocity\"]\ndistribution = \"normal\"\nsigma = "
        "1\n";
    EXPECT_NE(
        one_problem(head + "also = [\"initial.decelerator.velocity\"]\n" + own).find("dispersed"),
        std::string::npos);
    EXPECT_NE(
        one_problem(own + head + "also = [\"initial.decelerator.velocity\"]\n").find("dispersed"),
        std::string::npos);
    // The linked input's own plausible range, at the draw's bounds moved to
    // its nominal: 180 + (1.5 - 187.5) m/s is below 0.
    EXPECT_NE(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"uniform\"\n"
                          "lower = \"1.5 m/s\"\nupper = \"200 m/s\"\n"
                          "also = [\"initial.decelerator.velocity\"]\n")
                  .find("plausible range [0, 3000] m/s, found -6 m/s"),
              std::string::npos);
}

// A flag drawn true with its probability: the fraction of cases within a
// binomial 4 sigma band (Monte Carlo), within one case of n p (Latin
// hypercube strata), and the same values for the same seed and case.
TEST(StudyDispersions, AFlagIsDrawnTrueWithItsProbability) {
    FakeSchema schema;
    const Dispersions d = read_dispersions(R"(
[dispersions."initial.velocity"]
distribution = "normal"
sigma = "2 m/s"
[dispersions."decelerator.opening.stages[2].skipped"]
distribution = "bernoulli"
probability = 0.05
[dispersions."decelerator.opening.stages[1].fill_constant_to"]
distribution = "bernoulli"
probability = 0.7
)",
                                           "case.toml", schema);
    ASSERT_EQ(d.inputs.size(), 3u);
    EXPECT_TRUE(d.inputs[1].is_flag);
    EXPECT_EQ(d.inputs[1].distribution.kind, DistributionKind::bernoulli);
    EXPECT_EQ(d.inputs[1].distribution.probability, 0.05);
    EXPECT_EQ(d.inputs[2].nominal, 1);  // "peak" now
    const std::uint64_t n = 2000;
    for (const Sampling sampling : {Sampling::monte_carlo, Sampling::latin_hypercube}) {
        const DispersionSampler sampler(d, 20261222, n, sampling);
        const DispersionSampler other_seed(d, 20261223, n, sampling);
        std::array<double, 2> set = {0, 0};
        bool any_differs = false;
        for (std::uint64_t i = 0; i < n; ++i) {
            const auto v = sampler.values(i);
            for (std::size_t k = 1; k < 3; ++k) {
                ASSERT_TRUE(v[k] == 0 || v[k] == 1) << v[k];
                set[k - 1] += v[k];
            }
            EXPECT_EQ(v, sampler.values(i));
            any_differs = any_differs || other_seed.values(i)[1] != v[1];
            apply_values(d, v, schema);
            EXPECT_EQ(schema.flags_.at(FakeSchema::kSkipped), v[1] == 1);
            EXPECT_EQ(schema.flags_.at(FakeSchema::kFillTo), v[2] == 1);
            EXPECT_EQ(schema.set_.count(FakeSchema::kSkipped), 0u);
        }
        EXPECT_TRUE(any_differs);
        for (const auto& [count, p] : {std::pair{set[0], 0.05}, std::pair{set[1], 0.7}}) {
            const double band = sampling == Sampling::monte_carlo
                                    ? 4 * std::sqrt(static_cast<double>(n) * p * (1 - p))
                                    : 1.0;
            EXPECT_NEAR(count, static_cast<double>(n) * p, band) << sampling_name(sampling);
        }
    }
    // Probabilities 0 and 1: never and always.
    for (const double p : {0.0, 1.0}) {
        const Dispersions e = read_dispersions(
            "[dispersions.\"decelerator.opening.stages[2].skipped\"]\ndistribution = "
            "\"bernoulli\"\nprobability = " +
                std::string(p == 0 ? "0" : "1") + "\n",
            "case.toml", schema);
        const DispersionSampler sampler(e, 3, 500, Sampling::monte_carlo);
        for (std::uint64_t i = 0; i < 500; ++i) ASSERT_EQ(sampler.values(i)[0], p);
    }
}

TEST(StudyDispersions, AFlagsMistakesAreNamedWithLineAndField) {
    const std::string head = "\n[dispersions.\"decelerator.opening.stages[2].skipped\"]\n";
    const std::string field = "field dispersions.decelerator.opening.stages[2].skipped";
    // Not a probability.
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\nprobability = 1.5\n"),
              "case.toml:line 4:" + field +
                  ".probability: expected a probability in [0, 1], "
                  "found 1.5");
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\nprobability = -0.01\n"),
              "case.toml:line 4:" + field +
                  ".probability: expected a probability in [0, 1], "
                  "found -0.01");
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\nprobability = \"5 %\"\n"),
              "case.toml:line 4:" + field +
                  ".probability: expected a number, found the string "
                  "\"5 %\"");
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\n"),
              "case.toml:line 2:" + field +
                  ".probability: expected probability for a bernoulli "
                  "distribution, found no value (the key is required)");
    // A deviation on a flag, a distribution of numbers for a flag, an apply.
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\nprobability = 0.1\nsigma = 1\n"),
              "case.toml:line 5:" + field +
                  ".sigma: unknown key for a bernoulli distribution, "
                  "expected probability");
    EXPECT_EQ(
        one_problem(head + "distribution = \"normal\"\nsigma = 1\n"),
        "case.toml:line 3:" + field +
            ".distribution: expected \"bernoulli\" for a flag "
            "(decelerator.opening.stages[2].skipped is false or true; probability = P sets it "
            "true in a fraction P of the cases), found the string \"normal\"");
    EXPECT_NE(one_problem("[dispersions.\"decelerator.opening.stages[1].fill_constant_to\"]\n"
                          "distribution = \"choice\"\nvalues = [0, 1]\n")
                  .find("line 2:field dispersions.decelerator.opening.stages[1].fill_constant_to."
                        "distribution: expected \"bernoulli\" for a flag (decelerator.opening."
                        "stages[1].fill_constant_to is steady or peak; probability = P sets it "
                        "peak"),
              std::string::npos);
    EXPECT_EQ(one_problem(head + "distribution = \"bernoulli\"\napply = \"relative\"\n"
                                 "probability = 0.1\n"),
              "case.toml:line 4:" + field +
                  ".apply: expected no apply for a flag (the draw is "
                  "the flag's value: 1 true, 0 false), found the string \"relative\"");
    // A probability on a number.
    EXPECT_EQ(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"bernoulli\"\n"
                          "probability = 0.1\n"),
              "case.toml:line 2:field dispersions.initial.velocity.distribution: expected normal, "
              "truncated_normal, uniform, lognormal, triangular or choice for an input of numbers "
              "(initial.velocity, in m/s; a bernoulli draws a flag), found the string "
              "\"bernoulli\"");
    EXPECT_EQ(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\n"
                          "sigma = 1\nprobability = 0.1\n"),
              "case.toml:line 4:field dispersions.initial.velocity.probability: unknown key for a "
              "normal distribution, expected mean or sigma");
    // A value the case cannot run with: refused unless its probability is 0.
    EXPECT_EQ(one_problem("[dispersions.\"decelerator.opening.stages[3].skipped\"]\n"
                          "distribution = \"bernoulli\"\nprobability = 0.05\n"),
              "case.toml:line 3:field dispersions.decelerator.opening.stages[3].skipped."
              "probability: expected probability = 0 (the case cannot run with "
              "decelerator.opening.stages[3].skipped = true: expected the last stage (full open) "
              "not skipped), found 0.05");
    EXPECT_TRUE(problems("[dispersions.\"decelerator.opening.stages[3].skipped\"]\n"
                         "distribution = \"bernoulli\"\nprobability = 0\n")
                    .empty());
    // Dispersed twice.
    // (quoted, then as nested tables: one TOML file cannot repeat a table).
    EXPECT_NE(one_problem(head + "distribution = \"bernoulli\"\nprobability = 0.1\n"
                                 "[dispersions.decelerator.opening.\"stages[2]\".skipped]\n"
                                 "distribution = \"bernoulli\"\nprobability = 0.2\n")
                  .find(field + ": expected each input dispersed once, found it dispersed also "
                                "at line "),
              std::string::npos);
}

// `also` between flags: the linked flag takes the draw's value; across
// kinds (a flag and a number) it is refused.
TEST(StudyDispersions, AlsoLinksFlagsToFlagsOnly) {
    FakeSchema schema;
    const Dispersions d = read_dispersions(R"(
[dispersions."decelerator.opening.stages[1].skipped"]
distribution = "bernoulli"
probability = 0.5
also = ["decelerator.opening.stages[2].skipped", "decelerator.opening.stages[1].fill_constant_to"]
)",
                                           "case.toml", schema);
    const DispersionSampler sampler(d, 5, 64, Sampling::monte_carlo);
    int on = 0;
    for (std::uint64_t i = 0; i < 64; ++i) {
        const auto v = sampler.values(i);
        apply_values(d, v, schema);
        on += v[0] == 1;
        EXPECT_EQ(schema.flags_.at("decelerator.opening.stages[1].skipped"), v[0] == 1);
        EXPECT_EQ(schema.flags_.at(FakeSchema::kSkipped), v[0] == 1);
        EXPECT_EQ(schema.flags_.at(FakeSchema::kFillTo), v[0] == 1);  // though nominally peak
    }
    EXPECT_GT(on, 0);
    EXPECT_LT(on, 64);

    const std::string flag =
        "[dispersions.\"decelerator.opening.stages[1].skipped\"]\ndistribution = "
        "\"bernoulli\"\nprobability = 0.5\n";
    EXPECT_EQ(one_problem(flag + "also = [\"initial.velocity\"]\n"),
              "case.toml:line 4:field dispersions.decelerator.opening.stages[1].skipped.also: "
              "expected an input of the same kind and dimension as decelerator.opening.stages[1]."
              "skipped (a flag), found initial.velocity (m/s)");
    EXPECT_EQ(one_problem("[dispersions.\"initial.velocity\"]\ndistribution = \"normal\"\n"
                          "sigma = 1\nalso = [\"decelerator.opening.stages[1].skipped\"]\n"),
              "case.toml:line 4:field dispersions.initial.velocity.also: expected an input of the "
              "same kind and dimension as initial.velocity (m/s), found "
              "decelerator.opening.stages[1].skipped (a flag)");
    // A linked flag the case cannot run with set.
    EXPECT_EQ(one_problem(flag + "also = [\"decelerator.opening.stages[3].skipped\"]\n"),
              "case.toml:line 4:field dispersions.decelerator.opening.stages[1].skipped.also "
              "decelerator.opening.stages[3].skipped: expected probability = 0 (the case cannot "
              "run with decelerator.opening.stages[3].skipped = true: expected the last stage "
              "(full open) not skipped), found 0.5");
    EXPECT_NE(one_problem(flag + "also = [\"decelerator.opening.stages[1].skipped\"]\n")
                  .find("expected an input not dispersed otherwise"),
              std::string::npos);
    EXPECT_NE(one_problem(flag + "also = [\"decelerator.opening.stages[2].skipped\", "
                                 "\"decelerator.opening.stages[2].skipped\"]\n")
                  .find("expected an input not dispersed otherwise"),
              std::string::npos);
}
