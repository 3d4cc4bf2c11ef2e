// The printed blocks' storage is made resident a chunk ahead of the writes
// (run/print_record_storage.hpp): the blocks are unchanged, the pages just
// ahead of the last block are resident before they are written (no page
// fault), and no more than a chunk beyond the last block is.
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <vector>

#include "paraload/run/print_record_storage.hpp"

namespace paraload::run_internal {
namespace {

PrintRecord record(int i) {
    PrintRecord r{};
    r.time = 0.025 * i;
    r.altitude = 6096. - i;
    r.gust_velocity = -i;
    return r;
}

long minor_faults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

std::uintptr_t page_size() {
    return static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
}

// Whether the page holding `address` is resident.
bool resident(std::uintptr_t address) {
    unsigned char in_core = 0;
    const std::uintptr_t page = address & ~(page_size() - 1);
    EXPECT_EQ(mincore(reinterpret_cast<void*>(page), page_size(), &in_core), 0);
    return (in_core & 1) != 0;
}

// MADV_POPULATE_WRITE is Linux 5.14 or later.
bool populate_supported() {
#if defined(MADV_POPULATE_WRITE)
    const std::size_t n = page_size();
    void* p = mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return false;
    const bool ok = madvise(p, n, MADV_POPULATE_WRITE) == 0;
    munmap(p, n);
    return ok;
#else
    return false;
#endif
}

TEST(PrintRecordStorage, BlocksAreUnchangedThroughGrowthAndReallocation) {
    std::vector<PrintRecord> blocks;
    StoragePopulator storage;
    storage.ahead_of(blocks);  // no storage yet: nothing to do
    EXPECT_EQ(storage.calls(), 0);
    blocks.reserve(150);
    storage.ahead_of(blocks);
    for (int i = 0; i < 1000; ++i) {  // beyond the reserve: the vector moves
        blocks.push_back(record(i));
        storage.ahead_of(blocks);
    }
    ASSERT_EQ(blocks.size(), 1000u);
    for (int i = 0; i < 1000; ++i) {
        EXPECT_EQ(blocks[static_cast<std::size_t>(i)].time, 0.025 * i);
        EXPECT_EQ(blocks[static_cast<std::size_t>(i)].altitude, 6096. - i);
        EXPECT_EQ(blocks[static_cast<std::size_t>(i)].gust_velocity, -i);
    }
    // One call a chunk, not one a block.
    EXPECT_LE(storage.calls(), 40);
}

TEST(PrintRecordStorage, ResidentAheadOfTheWritesAndNoMoreThanAChunk) {
    if (!populate_supported()) GTEST_SKIP() << "madvise(MADV_POPULATE_WRITE) not supported here";
    // Far more than the run writes, as a reserve from TTT can be when the
    // run ends at HHH; large enough to be a fresh mapping of its own.
    std::vector<PrintRecord> blocks;
    blocks.reserve(20000);
    StoragePopulator storage;
    storage.ahead_of(blocks);
    const auto begin = reinterpret_cast<std::uintptr_t>(blocks.data());
    const std::size_t per_chunk = StoragePopulator::kChunk / sizeof(PrintRecord);
    // Under AddressSanitizer every write also touches its shadow memory,
    // whose fresh pages fault whatever the storage does: the count is not
    // the storage's there, and only the residency is checked.
#if defined(__SANITIZE_ADDRESS__)
    constexpr bool count_faults = false;
#else
    constexpr bool count_faults = true;
#endif
    for (std::size_t i = 0; i < 3 * per_chunk; ++i) {
        const long before = minor_faults();
        blocks.push_back(record(static_cast<int>(i)));
        if (count_faults) {
            EXPECT_EQ(minor_faults(), before) << "block " << i << " faulted";
        }
        storage.ahead_of(blocks);
    }
    const std::uintptr_t written = begin + blocks.size() * sizeof(PrintRecord);
    EXPECT_TRUE(resident(written));
    // What lies more than a chunk (and the page rounding) ahead was not touched.
    const std::uintptr_t far = written + StoragePopulator::kChunk + 2 * page_size();
    EXPECT_FALSE(resident(far));
    EXPECT_FALSE(resident(begin + blocks.capacity() * sizeof(PrintRecord) - 1));
    EXPECT_LE(storage.calls(), 4);
}

}  // namespace
}  // namespace paraload::run_internal
