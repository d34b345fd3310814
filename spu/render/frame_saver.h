// save_frames / save_which: which frames become PNG files, and where.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "backend.h"

namespace gls::render {

class FrameSaver {
 public:
  // pattern: "" (off) or a path with one printf integer conversion ("out/f-%05d.png").
  // which: "all", "last", or a list of frames and ranges ("0,5,10-20").
  bool configure(const std::string& pattern, const std::string& which, std::string& error);
  bool enabled() const { return !pattern_.empty(); }
  bool wants(uint64_t frame) const;
  // Writes the frame now, or keeps it in memory for "last". False with a reason.
  bool save(uint64_t frame, Image&& image, std::string& error);
  // Writes what "last" kept (at destroy / exit). False with a reason.
  bool flush(std::string& error);
  std::string path_for(uint64_t frame) const;

 private:
  std::string pattern_;
  bool all_ = true, last_ = false;
  std::vector<std::pair<uint64_t, uint64_t>> ranges_;
  std::optional<std::pair<uint64_t, Image>> kept_;
};

// Writes RGBA8 (top row first) as PNG, creating missing directories.
bool write_png(const std::string& path, const Image& image, std::string& error);

}  // namespace gls::render
