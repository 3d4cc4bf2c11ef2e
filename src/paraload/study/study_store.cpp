#include "paraload/study/study_store.hpp"

#include <sqlite3.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

namespace paraload::study {

namespace {

std::string quote_identifier(std::string_view name) {
    std::string q = "\"";
    for (char c : name) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

std::string join_lines(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) {
        if (!s.empty()) s += '\n';
        s += x;
    }
    return s;
}

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> v;
    if (s.empty()) return v;
    std::size_t start = 0;
    while (true) {
        const auto nl = s.find('\n', start);
        v.push_back(s.substr(start, nl - start));
        if (nl == std::string::npos) return v;
        start = nl + 1;
    }
}

class Statement {
  public:
    Statement(sqlite3* db, const std::string& sql) : db_(db) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
            throw StudyStoreError(std::string("SQLite: ") + sqlite3_errmsg(db) + " in: " + sql);
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    sqlite3_stmt* get() { return stmt_; }
    // true while there is a row.
    bool step() {
        const int rc = sqlite3_step(stmt_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        throw StudyStoreError(std::string("SQLite: ") + sqlite3_errmsg(db_));
    }
    void reset() {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    void bind(int i, std::string_view s) {
        sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    }
    void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
    void bind_double(int i, double v) {
        if (std::isnan(v))
            sqlite3_bind_null(stmt_, i);
        else
            sqlite3_bind_double(stmt_, i, v);
    }
    std::string text(int i) {
        const auto* p = sqlite3_column_text(stmt_, i);
        return p ? std::string(reinterpret_cast<const char*>(p),
                               static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
                 : std::string();
    }
    std::int64_t integer(int i) { return sqlite3_column_int64(stmt_, i); }
    double real(int i) {
        if (sqlite3_column_type(stmt_, i) == SQLITE_NULL) return std::nan("");
        return sqlite3_column_double(stmt_, i);
    }

  private:
    sqlite3* db_;
    sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
        std::string message = error ? error : sqlite3_errmsg(db);
        sqlite3_free(error);
        throw StudyStoreError("SQLite: " + message);
    }
}

sqlite3* open_database(const std::string& path, int flags) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
        std::string message = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        throw StudyStoreError(path + ": cannot open the study database: " + message);
    }
    sqlite3_busy_timeout(db, 10000);
    return db;
}

bool has_study_table(sqlite3* db, const std::string& schema = "main") {
    Statement s(db, "SELECT count(*) FROM " + schema +
                        ".sqlite_master WHERE type = 'table' AND name = 'study'");
    s.step();
    return s.integer(0) > 0;
}

StudyInfo read_info(sqlite3* db, const std::string& path, const std::string& schema = "main") {
    if (!has_study_table(db, schema))
        throw StudyStoreError(path + ": not a study database (it has no study table)");
    Statement s(db,
                "SELECT case_text, options, paraload_version, seed, case_count, sampling, "
                "inputs, outputs, shard FROM " +
                    schema + ".study");
    if (!s.step()) throw StudyStoreError(path + ": the study table is empty");
    StudyInfo info;
    info.case_text = s.text(0);
    info.options = s.text(1);
    info.version = s.text(2);
    info.seed = std::bit_cast<std::uint64_t>(s.integer(3));
    info.case_count = std::bit_cast<std::uint64_t>(s.integer(4));
    info.sampling = s.text(5);
    info.inputs = split_lines(s.text(6));
    info.outputs = split_lines(s.text(7));
    info.shard = s.text(8);
    return info;
}

void create_tables(sqlite3* db, const StudyInfo& info, const std::string& path) {
    std::set<std::string> names = {"case_index", "status", "message"};
    for (const auto* list : {&info.inputs, &info.outputs})
        for (const auto& n : *list) {
            if (n.empty() || n.find('\n') != std::string::npos)
                throw StudyStoreError(
                    path + ": a column name must be one non-empty line, found \"" + n + "\"");
            if (!names.insert(n).second)
                throw StudyStoreError(path + ": the column \"" + n + "\" is named twice");
        }
    exec(db, "BEGIN IMMEDIATE");
    try {
        exec(db,
             "CREATE TABLE study (case_text TEXT NOT NULL, options TEXT NOT NULL, "
             "paraload_version TEXT NOT NULL, seed INTEGER NOT NULL, case_count INTEGER NOT "
             "NULL, sampling TEXT NOT NULL, inputs TEXT NOT NULL, outputs TEXT NOT NULL, shard "
             "TEXT NOT NULL)");
        Statement insert(db, "INSERT INTO study VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
        insert.bind(1, info.case_text);
        insert.bind(2, info.options);
        insert.bind(3, info.version);
        insert.bind(4, std::bit_cast<std::int64_t>(info.seed));
        insert.bind(5, std::bit_cast<std::int64_t>(info.case_count));
        insert.bind(6, info.sampling);
        const std::string inputs = join_lines(info.inputs), outputs = join_lines(info.outputs);
        insert.bind(7, inputs);
        insert.bind(8, outputs);
        insert.bind(9, info.shard);
        insert.step();
        // Untyped value columns: see the header.
        std::string sql =
            "CREATE TABLE cases (case_index INTEGER PRIMARY KEY, status TEXT NOT NULL CHECK "
            "(status IN ('ok', 'failed', 'numerical_failure')), message TEXT NOT NULL";
        for (const auto* list : {&info.inputs, &info.outputs})
            for (const auto& n : *list) sql += ", " + quote_identifier(n);
        exec(db, sql + ")");
        exec(db, "COMMIT");
    } catch (...) {
        sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

std::string number_list(std::uint64_t a, std::uint64_t b) {
    return std::to_string(a) + " against " + std::to_string(b);
}

std::string abbreviated(const std::string& s) {
    return s.size() > 40 ? "\"" + s.substr(0, 40) + "...\"" : "\"" + s + "\"";
}

}  // namespace

struct StudyStore::Connection {
    sqlite3* db = nullptr;
    ~Connection() { sqlite3_close(db); }
};

std::string StudyInfo::difference(const StudyInfo& o, bool compare_shard) const {
    if (seed != o.seed) return "seed " + number_list(seed, o.seed);
    if (case_count != o.case_count) return "case count " + number_list(case_count, o.case_count);
    if (sampling != o.sampling) return "sampling " + sampling + " against " + o.sampling;
    if (inputs != o.inputs)
        return "inputs " + abbreviated(join_lines(inputs)) + " against " +
               abbreviated(join_lines(o.inputs));
    if (outputs != o.outputs)
        return "outputs " + abbreviated(join_lines(outputs)) + " against " +
               abbreviated(join_lines(o.outputs));
    if (version != o.version) return "paraload version " + version + " against " + o.version;
    if (options != o.options)
        return "options " + abbreviated(options) + " against " + abbreviated(o.options);
    if (case_text != o.case_text) return "case text (the case files differ)";
    if (compare_shard && shard != o.shard)
        return "shard \"" + shard + "\" against \"" + o.shard + "\"";
    return "";
}

std::string_view status_name(CaseStatus s) {
    switch (s) {
        case CaseStatus::ok:
            return "ok";
        case CaseStatus::failed:
            return "failed";
        case CaseStatus::numerical_failure:
            return "numerical_failure";
    }
    return "failed";
}

std::optional<CaseStatus> status_from_name(std::string_view name) {
    if (name == "ok") return CaseStatus::ok;
    if (name == "failed") return CaseStatus::failed;
    if (name == "numerical_failure") return CaseStatus::numerical_failure;
    return std::nullopt;
}

bool CaseRow::identical(const CaseRow& o) const {
    const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i]))
                return false;
        return true;
    };
    return case_index == o.case_index && status == o.status && message == o.message &&
           same(inputs, o.inputs) && same(outputs, o.outputs);
}

