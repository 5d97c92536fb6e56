// Whether this test build is instrumented by a sanitizer, and how many of a
// long check's seeded cases it runs there.
#pragma once

namespace rumex::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;  // g++
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitized = true;  // clang
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// `all` cases in a plain build, `sanitized` under a sanitizer. A sanitizer
// build looks for memory errors and undefined behaviour, which the first few
// cases of a seeded sweep exercise as well as the hundredth; each costs 5-20
// times as much there. The plain build still runs every case, and the
// assertions on the cases run are the same.
constexpr int cases(int all, int sanitized) { return kSanitized ? sanitized : all; }

}  // namespace rumex::test
