#include "paraload/study/study_setup.hpp"

#include <stdexcept>

namespace paraload::study {

StudySetup set_up_study(const std::string& case_text, const std::string& file,
                        const StudyRequest& request) {
    StudySetup s;
    // As paraload rerun reads the study's stored text (study_case.hpp).
    s.study_case = read_study_case(case_text, file);
    const Dispersions& dispersions = s.study_case.dispersions;
    if (!request.sampling.empty()) {
        const auto named = sampling_from_name(request.sampling);
        if (!named)
            throw std::invalid_argument("sampling: expected \"mc\" or \"lhs\", found \"" +
                                        request.sampling + "\"");
        s.sampling = *named;
    } else {
        s.sampling = dispersions.sampling.value_or(Sampling::monte_carlo);
    }

    StudyInfo& info = s.info;
    info.case_text = case_text;
    info.options = "{\"command\": \"disperse\"}";
    info.version = "0.1.0";
    info.seed = request.seed ? *request.seed : dispersions.seed.value_or(1);
    info.case_count = request.cases;
    info.sampling = std::string(sampling_name(s.sampling));
    for (const DispersedInput& d : dispersions.inputs) info.inputs.push_back(d.path);
    info.outputs = case_output_names();
    // A slice of the indices into a database of its own (paraload merge joins them).
    s.range = {0, request.cases};
    if (request.shards > 0) {
        s.range = shard_range(request.shard, request.shards, request.cases);
        info.shard = std::to_string(request.shard) + "/" + std::to_string(request.shards);
    }
    return s;
}

DispersionSampler study_sampler(const StudySetup& s) {
    return DispersionSampler(s.study_case.dispersions, s.info.seed, s.info.case_count, s.sampling);
}

StudyCaseRunner study_case_runner(const StudySetup& s) {
    return StudyCaseRunner(s.study_case.nominal, s.study_case.dispersions);
}

StudyProgress run_set_up_study(StudyStore& store, const StudySetup& s, StudyRunOptions options) {
    // The driver's end 0 would mean every case.
    if (s.range.first == s.range.second) return StudyProgress{};
    const DispersionSampler sampler = study_sampler(s);
    const StudyCaseRunner runner = study_case_runner(s);
    options.begin = s.range.first;
    options.end = s.range.second;
    return run_study(
        store, sampler, [&](std::uint64_t, std::span<const double> draws) { return runner(draws); },
        options);
}

}  // namespace paraload::study
