#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "paraload/study/random_stream.hpp"
#include "paraload/study/report_writers.hpp"
#include "paraload/study/study_report.hpp"
#include "paraload/study/study_store.hpp"
#include "study_temp_dir.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

// Each test's own folder (study_temp_dir.hpp).
struct TempDir : StudyTempDir {
    TempDir() : StudyTempDir("paraload_report") {}
};

constexpr std::uint64_t kCases = 2000;
constexpr std::uint64_t kSeed = 20261218;

// Output 0 is Exp(1) by its quantile function from the case's uniform u;
// input "u" is u itself (a monotone input: Spearman 1), input "minus_u" is
// -u (Spearman -1), input "noise" an independent uniform. Every 97th case
// fails, its outputs NaN.
double exp_quantile(double u) {
    return -std::log1p(-u);
}

void build_study(const std::string& path) {
    StudyInfo info;
    info.case_text = "[initial]\nvelocity = \"300 kt\" # <b>&</b>\n";
    info.options = R"({"threads":2})";
    info.version = "0.1.0";
    info.seed = kSeed;
    info.case_count = kCases;
    info.sampling = "mc";
    info.inputs = {"noise", "u", "minus_u"};
    info.outputs = {"end_time_s", "peak_tension_N"};
    StudyStore store(path, info, 128);
    for (std::uint64_t i = 0; i < kCases; ++i) {
        CaseRow row;
        row.case_index = i;
        const double u = case_uniform(kSeed, i, 0), noise = case_uniform(kSeed, i, 1);
        row.inputs = {noise, u, -u};
        row.outputs = {10 + noise, exp_quantile(u)};
        if (i % 97 == 5) {
            row.status = i % 2 ? CaseStatus::numerical_failure : CaseStatus::failed;
            row.message = "case " + std::to_string(i) + " <failed> & \"stopped\"";
            row.outputs.assign(2, std::nan(""));
        }
        store.add(row);
    }
}

std::vector<double> expected_tensions() {
    std::vector<double> v;
    for (std::uint64_t i = 0; i < kCases; ++i)
        if (i % 97 != 5) v.push_back(exp_quantile(case_uniform(kSeed, i, 0)));
    return v;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Every element opened is closed in order (HTML's void elements and
// self-closed SVG elements aside); comments, the doctype and the XML
// declaration skipped. Returns "" or the first problem.
std::string tag_balance_problem(const std::string& html) {
    static const std::vector<std::string> void_elements{
        "meta", "br", "hr", "img", "input", "link", "wbr", "col", "area", "base", "source"};
    std::vector<std::string> open;
    for (std::size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at + 1)) {
        if (html.compare(at, 4, "<!--") == 0) {
            at = html.find("-->", at);
            if (at == std::string::npos) return "an unclosed comment";
            continue;
        }
        if (html.compare(at, 2, "<!") == 0 || html.compare(at, 2, "<?") == 0) continue;
        const std::size_t end = html.find('>', at);
        if (end == std::string::npos) return "an unclosed tag at " + std::to_string(at);
        std::string tag = html.substr(at + 1, end - at - 1);
        const bool closing = !tag.empty() && tag[0] == '/';
        const bool self_closed = !tag.empty() && tag.back() == '/';
        if (closing) tag = tag.substr(1);
        const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
        if (name.empty()) return "an empty tag at " + std::to_string(at);
        if (closing) {
            if (open.empty() || open.back() != name)
                return "</" + name + "> closes <" + (open.empty() ? "nothing" : open.back()) + ">";
            open.pop_back();
        } else if (!self_closed && std::find(void_elements.begin(), void_elements.end(), name) ==
                                       void_elements.end()) {
            open.push_back(name);
        }
        at = end;
    }
    return open.empty() ? "" : "<" + open.back() + "> never closed";
}

}  // namespace

