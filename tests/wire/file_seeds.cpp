// Turns .glst recordings (streams recorded from the test apps, docs/wire-protocol.md §3c)
// into fuzz_unpacker seeds: each frame's message in the fuzz format (fuzz_message.h: the
// record buffer and its first blob; a message with more blobs keeps the first, so its
// later Blob references become the decoder's errors, which is fuzzing too).
// Usage: glstream_wire_file_seeds OUT_DIR FILE.glst...   (at most kMostSeedsPerFile each)
#include <cstdio>
#include <string>

#include "fuzz_message.h"
#include "glstream/wire_file.h"

namespace {

// A few frames of a test app are hundreds of messages, most alike: the first ones (context
// and object set-up, the first frame) and every later one apart cover what they hold.
constexpr int kMostSeedsPerFile = 200;

// pause: the fuzzer pauses and resumes the decoder after every pause-th call (0: never).
bool write_seed(const std::string& path, const gls::wire::FileFrame& frame, uint32_t pause) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const size_t blob = frame.sizes.size() > 1 ? frame.sizes[1] : 0;
  const uint32_t header[2] = {static_cast<uint32_t>(blob), pause};
  bool ok = std::fwrite(header, 1, gls::wire::test::kFuzzHeaderBytes, f) == gls::wire::test::kFuzzHeaderBytes;
  ok = ok && std::fwrite(frame.parts[0].data(), 1, frame.sizes[0], f) == frame.sizes[0];
  if (blob) ok = ok && std::fwrite(frame.parts[1].data(), 1, blob, f) == blob;
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUT_DIR FILE.glst...\n", argv[0]);
    return 2;
  }
  const std::string out = argv[1];
  int seeds = 0;
  for (int i = 2; i < argc; ++i) {
    auto reader = gls::wire::WireFileReader::open(argv[i]);
    if (!reader) {
      std::fprintf(stderr, "%s: %s\n", argv[0], reader.error().message.c_str());
      return 1;
    }
    gls::wire::FileFrame frame;
    int frames = 0, kept = 0;
    for (;;) {
      auto more = (*reader)->next(&frame);
      if (!more) {
        std::fprintf(stderr, "%s: %s\n", argv[0], more.error().message.c_str());
        return 1;
      }
      if (!*more) break;
      // Keep the first half of the budget in order, then every 8th frame.
      const bool keep = kept < kMostSeedsPerFile && (frames < kMostSeedsPerFile / 2 || frames % 8 == 0);
      ++frames;
      if (!keep || frame.sizes.empty()) continue;
      const std::string path = out + "/recorded-" + std::to_string(i - 1) + "-" + std::to_string(frames);
      // Every third seed pauses (every 1st..7th call): recorded runs resume mid-run.
      const uint32_t pause = kept % 3 == 2 ? static_cast<uint32_t>(kept % 7 + 1) : 0u;
      if (!write_seed(path, frame, pause)) {
        std::fprintf(stderr, "%s: cannot write %s\n", argv[0], path.c_str());
        return 1;
      }
      ++kept, ++seeds;
    }
    if (frames == 0) {
      std::fprintf(stderr, "%s: %s holds no frame: nothing was recorded\n", argv[0], argv[i]);
      return 1;
    }
    std::printf("%s: %d of %d frames as seeds\n", argv[i], kept, frames);
  }
  std::printf("wrote %d recorded seeds to %s\n", seeds, out.c_str());
  return 0;
}
