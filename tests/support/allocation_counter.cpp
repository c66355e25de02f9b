// Counts heap allocations at the malloc level, for the "allocates nothing" tests.
// The targets that link this file are linked with --wrap for malloc, calloc, realloc,
// aligned_alloc and posix_memalign (tdbn_count_allocations in tests/CMakeLists.txt), so every call
// to them from our objects and static libraries (the engine, the viewer, Eigen's inline
// allocator, the tests) comes here first, is counted, and goes on to the real function (the
// sanitizers' one under ASan). Every form of operator new and delete is replaced and goes through
// malloc and free, so allocations made by libstdc++ containers are counted as well, and memory
// always returns to the allocator it came from.
#include "allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_test_allocations{0};
void count() { g_test_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* __real_malloc(std::size_t n);
void* __real_calloc(std::size_t count, std::size_t n);
void* __real_realloc(void* p, std::size_t n);
void* __real_aligned_alloc(std::size_t alignment, std::size_t n);
int __real_posix_memalign(void** out, std::size_t alignment, std::size_t n);

void* __wrap_malloc(std::size_t n) {
    count();
    return __real_malloc(n);
}
void* __wrap_calloc(std::size_t count_, std::size_t n) {
    count();
    return __real_calloc(count_, n);
}
void* __wrap_realloc(void* p, std::size_t n) {
    count();
    return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(std::size_t alignment, std::size_t n) {
    count();
    return __real_aligned_alloc(alignment, n);
}
int __wrap_posix_memalign(void** out, std::size_t alignment, std::size_t n) {
    count();
    return __real_posix_memalign(out, alignment, n);
}
}

long allocation_count() { return g_test_allocations.load(std::memory_order_relaxed); }

namespace {
// Through the wrapped functions above: counted there, once.
void* allocate(std::size_t n) { return std::malloc(n ? n : 1); }
void* allocate_aligned(std::size_t n, std::align_val_t a) {
    const std::size_t al = static_cast<std::size_t>(a);
    return std::aligned_alloc(al, (n + al - 1) / al * al);
}
}  // namespace

void* operator new(std::size_t n) {
    if (void* p = allocate(n)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    if (void* p = allocate(n)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new(std::size_t n, std::align_val_t a) {
    if (void* p = allocate_aligned(n, a)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
    if (void* p = allocate_aligned(n, a)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
