// Errors in input files. Every refusal names the file, the card (decks) or
// line (case files), the field, what was expected and what was found, in one
// format: `FILE:card N:field F: expected ..., found ...`.
#pragma once

#include <stdexcept>
#include <string>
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

// Thrown by the readers; carries every problem found in the file.
class InputError : public std::runtime_error {
  public:
    explicit InputError(std::vector<InputProblem> problems)
        : std::runtime_error(join(problems)), problems_(std::move(problems)) {}
    const std::vector<InputProblem>& problems() const { return problems_; }

  private:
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
