// The infinite-mass setups of the opening's tests, from examples/
// reefed_main.toml: a 1e7 kg forebody the opening hardly slows, and one
// stage (full open: n = 10, j = 2, C_o = 1.3, t_d = 0.5 s). Each test then
// sets its own end time, attitude and riser.
#pragma once

#include <string>

#include "text_file.hpp"

namespace paraload::test {

inline std::string heavy_one_stage_case() {
    std::string text = read_text(std::string(PARALOAD_TEST_DATA) + "/../examples/reefed_main.toml");
    text = replaced(text, "mass = \"6200 slug\"", "mass = \"1e7 kg\"");
    text = replaced(text, "pitch_inertia = \"1.8e7 slug*ft^2\"", "pitch_inertia = \"1e12 kg*m^2\"");
    // One stage: cut the reefed stages off the front.
    const auto first = text.find("[[decelerator.opening.stages]]");
    const auto full = text.find("[[decelerator.opening.stages]]              # full open");
    text.erase(first, full - first);
    text = replaced(text, "fill_constant = 12.77", "fill_constant = 10");
    return replaced(text, "growth_exponent = 1\noverinflation = 1",
                    "growth_exponent = 2\noverinflation = 1.3\ndeflation_time = \"0.5 s\"");
}

}  // namespace paraload::test
