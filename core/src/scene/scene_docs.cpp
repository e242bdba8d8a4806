#include "saltbed/scene/scene_docs.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "saltbed/error.hpp"
#include "saltbed/scene/scene_schema.hpp"
#include "toml_text.hpp"

namespace saltbed {

namespace {

constexpr std::string_view kBegin = "<!-- keys: ";
constexpr std::string_view kBeginEnd = " -->";
constexpr std::string_view kEnd = "<!-- /keys -->";

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> words;
  std::istringstream in{std::string(text)};
  for (std::string word; in >> word;) words.push_back(word == "top" ? "" : word);
  return words;
}

std::string type_and_unit(const SceneKey& key) {
  switch (key.type) {
    case KeyType::Real:
    case KeyType::OptionalReal: return std::string(key.unit);
    case KeyType::Count: return key.unit.empty() ? "integer" : std::string(key.unit);
    case KeyType::Boolean: return "boolean";
    case KeyType::Text:
    case KeyType::Choice: return "string";
    case KeyType::Vector2: return std::string("[x, y], ").append(key.unit);
  }
  return {};
}

std::string range_column(const SceneKey& key) {
  switch (key.type) {
    case KeyType::Real:
    case KeyType::OptionalReal:
      return key.range_rule.empty() ? key.range.bare_text() : std::string(key.range_rule);
    case KeyType::Count: return std::to_string(key.minimum) + " to 2^63 - 1";
    case KeyType::Boolean: return "true, false";
    case KeyType::Text: return "non-empty UTF-8";
    case KeyType::Choice: {
      std::string names;
      for (const std::string_view name : key.choices) {
        if (!names.empty()) names += ", ";
        names.append("`").append(toml_string(name)).append("`");
      }
      return names;
    }
    case KeyType::Vector2: return std::string("two numbers, each ").append(key.range.bare_text());
  }
  return {};
}

// TOML text in code quotes; the phrases of keys without a default as they are.
std::string default_column(const SceneKey& key) {
  const std::string_view text = key.default_text;
  for (const std::string_view phrase : {"required", "none", "not given"}) {
    if (text.starts_with(phrase)) return std::string(text);
  }
  // Appended piece by piece: GCC 12 warns falsely on "`" + std::string.
  return std::string(1, '`').append(text).append("`");
}

}  // namespace

std::string scene_key_table(std::string_view tables) {
  const std::vector<std::string> names = split_words(tables);
  for (const std::string& name : names) {
    if (!name.empty() && !is_scene_table(name)) {
      throw InputError(std::string("scene docs: no table [").append(name).append("] in the scene schema"));
    }
  }
  // One table: its keys by their leaf; several: by their dotted path.
  const bool leaves = names.size() == 1;
  std::string out = "| key | type, unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const SceneKey& key : scene_keys()) {
    if (std::find(names.begin(), names.end(), key.table()) == names.end()) continue;
    out.append("| `").append(leaves ? key.leaf() : key.path).append("` | ");
    out.append(type_and_unit(key)).append(" | ").append(default_column(key)).append(" | ");
    out.append(range_column(key)).append(" | ").append(key.doc).append(" |\n");
  }
  return out;
}

std::string update_scene_docs(std::string_view text) {
  std::string out;
  std::size_t at = 0;
  std::vector<std::string> covered;  // the tables the marks name
  while (true) {
    const std::size_t begin = text.find(kBegin, at);
    if (begin == std::string_view::npos) break;
    const std::size_t names_end = text.find(kBeginEnd, begin + kBegin.size());
    const std::size_t end = text.find(kEnd, begin);
    if (names_end == std::string_view::npos || end == std::string_view::npos || end < names_end) {
      throw InputError("scene docs: a \"<!-- keys: ... -->\" mark without its \"<!-- /keys -->\"");
    }
    const std::size_t body = names_end + kBeginEnd.size();
    const std::string_view tables = text.substr(begin + kBegin.size(), names_end - begin -
                                                                         kBegin.size());
    out.append(text.substr(at, body - at)).append("\n").append(scene_key_table(tables));
    for (std::string& name : split_words(tables)) covered.push_back(std::move(name));
    at = end;
  }
  // Every key must stand in some table: a document without the marks, or
  // without the mark of a table the schema has, would pass as up to date
  // while it documents none or only part of the keys.
  for (const SceneKey& key : scene_keys()) {
    if (std::find(covered.begin(), covered.end(), key.table()) != covered.end()) continue;
    const std::string table = key.table().empty() ? "top" : std::string(key.table());
    throw InputError("scene docs: no \"<!-- keys: " + table + " -->\" mark for the key " +
                     std::string(key.path) + ": every table of the scene schema needs one");
  }
  out.append(text.substr(at));
  return out;
}

}  // namespace saltbed
