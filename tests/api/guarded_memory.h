#pragma once
// Client memory that ends where an unreadable page begins, so a read past its end faults in every
// build, not only under ASan: the API tests' way to hold what tests/fuzz checks with ASan (a call reads
// no more than GL says it reads).

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

namespace swgl::test {

class GuardedMemory {
  public:
    explicit GuardedMemory(size_t size) {
        const size_t page = size_t(sysconf(_SC_PAGESIZE));
        mappedBytes_ = (size + page - 1) / page * page + page;
        mapping_ = static_cast<uint8_t*>(
            mmap(nullptr, mappedBytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
        uint8_t* guard = mapping_ + mappedBytes_ - page;
        mprotect(guard, page, PROT_NONE);
        data_ = guard - size;
    }
    ~GuardedMemory() { munmap(mapping_, mappedBytes_); }
    GuardedMemory(const GuardedMemory&) = delete;
    GuardedMemory& operator=(const GuardedMemory&) = delete;

    // `size` bytes; with size 0, the first byte of the guard page.
    uint8_t* data() const { return data_; }

  private:
    uint8_t* mapping_ = nullptr;
    uint8_t* data_ = nullptr;
    size_t mappedBytes_ = 0;
};

} // namespace swgl::test
