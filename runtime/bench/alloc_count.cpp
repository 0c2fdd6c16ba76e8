// Interposes malloc, calloc and realloc to count calls (glibc only; elsewhere the count stays 0).
#include "alloc_count.hpp"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>

namespace {
std::atomic<std::uint64_t> g_allocations{0};
}

#if defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);

void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif

namespace dyngen_bench {

std::uint64_t allocations() { return g_allocations.load(std::memory_order_relaxed); }

bool allocation_counting_works() {
  const std::uint64_t before = allocations();
  int* p = new int(7);
  benchmark::DoNotOptimize(p);  // keeps the pair from being elided
  delete p;
  return allocations() > before;
}

}  // namespace dyngen_bench
