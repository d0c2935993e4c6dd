#pragma once
// Counts heap allocations: a test binary that links
// tests/support/allocation_counter.cpp has its global operator new
// replaced by one that counts every call.
namespace scarab::testing {

/// Allocations since the program started.
long allocation_count();

}  // namespace scarab::testing
