#include "explorer/scene_entries.hpp"

#include <sstream>

#include "saltbed/scene_file.hpp"

namespace saltbed::explorer {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

std::vector<SceneEntry> scene_entries(const Scene& scene) {
  std::vector<SceneEntry> entries;
  std::istringstream in(scene_to_toml(scene));
  std::string line, table;
  while (std::getline(in, line)) {
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    if (text[0] == '[') {
      table = text.substr(1, text.find(']') - 1);
      continue;
    }
    const auto equals = text.find('=');
    if (equals == std::string::npos) continue;
    SceneEntry entry;
    entry.key = (table.empty() ? "" : table + ".") + trimmed(text.substr(0, equals));
    std::string rest = text.substr(equals + 1);
    if (const auto hash = rest.find('#'); hash != std::string::npos) {
      entry.comment = trimmed(rest.substr(hash + 1));
      rest.erase(hash);
    }
    entry.value = trimmed(rest);
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace saltbed::explorer
