#include "gl/headless_context.hpp"

#include <string>

#include "saltbed/error.hpp"

namespace saltbed::viewer {

void check_frame_size(int width, int height, const char* what) {
  if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide) {
    throw InputError(std::string(what) + " of " + std::to_string(width) + " x " +
                     std::to_string(height) + " px is out of range: each side must be 1 to " +
                     std::to_string(kMaxFrameSide) + " px");
  }
}

void HeadlessContext::make_current() {
  activate();
  load_gl(proc_loader());
}

std::vector<std::uint8_t> HeadlessContext::read_rgba() const {
  gl_finish();
  return gl_read_rgba(width_, height_);
}

}  // namespace saltbed::viewer
