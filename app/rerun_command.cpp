// paraload rerun: one case of a study as a complete case file whose run
// reproduces the study's outputs for it (docs/dispersion.md, "Rerunning a
// case").
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "output_file.hpp"
#include "output_paths.hpp"
#include "paraload/study/rerun_case.hpp"
#include "paraload/study/study_driver.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::app {

namespace {

// Where a case index with no row is, for the message.
std::string why_no_row(const study::StudyInfo& info, std::uint64_t index) {
    unsigned long long k = 0, n = 0;
    if (std::sscanf(info.shard.c_str(), "%llu/%llu", &k, &n) == 2) {
        const auto [begin, end] = study::shard_range(k, n, info.case_count);
        if (index < begin || index >= end)
            return "the database is shard " + info.shard + ", cases " + std::to_string(begin) +
                   " to " + std::to_string(end) + " (exclusive); the case is in another shard";
    }
    return "the study has not run it yet (paraload disperse of the same case file on the "
           "database runs the cases missing)";
}

}  // namespace

int rerun_command(const RerunArgs& a) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(a.study, ec)) {
        std::cerr << "paraload rerun: " << a.study
                  << ": no such file (expected a study database written by paraload disperse)\n";
        return kExitBadInput;
    }
    const bool to_stdout = a.output == "-";
    if (!to_stdout)
        check_distinct({{{"the study", a.study}, identity_of(a.study)}},
                       {{"-o", a.output}});  // OutputConflict: exit 2
    study::RerunCase rerun;
    std::string status;
    try {
        const study::StudyInfo info = study::read_study_info(a.study);
        if (a.case_index >= info.case_count) {
            std::cerr << "paraload rerun: --case: expected a case index of the study, 0 to "
                      << info.case_count - 1 << ", found " << a.case_index << '\n';
            return kExitUsage;
        }
        const auto row = study::read_case(a.study, a.case_index);
        if (!row) {
            std::cerr << "paraload rerun: " << a.study << ": case " << a.case_index
                      << " has no row: " << why_no_row(info, a.case_index) << '\n';
            return kExitBadInput;
        }
        rerun = study::rerun_case(info, *row, a.study);
        if (row->status != study::CaseStatus::ok)
            status = std::string(study::status_name(row->status)) + ": " + row->message;
    } catch (const study::StudyStoreError& e) {
        std::cerr << "paraload rerun: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const study::RerunError& e) {
        std::cerr << "paraload rerun: " << a.study << ": " << e.what() << '\n';
        return kExitBadInput;
    }

    if (to_stdout) {
        std::cout << rerun.toml << std::flush;
        if (!std::cout) throw OutputError("standard output", os_reason(errno));
    } else {
        OutputFile out(a.output);
        out.stream() << rerun.toml;
        out.commit();
        std::cerr << a.study << ": case " << a.case_index << " written to " << a.output << '\n';
    }
    if (!status.empty())
        std::cerr << "paraload rerun: note: the study recorded the case as " << status
                  << "; running the file reproduces that\n";
    if (!rerun.draws_match_sampler)
        std::cerr << "paraload rerun: warning: this paraload draws other values for case "
                  << a.case_index << " than the study stored (another version?); the file has "
                  << "the stored ones\n";
    return kExitOk;
}

}  // namespace paraload::app
