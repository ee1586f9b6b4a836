#pragma once
// Whether the test executable is the AddressSanitizer build (tools/sanitize), and the sample
// counts of the heaviest randomised comparisons there. The sanitized suite is there for
// memory errors and undefined behaviour, which a tenth of the random poses of a comparison
// against FCL reaches as well as all of them (the same code paths, ten times over instead of
// a hundred); it runs about seven times slower, and the Release suite draws every sample.

#include <algorithm>

namespace nudge::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `n` samples, a tenth of them (at least 1) in the sanitized build.
inline int SampleCount(int n) { return kSanitizedBuild ? std::max(1, n / 10) : n; }

}  // namespace nudge::test
