// libFuzzer target: the TOML case-file reader (io/case/).
//
// Any text is either a case file (parse_case_toml returns) or refused with
// an InputError (CaseFileError); anything else (another exception, such as
// one of toml++'s escaping, a crash, a leak, undefined behaviour, a hang) is
// a finding. A refusal names the file in each problem.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "paraload/io/case/case_file.hpp"
#include "paraload/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const paraload::CaseFile file = paraload::parse_case_toml(text, "fuzz.toml");
        if (file.runs.empty()) std::abort();  // a case file has at least one run
    } catch (const paraload::InputError& e) {
        if (e.problems().empty()) std::abort();
        for (const auto& p : e.problems())
            if (p.file != "fuzz.toml" || p.message.empty()) std::abort();
    }
    return 0;
}