TEST(StudyReport, StatisticsOfAKnownDistribution) {
    TempDir dir;
    const std::string db = dir.file("study.db");
    build_study(db);
    const StudyReport r = make_report(db);

    EXPECT_EQ(r.case_rows, kCases);
    const std::uint64_t failures = (kCases - 5 + 96) / 97;
    EXPECT_EQ(r.failed_cases + r.numerical_failures, failures);
    EXPECT_EQ(r.ok_cases, kCases - failures);
    ASSERT_EQ(r.outputs.size(), 2u);
    const OutputReport& t = r.outputs[1];
    EXPECT_EQ(t.name, "peak_tension_N");

    std::vector<double> v = expected_tensions();
    const SampleSummary s = summarize(v);  // in case order, as the report sums
    std::sort(v.begin(), v.end());
    EXPECT_EQ(t.summary.count, v.size());
    EXPECT_DOUBLE_EQ(t.summary.mean, s.mean);
    EXPECT_DOUBLE_EQ(t.summary.sigma, s.sigma);
    EXPECT_EQ(t.summary.min, v.front());
    EXPECT_EQ(t.summary.max, v.back());
    // Exp(1): mean 1 and sigma 1, within a few standard errors (1/sqrt(n) = 0.023).
    EXPECT_NEAR(t.summary.mean, 1.0, 0.08);
    EXPECT_NEAR(t.summary.sigma, 1.0, 0.12);

    ASSERT_EQ(t.percentiles.size(), 5u);
    for (const PercentileEstimate& e : t.percentiles) {
        EXPECT_EQ(e.value, percentile(v, e.p));
        EXPECT_EQ(e.confidence, 0.90);
        ASSERT_TRUE(e.upper.has_value()) << e.p;
        ASSERT_TRUE(e.lower.has_value()) << e.p;
        EXPECT_EQ(*e.upper, v[*upper_bound_rank(v.size(), e.p, 0.9) - 1]);
        EXPECT_EQ(*e.lower, v[*lower_bound_rank(v.size(), e.p, 0.9) - 1]);
        EXPECT_LE(*e.lower, e.value);
        EXPECT_GE(*e.upper, e.value);
    }
    // At 99.9 % each, the bounds bracket Exp(1)'s true quantiles (each of the
    // ten bounds misses with probability at most 0.1 %; at 90 % one of ten
    // would miss more often than not, so the coverage is checked below).
    ReportOptions sure;
    sure.confidence = 0.999;
    const StudyReport wide = make_report(db, sure);
    for (const PercentileEstimate& e : wide.outputs[1].percentiles) {
        const double truth = exp_quantile(e.p);
        if (e.lower) {
            EXPECT_LE(*e.lower, truth) << "p = " << e.p;
        }
        if (e.upper) {
            EXPECT_GE(*e.upper, truth) << "p = " << e.p;
        }
    }
    EXPECT_EQ(t.percentiles[4].cases_needed, 1705u);
    EXPECT_EQ(r.requirement.cases_needed, 1705u);
    EXPECT_EQ(r.requirement.cases_available, v.size());
    EXPECT_TRUE(r.requirement.enough);

    // Sensitivities: monotone inputs +-1 exactly, the independent one small.
    ASSERT_EQ(t.spearman.size(), 3u);
    EXPECT_NEAR(t.spearman[1], 1.0, 1e-12);
    EXPECT_NEAR(t.spearman[2], -1.0, 1e-12);
    EXPECT_LT(std::abs(t.spearman[0]), 0.08);  // 3.5 / sqrt(n)
    EXPECT_NEAR(r.outputs[0].spearman[0], 1.0, 1e-12);

    // Histogram and CDF account for every value.
    std::uint64_t binned = 0;
    for (const HistogramBin& b : t.histogram) binned += b.count;
    EXPECT_EQ(binned, v.size());
    ASSERT_FALSE(t.cdf.empty());
    EXPECT_EQ(t.cdf.front().value, v.front());
    EXPECT_EQ(t.cdf.back().value, v.back());
    EXPECT_EQ(t.cdf.back().probability, 1.0);
}

TEST(StudyReport, BoundsCoverTheTrueQuantileAtTheirConfidence) {
    // 60 studies of 200 Exp(1) cases: the 90 % upper bound of the 90th
    // percentile and the 90 % lower bound of the median must each hold in
    // at least 90 % of them in expectation; 47 of 60 is three standard
    // deviations (3 x 3.9 %) below.
    TempDir dir;
    int upper_held = 0, lower_held = 0;
    StudyInfo info;
    info.version = "0.1.0";
    info.case_count = 200;
    info.sampling = std::string("mc");
    info.inputs = {"u"};
    info.outputs = {"y"};
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const std::string db = dir.file("s" + std::to_string(seed) + ".db");
        info.seed = seed;
        {
            StudyStore store(db, info, 200);
            for (std::uint64_t i = 0; i < 200; ++i) {
                const double u = case_uniform(seed, i, 0);
                store.add({i, CaseStatus::ok, "", {u}, {exp_quantile(u)}});
            }
        }
        ReportOptions o;
        o.percentiles = {0.5, 0.9};
        const StudyReport r = make_report(db, o);
        upper_held += *r.outputs[0].percentiles[1].upper >= exp_quantile(0.9);
        lower_held += *r.outputs[0].percentiles[0].lower <= exp_quantile(0.5);
    }
    EXPECT_GE(upper_held, 47);
    EXPECT_GE(lower_held, 47);
}

