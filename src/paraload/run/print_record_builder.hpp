// Assembles a printed block from a state and its evaluation (the main
// program's conversions before WRITE(IOUT,51)).
#pragma once

#include "paraload/dynamics/equations_of_motion.hpp"
#include "paraload/run/print_record.hpp"

namespace paraload {

PrintRecord build_print_record(const Model& m, double t, const State& s, const Evaluation& e);

}  // namespace paraload
