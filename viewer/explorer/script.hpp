#pragma once
// Viewer scripts: one command per line, run in order by `saltbed view
// --script FILE` (headless or in the window). '#' starts a comment; blank
// lines are skipped. The whole script is checked before anything runs, so
// a typo on line 40 does not cost the 39 lines before it. Commands (N a
// whole number, X a number):
//
//   step N               N integrator steps (negative: back)
//   back N               N integrator steps back
//   next-collision [N]   to the N-th next collision (default 1)
//   prev-collision [N]   to the N-th previous collision (default 1)
//   hop N                to the take-off of hop N
//   play X               X seconds of simulated time
//   speed X              playback speed (simulated s per real s)
//   playing on|off       play or pause (frames then advance the grain)
//   set KEY VALUE        a scene key as in the TOML (set collision.restitution 0.5;
//                        set bed.model "nino_garcia" switches the bed model and
//                        restarts the trajectory, as every bed.* key does)
//   toggle EFFECT        drag, lift, added_mass, magnus, rotation or basset
//   camera follow|free|fit
//   zoom X               pixels per grain diameter
//   centre X Y           view centre (D)
//   pan DX DY            move the view (D)
//   layer NAME on|off    bed, trajectory, future, section, contact, velocity, spin, labels
//   panel NAME           collision, scene, numerics, history or help
//   screenshot FILE      the whole window (panels included), PNG
//   export FILE          the view as a figure (.png, .svg or .pdf)
//   export-csv DIR       the history as DIR/hops.csv and DIR/collisions.csv
//   dump FILE            the cursor's state as JSON (every number exact)
//   frames N             render N frames
//   measure-frames N     render N frames and print their time
//   quit                 close the viewer

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "explorer/explorer_state.hpp"

namespace saltbed::explorer {

struct ScriptCommand {
  std::string source;  // file name, for messages
  std::size_t line = 0;
  std::string name;
  std::vector<std::string> args;
  std::string where() const { return source + ":" + std::to_string(line); }
};

// Parses and checks a script; throws InputError "source:line: message".
std::vector<ScriptCommand> parse_script(std::string_view text, const std::string& source);
std::vector<ScriptCommand> load_script(const std::filesystem::path& file);

// What only the window can do for a script.
class ScriptHost {
 public:
  virtual ~ScriptHost() = default;
  virtual void screenshot(const std::filesystem::path& file) = 0;
  // Renders `count` frames; with `measure`, prints their time per frame.
  virtual void render_frames(std::uint64_t count, bool measure) = 0;
  virtual void request_quit() = 0;
  // The view's page (pixels): for fit and export.
  virtual render::Rect view_page() const = 0;
  // The font figures are exported with.
  virtual std::string font_file() const = 0;
};

// Runs one command. A refused edit or a move that stops short is reported
// in state.status and state.warnings, not thrown: a script, like a user,
// sees what happened. Bad arguments were caught by parse_script; files
// that cannot be written throw std::runtime_error.
void run_command(const ScriptCommand& command, ExplorerState& state, ScriptHost& host);

// The cursor's state as JSON text (dump).
std::string state_json(const ExplorerState& state);

}  // namespace saltbed::explorer
