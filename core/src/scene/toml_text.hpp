#pragma once
// TOML values as text, for the scene writer: toml++ quotes and escapes
// strings; floats are written in the shortest form that reads back exactly.

#include <string>
#include <string_view>

namespace saltbed {

// A basic string, quoted and escaped by toml++ ("a\"b", "\u0001"); UTF-8
// text is kept as it is.
std::string toml_string(std::string_view text);

// Whether toml++ writes `text` as a string that reads back to the same
// bytes: false for text that is not UTF-8 (which TOML cannot hold).
bool toml_round_trips(std::string_view text);

// A TOML float: the shortest round-trip form, with ".0" when it would
// otherwise read as an integer ("1000" -> "1000.0"); inf and nan are TOML.
std::string toml_real(double value);

}  // namespace saltbed
