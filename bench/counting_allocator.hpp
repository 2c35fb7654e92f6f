#pragma once
// An allocator interposed on the whole process (malloc, calloc, realloc,
// posix_memalign, aligned_alloc, memalign, valloc and every operator new,
// aligned ones included), counting the allocations made while counting is
// on: a program linking counting_allocator.cpp sees every allocation of the
// libraries it loads too, the controller runtime's among them.
#include <cstdint>

namespace sptune::bench {

void start_counting_allocations();
// The allocations since start_counting_allocations().
std::uint64_t stop_counting_allocations();

}  // namespace sptune::bench
