#pragma once
// An OpenGL 3.3 core context that renders into memory: the explorer's frames
// without a display (tests, batch renders, --headless).
//
// make_headless_context() returns the OSMesa implementation
// (osmesa_context.cpp). Mesa 25.1 removed OSMesa; an EGL implementation on a
// surfaceless display (EGL_MESA_platform_surfaceless, rendering into a
// framebuffer object it binds in activate()) can replace it by implementing
// this interface, with nothing changed for its callers.

#include <cstdint>
#include <memory>
#include <vector>

#include "gl/gl_functions.hpp"

namespace saltbed::viewer {

// The largest frame side: an 8192 x 8192 RGBA8 frame is 256 MiB, held twice
// while it is read back. Larger is a mistake rather than a figure, and GL
// drivers commonly stop at 8192 or 16384 (GL_MAX_VIEWPORT_DIMS).
inline constexpr int kMaxFrameSide = 8192;  // px

// Throws InputError unless 1 <= width, height <= kMaxFrameSide; `what`
// names the frame in the message.
void check_frame_size(int width, int height, const char* what);

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  int width() const { return width_; }    // px
  int height() const { return height_; }  // px

  // Makes the context current on this thread and loads the GL functions
  // from it (load_gl), so that every GL call after it renders here.
  void make_current();
  // The get-proc-address callback of the context's library.
  virtual ProcLoader proc_loader() const = 0;

  // Finishes rendering and returns the frame: width x height RGBA8 pixels,
  // rows top-down, straight alpha. Needs the context current.
  std::vector<std::uint8_t> read_rgba() const;

 protected:
  HeadlessContext(int width, int height) : width_(width), height_(height) {}
  // Binds the context and its framebuffer to this thread.
  virtual void activate() = 0;

 private:
  int width_;
  int height_;
};

// A current headless context of width x height px with its GL functions
// loaded. Throws InputError for a size outside [1, kMaxFrameSide] and
// std::runtime_error when no 3.3 core context can be created.
std::unique_ptr<HeadlessContext> make_headless_context(int width, int height);

}  // namespace saltbed::viewer
