// Errors in input files. Every refusal names the file, the card (decks) or
// line (case files), the field, what was expected and what was found, in one
// format: `FILE:card N:field F: expected ..., found ...`.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace paraload {

struct InputProblem {
    std::string file;
    std::string location;  // "card 12" or "line 40"
    std::string field;     // "DT1", "decelerator.inflation.area"
    std::string message;   // "expected a number > 0, found -0.025"

    std::string to_string() const {
        std::string s = file;
        if (!location.empty()) s += ":" + location;
        if (!field.empty()) s += ":field " + field;
        return s + ": " + message;
    }
};

// At most this many problems are reported; a last one says how many more
// were found (a file of a million bad cards gives 51 lines, not a million).
inline constexpr std::size_t kMaxReportedProblems = 50;

// `text` whole when short; otherwise its first `limit` characters (UTF-8
// characters, never a byte of one) and "…": a huge value or key is never
// echoed whole in a message.
inline std::string clip(std::string_view text, std::size_t limit = 40) {
    std::size_t chars = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
        if (chars++ == limit) return std::string(text.substr(0, i)) + "\u2026";
    }
    return std::string(text);
}

// The first kMaxReportedProblems of `problems`, then "and N more problems"
// (N = the rest plus `more`, problems counted but not kept).
inline std::vector<InputProblem> capped(std::vector<InputProblem> problems, std::size_t more = 0) {
    if (problems.size() > kMaxReportedProblems) {
        more += problems.size() - kMaxReportedProblems;
        problems.resize(kMaxReportedProblems);
    }
    if (more > 0) {
        const std::string file = problems.empty() ? std::string() : problems.front().file;
        problems.push_back(
            {file,
             {},
             {},
             "and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s")});
    }
    return problems;
}

// Thrown by the readers and by set_input(); carries the problems found (the
// first kMaxReportedProblems, then how many more).
class InputError : public std::runtime_error {
  public:
    explicit InputError(std::vector<InputProblem> problems, std::size_t more = 0)
        : InputError(capped(std::move(problems), more), 0, 0) {}
    const std::vector<InputProblem>& problems() const { return problems_; }

  private:
    InputError(std::vector<InputProblem> problems, int, int)
        : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
    static std::string join(const std::vector<InputProblem>& problems) {
        std::string s;
        for (const auto& p : problems) {
            if (!s.empty()) s += '\n';
            s += p.to_string();
        }
        return s;
    }
    std::vector<InputProblem> problems_;
};

}  // namespace paraload
