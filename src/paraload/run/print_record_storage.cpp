#include "paraload/run/print_record_storage.hpp"

#include <unistd.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace paraload::run_internal {

std::uintptr_t StoragePopulator::populate(std::uintptr_t from, std::uintptr_t to) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    // Whole pages: the allocation's first and last pages are its own or the
    // heap's, all mapped, and populating does not change what they hold.
    const std::uintptr_t first = from & ~(page - 1), last = (to + page - 1) & ~(page - 1);
    madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
    return last;
#else
    (void)from;
    return to;
#endif
}

}  // namespace paraload::run_internal
