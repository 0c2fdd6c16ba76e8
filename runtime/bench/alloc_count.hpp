// Counts heap allocations, to show that a timed call allocates nothing. dyngen-bench defines
// malloc (forwarding to glibc's __libc_malloc), so every allocation of the process is seen:
// operator new, Eigen's aligned_malloc, and those inside libkdl and libstdc++.
#pragma once
#include <cstdint>

namespace dyngen_bench {

std::uint64_t allocations();     // malloc/calloc/realloc calls so far
bool allocation_counting_works();  // false if malloc is not interposed on this platform

}  // namespace dyngen_bench
