#pragma once
// The one family of range checks. A Range is the set of values a number may
// take (always finite: NaN and infinities fail every range); the require_*
// functions throw an InputError that names what was checked, the range and
// the value. The scene schema (scene_schema.hpp) keeps each key's Range, so
// a key's range is written once and read by the checks, the scene file's
// comments and docs/scenes.md.

#include <string>
#include <string_view>

namespace saltbed {

struct Range {
  enum class End { None, Open, Closed };
  End low_end = End::None;
  double low = 0.0;
  // How the bound is written ("pi/4"); empty: the number itself.
  std::string_view low_text = {};
  End high_end = End::None;
  double high = 0.0;
  std::string_view high_text = {};

  static constexpr Range greater_than(double low, std::string_view text = {}) {
    return {End::Open, low, text};
  }
  static constexpr Range at_least(double low, std::string_view text = {}) {
    return {End::Closed, low, text};
  }
  // [low, high], (low, high), [low, high) or (low, high].
  static constexpr Range between(End low_end, double low, double high, End high_end,
                                 std::string_view low_text = {},
                                 std::string_view high_text = {}) {
    return {low_end, low, low_text, high_end, high, high_text};
  }

  // Finite and within both ends. Inline: the checks run on every impact.
  // Written as !(value > low) and so on, so that NaN fails too.
  constexpr bool contains(double value) const {
    if (!(value - value == 0.0)) return false;  // NaN or an infinity
    if (low_end == End::Open && !(value > low)) return false;
    if (low_end == End::Closed && !(value >= low)) return false;
    if (high_end == End::Open && !(value < high)) return false;
    if (high_end == End::Closed && !(value <= high)) return false;
    return true;
  }
  // "> 0", ">= 0", "in [0, 1]", "in [0, pi/4)"; "finite" without ends.
  std::string text() const;
  // "[0, 1]" for two ends, otherwise text(): the form of a table column.
  std::string bare_text() const;
};

inline constexpr Range kAnyFinite{};
inline constexpr Range kPositive = Range::greater_than(0.0);
inline constexpr Range kNonNegative = Range::at_least(0.0);

// "must be a finite number > 0 (m/s)", "must be in [0, 1]": the requirement
// as a message states it; the unit in parentheses when not empty.
std::string requirement_text(const Range& range, std::string_view unit = {});

// Throws InputError("<what> <requirement>, got <value>").
[[noreturn]] void throw_out_of_range(double value, const Range& range, std::string_view what,
                                     std::string_view unit);

// Throws InputError("<what> <requirement>, got <value>") unless the range
// contains the value. The test is inline, the message built only on failure.
inline void require_in(double value, const Range& range, std::string_view what,
                       std::string_view unit = {}) {
  if (!range.contains(value)) throw_out_of_range(value, range, what, unit);
}
inline void require_positive(double value, std::string_view what, std::string_view unit = {}) {
  require_in(value, kPositive, what, unit);
}
inline void require_non_negative(double value, std::string_view what,
                                 std::string_view unit = {}) {
  require_in(value, kNonNegative, what, unit);
}
inline void require_finite(double value, std::string_view what, std::string_view unit = {}) {
  require_in(value, kAnyFinite, what, unit);
}

}  // namespace saltbed
