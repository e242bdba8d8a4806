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
#include "saltbed/error.hpp"
#include "saltbed/number_text.hpp"
#include "saltbed/scene_file.hpp"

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
  EXPECT_EQ(state.panel, "numerics");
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
  EXPECT_NE(json.find("\"alpha\": \"" + shortest_text(first.collision.impact.alpha) + "\""),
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
