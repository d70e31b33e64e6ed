#pragma once
/// @file count_allocations.h
/// Heap-allocation counting for tests (in the style of Drake's LimitMalloc): the test binary
/// replaces the global operator new/delete (count_allocations.cc, the only definition in the
/// binary) with counting wrappers around malloc/free, and CountAllocations reports how many
/// operator new calls the current thread made while it was alive.
///
///   {
///     CountAllocations guard;
///     controller.Compute(y, s, s_dot);
///     n = guard.num_allocations();
///   }
///   EXPECT_EQ(n, 0);   // assert outside the scope: gtest itself allocates
///
/// Every form of operator new is counted (plain, array, nothrow, aligned). Direct malloc calls
/// are not. Because the replacements only forward to malloc/free, sanitizers (ASan) still see
/// and check every allocation.

namespace suspsim::test_support {

class CountAllocations {
 public:
  CountAllocations() noexcept;
  ~CountAllocations() = default;
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;

  /// operator new calls on this thread since construction.
  long long num_allocations() const noexcept;

 private:
  long long start_;
};

/// operator new calls on this thread since it started (for diagnostics).
long long ThreadAllocationCount() noexcept;

}  // namespace suspsim::test_support
