// Wire protocol throughput (docs/performance.md "Wire protocol"): packing and unpacking
// against memcpy of the same bytes, measured in the same run.
//
//   glstream_bench_wire [--calls N] [--rounds R] [RECORDING.glst ...]
//
// 1. A glVertex3f stream packed through the generated packing entry (the path an
//    application's call takes after the interposer), in messages of send's default
//    flush size (1 MiB, cleared and reused as a transport would hand them on), with
//    record_done called once a message is full (as loopback has it) and after every
//    call (as send has it), then the same messages decoded into a no-op table.
// 2. For each recording (bench/record-mix.sh makes them): its messages decoded into a
//    no-op table; the decoded sink calls re-packed into 1 MiB messages (as the send SPU
//    would batch them: runs formed), and those decoded again. Queries and creates are
//    not re-packed (they would need a server's answer); they are counted apart.
// Each figure is the median of R rounds of this thread's CPU time; memcpy copies the same byte spans, in the same
// sizes, into a buffer of the same size.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <time.h>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_file.h"
#include "glstream/wire_model.h"
#include "glstream/wire_pack.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kMessageBytes = 1 << 20;  // send's flush_bytes default

// --- no-op destination ---------------------------------------------------------------
void GLAPIENTRY noop_call() { __asm__ volatile("" ::: "memory"); }
GlsDispatch noop_table() {
  GlsDispatch d;
  // Every slot a no-op (the callee ignores its arguments; as bench/spus/noop.cpp).
  void** slots = reinterpret_cast<void**>(&d);
  for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) slots[i] = reinterpret_cast<void*>(noop_call);
  return d;
}

// --- packing context: messages of kMessageBytes, handed on by clearing ----------------
struct Sink {
  gls::wire::PackContext ctx;
  uint64_t wire_bytes = 0;  // part 0 and blobs of every message
  uint64_t messages = 0;
  std::vector<gls::wire::OutMessage> kept;  // the messages themselves, when keeping
  bool keep = false;
  void hand_on() {
    const size_t n = ctx.writer.size();
    if (!n && !ctx.writer.blob_count()) return;
    wire_bytes += ctx.writer.pending_bytes();
    ++messages;
    if (keep) kept.push_back(ctx.writer.take_message());
    else ctx.writer.clear();
  }
};
Sink* sink;
gls::wire::PackContext& sink_context() { return sink->ctx; }
void flush_at_threshold(gls::wire::PackContext& c) {
  if (c.writer.size() >= kMessageBytes) sink->hand_on();
}
uint64_t refused_calls = 0, other_calls = 0;
GlsDispatch noop;
void count_refused(gls::wire::PackContext&, GlsFunctionId) { ++refused_calls; }
void GLAPIENTRY count_other_call() { ++other_calls; }

using Messages = std::vector<std::vector<std::span<const uint8_t>>>;
Messages spans_of(const std::vector<gls::wire::OutMessage>& kept) {
  Messages m;
  for (const auto& k : kept) m.push_back(k.spans());
  return m;
}
std::vector<std::span<const uint8_t>> every_part(const Messages& messages) {
  std::vector<std::span<const uint8_t>> all;
  for (const auto& m : messages) all.insert(all.end(), m.begin(), m.end());
  return all;
}

void use_sink(Sink& s) {
  sink = &s;
  s.ctx.fallback = &noop;
  s.ctx.record_done = flush_at_threshold;
  // As loopback: told only once a message is full (send is told of every record; the
  // glVertex3f stream is also timed that way).
  s.ctx.record_done_bytes = kMessageBytes;
  s.ctx.unpackable = count_refused;
  gls::wire::set_pack_context_provider(sink_context);
}

// --- measurement -----------------------------------------------------------------------
// This thread's CPU time: the machines these run on are shared with builds, and CPU
// time leaves out the time the scheduler gives to others (wall time is also printed).
double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}
double wall_total = 0, cpu_total = 0;

