/// @file
/// Counts heap calls so a test can assert that a hot-path call never touches the heap. Include in exactly
/// one translation unit of a test executable: it replaces the global operator new / delete and defines
/// malloc, calloc, realloc, free, aligned_alloc, posix_memalign and memalign, forwarding to glibc's
/// __libc_* entry points. Eigen's dynamic storage goes through malloc, not operator new, so counting
/// operator new alone would miss it. The executable's definitions interpose the shared libraries' calls
/// too (libstdc++, robossis_c). Calls are counted only inside count_allocations(), so the test framework's
/// own allocations elsewhere do not matter.
///
/// Under AddressSanitizer or ThreadSanitizer the sanitizer's runtime owns malloc and operator new (its
/// interceptors must stay in place), so nothing is replaced there: the counter installs the sanitizer's
/// allocation hooks instead (__sanitizer_install_malloc_and_free_hooks), which see the same calls, malloc
/// family and operator new alike.
#pragma once

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ROBOSSIS_TEST_SANITIZER_HEAP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ROBOSSIS_TEST_SANITIZER_HEAP 1
#endif
#endif

#if !defined(ROBOSSIS_TEST_SANITIZER_HEAP) && !defined(__GLIBC__)
#error "allocation_counter.hpp forwards to glibc's __libc_malloc family; it needs glibc"
#endif

#if defined(ROBOSSIS_TEST_SANITIZER_HEAP)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
#else
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void* __libc_memalign(std::size_t alignment, std::size_t n);
void __libc_free(void* p);
}
#endif

namespace robossis::test {

/// Heap calls seen while counting: allocations (operator new, malloc, calloc, realloc, the aligned
/// variants) and releases (operator delete, free of a non-null pointer).
struct HeapCalls {
  long allocations = 0;
  long releases = 0;
  [[nodiscard]] long total() const noexcept { return allocations + releases; }
};

inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_heap_allocations{0};
inline std::atomic<long> g_heap_releases{0};

inline void note_allocation() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_heap_allocations.fetch_add(1, std::memory_order_relaxed);
}
inline void note_release(void* p) noexcept {
  if (p != nullptr && g_counting.load(std::memory_order_relaxed))
    g_heap_releases.fetch_add(1, std::memory_order_relaxed);
}

/// Heap calls (of any thread) made while running f().
template <class F>
HeapCalls count_heap_calls(F&& f) {
  const long a0 = g_heap_allocations.load(), r0 = g_heap_releases.load();
  g_counting.store(true);
  f();
  g_counting.store(false);
  return {g_heap_allocations.load() - a0, g_heap_releases.load() - r0};
}

/// Number of heap calls (allocations and releases) made while running f().
template <class F>
long count_allocations(F&& f) {
  return count_heap_calls(static_cast<F&&>(f)).total();
}

/// Keeps a pointer observable so the compiler cannot drop the allocation that produced it.
inline void escape(const void* p) noexcept { asm volatile("" : : "g"(p) : "memory"); }

}  // namespace robossis::test

#if defined(ROBOSSIS_TEST_SANITIZER_HEAP)
namespace robossis::test {
inline void sanitizer_malloc_hook(const volatile void*, std::size_t) { note_allocation(); }
inline void sanitizer_free_hook(const volatile void* p) { note_release(const_cast<void*>(p)); }
inline const int g_sanitizer_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(&sanitizer_malloc_hook, &sanitizer_free_hook);
}  // namespace robossis::test
#else
extern "C" {
void* malloc(std::size_t n) noexcept {
  robossis::test::note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  robossis::test::note_allocation();
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  robossis::test::note_allocation();
  return __libc_realloc(p, n);
}
void free(void* p) noexcept {
  robossis::test::note_release(p);
  __libc_free(p);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  robossis::test::note_allocation();
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  robossis::test::note_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) noexcept {
  robossis::test::note_allocation();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr && n != 0) return ENOMEM;
  *out = p;
  return 0;
}
}

// Replaced so each counts once (the default ones would reach malloc through libstdc++, which also works,
// but this keeps new/delete counted even if libstdc++ were linked statically).
void* operator new(std::size_t n) {
  robossis::test::note_allocation();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept {
  robossis::test::note_release(p);
  __libc_free(p);
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
void operator delete[](void* p, std::size_t) noexcept { operator delete(p); }
#endif  // ROBOSSIS_TEST_SANITIZER_HEAP
