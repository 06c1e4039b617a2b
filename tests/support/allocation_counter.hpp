#pragma once
/// \file allocation_counter.hpp
/// Counting every heap allocation of a test program, for the zero-allocation tests.
///
/// What is counted, while an AllocationCounter is alive (a global flag, so any thread counts):
///  - every replaceable global operator new: plain, array, nothrow, aligned and aligned nothrow
///    (the matching operator deletes are replaced too, so the pairs stay consistent);
///  - every call of malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign, replaced
///    by counting forwarders to glibc's own allocator (__libc_malloc and friends), so allocations
///    inside Eigen (which uses std::malloc) or any C library are seen as well. Under
///    AddressSanitizer the malloc family is left to the sanitizer and only operator new is
///    counted (FF_ALLOC_TEST_COUNT_MALLOC is then 0).
/// The replacements are program-wide: include this header in exactly ONE translation unit of a
/// test executable (the C++ rules allow one definition per program). They only count when armed
/// and otherwise behave exactly like the default ones, so the program's other tests are
/// unaffected.

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define FF_ALLOC_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FF_ALLOC_TEST_COUNT_MALLOC 0
#endif
#endif
#ifndef FF_ALLOC_TEST_COUNT_MALLOC
#define FF_ALLOC_TEST_COUNT_MALLOC 1
#endif

namespace {

std::atomic<bool> g_armed{false};
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

inline void count_new() noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_new_calls.fetch_add(1, std::memory_order_relaxed);
}

[[maybe_unused]] inline void count_malloc() noexcept {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace

#if FF_ALLOC_TEST_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void __libc_free(void* p);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  count_malloc();
  return __libc_malloc(size);
}
void free(void* p) noexcept { __libc_free(p); }
void* calloc(std::size_t n, std::size_t size) noexcept {
  count_malloc();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_malloc();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_malloc();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

// the raw allocators behind operator new: glibc's directly, so a new is not also a malloc
void* raw_alloc(std::size_t size) noexcept {
#if FF_ALLOC_TEST_COUNT_MALLOC
  return __libc_malloc(size == 0 ? 1 : size);
#else
  return std::malloc(size == 0 ? 1 : size);
#endif
}

void* raw_aligned_alloc(std::size_t size, std::size_t alignment) noexcept {
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
#if FF_ALLOC_TEST_COUNT_MALLOC
  return __libc_memalign(alignment, size == 0 ? 1 : size);
#else
  void* p = nullptr;
  return posix_memalign(&p, alignment, size == 0 ? 1 : size) == 0 ? p : nullptr;
#endif
}

void raw_free(void* p) noexcept {
#if FF_ALLOC_TEST_COUNT_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}

void* throwing_new(std::size_t size) {
  count_new();
  for (;;) {
    if (void* p = raw_alloc(size)) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

void* throwing_aligned_new(std::size_t size, std::align_val_t al) {
  count_new();
  for (;;) {
    if (void* p = raw_aligned_alloc(size, static_cast<std::size_t>(al))) return p;
    std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

void* nothrow_new(std::size_t size) noexcept {
  try {
    return throwing_new(size);
  } catch (...) {
    return nullptr;
  }
}

void* nothrow_aligned_new(std::size_t size, std::align_val_t al) noexcept {
  try {
    return throwing_aligned_new(size, al);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

void* operator new(std::size_t size) { return throwing_new(size); }
void* operator new[](std::size_t size) { return throwing_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return nothrow_new(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return nothrow_new(size); }
void* operator new(std::size_t size, std::align_val_t al) { return throwing_aligned_new(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) {
  return throwing_aligned_new(size, al);
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrow_aligned_new(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrow_aligned_new(size, al);
}

void operator delete(void* p) noexcept { raw_free(p); }
void operator delete[](void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t) noexcept { raw_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }

namespace fuzzyforce::testing {

// allocations seen between construction and destruction
class AllocationCounter {
 public:
  AllocationCounter() noexcept {
    g_new_calls.store(0);
    g_malloc_calls.store(0);
    g_armed.store(true);
  }
  ~AllocationCounter() { stop(); }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  void stop() noexcept { g_armed.store(false); }
  long new_calls() const noexcept { return g_new_calls.load(); }
  long malloc_calls() const noexcept { return g_malloc_calls.load(); }
  long total() const noexcept { return new_calls() + malloc_calls(); }
};

// keeps the compiler from removing an allocation whose result is unused
template <class T>
void escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

}  // namespace fuzzyforce::testing
