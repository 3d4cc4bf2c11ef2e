// paraload report end to end: a study database made with the store API,
// the command's files and exit codes on bad input, and the page rendered by
// headless Chromium (skipped when Chromium is not installed).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "paraload/study/random_stream.hpp"
#include "paraload/study/study_store.hpp"

namespace {

namespace fs = std::filesystem;
using namespace paraload::study;

class ReportCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("paraload-report-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    int run(const std::string& command) {
        const std::string cmd = command + " >" + (dir_ / "stdout.txt").string() + " 2>" +
                                (dir_ / "stderr.txt").string();
        const int raw = std::system(cmd.c_str());
        err_ = slurp(dir_ / "stderr.txt");
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
    int report(const std::string& args) {
        return run(std::string(PARALOAD_EXECUTABLE) + " report " + args);
    }
    static std::string slurp(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // A study of 1 800 cases: a peak tension rising with the deployment
    // speed, falling with the mass, and a few failures.
    void build_study(const std::string& db) {
        StudyInfo info;
        info.case_text =
            "# sample dispersion\n[initial]\nvelocity = \"300 "
            "kt\"\n[dispersions.\"initial.velocity\"]\n"
            "distribution = \"normal\"\nsigma = \"10 kt\"\n";
        info.options = R"({"n":1800,"seed":7,"sampling":"lhs"})";
        info.version = "0.1.0";
        info.seed = 7;
        info.case_count = 1800;
        info.sampling = "lhs";
        info.inputs = {"initial.velocity", "decelerator.mass", "decelerator.inflation.time"};
        info.outputs = {"peak_tension_N", "peak_tension_time_s", "end_time_s"};
        StudyStore store(db, info);
        for (std::uint64_t i = 0; i < 1800; ++i) {
            CaseRow row;
            row.case_index = i;
            const double v = 150 + 5 * case_uniform(7, i, 0);
            const double m = 90 * (1 + 0.03 * (2 * case_uniform(7, i, 1) - 1));
            const double t = 0.5 * (1 + 0.05 * (2 * case_uniform(7, i, 2) - 1));
            row.inputs = {v, m, t};
            const double noise = 1 + 0.01 * (case_uniform(7, i, 3) - 0.5);
            row.outputs = {40 * v * v / std::sqrt(m) * noise, 1.2 + t, 60 + 0.01 * m};
            if (i % 300 == 17) {
                row.status = CaseStatus::numerical_failure;
                row.message = "step size below 1e-12 s at T = 1.23 s";
                row.outputs.assign(3, std::nan(""));
            }
            store.add(row);
        }
    }

    fs::path dir_;
    std::string err_;
};

TEST_F(ReportCli, WritesTheReport) {
    build_study(path("study.db"));
    ASSERT_EQ(report(path("study.db") + " -o " + path("out")), 0) << err_;
    for (const char* f :
         {"report.json", "report.html", "figures/01_peak_tension_N_histogram.svg",
          "figures/01_peak_tension_N_histogram.png", "figures/01_peak_tension_N_cdf.png",
          "figures/01_peak_tension_N_tornado.svg", "figures/01_peak_tension_N.gp"})
        EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
    const auto j = nlohmann::json::parse(slurp(dir_ / "out" / "report.json"));
    EXPECT_EQ(j["cases"]["numerical_failure"].get<int>(), 6);
    EXPECT_EQ(j["worst_output"], "peak_tension_N");
    EXPECT_GT(j["outputs"][0]["spearman"]["initial.velocity"].get<double>(), 0.9);
    EXPECT_LT(j["outputs"][0]["spearman"]["decelerator.mass"].get<double>(), 0);
    EXPECT_TRUE(j["requirement"]["enough"].get<bool>());  // 1 794 >= 1 705
    EXPECT_NE(err_.find("report.html"), std::string::npos) << err_;

    // --confidence changes the bounds; 99 % needs more cases than the study has.
    ASSERT_EQ(report(path("study.db") + " -o " + path("out99") + " --confidence 0.99 -q"), 0)
        << err_;
    const auto j99 = nlohmann::json::parse(slurp(dir_ / "out99" / "report.json"));
    EXPECT_EQ(j99["confidence"].get<double>(), 0.99);
    EXPECT_EQ(j99["requirement"]["cases_needed"].get<int>(), 3409);
    EXPECT_FALSE(j99["requirement"]["enough"].get<bool>());
    EXPECT_GE(j99["outputs"][0]["percentiles"][3]["upper_bound"].get<double>(),
              j["outputs"][0]["percentiles"][3]["upper_bound"].get<double>());
}

TEST_F(ReportCli, BadInputIsRefused) {
    EXPECT_EQ(report(path("missing.db") + " -o " + path("out")), 1);
    EXPECT_NE(err_.find("missing.db"), std::string::npos) << err_;
    EXPECT_NE(err_.find("no such file"), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(dir_ / "out"));

    std::ofstream(path("notes.txt")) << "these are not the cases you are looking for\n";
    EXPECT_EQ(report(path("notes.txt") + " -o " + path("out")), 1);
    EXPECT_NE(err_.find("notes.txt"), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "report.html"));

    build_study(path("study.db"));
    std::ofstream(path("a_file")) << "x";
    EXPECT_EQ(report(path("study.db") + " -o " + path("a_file") + "/out"), 1);
    EXPECT_NE(err_.find("cannot create the report folder"), std::string::npos) << err_;

    EXPECT_EQ(report(path("study.db") + " -o " + path("out") + " --worst nothing"), 2);
    EXPECT_NE(err_.find("no output named 'nothing' (expected one of: peak_tension_N,"),
              std::string::npos)
        << err_;
    EXPECT_EQ(report(path("study.db") + " -o " + path("out") + " --percentile 0"), 2);
    EXPECT_NE(err_.find("percentile must lie strictly between 0 and 1"), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "report.html"));
    EXPECT_EQ(report(path("study.db")), 2);  // -o is required
}

TEST_F(ReportCli, ChromiumRendersThePage) {
    if (std::system("command -v chromium >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "chromium is not installed (Debian package chromium)";
    build_study(path("study.db"));
    ASSERT_EQ(report(path("study.db") + " -o " + path("out") + " -q"), 0) << err_;
    const fs::path png = dir_ / "page.png";
    // Headless Chromium with a profile of its own, so that it does not touch
    // (or wait for) a user's; its chatter goes to stderr.txt.
    const int status =
        run("timeout 120 chromium --headless --no-sandbox --disable-gpu "
            "--user-data-dir=" +
            path("profile") + " --screenshot=" + png.string() + " --window-size=1200,2000 file://" +
            (dir_ / "out" / "report.html").string());
    ASSERT_EQ(status, 0) << err_;
    ASSERT_TRUE(fs::exists(png)) << err_;
    const std::string image = slurp(png);
    ASSERT_GT(image.size(), 20000u);  // a page of text and figures, not a blank one
    EXPECT_EQ(image.substr(1, 3), "PNG");
    // Kept for a look when PARALOAD_REPORT_SCREENSHOT names a file.
    if (const char* keep = std::getenv("PARALOAD_REPORT_SCREENSHOT")) {
        fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
        fs::copy_file(dir_ / "out" / "report.html", std::string(keep) + ".html",
                      fs::copy_options::overwrite_existing);
    }
}

}  // namespace
