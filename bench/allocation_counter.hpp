#pragma once
// Counts the program's heap allocations through operator new, so the bench can show that the
// timed plans allocate nothing (the core itself has no allocation symbol at all; this checks
// the whole timed loop, observer and bookkeeping included).
#include <cstdint>

namespace quadgrasp::bench {

// operator new / new[] calls so far in this process.
std::uint64_t heap_allocations();

}  // namespace quadgrasp::bench