template <class F>
double median_seconds(int rounds, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < rounds; ++r) {
    auto a = Clock::now();
    const double c = thread_seconds();
    f();
    t.push_back(thread_seconds() - c);
    cpu_total += t.back();
    wall_total += std::chrono::duration<double>(Clock::now() - a).count();
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// memcpy of the same spans (sizes and count) into a destination of the largest size.
double memcpy_seconds(int rounds, const std::vector<std::span<const uint8_t>>& spans) {
  size_t largest = 0;
  for (auto& s : spans) largest = std::max(largest, s.size());
  std::vector<uint64_t> dst((largest + 7) / 8 + 1);
  return median_seconds(rounds, [&] {
    for (auto& s : spans) {
      std::memcpy(dst.data(), s.data(), s.size());
      __asm__ volatile("" : : "r"(dst.data()) : "memory");
    }
  });
}

void row(const char* what, uint64_t calls, uint64_t bytes, double seconds, double memcpy_s) {
  const double gbs = bytes / seconds / 1e9, mgbs = bytes / memcpy_s / 1e9;
  std::printf("| %-44s | %10.1f | %7.3f | %7.3f | %5.1f %% |\n", what, calls / seconds / 1e6, gbs, mgbs,
              100.0 * gbs / mgbs);
}

void header() {
  std::printf("| %-44s | %10s | %7s | %7s | %7s |\n", "case", "Mcalls/s", "GB/s", "memcpy", "of memcpy");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(12, '-').c_str(),
              std::string(9, '-').c_str(), std::string(9, '-').c_str(), std::string(11, '-').c_str());
}

// Decodes messages (blobs included) into the decoder's table; returns the calls made.
uint64_t decode_all(gls::wire::Decoder& d, const Messages& messages) {
  const uint64_t before = d.records_decoded();
  for (const auto& parts : messages) {
    auto r = d.decode(gls::wire::InMessage{parts}, 0, nullptr, nullptr);
    if (!r) {
      std::fprintf(stderr, "glstream_bench_wire: %s\n", r.error().message.c_str());
      std::exit(1);
    }
  }
  return d.records_decoded() - before;
}

void vertex_stream(uint64_t calls, int rounds, GlsDispatch& packing) {
  Sink s;
  s.keep = true;
  use_sink(s);
  // Once to keep the messages (for unpack and memcpy), then timed.
  auto pack = [&] {
    for (uint64_t i = 0; i < calls; ++i) {
      const float f = static_cast<float>(i);
      packing.glVertex3f(f, f + 1.0f, f + 2.0f);
    }
    s.hand_on();
  };
  pack();
  s.keep = false;
  const uint64_t bytes = s.wire_bytes;
  const double pack_s = median_seconds(rounds, pack);
  s.ctx.record_done_bytes = 0;
  const double pack_every_s = median_seconds(rounds, pack);
  s.ctx.record_done_bytes = kMessageBytes;
  const Messages messages = spans_of(s.kept);
  const double copy_s = memcpy_seconds(rounds, every_part(messages));
  gls::wire::Decoder d(noop);
  uint64_t decoded = 0;
  const double unpack_s = median_seconds(rounds, [&] { decoded = decode_all(d, messages); });
  std::printf("\nglVertex3f stream: %llu calls, %llu wire bytes in %zu messages: %.2f bytes per call\n\n",
              (unsigned long long)calls, (unsigned long long)bytes, messages.size(), double(bytes) / calls);
  header();
  row("pack glVertex3f (entry -> Writer, runs)", calls, bytes, pack_s, copy_s);
  row("pack glVertex3f, record_done every call", calls, bytes, pack_every_s, copy_s);
  row("unpack glVertex3f (Decoder -> no-op)", decoded, bytes, unpack_s, copy_s);
}

