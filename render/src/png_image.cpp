#include "saltbed/render/png_image.hpp"

#include <cairo.h>

#include <cstring>
#include <memory>
#include <stdexcept>

#include "saltbed/error.hpp"

namespace saltbed::render {
namespace {

// Cairo's ARGB32 stores premultiplied colour; rounded to nearest.
std::uint32_t premultiply(std::uint32_t channel, std::uint32_t alpha) {
  return (channel * alpha + 127) / 255;
}

}  // namespace

void write_png_rgba(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != 4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw InputError("cannot write " + path + ": " + std::to_string(rgba.size()) +
                     " bytes are not " + std::to_string(width) + " x " + std::to_string(height) +
                     " RGBA pixels");
  }
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write " + path + ": no " + std::to_string(width) + " x " +
                             std::to_string(height) + " image surface: " +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = rgba.data() + 4 * static_cast<std::size_t>(width) * y;
    unsigned char* out = data + static_cast<std::size_t>(stride) * y;
    for (int x = 0; x < width; ++x, in += 4) {
      const std::uint32_t a = in[3];
      // One native-endian word per pixel: A in the high byte, then R, G, B.
      const std::uint32_t pixel = a << 24 | premultiply(in[0], a) << 16 |
                                  premultiply(in[1], a) << 8 | premultiply(in[2], a);
      std::memcpy(out + 4 * x, &pixel, sizeof pixel);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write " + path + ": " + cairo_status_to_string(status));
  }
}

}  // namespace saltbed::render
