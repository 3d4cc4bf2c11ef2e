// Case rows through bytes (what the MPI ranks send): every bit back, the
// order kept, and bytes cut short or with a bad status refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "paraload/study/case_row_codec.hpp"

using namespace paraload::study;

namespace {

std::vector<CaseRow> awkward_rows() {
    CaseRow a;
    a.case_index = 0;
    a.inputs = {187.5, -0.0, std::numeric_limits<double>::denorm_min()};
    a.outputs = {1.2345678901234567e6, std::numeric_limits<double>::infinity(),
                 std::bit_cast<double>(std::uint64_t{0x7ff8000000000123})};  // a NaN payload
    CaseRow b;
    b.case_index = std::numeric_limits<std::uint64_t>::max();
    b.status = CaseStatus::numerical_failure;
    b.message = std::string("step size \0 underflow at t = 3.2 s", 34);
    b.inputs = {1.0 / 3.0, 0.1, 0.2};
    b.outputs = {std::nan(""), 0, -1e-300};
    CaseRow c;
    c.case_index = 41;
    c.status = CaseStatus::failed;
    c.message = "decelerator.mass: -3 kg is below the plausible range";
    return {a, b, c};  // c: no inputs, no outputs
}

}  // namespace

TEST(CaseRowCodec, RowsComeBackBitForBitInOrder) {
    const auto rows = awkward_rows();
    std::vector<std::byte> bytes;
    for (const auto& r : rows) encode_row(r, bytes);
    const auto back = decode_rows(bytes);
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_TRUE(back[i].identical(rows[i])) << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[0].outputs[2]), 0x7ff8000000000123u);
    EXPECT_TRUE(std::signbit(back[0].inputs[1]));
    EXPECT_EQ(back[1].message.size(), 34u);
}

TEST(CaseRowCodec, NoBytesAreNoRows) {
    EXPECT_TRUE(decode_rows({}).empty());
}

TEST(CaseRowCodec, BytesCutShortAnywhereAreRefused) {
    std::vector<std::byte> bytes;
    for (const auto& r : awkward_rows()) encode_row(r, bytes);
    std::vector<std::size_t> row_ends;
    {
        std::vector<std::byte> b;
        for (const auto& r : awkward_rows()) {
            encode_row(r, b);
            row_ends.push_back(b.size());
        }
    }
    for (std::size_t n = 1; n < bytes.size(); ++n) {
        const std::span<const std::byte> cut(bytes.data(), n);
        if (std::find(row_ends.begin(), row_ends.end(), n) != row_ends.end()) {
            EXPECT_NO_THROW(decode_rows(cut)) << n;  // whole rows
        } else {
            EXPECT_THROW(decode_rows(cut), CaseRowCodecError) << n;
        }
    }
}

TEST(CaseRowCodec, AHugeCountIsRefusedNotAllocated) {
    CaseRow r;
    r.inputs = {1.0};
    std::vector<std::byte> bytes;
    encode_row(r, bytes);
    // The inputs' count follows the index (8), status (1), message length (8).
    const std::uint64_t huge = std::uint64_t{1} << 62;
    std::memcpy(bytes.data() + 17, &huge, sizeof huge);
    EXPECT_THROW(decode_rows(bytes), CaseRowCodecError);
}

TEST(CaseRowCodec, AnUnknownStatusIsRefused) {
    std::vector<std::byte> bytes;
    encode_row(CaseRow{}, bytes);
    bytes[8] = std::byte{7};
    EXPECT_THROW(decode_rows(bytes), CaseRowCodecError);
}
