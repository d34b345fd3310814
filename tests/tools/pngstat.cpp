// pngstat IMAGE.png... [--require-nonblack]
//
// Prints, per image, its size, how many pixels are not black (any of R,G,B > 0)
// and how many distinct colours it has. With --require-nonblack exits 1 if any
// image is entirely black (a frame that rendered nothing). Exit 2 on read errors.
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_set>
#include <vector>

#include "png_io.h"

int main(int argc, char** argv) {
  bool require_nonblack = false;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--require-nonblack") require_nonblack = true;
    else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "pngstat: unknown option '%s'\nusage: pngstat IMAGE.png... "
                           "[--require-nonblack]\n", arg.c_str());
      return 2;
    } else paths.push_back(arg);
  }
  if (paths.empty()) {
    std::fprintf(stderr, "pngstat: no images given\nusage: pngstat IMAGE.png... [--require-nonblack]\n");
    return 2;
  }
  int status = 0;
  for (const auto& path : paths) {
    gls_tools::RgbaImage image;
    std::string error;
    if (!gls_tools::read_png_rgba(path, image, error)) {
      std::fprintf(stderr, "pngstat: %s\n", error.c_str());
      return 2;
    }
    long nonblack = 0;
    std::unordered_set<uint32_t> colours;
    for (size_t o = 0; o < image.pixels.size(); o += 4) {
      const uint8_t* p = &image.pixels[o];
      if (p[0] || p[1] || p[2]) ++nonblack;
      colours.insert(uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]);
    }
    std::printf("%s: %dx%d, %ld non-black pixels, %zu distinct colours\n", path.c_str(),
                image.width, image.height, nonblack, colours.size());
    if (require_nonblack && nonblack == 0) {
      std::printf("pngstat: %s is entirely black\n", path.c_str());
      status = 1;
    }
  }
  return status;
}
