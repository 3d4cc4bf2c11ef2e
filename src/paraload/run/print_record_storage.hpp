// The printed blocks' storage made resident ahead of the writes.
//
// A short run's blocks go into fresh memory, and on a virtual machine a
// page's first write costs a page fault, dearer than making the same pages
// resident inside one system call (measured in docs/numerics.md,
// "Start-up"). A
// StoragePopulator asks the kernel for the next chunk of the vector's
// capacity (madvise MADV_POPULATE_WRITE, Linux 5.14) whenever the blocks
// come within a record of the part made resident so far: at most one chunk
// more than the run writes, whatever the vector reserved. Only a hint: the
// contents are not touched, and where the call is not known (or fails)
// nothing happens but the usual page faults.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "paraload/run/print_record.hpp"

namespace paraload::run_internal {

class StoragePopulator {
  public:
    static constexpr std::size_t kChunk = 64 * 1024;  // bytes made resident per call

    // After the vector's reserve() and after every append.
    void ahead_of(const std::vector<PrintRecord>& blocks) {
        const auto begin = reinterpret_cast<std::uintptr_t>(blocks.data());
        const std::uintptr_t written = begin + blocks.size() * sizeof(PrintRecord);
        if (begin == base_ && written + sizeof(PrintRecord) <= resident_end_) return;
        if (begin != base_) {  // the first call, or the vector moved: what it holds is resident
            base_ = begin;
            resident_end_ = written;
        }
        const std::uintptr_t capacity_end = begin + blocks.capacity() * sizeof(PrintRecord);
        if (resident_end_ >= capacity_end) return;
        resident_end_ = populate(resident_end_, std::min(resident_end_ + kChunk, capacity_end));
        ++calls_;
    }

    // The madvise calls made (for the tests).
    long calls() const { return calls_; }

  private:
    // Makes [from, to) resident, whole pages; returns the end of what it
    // covered (`to` rounded up to a page), or `to` when not supported.
    static std::uintptr_t populate(std::uintptr_t from, std::uintptr_t to);

    std::uintptr_t base_ = 0, resident_end_ = 0;
    long calls_ = 0;
};

}  // namespace paraload::run_internal
