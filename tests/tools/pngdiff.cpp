// pngdiff A.png B.png [--tolerance N] [--diff out.png]
//
// Compares two PNG images pixel by pixel (as RGBA8). Exit status:
//   0  equal (every channel differs by at most N, default 0)
//   1  different: prints the number of differing pixels, the largest channel
//      delta and the first differing (x,y) with both values; or sizes differ
//   2  usage or read error (naming the file)
// --diff writes an image that shows differing pixels in red over a dimmed A.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "png_io.h"

namespace {

int usage(const char* message) {
  std::fprintf(stderr, "pngdiff: %s\nusage: pngdiff A.png B.png [--tolerance N] [--diff out.png]\n",
               message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string paths[2];
  int path_count = 0;
  int tolerance = 0;
  std::string diff_path;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--tolerance" || arg == "--diff") {
      if (i + 1 >= argc) return usage((arg + " needs a value").c_str());
      std::string value = argv[++i];
      if (arg == "--diff") {
        diff_path = value;
      } else {
        char* end = nullptr;
        long t = std::strtol(value.c_str(), &end, 10);
        if (end == value.c_str() || *end || t < 0 || t > 255)
          return usage(("bad --tolerance '" + value + "' (want 0..255)").c_str());
        tolerance = static_cast<int>(t);
      }
    } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
      return usage(("unknown option '" + arg + "'").c_str());
    } else if (path_count < 2) {
      paths[path_count++] = arg;
    } else {
      return usage("more than two images given");
    }
  }
  if (path_count != 2) return usage("two images are needed");

  gls_tools::RgbaImage a, b;
  std::string error;
  if (!gls_tools::read_png_rgba(paths[0], a, error) ||
      !gls_tools::read_png_rgba(paths[1], b, error)) {
    std::fprintf(stderr, "pngdiff: %s\n", error.c_str());
    return 2;
  }
  if (a.width != b.width || a.height != b.height) {
    std::printf("pngdiff: sizes differ: %s is %dx%d, %s is %dx%d\n", paths[0].c_str(),
                a.width, a.height, paths[1].c_str(), b.width, b.height);
    return 1;
  }

  long differing = 0;
  int max_delta = 0;
  int first_x = -1, first_y = -1;
  gls_tools::RgbaImage diff = a;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      size_t o = (static_cast<size_t>(y) * a.width + x) * 4;
      int delta = 0;
      for (int c = 0; c < 4; ++c)
        delta = std::max(delta, std::abs(int(a.pixels[o + c]) - int(b.pixels[o + c])));
      max_delta = std::max(max_delta, delta);
      bool differs = delta > tolerance;
      if (differs) {
        if (differing == 0) first_x = x, first_y = y;
        ++differing;
      }
      for (int c = 0; c < 3; ++c)
        diff.pixels[o + c] = differs ? (c == 0 ? 255 : 0) : a.pixels[o + c] / 4;
      diff.pixels[o + 3] = 255;
    }
  }
  if (!diff_path.empty() && !gls_tools::write_png_rgba(diff_path, diff, error)) {
    std::fprintf(stderr, "pngdiff: %s\n", error.c_str());
    return 2;
  }
  if (differing == 0) {
    std::printf("pngdiff: equal (%dx%d, max channel delta %d, tolerance %d)\n", a.width,
                a.height, max_delta, tolerance);
    return 0;
  }
  size_t o = (static_cast<size_t>(first_y) * a.width + first_x) * 4;
  // (x,y) are image coordinates: origin at the top-left, as in the PNG file.
  std::printf(
      "pngdiff: %ld of %ld pixels differ (tolerance %d), max channel delta %d; first at "
      "(%d,%d) from top-left: %s=(%d,%d,%d,%d) %s=(%d,%d,%d,%d)\n",
      differing, long(a.width) * a.height, tolerance, max_delta, first_x, first_y,
      paths[0].c_str(), a.pixels[o], a.pixels[o + 1], a.pixels[o + 2], a.pixels[o + 3],
      paths[1].c_str(), b.pixels[o], b.pixels[o + 1], b.pixels[o + 2], b.pixels[o + 3]);
  return 1;
}
