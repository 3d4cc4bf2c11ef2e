#include "paraload/study/study_case.hpp"

#include "paraload/io/case/case_file.hpp"
#include "paraload/study/schema_inputs.hpp"

namespace paraload::study {

StudyCase read_study_case(std::string_view text, const std::string& file) {
    CaseFile parsed = parse_case_toml(text, file);
    if (parsed.runs.size() != 1)
        throw InputError({{file,
                           {},
                           {},
                           "expected a case file of one run, found " +
                               std::to_string(parsed.runs.size()) + " runs ([[runs]])"}});
    StudyCase c{std::move(parsed.runs[0]), {}};
    Case nominal = c.nominal.input;
    SchemaInputs schema(nominal);
    c.dispersions = read_dispersions(text, file, schema);
    if (c.dispersions.inputs.empty())
        throw InputError({{file,
                           {},
                           {},
                           "expected a [dispersions] table naming at least one input, found "
                           "none"}});
    return c;
}

}  // namespace paraload::study
