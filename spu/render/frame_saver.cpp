#include "frame_saver.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace gls::render {
namespace {

// Exactly one %d/%i/%u conversion (flags, width allowed), any number of %%.
bool valid_pattern(const std::string& p) {
  int conversions = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    if (++i < p.size() && p[i] == '%') continue;
    while (i < p.size() && strchr("0-+ #", p[i])) ++i;
    while (i < p.size() && isdigit(static_cast<unsigned char>(p[i]))) ++i;
    if (i >= p.size() || !strchr("diu", p[i])) return false;
    ++conversions;
  }
  return conversions == 1;
}

bool parse_number(const std::string& text, uint64_t& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoull(text);
  return true;
}

}  // namespace

bool FrameSaver::configure(const std::string& pattern, const std::string& which, std::string& error) {
  pattern_ = pattern;
  if (pattern.empty()) return true;
  if (!valid_pattern(pattern)) {
    error = "option save_frames: '" + pattern + "' needs exactly one integer conversion such as %05d";
    return false;
  }
  all_ = which == "all";
  last_ = which == "last";
  if (all_ || last_) return true;
  size_t start = 0;
  while (start <= which.size()) {
    size_t comma = which.find(',', start);
    std::string item = which.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!item.empty() && item.front() == ' ') item.erase(0, 1);
    while (!item.empty() && item.back() == ' ') item.pop_back();
    uint64_t a = 0, b = 0;
    size_t dash = item.find('-');
    bool ok = dash == std::string::npos ? parse_number(item, a) && ((b = a), true)
                                        : parse_number(item.substr(0, dash), a) &&
                                              parse_number(item.substr(dash + 1), b) && a <= b;
    if (!ok) {
      error = "option save_which: '" + item + "' in '" + which +
              "' is not a frame number or range (use \"all\", \"last\" or e.g. \"0,5,10-20\")";
      return false;
    }
    ranges_.push_back({a, b});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return true;
}

bool FrameSaver::wants(uint64_t frame) const {
  if (pattern_.empty()) return false;
  if (all_ || last_) return true;
  for (auto [a, b] : ranges_)
    if (frame >= a && frame <= b) return true;
  return false;
}

std::string FrameSaver::path_for(uint64_t frame) const {
  char path[4096];
  snprintf(path, sizeof path, pattern_.c_str(), int(frame));
  return path;
}

bool FrameSaver::save(uint64_t frame, Image&& image, std::string& error) {
  if (last_) {
    kept_.emplace(frame, std::move(image));
    return true;
  }
  return write_png(path_for(frame), image, error);
}

bool FrameSaver::flush(std::string& error) {
  if (!kept_) return true;
  bool ok = write_png(path_for(kept_->first), kept_->second, error);
  kept_.reset();
  return ok;
}

bool write_png(const std::string& path, const Image& image, std::string& error) {
  std::error_code ec;
  auto dir = std::filesystem::path(path).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = "cannot create directory " + dir.string() + " for " + path + ": " + ec.message();
    return false;
  }
  FILE* file = fopen(path.c_str(), "wb");
  if (!file) {
    error = "cannot write " + path + ": " + strerror(errno);
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fclose(file);
    error = "libpng failed writing " + path;
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 1);  // speed over size: frames are test output
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&image.rgba[size_t(y) * image.width * 4]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (fclose(file) != 0) {
    error = "cannot write " + path + ": " + strerror(errno);
    return false;
  }
  return true;
}

}  // namespace gls::render
