// Reads a paraload CSV (`paraload run --csv`) back into plot data, one
// PlotData per RUN, in the order the runs first appear.
//
// The first line must be a header whose first field is RUN and which names
// at least the plotted columns (T, Z, DYPR, V, TENS, THEDEG, THEDDE, GAMDEG,
// ALPDEG); a CAAP column (the decelerator's drag area, which paraload's
// CSV always has) is read too, for the opening figure (plots.hpp: drag area
// and tension against time). A heading is NAME [UNIT], as paraload writes it (`TENS [N]`), or
// the bare NAME of the header written before units were added (`TENS`); a
// plotted column given in a unit other than paraload's is refused. Every other
// line must have as many fields as the header, an
// integer RUN, and a number (or `nan`, as the writer puts a non-finite
// value) in every other column. A blank last line is allowed. Anything else is
// refused with an InputError naming the file and the line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "paraload/io/input_error.hpp"
#include "paraload/io/output/plots.hpp"

namespace paraload {

// Each PlotData's title is the file's name (a CSV does not hold the HEADER
// card). Throws InputError, also when the file cannot be read.
std::vector<PlotData> read_run_csv(const std::string& path);

// The same from text; `file_name` is used in titles and messages.
std::vector<PlotData> parse_run_csv(std::string_view text, const std::string& file_name);

}  // namespace paraload