void recording(const char* path, int rounds, GlsDispatch& packing) {
  auto reader = gls::wire::WireFileReader::open(path);
  if (!reader) {
    std::fprintf(stderr, "glstream_bench_wire: %s\n", reader.error().message.c_str());
    std::exit(1);
  }
  std::vector<gls::wire::FileFrame> frames;
  uint64_t file_part_bytes = 0;
  for (;;) {
    gls::wire::FileFrame f;
    auto more = (*reader)->next(&f);
    if (!more) {
      std::fprintf(stderr, "glstream_bench_wire: %s\n", more.error().message.c_str());
      std::exit(1);
    }
    if (!*more) break;
    for (size_t sz : f.sizes) file_part_bytes += sz;
    frames.push_back(std::move(f));
  }
  // Every part of every message (blobs included) for the decoders and for memcpy.
  Messages messages;
  for (auto& f : frames) messages.push_back(f.spans());
  const std::vector<std::span<const uint8_t>> all_spans = every_part(messages);
  auto decode_frames = [&](gls::wire::Decoder& d) { return decode_all(d, messages); };
  gls::wire::Decoder unpack_decoder(noop);
  uint64_t calls = 0;
  const double unpack_s = median_seconds(rounds, [&] { calls = decode_frames(unpack_decoder); });
  const double copy_s = memcpy_seconds(rounds, all_spans);

  // Re-pack: sinks (and glstream's own sink records) into the packer; the rest no-ops.
  GlsDispatch repack = noop;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) reinterpret_cast<void**>(&repack)[fn] = reinterpret_cast<void*>(count_other_call);
  void** to = reinterpret_cast<void**>(&repack);
  void* const* from = reinterpret_cast<void* const*>(&packing);
  uint64_t sinks = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (gls_wire_function_info[fn].packable && gls_wire_function_info[fn].wire_class == GLS_WIRE_CLASS_SINK)
      to[fn] = from[fn];
  Sink s;
  s.keep = true;
  use_sink(s);
  gls::wire::Decoder repack_decoder(repack);
  refused_calls = other_calls = 0;
  uint64_t repack_calls = decode_frames(repack_decoder);
  const uint64_t not_repacked = other_calls;
  s.hand_on();
  s.keep = false;
  const uint64_t repack_bytes = s.wire_bytes;
  std::vector<gls::wire::OutMessage> batched = std::move(s.kept);
  const Messages batched_spans = spans_of(batched);
  // What the re-pack's records stand for: count them by decoding its output.
  gls::wire::Decoder batched_decoder(noop);
  decode_all(batched_decoder, batched_spans);  // once, untimed
  const double repack_s = median_seconds(rounds, [&] {
    s.wire_bytes = 0;
    decode_frames(repack_decoder);
    s.hand_on();
  });
  const double repack_copy_s = memcpy_seconds(rounds, every_part(batched_spans));
  uint64_t batched_calls = 0;
  const double batched_unpack_s = median_seconds(rounds, [&] { batched_calls = decode_all(batched_decoder, batched_spans); });
  sinks = repack_calls - not_repacked;  // calls the packing entries took

  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  std::printf("\n%s: %llu calls in %zu messages; file %llu bytes (%.2f per call), message parts %llu bytes "
              "(%.2f per call)\n",
              path, (unsigned long long)calls, frames.size(), (unsigned long long)file_bytes, double(file_bytes) / calls,
              (unsigned long long)file_part_bytes, double(file_part_bytes) / calls);
  std::printf("re-packed in %zu messages of <= 1 MiB: %llu sink calls, %llu wire bytes (%.2f per call); "
              "%llu queries/creates not re-packed; %llu refused by the packer\n\n",
              batched_spans.size(), (unsigned long long)sinks, (unsigned long long)repack_bytes,
              double(repack_bytes) / sinks, (unsigned long long)not_repacked, (unsigned long long)refused_calls);
  header();
  row("unpack recording (messages as recorded)", calls, file_part_bytes, unpack_s, copy_s);
  row("decode + re-pack into 1 MiB messages", sinks, repack_bytes, repack_s, repack_copy_s);
  row("unpack re-packed messages", batched_calls, repack_bytes, batched_unpack_s, repack_copy_s);
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t calls = 20'000'000;
  int rounds = 5;
  std::vector<const char*> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--calls" && i + 1 < argc) calls = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--help" || a == "-h" || (a.size() > 1 && a[0] == '-')) {
      std::fprintf(stderr, "usage: %s [--calls N] [--rounds R] [RECORDING.glst ...]\n", argv[0]);
      return a == "--help" || a == "-h" ? 0 : 2;
    } else files.push_back(argv[i]);
  }
  noop = noop_table();
  GlsDispatch packing = noop;
  gls::wire::fill_pack_dispatch(&packing);
  std::printf("glstream_bench_wire: medians of %d rounds; GB/s counts wire bytes\n", rounds);
  vertex_stream(calls, rounds, packing);
  for (const char* f : files) recording(f, rounds, packing);
  std::printf("\nCPU time of this thread; the timed rounds took %.2f s CPU in %.2f s wall (%.0f %% of a core)\n",
              cpu_total, wall_total, 100.0 * cpu_total / wall_total);
  return 0;
}
