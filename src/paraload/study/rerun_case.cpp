#include "paraload/study/rerun_case.hpp"

#include <bit>
#include <cstdint>
#include <variant>

#include "paraload/input/access.hpp"
#include "paraload/io/case/case_writer.hpp"
#include "paraload/study/case_runner.hpp"
#include "paraload/study/study_case.hpp"

namespace paraload::study {

namespace {

// "truncated_normal(mean 1, sigma 0.03, lower 0.92, upper 1.08)".
std::string describe(const Distribution& d) {
    std::string s(distribution_name(d.kind));
    const auto list = [](const std::vector<double>& v) {
        std::string t = "[";
        for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + toml_number(v[i]);
        return t + "]";
    };
    const auto n = [](double v) { return toml_number(v); };
    switch (d.kind) {
        case DistributionKind::normal:
            return s + "(mean " + n(d.mean) + ", sigma " + n(d.sigma) + ")";
        case DistributionKind::truncated_normal:
            return s + "(mean " + n(d.mean) + ", sigma " + n(d.sigma) + ", lower " + n(d.lower) +
                   ", upper " + n(d.upper) + ")";
        case DistributionKind::uniform:
            return s + "(lower " + n(d.lower) + ", upper " + n(d.upper) + ")";
        case DistributionKind::lognormal:
            return s + "(median " + n(d.median) + ", log_sigma " + n(d.log_sigma) + ")";
        case DistributionKind::triangular:
            return s + "(lower " + n(d.lower) + ", mode " + n(d.mode) + ", upper " + n(d.upper) +
                   ")";
        case DistributionKind::choice:
            return s + "(values " + list(d.values) +
                   (d.weights.empty() ? "" : ", weights " + list(d.weights)) + ")";
        case DistributionKind::bernoulli:
            return s + "(probability " + n(d.probability) + ")";
    }
    return s;
}

// `case_` holds the drawn values: a flag's note gives its word.
std::string drawn_note(const DispersedInput& in, double value, std::uint64_t index,
                       const Case& case_) {
    const std::string drawn = "drawn for case " + std::to_string(index) + ": ";
    if (in.is_flag)
        return drawn + std::get<std::string>(get_input(case_, in.path)) + " (" +
               toml_number(value) + ") from " + describe(in.distribution);
    switch (in.application) {
        case Application::absolute:
            return drawn + toml_number(value) + " (SI) from " + describe(in.distribution);
        case Application::relative:
            return drawn + toml_number(value) + " (SI) = nominal " + toml_number(in.nominal) +
                   " x (1 + q), q from " + describe(in.distribution);
        case Application::factor:
            return drawn + "the file's values x " + toml_number(value) + ", the factor from " +
                   describe(in.distribution);
    }
    return drawn + toml_number(value);
}

// The key an input's value is written under: a disreef trigger's value
// (decelerator.opening.stages[k].disreef.KEY) in its stage's `disreef`.
std::string written_under(const std::string& path) {
    const std::string disreef = ".disreef.";
    const auto at = path.find(disreef);
    return at == std::string::npos ? path : path.substr(0, at + disreef.size() - 1);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    return true;
}

}  // namespace

RerunCase rerun_case(const StudyInfo& info, const CaseRow& row, const std::string& study_name) {
    const StudyCase study = read_study_case(info.case_text, study_name + " (its case text)");
    const Dispersions& d = study.dispersions;
    std::vector<std::string> paths;
    for (const DispersedInput& in : d.inputs) paths.push_back(in.path);
    if (paths != info.inputs || row.inputs.size() != paths.size())
        throw RerunError(study_name +
                         ": the study's input columns are not its case text's "
                         "[dispersions]");

    CaseRun run = study.nominal;
    try {
        // The study's own transformation of the nominal case (case_runner.hpp).
        run.input = StudyCaseRunner(study.nominal, d).dispersed_case(row.inputs);
    } catch (const InputError& e) {
        throw RerunError("case " + std::to_string(row.case_index) +
                         " cannot be written as a case file: its draws are refused (" + e.what() +
                         "); the study recorded it as " + std::string(status_name(row.status)));
    }

    RerunCase out;
    const auto sampling = sampling_from_name(info.sampling);
    if (sampling) {
        const DispersionSampler sampler(d, info.seed, info.case_count, *sampling);
        out.draws_match_sampler = same_bits(sampler.values(row.case_index), row.inputs);
    }

    CaseTomlNotes notes;
    notes.header = {
        "paraload case file: case " + std::to_string(row.case_index) + " of the dispersion study " +
            study_name + ", written by paraload rerun.",
        "The study: seed " + std::to_string(info.seed) + ", " + std::to_string(info.case_count) +
            " cases, " + info.sampling + " sampling, paraload " + info.version +
            (info.shard.empty() ? "" : ", shard " + info.shard) + ".",
        "The case's status there: " + std::string(status_name(row.status)) +
            (row.message.empty() ? "" : " (" + row.message + ")") + ".",
        "",
        "Every input is written, in SI (angles in degrees); the drawn ones are marked",
        "\"drawn\" with their distribution. `paraload run` of this file gives the study's",
        "outputs for the case bit for bit, with the time history, listing and plots",
        "asked for (--csv, --listing, --plots). The study's [dispersions] and [outputs]",
        "tables are left out.",
    };
    if (d.correlation) notes.header.push_back("Some draws were correlated (a Gaussian copula).");
    for (std::size_t k = 0; k < d.inputs.size(); ++k) {
        const DispersedInput& in = d.inputs[k];
        notes.inputs[written_under(in.path)].push_back(
            drawn_note(in, row.inputs[k], row.case_index, run.input));
        for (const LinkedInput& l : in.also)
            notes.inputs[written_under(l.path)].push_back(
                "moved with " + in.path + " for case " + std::to_string(row.case_index) + ": " +
                (in.is_flag ? std::get<std::string>(get_input(run.input, l.path))
                            : toml_number(linked_value(in, l, row.inputs[k])) +
                                  (in.application == Application::factor ? " x the file's values"
                                                                         : " (SI)")));
    }
    out.toml = write_case_toml(run, notes);
    return out;
}

}  // namespace paraload::study
