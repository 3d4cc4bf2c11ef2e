// `paraload schema [--json|--markdown]`: the input schema as the command
// prints it.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "paraload/input/schema.hpp"

namespace paraload {
namespace {

namespace fs = std::filesystem;

struct Output {
    int status;
    std::string out;
};

Output run(const std::string& args) {
    const fs::path file =
        fs::temp_directory_path() / ("paraload-schema-" + std::to_string(::getpid()) + ".txt");
    const std::string cmd =
        std::string(PARALOAD_EXECUTABLE) + " " + args + " >" + file.string() + " 2>&1";
    const int raw = std::system(cmd.c_str());
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    fs::remove(file);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}

TEST(SchemaCommand, TextListsEveryInputWithItsRangeAndUnits) {
    const Output o = run("schema");
    ASSERT_EQ(o.status, 0) << o.out;
    for (const InputRow& r : input_schema()) {
        EXPECT_NE(o.out.find(std::string(r.path) + " "), std::string::npos) << r.path;
        if (r.kind != InputKind::text) {
            EXPECT_NE(o.out.find(range_text(r)), std::string::npos) << r.path;
        }
    }
    EXPECT_NE(o.out.find("initial.altitude"), std::string::npos);
    EXPECT_NE(o.out.find("[-5000, 700000] m [m, ft, in, km or mm]"), std::string::npos) << o.out;
}

TEST(SchemaCommand, JsonIsOneObjectPerRow) {
    const Output o = run("schema --json");
    ASSERT_EQ(o.status, 0) << o.out;
    const auto j = nlohmann::json::parse(o.out);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), input_schema().size());
    for (std::size_t i = 0; i < j.size(); ++i) {
        const InputRow& r = input_schema()[i];
        EXPECT_EQ(j[i]["path"], std::string(r.path));
        EXPECT_EQ(j[i]["fortran"], std::string(r.fortran));
        EXPECT_EQ(j[i]["kind"], std::string(kind_name(r.kind)));
        EXPECT_EQ(j[i]["required"], r.required());
        EXPECT_EQ(j[i]["doc"], std::string(r.doc));
        if (r.kind != InputKind::text) {
            EXPECT_EQ(j[i]["low"].get<double>(), r.low);
            EXPECT_EQ(j[i]["high"].get<double>(), r.high);
            EXPECT_EQ(j[i]["range_reason"], std::string(r.range_reason));
        }
    }
    // The opening's rows carry their table; a stage's, a repeated one.
    for (const auto& row : j) {
        const std::string path = row["path"];
        if (!path.starts_with("decelerator.opening.")) {
            EXPECT_FALSE(row.contains("table")) << path;
            continue;
        }
        EXPECT_EQ(row["deck"], "not in a deck") << path;
        const bool stage = path.starts_with("decelerator.opening.stages[k].");
        EXPECT_EQ(row["table"], stage ? "decelerator.opening.stages" : "decelerator.opening");
        EXPECT_EQ(row["repeated"], stage) << path;
    }
    const auto& mp = j[17];
    EXPECT_EQ(mp["path"], "decelerator.mass");
    EXPECT_EQ(mp["deck"], "run card 6, field 2");
    EXPECT_EQ(mp["units"], "kg, lbm or slug");
}

TEST(SchemaCommand, MarkdownIsTheDocumentsTables) {
    const Output o = run("schema --markdown");
    ASSERT_EQ(o.status, 0);
    EXPECT_EQ(o.out, schema_markdown());
}

}  // namespace
}  // namespace paraload
