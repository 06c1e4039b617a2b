#pragma once
/// \file allocations.hpp
/// The number of global operator new calls so far in test_geometry (one replacement operator new
/// per program: it is defined in surface_test.cpp).

namespace fuzzyforce::test {
long allocation_count() noexcept;
}  // namespace fuzzyforce::test
