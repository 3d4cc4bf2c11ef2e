// Case rows as bytes, for sending between processes (the MPI ranks of a
// study): each double as its 64 bits, so that a row decoded is identical
// (CaseRow::identical) to the row encoded, NaNs and -0.0 included. The
// bytes are in the machine's own order: the ranks of one study run the
// same build on one kind of machine.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "paraload/study/study_store.hpp"

namespace paraload::study {

class CaseRowCodecError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Appends `row` to `bytes`.
void encode_row(const CaseRow& row, std::vector<std::byte>& bytes);

// Every row of `bytes`, in the order encoded; CaseRowCodecError when the
// bytes end inside a row or hold an unknown status.
std::vector<CaseRow> decode_rows(std::span<const std::byte> bytes);

}  // namespace paraload::study
