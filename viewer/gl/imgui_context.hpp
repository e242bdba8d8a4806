#pragma once
// Dear ImGui for the explorer: its context, the font, a light style and the
// OpenGL 3 renderer backend, for windowed and headless frames alike.

#include <string>
#include <vector>

#include "saltbed/render/canvas.hpp"

struct ImFont;
struct ImGuiContext;

namespace saltbed::viewer {

// The GLSL of ImGui's shaders: the 3.3 core context of both kinds of frame.
inline constexpr const char* kGlslVersion = "#version 330 core";

class ImGuiInstance {
 public:
  // Creates an ImGui context and makes it current, loads the TrueType font
  // `font_file` at `font_pixels` px (no imgui.ini is read or written) and
  // starts the OpenGL 3 renderer in the GL context current now, which must
  // be current whenever a frame is rendered. Throws std::runtime_error
  // naming the file when the font cannot be read or built.
  ImGuiInstance(const std::string& font_file, float font_pixels);
  // Releases the renderer's GL objects: its GL context must be current.
  ~ImGuiInstance();
  ImGuiInstance(const ImGuiInstance&) = delete;
  ImGuiInstance& operator=(const ImGuiInstance&) = delete;

  // The loaded font; it draws at any size (scaled from font_pixels).
  const ImFont& font() const { return *font_; }

  // Starts a headless frame of display_width x display_height units (the
  // coordinates of the draw lists) rendered at framebuffer_scale pixels per
  // unit, delta_time seconds after the previous one (> 0).
  void begin_frame(float display_width, float display_height, float framebuffer_scale,
                   float delta_time);
  // Starts a windowed frame, after ImGuiGlfwPlatform::new_frame() has set
  // the display size, scale and time.
  void begin_frame();
  // Ends the frame, clears the framebuffer to `background` and renders
  // ImGui's draw lists into it.
  void end_frame_and_render(const render::Color& background);

 private:
  // The TTF bytes; ImGui's atlas reads them and does not own them.
  std::vector<unsigned char> font_data_;
  ImGuiContext* context_ = nullptr;
  ImFont* font_ = nullptr;
};

}  // namespace saltbed::viewer
