#pragma once
// Everything the explorer shows besides the GL window: the session, the
// camera, the layers, playback and the messages of the last actions. The
// window's panels and the script commands both act on it.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "explorer/camera.hpp"
#include "explorer/session.hpp"
#include "explorer/view_drawing.hpp"

namespace saltbed::explorer {

// Playback speed bounds (simulated seconds per real second): a hop of the
// default scene lasts about 0.05 s, so 0.01 shows it over 5 s and 100 runs
// 30 hops a frame.
inline constexpr double kMinSpeed = 1e-3;
inline constexpr double kMaxSpeed = 100.0;
inline constexpr double kDefaultSpeed = 0.05;

// The panels of the side bar.
enum class Panel { Collision, Scene, Numerics, History, Help };
// In tab order (the keys 1 to 5).
inline constexpr Panel kPanels[] = {Panel::Collision, Panel::Scene, Panel::Numerics,
                                    Panel::History, Panel::Help};
// "collision", ...: the name a script's `panel` command takes.
std::string_view panel_name(Panel panel);
// The panel of that name; throws InputError listing the names.
Panel panel_named(std::string_view name);

struct ExplorerState {
  std::unique_ptr<Session> session;
  Camera camera;
  ViewLayers layers;
  double speed = kDefaultSpeed;
  bool playing = false;
  // Simulated time of playback (s): it runs at `speed`, and the cursor
  // follows it step by step, so that steps longer than a frame's share do
  // not speed playback up.
  double play_clock = 0.0;
  bool play_clock_running = false;
  Panel panel = Panel::Collision;
  // Measured times are shown unless frozen (reproducible screenshots show
  // no wall-clock numbers).
  bool frozen_clock = false;
  std::string status;                 // the last action's outcome
  std::vector<std::string> warnings;  // refused edits, limits hit (newest last)

  void warn(std::string message);
  // Playback: faster or slower by a factor of two, within the bounds.
  void faster();
  void slower();
  // Moves the camera to show the cursor's hop whole, the bed under it.
  void fit_current_hop(const render::Rect& page);
};

}  // namespace saltbed::explorer
