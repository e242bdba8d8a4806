#include "explorer/scene_entries.hpp"

#include <algorithm>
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

// "# impact_level: not given, bed.mean_diameter / 2": the leaf and what
// stands in for it, or false for any other comment.
bool not_given_line(const std::string& text, std::string& leaf, std::string& stand_in) {
  static const std::string kMarker = ": not given, ";
  const auto marker = text.find(kMarker);
  if (text.size() < 2 || text[0] != '#' || marker == std::string::npos) return false;
  leaf = trimmed(text.substr(1, marker - 1));
  if (leaf.empty() || leaf.find(' ') != std::string::npos) return false;
  stand_in = trimmed(text.substr(marker + kMarker.size()));
  return true;
}

}  // namespace

std::vector<SceneEntry> scene_entries(const Scene& scene) {
  std::vector<SceneEntry> entries;
  std::istringstream in(scene_to_toml(scene));
  std::string line, table;
  while (std::getline(in, line)) {
    const std::string text = trimmed(line);
    if (text.empty()) continue;
    if (text[0] == '#') {
      std::string leaf, stand_in;
      if (!table.empty() && not_given_line(text, leaf, stand_in)) {
        SceneEntry entry;
        entry.key = table + "." + leaf;
        entry.comment = "not given: " + stand_in;
        entry.given = false;
        entries.push_back(std::move(entry));
      }
      continue;
    }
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

const std::vector<std::string_view>& bed_model_parameter_keys() {
  static const std::vector<std::string_view> keys{
      "bed.lattice_origin", "bed.impact_level", "bed.neighbour_spacing_ratio",
      "bed.placement_segment_ratio",
      "collision.takeoff_speed_ratio", "collision.takeoff_angle"};
  return keys;
}

bool is_bed_model_parameter(std::string_view key) {
  const auto& keys = bed_model_parameter_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool applies_to_model(std::string_view key, BedModel model) {
  if (key == "bed.lattice_origin") return model == BedModel::SekineKikkawa;
  if (key == "bed.impact_level") return !has_bed_spheres(model);
  if (key == "bed.neighbour_spacing_ratio") return model == BedModel::NinoGarcia;
  if (key == "bed.placement_segment_ratio") return model == BedModel::Loukertchenko;
  if (key == "collision.takeoff_speed_ratio" || key == "collision.takeoff_angle") {
    return model == BedModel::LeeHsu;
  }
  return true;
}

}  // namespace saltbed::explorer
