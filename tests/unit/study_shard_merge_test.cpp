// paraload disperse --shard k/K and paraload merge as commands: the shards'
// merged `cases` table equals the unsharded study's row for row and bit for
// bit (compared with SQLite's own queries and double by double), and what
// cannot be merged is refused with nothing written.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "paraload/study/study_driver.hpp"
#include "paraload/study/study_store.hpp"
#include "study_temp_dir.hpp"

using namespace paraload::study;
namespace fs = std::filesystem;

namespace {

const std::string example = std::string(PARALOAD_TEST_DATA) + "/../examples/sample_dispersion.toml";

struct Outcome {
    int status;
    std::string err;
};

Outcome run_paraload(const StudyTempDir& dir, const std::string& arguments) {
    const std::string err = dir.file("stderr.txt");
    const std::string command =
        std::string(PARALOAD_EXECUTABLE) + " " + arguments + " >/dev/null 2>" + err;
    const int status = std::system(command.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// One integer from an SQL query over `main` with `other` attached as `w`.
std::int64_t query(const std::string& main, const std::string& other, const std::string& sql) {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open_v2(main.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    std::int64_t value = -1;
    const std::string attach = "ATTACH DATABASE '" + other + "' AS w";
    EXPECT_EQ(sqlite3_exec(db, attach.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db) << " in " << sql;
    if (s && sqlite3_step(s) == SQLITE_ROW) value = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    sqlite3_close(db);
    return value;
}

// The tables of `a` and `b` equal row for row: every column's value and
// storage type, by SQLite's queries, then every double's bits.
void expect_same_tables(const std::string& a, const std::string& b) {
    EXPECT_EQ(query(a, b, "SELECT count(*) FROM main.cases"),
              query(a, b, "SELECT count(*) FROM w.cases"));
    EXPECT_EQ(query(a, b,
                    "SELECT count(*) FROM (SELECT * FROM main.cases EXCEPT SELECT * FROM "
                    "w.cases)"),
              0);
    EXPECT_EQ(query(a, b,
                    "SELECT count(*) FROM (SELECT * FROM w.cases EXCEPT SELECT * FROM "
                    "main.cases)"),
              0);
    EXPECT_EQ(query(a, b,
                    "SELECT count(*) FROM (SELECT * FROM main.study EXCEPT SELECT * FROM "
                    "w.study)"),
              0);
    const StudyInfo info = read_study_info(a);
    std::string types =
        "SELECT count(*) FROM main.cases x JOIN w.cases y USING (case_index) WHERE 0";
    for (const auto* list : {&info.inputs, &info.outputs})
        for (const std::string& c : *list)
            types += " OR typeof(x.\"" + c + "\") IS NOT typeof(y.\"" + c + "\") OR x.\"" + c +
                     "\" IS NOT y.\"" + c + "\"";
    EXPECT_EQ(query(a, b, types + " OR x.status IS NOT y.status OR x.message IS NOT y.message"), 0);

    const auto x = read_cases(a), y = read_cases(b);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_TRUE(x[i].identical(y[i])) << "case " << i;
}

}  // namespace

TEST(StudyShardMerge, ThreeShardsMergedEqualTheWholeStudyBitForBit) {
    StudyTempDir dir("paraload_study_shards");
    const std::string whole = dir.file("whole.db"), merged = dir.file("merged.db");
    const std::uint64_t n = 31;  // not a multiple of 3: slices of 10 and 11
    const std::string common = "disperse " + example + " -n " + std::to_string(n) + " -q";
    ASSERT_EQ(run_paraload(dir, common + " -o " + whole).status, 0);
    std::string shards;
    for (int k = 1; k <= 3; ++k) {
        const std::string shard = dir.file("s" + std::to_string(k) + ".db");
        // The thread count is not part of the study, so neither of a shard.
        const Outcome o =
            run_paraload(dir, common + " --shard " + std::to_string(k) + "/3 --threads " +
                                  std::to_string(k == 2 ? 2 : 1) + " -o " + shard);
        ASSERT_EQ(o.status, 0) << o.err;
        const StudyInfo info = read_study_info(shard);
        EXPECT_EQ(info.shard, std::to_string(k) + "/3");
        EXPECT_EQ(info.case_count, n);
        const auto [begin, end] = shard_range(k, 3, n);
        const auto rows = read_cases(shard);
        ASSERT_EQ(rows.size(), end - begin);
        EXPECT_EQ(rows.front().case_index, begin);
        EXPECT_EQ(rows.back().case_index, end - 1);
        shards += " " + shard;
    }
    // In another order than the slices'.
    const std::string reordered =
        " " + dir.file("s3.db") + " " + dir.file("s1.db") + " " + dir.file("s2.db");
    const Outcome o = run_paraload(dir, "merge" + reordered + " -o " + merged);
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find(std::to_string(n) + " of " + std::to_string(n) + " cases"),
              std::string::npos)
        << o.err;
    EXPECT_EQ(read_study_info(merged).shard, "");
    expect_same_tables(merged, whole);
    // Nothing of the merge's temporaries is left beside it.
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename().string().find(".merging."), std::string::npos) << e.path();

    // The merged study is the whole study: disperse on it has nothing to do.
    ASSERT_EQ(run_paraload(dir, common + " -o " + merged).status, 0);
    expect_same_tables(merged, whole);
    // And the report reads it.
    EXPECT_EQ(run_paraload(dir, "report " + merged + " -q -o " + dir.file("report")).status, 0);
}

TEST(StudyShardMerge, AMergeOfSomeShardsIsCompletedByDisperse) {
    StudyTempDir dir("paraload_study_shards");
    const std::string common = "disperse " + example + " -n 20 -q";
    const std::string whole = dir.file("whole.db"), part = dir.file("part.db");
    ASSERT_EQ(run_paraload(dir, common + " -o " + whole).status, 0);
    ASSERT_EQ(run_paraload(dir, common + " --shard 1/3 -o " + dir.file("a.db")).status, 0);
    ASSERT_EQ(run_paraload(dir, common + " --shard 3/3 -o " + dir.file("c.db")).status, 0);
    const Outcome o =
        run_paraload(dir, "merge " + dir.file("a.db") + " " + dir.file("c.db") + " -o " + part);
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.err.find("warning"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("shards not given: 2/3"), std::string::npos) << o.err;
    EXPECT_EQ(read_cases(part).size(), 20u - 7u);  // shard 2/3 is cases 6 to 13
    ASSERT_EQ(run_paraload(dir, common + " -o " + part).status, 0);
    expect_same_tables(part, whole);
}

TEST(StudyShardMerge, WhatCannotBeMergedIsRefusedWithNothingWritten) {
    StudyTempDir dir("paraload_study_shards");
    const std::string common = "disperse " + example + " -n 10 -q";
    const std::string a = dir.file("a.db"), b = dir.file("b.db"), out = dir.file("out.db");
    ASSERT_EQ(run_paraload(dir, common + " --shard 1/2 -o " + a).status, 0);
    ASSERT_EQ(run_paraload(dir, common + " --shard 2/2 -o " + b).status, 0);

    // Another study (another seed): refused naming the difference.
    const std::string other = dir.file("other.db");
    ASSERT_EQ(run_paraload(dir, common + " --seed 5 --shard 2/2 -o " + other).status, 0);
    Outcome o = run_paraload(dir, "merge " + a + " " + other + " -o " + out);
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("another study"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("seed"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));

    // Cases in two databases: the whole study holds shard 1/2's.
    const std::string whole = dir.file("whole.db");
    ASSERT_EQ(run_paraload(dir, common + " -o " + whole).status, 0);
    o = run_paraload(dir, "merge " + a + " " + whole + " -o " + out);
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("in another shard too"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));

    // One shard twice, by another name for the same file.
    o = run_paraload(dir, "merge " + a + " " + dir.path().string() + "/./a.db -o " + out);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("the same file"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out));

