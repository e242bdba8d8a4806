#pragma once
// Degrees and radians: the one conversion saltbed uses.
//
// The engine works in radians; degrees are for people (figures, panels,
// summary.json's angle histogram, compare's table). The arithmetic is fixed
// here because outputs depend on its last bit: degrees() multiplies by 180
// and then divides by pi (not one multiplication by 180 / pi, which rounds
// differently), as the seeded summaries' histogram bins were computed;
// radians() multiplies by the rounded pi / 180.

#include <numbers>

namespace saltbed {

constexpr double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

constexpr double radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

}  // namespace saltbed
