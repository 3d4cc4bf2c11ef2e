// The printed blocks of a run as CSV: one row per printed block, the 84
// quantities of the listing at full precision, for comparing runs without the
// listing's rounding.
//
// Header: RUN followed by the FORTRAN names of kPrintColumnTable (T, X, XD,
// ... VG, the header of the manual's sample rows), each with its unit in
// brackets: `T [s]`, `TENS [N]`, `XDD [m/s^2]`, `THPDDE [deg/s]`; a bare
// number (AM, CA, ...) has no unit. Values are the shortest
// text that reads back to the same double (std::to_chars); a NaN or an
// infinity is written `nan` (the run control reports how it arose).
#pragma once

#include <ostream>
#include <string>

#include "paraload/run/run_result.hpp"

namespace paraload {

// One column's heading: its FORTRAN name, then its unit as ` [unit]` unless
// it is a bare number.
std::string csv_column_heading(const PrintColumn& column);

void write_csv_header(std::ostream& out);

// Every printed block, including the one after "RUN ENDED BY CONSTRAINT";
// the first column is result.run_number.
void write_csv_rows(std::ostream& out, const RunResult& result);

}  // namespace paraload
