// The 1973 card deck of ZK886: 80-column cards in the order of the main
// program's READ statements (users manual section IV-1), numeric cards
// 8F10.0, text cards 20A4 (HEADER 13A6,A2).
//
// A deck holds a common part, read once (the text cards ATMOS, TIMEI, AREAI,
// the inflation schedule TTI/SSPI/MMA/IIYP, the gust table TTG/VVG, the Mach
// and angle-of-attack grids, the eight coefficient tables and the spring
// constant table TTENS/KKS: cards 1-149), then one case part of 11 cards per
// run, then the end card (`1.` in columns 1-2). Every run reuses the common
// part; each Case returned is complete.
//
// Fixed-size arrays are cut where their abscissae stop increasing; what
// follows must be zeros. Angles are converted from degrees to radians with
// the exact pi/180.
//
// The reader refuses a deck before any run starts: a missing card stops the
// parse at once; malformed fields are all collected; then, when every field
// reads, the table layout and validate_case() of every run are checked and
// all their problems reported. Each problem names the file, `card N`, the
// FORTRAN field and what was expected and found.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "paraload/case.hpp"
#include "paraload/input/input_error.hpp"

namespace paraload {

struct Deck {
    std::string file;
    std::vector<Case> runs;  // at least one
};

// Reads and parses a deck file; the file name in messages is `path` as given.
// Throws InputError, also when the file cannot be read.
Deck read_deck_file(const std::string& path);

// Parses the text of a deck (LF or CRLF line endings); `file_name` is used in
// Case::origin and in messages. Throws InputError.
Deck parse_deck(std::string_view text, const std::string& file_name);

}  // namespace paraload