StudyStore::StudyStore(const std::string& path, const StudyInfo& info, std::size_t batch_size)
    : db_(std::make_unique<Connection>()),
      info_(info),
      batch_size_(std::max<std::size_t>(batch_size, 1)) {
    db_->db = open_database(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    try {
        exec(db_->db, "PRAGMA journal_mode = WAL");
        // In WAL mode NORMAL loses no committed transaction when the process
        // dies (only on a power cut), at a fraction of FULL's fsyncs.
        exec(db_->db, "PRAGMA synchronous = NORMAL");
        if (!has_study_table(db_->db)) {
            create_tables(db_->db, info, path);
            return;
        }
    } catch (const StudyStoreError& e) {
        const std::string what = e.what();
        if (what.rfind(path + ":", 0) == 0) throw;
        throw StudyStoreError(path + ": not a study database (" + what + ")");
    }
    const StudyInfo stored = read_info(db_->db, path);
    const std::string d = stored.difference(info);
    if (!d.empty()) throw StudyStoreError(path + ": the database holds another study (" + d + ")");
}

StudyStore::~StudyStore() {
    try {
        commit();
    } catch (...) {  // a destructor does not throw: the batch is lost, as if killed
    }
}

void StudyStore::add(CaseRow row) {
    if (row.inputs.size() != info_.inputs.size() || row.outputs.size() != info_.outputs.size())
        throw StudyStoreError(
            "case " + std::to_string(row.case_index) + ": " + std::to_string(row.inputs.size()) +
            " inputs and " + std::to_string(row.outputs.size()) + " outputs for a study of " +
            std::to_string(info_.inputs.size()) + " and " + std::to_string(info_.outputs.size()));
    pending_.push_back(std::move(row));
    if (pending_.size() >= batch_size_) commit();
}

void StudyStore::commit() {
    if (pending_.empty()) return;
    sqlite3* db = db_->db;
    std::string sql = "INSERT INTO cases VALUES (?, ?, ?";
    for (std::size_t k = 0; k < info_.inputs.size() + info_.outputs.size(); ++k) sql += ", ?";
    sql += ")";
    exec(db, "BEGIN IMMEDIATE");
    try {
        Statement insert(db, sql);
        for (const auto& row : pending_) {
            insert.bind(1, std::bit_cast<std::int64_t>(row.case_index));
            insert.bind(2, status_name(row.status));
            insert.bind(3, row.message);
            int column = 4;
            for (double v : row.inputs) insert.bind_double(column++, v);
            for (double v : row.outputs) insert.bind_double(column++, v);
            insert.step();
            insert.reset();
        }
        exec(db, "COMMIT");
    } catch (...) {
        sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
    pending_.clear();
}

std::vector<std::uint64_t> StudyStore::missing(std::uint64_t begin, std::uint64_t end) const {
    std::vector<std::uint64_t> out;
    Statement s(db_->db,
                "SELECT case_index FROM cases WHERE case_index >= ? AND case_index < ? ORDER BY "
                "case_index");
    s.bind(1, static_cast<std::int64_t>(begin));
    s.bind(2, static_cast<std::int64_t>(end));
    std::uint64_t next = begin;
    while (s.step()) {
        const auto present = static_cast<std::uint64_t>(s.integer(0));
        for (; next < present; ++next) out.push_back(next);
        next = present + 1;
    }
    for (; next < end; ++next) out.push_back(next);
    return out;
}

std::uint64_t StudyStore::row_count() const {
    Statement s(db_->db, "SELECT count(*) FROM cases");
    s.step();
    return static_cast<std::uint64_t>(s.integer(0));
}

StudyInfo read_study_info(const std::string& path) {
    if (!std::filesystem::exists(path)) throw StudyStoreError(path + ": no such file");
    sqlite3* db = open_database(path, SQLITE_OPEN_READONLY);
    try {
        StudyInfo info = read_info(db, path);
        sqlite3_close(db);
        return info;
    } catch (const StudyStoreError& e) {
        sqlite3_close(db);
        // As the store's constructor says it: the file named.
        const std::string what = e.what();
        if (what.rfind(path + ":", 0) == 0) throw;
        throw StudyStoreError(path + ": not a study database (" + what + ")");
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
}

namespace {
// The row `s` is on (SELECT * FROM cases).
void read_row(Statement& s, const StudyInfo& info, const std::string& path, CaseRow& row) {
    row.case_index = static_cast<std::uint64_t>(s.integer(0));
    const auto status = status_from_name(s.text(1));
    if (!status) throw StudyStoreError(path + ": an unknown status " + s.text(1));
    row.status = *status;
    row.message = s.text(2);
    row.inputs.clear();
    row.outputs.clear();
    int column = 3;
    for (std::size_t k = 0; k < info.inputs.size(); ++k) row.inputs.push_back(s.real(column++));
    for (std::size_t k = 0; k < info.outputs.size(); ++k) row.outputs.push_back(s.real(column++));
}
}  // namespace

std::optional<CaseRow> read_case(const std::string& path, std::uint64_t case_index) {
    if (!std::filesystem::exists(path)) throw StudyStoreError(path + ": no such file");
    sqlite3* db = open_database(path, SQLITE_OPEN_READONLY);
    std::optional<CaseRow> row;
    try {
        const StudyInfo info = read_info(db, path);
        Statement s(db, "SELECT * FROM cases WHERE case_index = ?");
        s.bind(1, std::bit_cast<std::int64_t>(case_index));
        if (s.step()) read_row(s, info, path, row.emplace());
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
    sqlite3_close(db);
    return row;
}

void for_each_case(const std::string& path, const std::function<void(const CaseRow&)>& visit) {
    if (!std::filesystem::exists(path)) throw StudyStoreError(path + ": no such file");
    sqlite3* db = open_database(path, SQLITE_OPEN_READONLY);
    try {
        const StudyInfo info = read_info(db, path);
        Statement s(db, "SELECT * FROM cases ORDER BY case_index");
        CaseRow row;
        while (s.step()) {
            read_row(s, info, path, row);
            visit(row);
        }
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
    sqlite3_close(db);
}

std::vector<CaseRow> read_cases(const std::string& path) {
    std::vector<CaseRow> rows;
    for_each_case(path, [&](const CaseRow& row) { rows.push_back(row); });
    return rows;
}

std::uint64_t committed_case_count(const std::string& path) {
    if (!std::filesystem::exists(path)) return 0;
    sqlite3* db = open_database(path, SQLITE_OPEN_READONLY);
    std::uint64_t count = 0;
    try {
        Statement tables(db,
                         "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = "
                         "'cases'");
        tables.step();
        if (tables.integer(0) > 0) {
            Statement s(db, "SELECT count(*) FROM cases");
            s.step();
            count = static_cast<std::uint64_t>(s.integer(0));
        }
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
    sqlite3_close(db);
    return count;
}

void merge_studies(const std::vector<std::string>& shards, const std::string& output) {
    if (shards.empty()) throw StudyStoreError("merge: no shard databases given");
    if (std::filesystem::exists(output))
        throw StudyStoreError(output + ": exists already (merge writes a new database)");
    StudyInfo first = read_study_info(shards.front());
    for (std::size_t k = 1; k < shards.size(); ++k) {
        const std::string d = first.difference(read_study_info(shards[k]), false);
        if (!d.empty())
            throw StudyStoreError(shards[k] + ": another study than " + shards.front() + " (" + d +
                                  ")");
    }
    StudyInfo merged = first;
    merged.shard.clear();
    { StudyStore created(output, merged); }
    sqlite3* db = open_database(output, SQLITE_OPEN_READWRITE);
    try {
        for (const auto& shard : shards) {
            Statement attach(db, "ATTACH DATABASE ? AS shard");
            attach.bind(1, shard);
            attach.step();
            {
                Statement twice(db,
                                "SELECT case_index FROM shard.cases WHERE case_index IN (SELECT "
                                "case_index FROM main.cases) LIMIT 1");
                if (twice.step())
                    throw StudyStoreError(shard + ": case " + std::to_string(twice.integer(0)) +
                                          " is in another shard too");
            }
            exec(db, "INSERT INTO main.cases SELECT * FROM shard.cases");
            exec(db, "DETACH DATABASE shard");
        }
    } catch (...) {
        sqlite3_close(db);
        std::filesystem::remove(output);
        throw;
    }
    sqlite3_close(db);
}

}  // namespace paraload::study