TEST(StudyReport, OutputsReadInPassesGiveTheSameReport) {
    TempDir dir;
    const std::string db = dir.file("study.db");
    build_study(db);
    ReportOptions small;
    small.output_memory = 1;  // one output column per pass over the store
    const auto one = report_json(make_report(db)), passes = report_json(make_report(db, small));
    EXPECT_EQ(one.dump(), passes.dump());
}

TEST(StudyReport, WorstAndFailedCases) {
    TempDir dir;
    const std::string db = dir.file("study.db");
    build_study(db);
    ReportOptions o;
    o.worst_count = 5;
    const StudyReport r = make_report(db, o);
    EXPECT_EQ(r.worst_output, "peak_tension_N");  // the default when present
    ASSERT_EQ(r.worst.size(), 5u);
    std::vector<double> v = expected_tensions();
    std::sort(v.rbegin(), v.rend());
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_EQ(r.worst[k].value, v[k]);
        const double u = case_uniform(kSeed, r.worst[k].case_index, 0);
        ASSERT_EQ(r.worst[k].inputs.size(), 3u);
        EXPECT_EQ(r.worst[k].inputs[1], u);
        EXPECT_EQ(exp_quantile(u), r.worst[k].value);
    }
    ASSERT_FALSE(r.failed.empty());
    EXPECT_EQ(r.failed.front().case_index, 5u);
    EXPECT_EQ(r.failed.front().status, CaseStatus::numerical_failure);
    EXPECT_EQ(r.failed.front().message, "case 5 <failed> & \"stopped\"");
    EXPECT_EQ(r.failed[1].case_index, 102u);
    EXPECT_EQ(r.failed[1].status, CaseStatus::failed);

    o.worst_output = "end_time_s";
    EXPECT_EQ(make_report(db, o).worst_output, "end_time_s");
    o.worst_output = "no_such_output";
    EXPECT_THROW(make_report(db, o), std::invalid_argument);
    o.worst_output = "";
    o.confidence = 1.0;
    EXPECT_THROW(make_report(db, o), std::invalid_argument);
}

TEST(StudyReport, TooFewCasesSaySo) {
    TempDir dir;
    const std::string db = dir.file("small.db");
    StudyInfo info;
    info.version = "0.1.0";
    info.case_count = 50;
    info.sampling = "lhs";
    info.inputs = {"x"};
    info.outputs = {"y"};
    {
        StudyStore store(db, info);
        for (std::uint64_t i = 0; i < 50; ++i)
            store.add({i, CaseStatus::ok, "", {double(i)}, {double(i * i)}});
    }
    const StudyReport r = make_report(db);
    EXPECT_EQ(r.worst_output, "y");  // no peak tension: the first output
    EXPECT_FALSE(r.requirement.enough);
    EXPECT_EQ(r.requirement.cases_available, 50u);
    EXPECT_FALSE(r.outputs[0].percentiles[4].upper.has_value());  // 50 < 1705
    EXPECT_TRUE(r.outputs[0].percentiles[0].upper.has_value());
    EXPECT_EQ(r.outputs[0].spearman[0], 1.0);
    const auto j = report_json(r);
    EXPECT_TRUE(j["outputs"][0]["percentiles"][4]["upper_bound"].is_null());
    EXPECT_FALSE(j["requirement"]["enough"].get<bool>());
}

TEST(StudyReport, NotAStudyIsRefused) {
    TempDir dir;
    std::ofstream(dir.file("junk.db")) << "not a database";
    EXPECT_THROW(make_report(dir.file("junk.db")), StudyStoreError);
}

