#pragma once
// Errors of scene files (scene_file.hpp): where a value came from, and the
// one-line InputError that names the source, the position, the key and
// what was expected.

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

namespace saltbed {

// Where a value came from, for messages.
struct Where {
  const std::string& source;
  // The parsed file, to find the line of a key; null for set_scene_value
  // and validate_scene, which have no lines.
  const toml::table* document = nullptr;
  // Keys the text gave explicitly (for "given" checks such as
  // roughness_height > 0).
  const std::vector<std::string>* given = nullptr;

  bool gave(std::string_view key) const;
};

// "<source>[:line:column]: <key>: <what>". The position is that of
// `region` when given, otherwise that of the key in the document.
[[noreturn]] void fail(const Where& where, std::string_view key, std::string_view what,
                       const toml::source_region* region = nullptr);

// "an integer", "a string", ...: what a node is, for "expected ..., got ...".
std::string type_name(const toml::node& node);

// Known keys of a table, for the message about an unknown one.
std::string keys_of_table(std::string_view table);

// An unknown key or table, with the nearest known name as a suggestion.
[[noreturn]] void fail_unknown(const Where& where, std::string_view key, bool is_table,
                               const toml::source_region* region);

}  // namespace saltbed
