#pragma once
// PNG files of RGBA pixels that come from elsewhere than a Cairo page: the
// explorer's headless frames, written through Cairo's PNG writer so that
// every PNG saltbed writes comes from the same code.

#include <cstdint>
#include <string>
#include <vector>

namespace saltbed::render {

// Writes width x height pixels of `rgba` (RGBA8, rows top-down, straight
// alpha) to the PNG file `path`. The same pixels give the same bytes.
// Throws InputError when the sizes do not match the data and
// std::runtime_error naming the path when the file cannot be written.
void write_png_rgba(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgba);

}  // namespace saltbed::render
