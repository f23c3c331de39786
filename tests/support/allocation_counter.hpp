/// @file
/// Counts global operator new calls so a test can assert that a hot-path call does not allocate.
/// Include in exactly one translation unit of a test executable (it replaces the global operator new).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace robossis::test {
inline std::atomic<long> g_allocations{0};
/// Number of global allocations made while running f().
template <class F>
long count_allocations(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}
}  // namespace robossis::test

// The replacements pair malloc with free; GCC cannot see that and warns about the delete operators.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t n) {
  ++robossis::test::g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
