// The study's view of the input schema (CaseInputs over input/access.hpp):
// describe() from the schema row and the case's nominal value, set() by
// set_input(), scale() by scale_input(), each checked as the case file's
// reader checks (an out-of-range value throws InputError naming the path).
#pragma once

#include "paraload/case.hpp"
#include "paraload/study/dispersions.hpp"

namespace paraload::study {

class SchemaInputs : public CaseInputs {
  public:
    // `c` must outlive this; set() and scale() change it.
    explicit SchemaInputs(Case& c) : case_(c) {}
    // A text input is not dispersible: none, as for an unknown path.
    std::optional<InputInfo> describe(std::string_view path) const override;
    // An entry the case lacks (`decelerator.opening.stages[9].drag_area` of
    // three stages), a bad entry number.
    std::string why_none(std::string_view path) const override;
    void set(std::string_view path, double si) override;
    void scale(std::string_view path, double factor) override;

  private:
    Case& case_;
};

}  // namespace paraload::study
