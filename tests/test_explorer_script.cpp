// Viewer scripts (viewer/explorer/script.hpp) and the GL-free parts of the
// explorer: parsing with line numbers, commands acting on the session, the
// JSON dump, the layers, the scene panel's entries and the Cairo export of
// the view.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "explorer/export.hpp"
#include "explorer/scene_entries.hpp"
#include "explorer/script.hpp"
#include "saltbed/bed/bed_model.hpp"
#include "saltbed/error.hpp"
#include "saltbed/scene/scene_file.hpp"
#include "saltbed/support/number_text.hpp"

namespace saltbed::explorer {
namespace {

namespace fs = std::filesystem;

Scene default_scene() { return load_scene(SALTBED_ASSETS_DIR "/scenes/default.toml"); }

std::string error_of(std::string_view script) {
  try {
    parse_script(script, "test.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(ExplorerScript, ParsesCommandsSkippingCommentsAndBlankLines) {
  const auto commands = parse_script(
      "# a session\n\nstep 10\nnext-collision   # one\nset run.start.velocity [0.1, 0.0]\n"
      "layer velocity off\nquit\n",
      "s.txt");
  ASSERT_EQ(commands.size(), 5u);
  EXPECT_EQ(commands[0].name, "step");
  EXPECT_EQ(commands[0].line, 3u);
  EXPECT_TRUE(commands[1].args.empty());
  // A TOML value with spaces is the rest of the line.
  ASSERT_EQ(commands[2].args.size(), 2u);
  EXPECT_EQ(commands[2].args[1], "[0.1, 0.0]");
  EXPECT_EQ(commands[3].where(), "s.txt:6");
}

TEST(ExplorerScript, RejectsBadLinesNamingFileAndLine) {
  EXPECT_NE(error_of("step 1\nwarp 9\n").find("test.txt:2: unknown command 'warp'"),
            std::string::npos);
  EXPECT_NE(error_of("step ten\n").find("test.txt:1: step: expected a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("hop -3\n").find("expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(error_of("next-collision 1 2\n").find("takes 0 to 1 argument(s), got 2"),
            std::string::npos);
  EXPECT_NE(error_of("layer bed maybe\n").find("expected one of on, off"), std::string::npos);
  EXPECT_NE(error_of("layer bedrock on\n").find("unknown layer 'bedrock'"), std::string::npos);
  EXPECT_NE(error_of("toggle gravity\n").find("unknown effect 'gravity'"), std::string::npos);
  EXPECT_NE(error_of("panel graphs\n").find("unknown panel 'graphs'"), std::string::npos);
  EXPECT_NE(error_of("speed 1e9\n").find("speed must be in"), std::string::npos);
  EXPECT_NE(error_of("zoom nan\n").find("expected a finite number"), std::string::npos);
  EXPECT_NE(error_of("set collision.restitution\n").find("takes 2 argument(s), got 1"),
            std::string::npos);
}

// A host that records what only a window could do.
class RecordingHost final : public ScriptHost {
 public:
  void screenshot(const fs::path& file) override { screenshots.push_back(file.string()); }
  void render_frames(std::uint64_t count, bool) override { frames += count; }
  void request_quit() override { quit = true; }
  render::Rect view_page() const override { return {0, 0, 850, 616}; }
  std::string font_file() const override { return SALTBED_ASSETS_DIR "/fonts/DejaVuSans.ttf"; }
  std::vector<std::string> screenshots;
  std::uint64_t frames = 0;
  bool quit = false;
};

void run(std::string_view script, ExplorerState& state, RecordingHost& host) {
  for (const ScriptCommand& c : parse_script(script, "test.txt")) run_command(c, state, host);
}

TEST(ExplorerScript, CommandsMoveTheSessionAndReportWhatHappened) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  run("next-collision 2\nstep 5\nback 5\nlayer spin off\npanel numerics\nspeed 0.5\n"
      "screenshot a.png\nframes 3\nset collision.restitution 7\nquit\n",
      state, host);
  EXPECT_EQ(state.session->selected_impact(), 1u);
  EXPECT_EQ(state.session->position(), state.session->history().impacts[1].position);
  EXPECT_FALSE(state.layers.spin);
  EXPECT_EQ(state.panel, Panel::Numerics);
  EXPECT_EQ(state.speed, 0.5);
  EXPECT_EQ(host.screenshots, std::vector<std::string>{"a.png"});
  EXPECT_EQ(host.frames, 3u);
  EXPECT_TRUE(host.quit);
  // The refused edit is a warning naming the line, not an abort.
  ASSERT_EQ(state.warnings.size(), 1u);
  EXPECT_NE(state.warnings[0].find("test.txt:9"), std::string::npos);
  EXPECT_NE(state.warnings[0].find("collision.restitution"), std::string::npos);
  EXPECT_EQ(state.session->segment_count(), 1u);
}

TEST(ExplorerScript, DumpGivesTheCursorExactly) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  const fs::path file = fs::temp_directory_path() / "saltbed_explorer_dump.json";
  run("next-collision 1\ndump " + file.string() + "\n", state, host);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  const ImpactRecord& first = state.session->history().impacts[0].record;
  EXPECT_NE(
      json.find("\"alpha\": \"" + shortest_text(first.collision.impact.geometry.alpha) + "\""),
      std::string::npos)
      << json;
  EXPECT_NE(json.find("\"number\": 1"), std::string::npos);
  EXPECT_NE(json.find("\"hop\": 1"), std::string::npos);
  fs::remove(file);
}

TEST(ExplorerScript, SceneEntriesCoverEveryKeyAndSetBackTheSameScene) {
  const Scene scene = default_scene();
  const std::vector<SceneEntry> entries = scene_entries(scene);
  ASSERT_GT(entries.size(), 30u);
  Scene copy = scene;
  for (const SceneEntry& e : entries) {
    if (e.key == "flow.transport_stage") continue;  // setting it drops shear_velocity's twin
    if (!e.given) continue;                          // nothing to set back
    EXPECT_NO_THROW(set_scene_value(copy, e.key, e.value)) << e.key << " = " << e.value;
  }
  EXPECT_EQ(scene_to_toml(copy), scene_to_toml(scene));
  bool restitution = false;
  for (const SceneEntry& e : entries) {
    if (e.key == "collision.restitution") {
      restitution = true;
      EXPECT_EQ(e.value, "0.65");
      EXPECT_NE(e.comment.find("[0, 1]"), std::string::npos);
    }
  }
  EXPECT_TRUE(restitution);
}

const SceneEntry* find_entry(const std::vector<SceneEntry>& entries, std::string_view key) {
  for (const SceneEntry& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

TEST(ExplorerScript, SceneEntriesHoldTheBedModelAndItsParameters) {
  Scene scene = default_scene();
  std::vector<SceneEntry> entries = scene_entries(scene);
  const SceneEntry* model = find_entry(entries, "bed.model");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->value, "\"kharlamov\"");
  // Every model parameter is an entry; the impact level, not given, says
  // what stands in for it.
  for (std::string_view key : bed_model_parameter_keys()) {
    EXPECT_NE(find_entry(entries, key), nullptr) << key;
    EXPECT_TRUE(is_bed_model_parameter(key)) << key;
  }
  const SceneEntry* level = find_entry(entries, "bed.impact_level");
  ASSERT_NE(level, nullptr);
  EXPECT_FALSE(level->given);
  EXPECT_EQ(level->value, "");
  EXPECT_EQ(level->comment, "not given: bed.mean_diameter / 2");
  const SceneEntry* origin = find_entry(entries, "bed.lattice_origin");
  ASSERT_NE(origin, nullptr);
  EXPECT_FALSE(origin->given);
  EXPECT_EQ(origin->comment, "not given: uniform per trajectory");
  set_scene_value(scene, "bed.impact_level", "2e-4");
  entries = scene_entries(scene);
  level = find_entry(entries, "bed.impact_level");
  ASSERT_NE(level, nullptr);
  EXPECT_TRUE(level->given);
  EXPECT_EQ(level->value, "2e-4");
  EXPECT_FALSE(is_bed_model_parameter("bed.model"));
  EXPECT_FALSE(is_bed_model_parameter("collision.restitution"));
}

TEST(ExplorerScript, ModelParametersApplyOnlyToTheirModels) {
  const auto applies = [](std::string_view key) {
    std::string models;
    for (int k = 0; k < kBedModelCount; ++k) {
      const BedModel m = all_bed_models()[k];
      if (!applies_to_model(key, m)) continue;
      if (!models.empty()) models += ' ';
      models += bed_model_name(m);
    }
    return models;
  };
  EXPECT_EQ(applies("bed.lattice_origin"), "sekine_kikkawa");
  EXPECT_EQ(applies("bed.impact_level"), "nino_garcia loukertchenko lee_hsu");
  EXPECT_EQ(applies("bed.neighbour_spacing_ratio"), "nino_garcia");
  EXPECT_EQ(applies("bed.placement_segment_ratio"), "loukertchenko");
  EXPECT_EQ(applies("collision.takeoff_speed_ratio"), "lee_hsu");
  EXPECT_EQ(applies("collision.takeoff_angle"), "lee_hsu");
  EXPECT_EQ(applies("collision.restitution"),
            "kharlamov sekine_kikkawa nino_garcia loukertchenko lee_hsu");
  EXPECT_EQ(applies("bed.model"), "kharlamov sekine_kikkawa nino_garcia loukertchenko lee_hsu");
}

TEST(ExplorerScript, SetBedModelSwitchesTheModelAndRestarts) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  run("hop 3\nset bed.model \"nino_garcia\"\n", state, host);
  EXPECT_TRUE(state.warnings.empty()) << state.warnings.front();
  EXPECT_EQ(state.session->scene().bed_model.model, BedModel::NinoGarcia);
  EXPECT_NE(state.status.find("bed.model = \"nino_garcia\""), std::string::npos) << state.status;
  EXPECT_NE(state.status.find("restarted"), std::string::npos) << state.status;
  EXPECT_EQ(state.session->cursor().hop().hop, 3u);
  // The model's parameters are set the same way.
  run("set bed.neighbour_spacing_ratio 1.5\nset bed.impact_level 2e-4\nnext-collision 1\n", state,
      host);
  EXPECT_TRUE(state.warnings.empty()) << state.warnings.front();
  EXPECT_EQ(state.session->scene().bed_model.neighbour_spacing_ratio, 1.5);
  EXPECT_EQ(state.session->scene().bed_model.impact_level, 2e-4);
  ASSERT_TRUE(state.session->selected_impact().has_value());
  const CollisionRecord& c =
      state.session->history().impacts[*state.session->selected_impact()].record.collision;
  // The grain's lowest point is at the impact level at the impact.
  EXPECT_NEAR(c.before.position.y() - 0.5 * default_scene().particle.diameter, 2e-4, 1e-12);
}

TEST(ExplorerScript, AnUnknownBedModelIsRefusedNamingTheAcceptedOnes) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  run("hop 2\nset bed.model \"bogus\"\n", state, host);
  ASSERT_EQ(state.warnings.size(), 1u);
  const std::string& warning = state.warnings[0];
  EXPECT_NE(warning.find("test.txt:2"), std::string::npos) << warning;
  EXPECT_NE(warning.find("bed.model"), std::string::npos) << warning;
  EXPECT_NE(warning.find("\"bogus\""), std::string::npos) << warning;
  for (int k = 0; k < kBedModelCount; ++k) {
    const std::string name = "\"" + std::string(bed_model_name(all_bed_models()[k])) + "\"";
    EXPECT_NE(warning.find(name), std::string::npos) << name << " in " << warning;
  }
  // Unquoted, the value is not a TOML string: the message says so.
  run("set bed.model nino_garcia\n", state, host);
  ASSERT_EQ(state.warnings.size(), 2u);
  EXPECT_NE(state.warnings[1].find("strings need quotes"), std::string::npos) << state.warnings[1];
  EXPECT_EQ(state.session->scene().bed_model.model, BedModel::Kharlamov);
  EXPECT_EQ(state.session->segment_count(), 1u);
  EXPECT_EQ(state.session->cursor().hop().hop, 2u);
}

TEST(ExplorerScript, DumpOfAFixedTakeOffHasNoGeometry) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  const fs::path file = fs::temp_directory_path() / "saltbed_explorer_dump_lee_hsu.json";
  run("set bed.model \"lee_hsu\"\nnext-collision 2\ndump " + file.string() + "\n", state, host);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  EXPECT_NE(json.find("\"bed_model\": \"lee_hsu\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"mode\": \"takeoff\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"has_geometry\": false"), std::string::npos) << json;
  EXPECT_EQ(json.find("\"alpha\""), std::string::npos) << json;
  fs::remove(file);
}

// The Cairo export of each model's view: written, and not the paper's picture.
TEST(ExplorerExport, EachModelDrawsItsOwnView) {
  const fs::path dir = fs::temp_directory_path() / "saltbed_explorer_export_models";
  fs::remove_all(dir);
  std::vector<std::string> pictures;
  for (int k = 0; k < kBedModelCount; ++k) {
    const BedModel model = all_bed_models()[k];
    ExplorerState state;
    Scene scene = default_scene();
    scene.bed_model.model = model;
    state.session = std::make_unique<Session>(scene);
    RecordingHost host;
    run("next-collision 3\ncamera fit\n", state, host);
    ASSERT_TRUE(state.warnings.empty()) << bed_model_name(model) << ": " << state.warnings.front();
    const fs::path file = dir / (std::string(bed_model_name(model)) + ".png");
    export_view(file, 850, 616, *state.session, state.camera, state.layers, host.font_file());
    std::ifstream in(file, std::ios::binary);
    pictures.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    EXPECT_GT(pictures.back().size(), 10000u) << bed_model_name(model);
    for (std::size_t j = 0; j + 1 < pictures.size(); ++j) {
      EXPECT_NE(pictures[j], pictures.back()) << bed_model_name(model);
    }
  }
  fs::remove_all(dir);
}

TEST(ExplorerExport, ViewAndHistoryAreWrittenAndReproducible) {
  ExplorerState state;
  state.session = std::make_unique<Session>(default_scene());
  RecordingHost host;
  run("next-collision 3\ncentre 40 1\nzoom 60\n", state, host);
  const fs::path dir = fs::temp_directory_path() / "saltbed_explorer_export";
  fs::remove_all(dir);
  export_view(dir / "a.png", 850, 616, *state.session, state.camera, state.layers,
              host.font_file());
  export_view(dir / "b.png", 850, 616, *state.session, state.camera, state.layers,
              host.font_file());
  export_view(dir / "a.svg", 850, 616, *state.session, state.camera, state.layers,
              host.font_file());
  std::ifstream a(dir / "a.png", std::ios::binary), b(dir / "b.png", std::ios::binary);
  const std::string bytes_a((std::istreambuf_iterator<char>(a)), {});
  const std::string bytes_b((std::istreambuf_iterator<char>(b)), {});
  EXPECT_GT(bytes_a.size(), 10000u);
  EXPECT_EQ(bytes_a, bytes_b);
  EXPECT_GT(fs::file_size(dir / "a.svg"), 10000u);
  EXPECT_THROW(export_view(dir / "a.bmp", 850, 616, *state.session, state.camera, state.layers,
                           host.font_file()),
               InputError);
  export_history(dir / "csv", *state.session);
  std::ifstream hops(dir / "csv" / "hops.csv"), collisions(dir / "csv" / "collisions.csv");
  std::string line;
  int hop_rows = -1, collision_rows = -1;
  while (std::getline(hops, line)) ++hop_rows;
  while (std::getline(collisions, line)) ++collision_rows;
  EXPECT_EQ(hop_rows, 3);  // hops 0..2 ended; hop 3 is in flight
  EXPECT_EQ(collision_rows, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saltbed::explorer
