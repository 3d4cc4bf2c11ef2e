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

#include "paraload/dynamics/model.hpp"
#include "paraload/run/recorder.hpp"
#include "paraload/run/run_result.hpp"

namespace paraload {

// One column's unit as its heading writes it: "m/s^2" for kPrintColumnTable's
// "m/s2"; "" for a bare number.
std::string csv_column_unit(const PrintColumn& column);

// One column's heading: its FORTRAN name, then its unit as ` [unit]` unless
// it is a bare number.
std::string csv_column_heading(const PrintColumn& column);

void write_csv_header(std::ostream& out);

// Every column equal (NaN equal to NaN).
bool same_row(const PrintRecord& a, const PrintRecord& b);

// Every printed block, including the one after "RUN ENDED BY CONSTRAINT"
// unless it repeats the row before it exactly (an adaptive run that ends
// at T = TTT on the print schedule); the first column is result.run_number.
void write_csv_rows(std::ostream& out, const RunResult& result);

// The same rows streamed as the run makes them (a Recorder: run_case with
// RunOutputs), each written to `out` whole as it comes, the numbers the
// same to the last bit; the final block skipped when it repeats the row
// before it. `model` and `out` must outlive the recorder.
class CsvRecorder : public Recorder {
  public:
    CsvRecorder(const Model& model, std::ostream& out, int run_number);
    void row(double t, const State& s, const Evaluation& e, bool final) override;

  private:
    const Model& model_;
    std::ostream& out_;
    std::string run_;
    std::string line_;
    PrintRecord last_{};
    bool have_last_ = false;
};

}  // namespace paraload
