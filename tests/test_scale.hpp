// The size at which the long tests run: their full size in the release
// suite, a tenth in the sanitizer build (SALTBED_SANITIZE), where the
// engine runs 9 to 35 times slower. The CMake variable SALTBED_TEST_SCALE
// sets it (cmake/SaltbedTestScale.cmake). A reduced test asserts the same
// thing on fewer hops or descents.

#pragma once

#include <cstdint>

namespace saltbed::test {

inline constexpr double kTestScale = SALTBED_TEST_SCALE;
static_assert(kTestScale >= 0.1 && kTestScale <= 1.0, "SALTBED_TEST_SCALE is in [0.1, 1]");

// `full` at the suite's scale, rounded to the nearest whole number.
constexpr std::uint64_t scaled(std::uint64_t full) {
  return static_cast<std::uint64_t>(static_cast<double>(full) * kTestScale + 0.5);
}

}  // namespace saltbed::test
