#include "saltbed/require.hpp"

#include <cmath>

#include "saltbed/error.hpp"
#include "saltbed/support/number_text.hpp"

namespace saltbed {

namespace {

std::string bound_text(double value, std::string_view text) {
  return text.empty() ? shortest_text(value, ExponentForm::AsWritten) : std::string(text);
}

bool two_ends(const Range& range) {
  return range.low_end != Range::End::None && range.high_end != Range::End::None;
}

}  // namespace

std::string Range::bare_text() const {
  if (two_ends(*this)) {
    return std::string(low_end == End::Open ? "(" : "[") + bound_text(low, low_text) + ", " +
           bound_text(high, high_text) + (high_end == End::Open ? ")" : "]");
  }
  if (low_end != End::None) {
    return std::string(low_end == End::Open ? "> " : ">= ") + bound_text(low, low_text);
  }
  if (high_end != End::None) {
    return std::string(high_end == End::Open ? "< " : "<= ") + bound_text(high, high_text);
  }
  return "finite";
}

std::string Range::text() const {
  return two_ends(*this) ? "in " + bare_text() : bare_text();
}

std::string requirement_text(const Range& range, std::string_view unit) {
  std::string text = "must be ";
  if (two_ends(range)) {
    text += range.text();
  } else if (range.low_end == Range::End::None && range.high_end == Range::End::None) {
    text += "a finite number";
  } else {
    text += "a finite number " + range.text();
  }
  if (!unit.empty()) text += " (" + std::string(unit) + ")";
  return text;
}

void throw_out_of_range(double value, const Range& range, std::string_view what,
                        std::string_view unit) {
  throw InputError(std::string(what) + " " + requirement_text(range, unit) + ", got " +
                   shortest_text(value));
}

}  // namespace saltbed
