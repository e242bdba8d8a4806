#pragma once
// A desktop window with an OpenGL 3.3 core context (GLFW), and Dear ImGui's
// GLFW platform backend that feeds it the window's input.

#include <string>

#include "gl/gl_functions.hpp"

struct GLFWwindow;

namespace saltbed::viewer {

struct PixelSize {
  int width = 0;
  int height = 0;
};

class Window {
 public:
  // Opens a window of width x height screen units titled `title` with a GL
  // 3.3 core context and vsync, current on this thread with its GL functions
  // loaded. Throws std::runtime_error with GLFW's reason when there is no
  // display or no such context.
  Window(const std::string& title, int width, int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Makes the context current on this thread and loads the GL functions
  // from it (load_gl).
  void make_current();
  // The get-proc-address callback of the window's GL library.
  static ProcLoader proc_loader();

  // Handles pending input and window events (the ImGui backend's callbacks
  // run here).
  void poll_events();
  // True once the user closed the window or request_close() was called.
  bool should_close() const;
  void request_close();
  // Shows the frame rendered since the last swap (waits for vsync).
  void swap();
  // The framebuffer in pixels (the window size times the content scale on
  // high-density displays).
  PixelSize framebuffer_size() const;
  // Pixels per screen unit the system asks for (1 on a plain display, 2 on
  // a high-density one), to scale fonts and sizes.
  float content_scale() const;

 private:
  friend class ImGuiGlfwPlatform;
  GLFWwindow* window_ = nullptr;
};

// Dear ImGui's GLFW platform backend on a window: display size, framebuffer
// scale, frame time, mouse, keyboard and cursor. It lives inside an ImGui
// context: create it after the ImGuiInstance and destroy it before.
class ImGuiGlfwPlatform {
 public:
  explicit ImGuiGlfwPlatform(Window& window);
  ~ImGuiGlfwPlatform();
  ImGuiGlfwPlatform(const ImGuiGlfwPlatform&) = delete;
  ImGuiGlfwPlatform& operator=(const ImGuiGlfwPlatform&) = delete;

  // Updates ImGui's display size, time and input; call it before
  // ImGuiInstance::begin_frame().
  void new_frame();
};

}  // namespace saltbed::viewer
