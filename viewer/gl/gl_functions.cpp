#include "gl/gl_functions.hpp"

// ImGui's stripped gl3w: GL types, constants and `#define glXxx
// imgl3wProcs.gl.Xxx`, so every glXxx below is a call through a pointer. Its
// implementation (IMGL3W_IMPL) is compiled once, in imgui_backend_opengl3.cpp.
#include "imgui_impl_opengl3_loader.h"

#include <array>
#include <cassert>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace saltbed::viewer {
namespace {

// glFinish is not among the functions ImGui's loader knows.
using FinishFunction = void (*)();
FinishFunction finish_function = nullptr;

constexpr std::size_t kBytesPerPixel = 4;  // RGBA8

// How to release the current context, by its library.
ReleaseCurrent current_release = nullptr;

[[maybe_unused]] bool loaded() { return finish_function != nullptr && glReadPixels != nullptr; }

}  // namespace

void take_current(ReleaseCurrent release) {
  if (current_release != nullptr && current_release != release) current_release();
  current_release = release;
}

void drop_current(ReleaseCurrent release) {
  if (current_release == release) current_release = nullptr;
}

void load_gl(ProcLoader loader) {
  finish_function = nullptr;
  const int status = imgl3wInit2(loader);
  // Dear ImGui 1.86's loader declares its pointer array one entry short
  // (53 for 54 functions, ocornut/imgui#4830): the last one, glViewport, is
  // written past the array's end, which is undefined behaviour; it is loaded
  // again here by name.
  imgl3wProcs.gl.Viewport = reinterpret_cast<PFNGLVIEWPORTPROC>(loader("glViewport"));
  if (status == GL3W_ERROR_INIT) {
    throw std::runtime_error(
        "cannot load OpenGL functions: glGetIntegerv is missing (no current context?)");
  }
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (status == GL3W_ERROR_OPENGL_VERSION || major < kGlMajorVersion ||
      (major == kGlMajorVersion && minor < kGlMinorVersion)) {
    throw std::runtime_error("the OpenGL context is version " + std::to_string(major) + "." +
                             std::to_string(minor) + "; saltbed's viewer needs " +
                             std::to_string(kGlMajorVersion) + "." +
                             std::to_string(kGlMinorVersion) + " core");
  }
  // Every function of ImGui's list exists in a 3.3 core context. The table
  // is copied out, not indexed through its short array.
  constexpr std::size_t kCount = sizeof(imgl3wProcs.gl) / sizeof(GL3WglProc);
  std::array<GL3WglProc, kCount> table{};
  std::memcpy(table.data(), &imgl3wProcs.gl, sizeof(imgl3wProcs.gl));
  std::size_t missing = 0;
  for (GL3WglProc proc : table) missing += proc == nullptr ? 1 : 0;
  if (missing > 0) {
    throw std::runtime_error("cannot load OpenGL functions: " + std::to_string(missing) +
                             " of the " + std::to_string(kCount) +
                             " that ImGui's renderer calls are missing");
  }
  finish_function = reinterpret_cast<FinishFunction>(loader("glFinish"));
  if (finish_function == nullptr) {
    throw std::runtime_error("cannot load OpenGL functions: glFinish is missing");
  }
}

void gl_viewport(int x, int y, int width, int height) {
  assert(loaded() && "load_gl() first");
  glViewport(x, y, width, height);
}

void gl_clear(const render::Color& color) {
  assert(loaded() && "load_gl() first");
  glClearColor(static_cast<GLfloat>(color.r), static_cast<GLfloat>(color.g),
               static_cast<GLfloat>(color.b), static_cast<GLfloat>(color.a));
  glClear(GL_COLOR_BUFFER_BIT);
}

void gl_finish() {
  assert(loaded() && "load_gl() first");
  finish_function();
}

std::vector<std::uint8_t> gl_read_rgba(int width, int height) {
  assert(loaded() && "load_gl() first");
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("cannot read " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels: sizes must be positive");
  }
  const std::size_t row = kBytesPerPixel * static_cast<std::size_t>(width);
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(height));
  // Rows packed without padding (RGBA8 rows are 4-byte aligned anyway; the
  // state may have been changed by someone else).
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<std::uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(top_down.data() + row * static_cast<std::size_t>(y),
                bottom_up.data() + row * static_cast<std::size_t>(height - 1 - y), row);
  }
  return top_down;
}

}  // namespace saltbed::viewer
