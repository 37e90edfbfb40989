// Counts heap allocations (malloc, calloc, realloc; operator new calls malloc) made between
// start_counting() and stop_counting(). Link allocation_counter.cpp into the test binary: it
// interposes those functions for the whole binary.
#pragma once

namespace test_support {

void start_counting();
long stop_counting();  // the allocations since start_counting()

}  // namespace test_support
