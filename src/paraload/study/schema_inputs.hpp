// The study's view of the input schema (CaseInputs over input/access.hpp):
// describe() from the schema row and the case's nominal value, set() by
// set_input(), set_flag() and scale() by their namesakes, each checked as
// the case file's reader checks (an out-of-range value throws InputError
// naming the path).
#pragma once

#include "paraload/case.hpp"
#include "paraload/study/dispersions.hpp"

namespace paraload::study {

class SchemaInputs : public CaseInputs {
  public:
    // `c` must outlive this; set() and scale() change it.
    explicit SchemaInputs(Case& c) : case_(c) {}
    // A text input is not dispersible: none, as for an unknown path. A flag
    // is described by its value now (0, 1) and its words.
    std::optional<InputInfo> describe(std::string_view path) const override;
    // An entry the case lacks (`decelerator.opening.stages[9].drag_area` of
    // three stages), a bad entry number.
    std::string why_none(std::string_view path) const override;
    // The first problem of the case with the flag set so, written and read
    // back as a case file, then built as a model ("expected the last stage
    // (full open) not skipped, ..."; another input's problem is prefixed by
    // its field), that the case without the change does not have.
    std::string why_refused(std::string_view path, bool on) const override;
    void set(std::string_view path, double si) override;
    void set_flag(std::string_view path, bool on) override;
    void scale(std::string_view path, double factor) override;

  private:
    Case& case_;
};

}  // namespace paraload::study
