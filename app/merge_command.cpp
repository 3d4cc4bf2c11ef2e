// paraload merge: the shard databases of one study (paraload disperse
// --shard k/K) joined into one study database (docs/dispersion.md,
// "Shards"). The merge is written beside the output and linked into place
// only when complete, so a study database at the name is always whole.
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "output_file.hpp"
#include "output_paths.hpp"
#include "paraload/study/study_store.hpp"

namespace paraload::app {

namespace {

// The slices of K that no shard named "k/K" covers, as "2/3, 3/3"; "" when
// the shards are not all slices of one K.
std::string shards_not_given(const std::vector<study::StudyInfo>& infos) {
    std::set<unsigned long long> given;
    unsigned long long total = 0;
    for (const auto& info : infos) {
        unsigned long long k = 0, n = 0;
        if (std::sscanf(info.shard.c_str(), "%llu/%llu", &k, &n) != 2) return "";
        if (total != 0 && n != total) return "";
        total = n;
        given.insert(k);
    }
    std::string missing;
    for (unsigned long long k = 1; k <= total && missing.size() < 200; ++k)
        if (!given.count(k))
            missing +=
                (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(total);
    return missing;
}

void remove_database(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) ::unlink((path + suffix).c_str());
}

}  // namespace

int merge_command(const MergeArgs& a) {
    namespace fs = std::filesystem;
    std::vector<std::pair<NamedPath, std::optional<FileIdentity>>> inputs;
    for (const std::string& shard : a.shards) {
        std::error_code ec;
        if (!fs::is_regular_file(shard, ec)) {
            std::cerr << "paraload merge: " << shard
                      << ": no such file (expected a study database written by paraload "
                         "disperse --shard k/K)\n";
            return kExitBadInput;
        }
        const auto id = identity_of(shard);
        for (const auto& [other, other_id] : inputs)
            if (id && other_id && *id == *other_id) {
                std::cerr << "paraload merge: " << shard << " and " << other.path
                          << " are the same file: each shard is given once\n";
                return kExitUsage;
            }
        inputs.push_back({{"the shard", shard}, id});
    }
    check_distinct(inputs, {{"-o", a.output}});  // OutputConflict: exit 2
    std::error_code ec;
    if (fs::exists(fs::symlink_status(a.output, ec))) {
        std::cerr << "paraload merge: " << a.output
                  << " exists already: merge writes a new study database (remove it or name "
                     "another)\n";
        return kExitUsage;
    }

    const fs::path folder = fs::path(a.output).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, ec))
        throw OutputError(a.output, "its folder " + folder.string() + " does not exist");

    std::vector<study::StudyInfo> infos;
    const std::string temporary = a.output + ".merging." + std::to_string(::getpid());
    remove_database(temporary);
    try {
        for (const std::string& shard : a.shards) infos.push_back(study::read_study_info(shard));
        study::merge_studies(a.shards, temporary);
    } catch (const study::StudyStoreError& e) {
        remove_database(temporary);
        std::cerr << "paraload merge: " << e.what() << '\n';
        return kExitBadInput;
    }
    // A hard link does not replace a file that appeared meanwhile, as a
    // rename would; where links are not supported, the rename.
    if (::link(temporary.c_str(), a.output.c_str()) != 0) {
        const int error = errno;
        if (error == EEXIST) {
            remove_database(temporary);
            std::cerr << "paraload merge: " << a.output << " appeared during the merge: left as "
                      << "it is\n";
            return kExitUsage;
        }
        if (::rename(temporary.c_str(), a.output.c_str()) != 0) {
            const int rename_error = errno;
            remove_database(temporary);
            throw OutputError(a.output, os_reason(rename_error));
        }
    }
    remove_database(temporary);

    const std::uint64_t rows = study::committed_case_count(a.output);
    const std::uint64_t n = infos.front().case_count;
    if (!a.quiet)
        std::cerr << a.output << ": " << rows << " of " << n << " cases from " << a.shards.size()
                  << " shard(s)\n";
    if (rows < n) {
        const std::string absent = shards_not_given(infos);
        std::cerr << "paraload merge: warning: " << a.output << " lacks " << n - rows
                  << " of the study's cases"
                  << (absent.empty() ? "" : " (shards not given: " + absent + ")")
                  << "; paraload disperse of the study's case file with -n " << n << " -o "
                  << a.output << " runs them\n";
    }
    return kExitOk;
}

}  // namespace paraload::app
