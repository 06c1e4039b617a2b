#pragma once
/// \file sanitizers.hpp
/// Whether this test program is built under AddressSanitizer (scripts/sanitize.sh), for the few
/// tests whose grid repeats one code path many times to check a physical claim. Under the
/// sanitizers such a test runs a covering part of its grid (every controller kind, every contact
/// model, every code path of the full grid at least once), which is what a memory or
/// undefined-behaviour check needs; the Release suite runs the whole grid and checks the claim.

#if defined(__SANITIZE_ADDRESS__)
#define FF_TEST_UNDER_SANITIZERS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FF_TEST_UNDER_SANITIZERS 1
#endif
#endif
#ifndef FF_TEST_UNDER_SANITIZERS
#define FF_TEST_UNDER_SANITIZERS 0
#endif

namespace fuzzyforce::test {

/// True in the sanitizer build: run the covering part of a grid, not all of it.
inline constexpr bool kUnderSanitizers = FF_TEST_UNDER_SANITIZERS != 0;

}  // namespace fuzzyforce::test
