// Reading PNG files as RGBA8 for the image test tools (libpng simplified API).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gls_tools {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // top-down rows, 4 bytes per pixel
};

// Reads any PNG, converting it to 8-bit RGBA. On failure returns false and sets
// `error` to a message naming the file.
bool read_png_rgba(const std::string& path, RgbaImage& image, std::string& error);

// Writes an RGBA8 image; on failure returns false with a message naming the file.
bool write_png_rgba(const std::string& path, const RgbaImage& image, std::string& error);

}  // namespace gls_tools