TEST(StudyReportFiles, JsonHtmlAndFigures) {
    TempDir dir;
    const std::string db = dir.file("study.db");
    build_study(db);
    const StudyReport r = make_report(db);
    const fs::path out = dir.path() / "report";
    const auto written = write_report(r, out);
    ASSERT_TRUE(fs::exists(out / "report.json"));
    ASSERT_TRUE(fs::exists(out / "report.html"));
    for (const ReportFigure& f : report_figures(r))
        for (const char* ext : {".svg", ".png"})
            EXPECT_GT(fs::file_size(out / "figures" / (f.stem + ext)), 0u) << f.stem << ext;
    EXPECT_EQ(report_figures(r).size(), 6u);           // two outputs x histogram, CDF, tornado
    for (const auto& e : fs::directory_iterator(out))  // no scratch folder left
        EXPECT_EQ(e.path().filename().string().rfind(".report-", 0), std::string::npos);

    const auto j = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(j["study"]["seed"].get<std::uint64_t>(), kSeed);
    EXPECT_EQ(j["study"]["case_count"].get<std::uint64_t>(), kCases);
    EXPECT_EQ(j["study"]["sampling"], "mc");
    EXPECT_EQ(j["cases"]["rows"].get<std::uint64_t>(), kCases);
    EXPECT_EQ(j["confidence"].get<double>(), 0.9);
    EXPECT_EQ(j["requirement"]["cases_needed"].get<std::size_t>(), 1705u);
    const auto& t = j["outputs"][1];
    EXPECT_EQ(t["name"], "peak_tension_N");
    EXPECT_EQ(t["count"].get<std::size_t>(), r.outputs[1].summary.count);
    EXPECT_EQ(t["mean"].get<double>(), r.outputs[1].summary.mean);
    EXPECT_EQ(t["sigma"].get<double>(), r.outputs[1].summary.sigma);
    EXPECT_EQ(t["max"].get<double>(), r.outputs[1].summary.max);
    ASSERT_EQ(t["percentiles"].size(), 5u);
    EXPECT_EQ(t["percentiles"][4]["name"], "P99.865");
    EXPECT_EQ(t["percentiles"][4]["upper_bound"].get<double>(), *r.outputs[1].percentiles[4].upper);
    EXPECT_EQ(t["spearman"]["u"].get<double>(), r.outputs[1].spearman[1]);
    EXPECT_EQ(j["worst_cases"].size(), 10u);
    EXPECT_EQ(j["worst_cases"][0]["value"].get<double>(), r.outputs[1].summary.max);
    EXPECT_TRUE(j["worst_cases"][0]["inputs"].contains("minus_u"));
    EXPECT_EQ(j["failed_cases"][0]["status"], "numerical_failure");
    EXPECT_EQ(j["failed_cases"][0]["message"], "case 5 <failed> & \"stopped\"");

    const std::string html = slurp(out / "report.html");
    EXPECT_EQ(tag_balance_problem(html), "");
    // Self-contained: no scripts, no external resources or links.
    for (const char* bad :
         {"<script", "<link", "src=", "href=\"http", "href='http", "@import", "url(http"})
        EXPECT_EQ(html.find(bad), std::string::npos) << bad;
    EXPECT_EQ(html.find("<?xml"), std::string::npos);
    EXPECT_EQ(html.find("<!DOCTYPE svg"), std::string::npos);
    EXPECT_NE(html.find("<svg"), std::string::npos);
    // The study's texts escaped.
    EXPECT_NE(html.find("case 5 &lt;failed&gt; &amp; &quot;stopped&quot;"), std::string::npos);
    EXPECT_EQ(html.find("<failed>"), std::string::npos);
    EXPECT_NE(html.find("# &lt;b&gt;&amp;&lt;/b&gt;"), std::string::npos);
    EXPECT_NE(html.find("<details><summary>Case file</summary>"), std::string::npos);
    EXPECT_NE(html.find("1705"), std::string::npos);
}

TEST(StudyReportFiles, HostileNamesReachGnuplotAndHtmlQuoted) {
    // A report made in memory, with an output and inputs named with quotes,
    // a backslash, a newline and markup: gnuplot must draw it and the page
    // must escape it.
    StudyReport r;
    r.source = "/tmp/it's <a> \"study\".db";
    r.info.version = "0.1.0";
    r.info.case_count = 20;
    r.info.sampling = "mc";
    r.info.inputs = {"in'put\\one", "<b>two</b>\n\"three\""};
    r.info.outputs = {"out'put\n`x`"};
    r.info.case_text = "</pre><script>alert('x')</script>";
    OutputReport o;
    o.name = r.info.outputs[0];
    std::vector<double> v;
    for (int i = 0; i < 20; ++i) v.push_back(i * 0.5);
    o.summary = summarize(v);
    for (double p : {0.5, 0.9}) o.percentiles.push_back(estimate_percentile(v, p, 0.9));
    o.histogram = histogram(v);
    o.cdf = empirical_cdf(v, 100);
    o.spearman = {0.5, -0.25};
    r.outputs.push_back(o);
    r.worst_output = o.name;
    r.worst.push_back({3, 9.5, {1, 2}});
    r.failed.push_back({4, CaseStatus::failed, "bad <input> 'x'", {}});
    r.failed_cases = 1;

    const std::string script = figure_script(r, 0);
    EXPECT_NE(script.find("'out''put `x`'"), std::string::npos);
    EXPECT_NE(script.find("'in''put\\one'"), std::string::npos);

    TempDir dir;
    write_report(r, dir.path());
    const std::string html = slurp(dir.path() / "report.html");
    EXPECT_EQ(tag_balance_problem(html), "");
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_NE(html.find("&lt;/pre&gt;&lt;script&gt;"), std::string::npos);
    EXPECT_NE(html.find("bad &lt;input&gt; &#39;x&#39;"), std::string::npos);
    EXPECT_NE(html.find("it&#39;s &lt;a&gt;"), std::string::npos);
}

