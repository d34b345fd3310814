// glstream replay FILE [--config CONFIG] [--set ...] [--node NAME]
//
// Plays a recording (docs/wire-protocol.md §3c, written by loopback's `record` option)
// into the chain of CONFIG's app node (default: the embedded [render]), built here as a
// server would build it: render opens its own windows; the client-memory layer turns
// glstream's array and pixel records back into GL calls, as in a server. A file from a build with another
// opcode table is refused with both hashes named. Queries in the file are executed again
// and their replies dropped.
#include <cstdlib>
#include <map>
#include <memory>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "glstream/client_memory_layer.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_file.h"
#include "xvfb.h"

namespace gls::launcher {

namespace {

struct ReplayArgs {
  std::string file;
  std::string config = kEmbeddedDefaultConfig;
  std::vector<std::string> sets;
  std::string node;
};

// One recorded application thread: its decoder, and the context it made current last,
// which is made current again whenever the replay switches to this stream.
struct Stream {
  std::unique_ptr<wire::Decoder> decoder;
  bool made_current = false;
  GLuint draw = 0, read = 0, context = 0;
};

const GlsDispatch* head = nullptr;
Stream* decoding = nullptr;  // the stream whose frame is being decoded

void GLAPIENTRY remember_make_current(GLuint draw, GLuint read, GLuint context) {
  decoding->made_current = true;
  decoding->draw = draw, decoding->read = read, decoding->context = context;
  head->glsMakeCurrent(draw, read, context);
}

const config::NodeSpec* app_node(const config::Config& cfg, const std::string& wanted) {
  for (const auto& n : cfg.nodes)
    if (n.kind == config::NodeKind::App && (wanted.empty() || n.name == wanted)) return &n;
  return nullptr;
}

int replay(const ReplayArgs& args) {
  SpuRegistry registry;
  auto checked = load_checked_config(args.config, args.sets, registry);
  if (!checked) {
    print_error(checked.error().message);
    return kExitUsage;
  }
  const config::NodeSpec* node = app_node(checked->config, args.node);
  if (!node) {
    print_error(fmt::format("{} has no app node{} to replay into", args.config,
                            args.node.empty() ? "" : " named " + args.node));
    return kExitUsage;
  }
  auto reader = wire::WireFileReader::open(args.file);
  if (!reader) {
    print_error(reader.error().message);
    return kExitFailure;
  }
  auto started = start_unless_display_set();
  if (!started) {
    print_error(started.error().message);
    return kExitCannotRun;
  }
  std::unique_ptr<PrivateXServer> xserver = std::move(started.value());
  if (xserver) setenv("DISPLAY", xserver->display().c_str(), 1);
  auto chain = Chain::build(*node, registry, ChainOptions{false});
  if (!chain) {
    print_error(chain.error().message);
    return kExitUsage;
  }
  auto layer = client_memory::make_client_memory_layer(*chain.value()->head());
  if (!layer) {
    print_error(layer.error().message);
    return kExitFailure;
  }
  head = &layer.value()->dispatch();
  GlsDispatch target = *head;
  target.glsMakeCurrent = remember_make_current;

  auto names = std::make_shared<wire::NameSpaces>();
  std::map<uint32_t, Stream> streams;
  uint32_t last_stream = 0;
  uint64_t frames = 0;
  wire::FileFrame frame;
  for (;;) {
    auto more = reader.value()->next(&frame);
    if (!more) {
      print_error(more.error().message);
      return kExitFailure;
    }
    if (!more.value()) break;
    Stream& s = streams[frame.stream];
    if (!s.decoder) s.decoder = std::make_unique<wire::Decoder>(target, names);
    if (frame.stream != last_stream && s.made_current) head->glsMakeCurrent(s.draw, s.read, s.context);
    last_stream = frame.stream;
    decoding = &s;
    auto parts = frame.spans();
    auto r = s.decoder->decode(wire::InMessage{parts}, 0, nullptr, nullptr);
    if (std::string refused = layer.value()->take_error(); r && !refused.empty()) r = Error{refused};
    if (!r) {
      print_error(fmt::format("{}: frame {} (stream {}): {}", args.file, frames, frame.stream, r.error().message));
      return kExitFailure;
    }
    ++frames;
  }
  print_note(fmt::format("replayed {} messages of {} stream(s) from {} ({})", frames, streams.size(), args.file,
                         reader.value()->recorded_by()));
  return kExitOk;
}

}  // namespace

void add_replay_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand("replay", "Play a recorded wire stream (.glst) into CONFIG's SPU chain");
  cmd->add_option("file", args->file, "The recording (glstream run configs/record.toml -- PROGRAM writes one)")
      ->required();
  cmd->add_option("--config", args->config, "The config whose app node's chain receives the calls (default: [render])");
  cmd->add_option("--set", args->sets, "Override an SPU option: SPU.OPTION=VALUE (VALUE in TOML syntax)")
      ->type_name("ASSIGNMENT")
      ->allow_extra_args(false);
  cmd->add_option("--node", args->node, "The app node whose chain plays the file (default: the first)");
  cmd->footer("Example:\n  glstream run configs/record.toml --set 'loopback.record=\"gears.glst\"' -- glxgears\n"
              "  glstream replay gears.glst --set 'render.save_frames=\"out/%05d.png\"'");
  cmd->callback([args, &action] { action = [args] { return replay(*args); }; });
}

}  // namespace gls::launcher