    // The output is a shard (or a link to one): refused before anything.
    const auto before = read_cases(a);
    fs::create_symlink(a, dir.file("link.db"));
    for (const std::string& target : {a, dir.file("link.db")}) {
        o = run_paraload(dir, "merge " + a + " " + b + " -o " + target);
        EXPECT_EQ(o.status, 2) << target;
        EXPECT_NE(o.err.find("refusing to overwrite"), std::string::npos) << o.err;
    }
    const auto after = read_cases(a);
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i) EXPECT_TRUE(after[i].identical(before[i]));

    // An existing output, even one that is no study: left as it is.
    { std::ofstream(out) << "keep me\n"; }
    o = run_paraload(dir, "merge " + a + " " + b + " -o " + out);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("exists already"), std::string::npos) << o.err;
    std::ifstream kept(out);
    std::string line;
    std::getline(kept, line);
    EXPECT_EQ(line, "keep me");

    // A file that is not a study, and a missing one.
    const std::string text = dir.file("text.db");
    { std::ofstream(text) << "not a database\n"; }
    const std::string fresh = dir.file("fresh.db");
    o = run_paraload(dir, "merge " + a + " " + text + " -o " + fresh);
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find(text), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(fresh));
    o = run_paraload(dir, "merge " + a + " " + dir.file("missing.db") + " -o " + fresh);
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("no such file"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(fresh));
}

TEST(StudyShardMerge, AMalformedShardIsRefusedAsAUsageError) {
    StudyTempDir dir("paraload_study_shards");
    const std::string db = dir.file("s.db");
    for (const char* bad : {"0/3", "4/3", "1/0", "0/0", "a/3", "3", "-1/3", "1/3/4", "1.5/3", "/3",
                            "2/", "99999999999999999999/3"}) {
        const Outcome o =
            run_paraload(dir, "disperse " + example + " -n 10 -q --shard '" + bad + "' -o " + db);
        EXPECT_EQ(o.status, 2) << bad;
        EXPECT_NE(o.err.find("--shard"), std::string::npos) << bad << ": " << o.err;
        EXPECT_NE(o.err.find("1 <= k <= K"), std::string::npos) << bad << ": " << o.err;
        EXPECT_FALSE(fs::exists(db)) << bad;
    }
    // A shard database resumed as another shard, or as the whole study.
    ASSERT_EQ(run_paraload(dir, "disperse " + example + " -n 10 -q --shard 1/2 -o " + db).status,
              0);
    Outcome o = run_paraload(dir, "disperse " + example + " -n 10 -q --shard 2/2 -o " + db);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("shard \"1/2\" against \"2/2\""), std::string::npos) << o.err;
    o = run_paraload(dir, "disperse " + example + " -n 10 -q -o " + db);
    EXPECT_EQ(o.status, 2);
    EXPECT_EQ(read_cases(db).size(), 5u);
    // More shards than cases: the empty slices are empty studies, and merge well.
    std::string all;
    for (int k = 1; k <= 4; ++k) {
        const std::string s = dir.file("tiny" + std::to_string(k) + ".db");
        ASSERT_EQ(run_paraload(dir, "disperse " + example + " -n 2 -q --shard " +
                                        std::to_string(k) + "/4 -o " + s)
                      .status,
                  0);
        all += " " + s;
    }
    ASSERT_EQ(run_paraload(dir, "merge" + all + " -o " + dir.file("tiny.db")).status, 0);
    EXPECT_EQ(read_cases(dir.file("tiny.db")).size(), 2u);
}