TEST(StudyReportFiles, UnwritableFolderLeavesNothing) {
    TempDir dir;
    const fs::path blocker = dir.path() / "a_file";
    std::ofstream(blocker) << "x";
    StudyReport r;
    r.info.version = "0.1.0";
    EXPECT_THROW(write_report(r, blocker / "report"), ReportWriteError);
    EXPECT_THROW(write_report(r, blocker), ReportWriteError);
}

TEST(StudyReportFiles, MissingGnuplotLeavesNoFinalFiles) {
    TempDir dir;
    const std::string db = dir.file("study.db");
    build_study(db);
    const StudyReport r = make_report(db);
    const fs::path out = dir.path() / "report";
    EXPECT_THROW(write_report(r, out, "/nonexistent/gnuplot"), ReportWriteError);
    EXPECT_FALSE(fs::exists(out / "report.html"));
    EXPECT_FALSE(fs::exists(out / "report.json"));
    EXPECT_FALSE(fs::exists(out / "figures"));
    ASSERT_TRUE(fs::exists(out));
    EXPECT_TRUE(fs::is_empty(out));  // the scratch folder removed
}

TEST(StudyReportHistogram, EveryValueInABin) {
    std::vector<double> v{1, 1, 1};
    auto h = histogram(v);
    ASSERT_EQ(h.size(), 1u);
    EXPECT_EQ(h[0].count, 3u);
    v = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 100};
    h = histogram(v);
    EXPECT_GE(h.size(), 10u);
    EXPECT_LE(h.size(), 60u);
    EXPECT_EQ(h.back().upper, 100);
    EXPECT_EQ(h.back().count, 1u);
    std::uint64_t total = 0;
    for (const auto& b : h) total += b.count;
    EXPECT_EQ(total, v.size());
    EXPECT_TRUE(histogram(std::vector<double>{}).empty());
}

TEST(StudyReport, SpearmanOverTheCasesWithValues) {
    // Output "b" lacks a value in some cases and input "x" in one: each
    // correlation is Spearman's over the pairs with both values.
    TempDir dir;
    const std::string db = dir.file("gaps.db");
    StudyInfo info;
    info.version = "0.1.0";
    info.case_count = 300;
    info.sampling = "mc";
    info.inputs = {"x", "z"};
    info.outputs = {"a", "b"};
    std::vector<double> xs, zs, as, bs;
    {
        StudyStore store(db, info);
        for (std::uint64_t i = 0; i < 300; ++i) {
            const double x = i == 7 ? std::nan("") : case_uniform(3, i, 0);
            const double z = case_uniform(3, i, 1);
            const double a = z + 0.3 * case_uniform(3, i, 2);
            const double b = i % 10 == 3 ? std::nan("") : z * z - 0.5 * case_uniform(3, i, 3);
            xs.push_back(x), zs.push_back(z), as.push_back(a), bs.push_back(b);
            store.add({i, CaseStatus::ok, "", {x, z}, {a, b}});
        }
    }
    const auto expected = [](const std::vector<double>& in, const std::vector<double>& out) {
        std::vector<double> x, y;
        for (std::size_t k = 0; k < in.size(); ++k)
            if (std::isfinite(in[k]) && std::isfinite(out[k]))
                x.push_back(in[k]), y.push_back(out[k]);
        return spearman(x, y);
    };
    const StudyReport r = make_report(db);
    EXPECT_NEAR(r.outputs[0].spearman[0], expected(xs, as), 1e-14);
    EXPECT_NEAR(r.outputs[0].spearman[1], expected(zs, as), 1e-14);
    EXPECT_NEAR(r.outputs[1].spearman[0], expected(xs, bs), 1e-14);
    EXPECT_NEAR(r.outputs[1].spearman[1], expected(zs, bs), 1e-14);
    EXPECT_GT(r.outputs[0].spearman[1], 0.8);
    EXPECT_EQ(r.outputs[1].summary.count, 270u);
}
