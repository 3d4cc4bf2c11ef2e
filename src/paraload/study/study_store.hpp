// The study database (SQLite, WAL): a `study` table of one row (the case
// text, the options, paraload's version, the seed, N, the sampling, the
// input and output columns, the shard) and a `cases` table of one row per
// case: case_index, status ("ok", "failed", "numerical_failure"), message,
// one column per drawn input (named by its schema path), one column per
// summary output.
//
// Rows are buffered and committed in batches, one transaction each: a
// process killed at any moment loses at most the batch in flight, and
// missing() says which cases a re-run must still do. Values are bound as
// doubles into columns without a declared type, so SQLite keeps all 64
// bits (a REAL column would store an integral value as an integer and lose
// the sign of -0.0); NaN, which SQLite cannot store, is NULL, and NULL reads
// back as NaN.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace paraload::study {

class StudyStoreError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct StudyInfo {
    std::string case_text;   // the case file as read
    std::string options;     // the command's options, as text (JSON by convention)
    std::string version;     // paraload's version
    std::uint64_t seed = 0;  // stored as SQLite's signed 64-bit integer, bit for bit
    std::uint64_t case_count = 0;
    std::string sampling;              // "mc", "lhs"
    std::vector<std::string> inputs;   // column names: the schema paths
    std::vector<std::string> outputs;  // column names: the summary's
    std::string shard;                 // "k/K" for a slice, "" for the whole study

    // The first field in which two studies differ ("seed 1 against 2"),
    // "" when they are the same study; the shard is compared only if asked.
    std::string difference(const StudyInfo& other, bool compare_shard = true) const;
};

enum class CaseStatus { ok, failed, numerical_failure };
std::string_view status_name(CaseStatus s);
std::optional<CaseStatus> status_from_name(std::string_view name);

struct CaseRow {
    std::uint64_t case_index = 0;
    CaseStatus status = CaseStatus::ok;
    std::string message;
    std::vector<double> inputs;   // in StudyInfo::inputs' order
    std::vector<double> outputs;  // in StudyInfo::outputs' order; NaN when not available

    // Equal bit for bit (NaNs of the same bits equal).
    bool identical(const CaseRow& other) const;
};

class StudyStore {
  public:
    // Creates the database at `path`, or opens it to resume the same study;
    // throws StudyStoreError when it holds another (naming the difference)
    // or is not a study database.
    StudyStore(const std::string& path, const StudyInfo& info, std::size_t batch_size = 256);
    ~StudyStore();  // commits the batch in flight
    StudyStore(const StudyStore&) = delete;
    StudyStore& operator=(const StudyStore&) = delete;

    // Buffers a row; commits the batch when it is full.
    void add(CaseRow row);
    // Commits the rows buffered.
    void commit();

    // The case indices in [begin, end) with no row, ascending.
    std::vector<std::uint64_t> missing(std::uint64_t begin, std::uint64_t end) const;
    std::uint64_t row_count() const;
    const StudyInfo& info() const { return info_; }

  private:
    struct Connection;
    std::unique_ptr<Connection> db_;
    StudyInfo info_;
    std::size_t batch_size_;
    std::vector<CaseRow> pending_;
};

// The study a database holds (StudyStoreError when it is none).
StudyInfo read_study_info(const std::string& path);
// Every case row, by case_index.
std::vector<CaseRow> read_cases(const std::string& path);
// The row of case `case_index`, or nothing when the study has none.
std::optional<CaseRow> read_case(const std::string& path, std::uint64_t case_index);
// Calls `visit` with each case row in case_index order, one row in memory
// at a time (a report over 10^6 cases).
void for_each_case(const std::string& path, const std::function<void(const CaseRow&)>& visit);
// The rows committed so far (0 when the tables are not created yet), read
// without writing: another process may be writing the study.
std::uint64_t committed_case_count(const std::string& path);

// Joins shard databases of one study into a new database `output` (which
// must not exist): refuses shards of studies that differ (in anything but
// the shard) and cases present in two shards.
void merge_studies(const std::vector<std::string>& shards, const std::string& output);

}  // namespace paraload::study
