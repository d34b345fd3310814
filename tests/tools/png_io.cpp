#include "png_io.h"

#include <png.h>

namespace gls_tools {

bool read_png_rgba(const std::string& path, RgbaImage& image, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    error = "cannot read PNG '" + path + "': " + png.message;
    return false;
  }
  png.format = PNG_FORMAT_RGBA;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.assign(PNG_IMAGE_SIZE(png), 0);
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    error = "cannot decode PNG '" + path + "': " + png.message;
    png_image_free(&png);
    return false;
  }
  return true;
}

bool write_png_rgba(const std::string& path, const RgbaImage& image, std::string& error) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(),
                               image.width * 4, nullptr)) {
    error = "cannot write PNG '" + path + "': " + png.message;
    return false;
  }
  return true;
}

}  // namespace gls_tools
