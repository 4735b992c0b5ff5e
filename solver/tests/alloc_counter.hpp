// Counts heap allocations for the tests that check the right-hand-side paths allocate nothing.
// Link solver/tests/alloc_counter.cpp into the test executable: it replaces the global
// operator new / delete (once per program).
#pragma once

namespace heavesim::testutil {

/// Calls of the global operator new since the program started.
long allocationCount();

/// Allocations since construction.
struct AllocationWindow {
  long start = allocationCount();
  long count() const { return allocationCount() - start; }
};

}  // namespace heavesim::testutil
