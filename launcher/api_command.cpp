// glstream api coverage: what the wire protocol handles, per command class, from the
// generated wire model (glapi/gen_wire.py over gl.xml + glapi/annotations) and the
// client-memory entries (client arrays, pixels, maps: packer/client_memory).
// Other `api` subcommands/flags may be added here beside add_api_coverage().
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "glstream/client_memory.h"
#include "glstream/gl_api_info.h"
#include "glstream/wire_model.h"
#include "glstream/wire_pack.h"

namespace gls::launcher {

namespace {

const char* origin_name(GlsOrigin o) {
  switch (o) {
    case GLS_ORIGIN_CORE: return "core";
    case GLS_ORIGIN_EXTENSION: return "extension";
    case GLS_ORIGIN_GLSTREAM: return "glstream";
    case GLS_ORIGIN_GLX: return "glx";
  }
  return "?";
}

// Packed by the generated packer, or by the client-memory entries installed after it.
bool packed_at_all(int fn) {
  return gls_wire_function_info[fn].packable || client_memory::handles_function(GlsFunctionId(fn));
}

int coverage(bool summary_only) {
  // handles_function() knows the slots once the entries are installed: do it on a scratch
  // table, as the send and loopback SPUs do on theirs.
  static GlsDispatch scratch{};
  wire::fill_pack_dispatch(&scratch);
  client_memory::fill_client_memory_dispatch(&scratch);
  // [class][origin]: commands, packed
  int total[GLS_WIRE_CLASS_COUNT][3] = {};
  int packed[GLS_WIRE_CLASS_COUNT][3] = {};
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    const GlsWireFunctionInfo& w = gls_wire_function_info[fn];
    int o = gls_function_table[fn].origin;
    if (o > 2) continue;
    ++total[w.wire_class][o];
    if (packed_at_all(fn)) ++packed[w.wire_class][o];
  }
  std::printf("wire protocol coverage (opcode table %s): packed / commands\n\n", gls_wire_opcode_table_hash_text);
  std::printf("%-12s %17s %17s %17s %17s\n", "class", "GL 1.0-4.6", "extensions", "glstream", "all");
  int all_packed = 0, all_total = 0;
  for (int c = 0; c < GLS_WIRE_CLASS_COUNT; ++c) {
    int p = 0, t = 0;
    std::string row = fmt::format("{:<12}", gls_wire_class_names[c]);
    for (int o = 0; o < 3; ++o) {
      row += fmt::format(" {:>17}", fmt::format("{} / {}", packed[c][o], total[c][o]));
      p += packed[c][o];
      t += total[c][o];
    }
    row += fmt::format(" {:>17}", fmt::format("{} / {}", p, t));
    std::printf("%s\n", row.c_str());
    all_packed += p;
    all_total += t;
  }
  std::printf("%-12s %17s %17s %17s %17s\n", "total", "", "", "", fmt::format("{} / {}", all_packed, all_total).c_str());
  if (summary_only) return kExitOk;
  std::printf("\nnot packed (%d): passed straight through by loopback and reported once if called\n",
              all_total - all_packed);
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    const GlsWireFunctionInfo& w = gls_wire_function_info[fn];
    if (packed_at_all(fn) || gls_function_table[fn].origin > GLS_ORIGIN_GLSTREAM) continue;
    std::printf("  %-48s %-10s %s\n", gls_function_table[fn].name, origin_name(gls_function_table[fn].origin),
                w.reason);
  }
  return kExitOk;
}

void add_api_coverage(CLI::App& api, Action& action) {
  auto* cmd = api.add_subcommand("coverage", "per command class, how many commands the wire packer handles; "
                                             "lists every command it does not");
  auto summary = std::make_shared<bool>(false);
  cmd->add_flag("--summary", *summary, "print the table only");
  auto state = std::make_shared<bool>(false);
  cmd->add_flag("--state", *state, "the glGet pnames the state tracker answers, and those it does not");
  cmd->callback([&action, summary, state] {
    action = [summary, state] { return *state ? state_coverage(*summary) : coverage(*summary); };
  });
}

}  // namespace

void add_api_command(CLI::App& app, Action& action) {
  auto* api = app.add_subcommand("api", "facts about the GL API model");
  api->require_subcommand(1);
  add_api_coverage(*api, action);
}

}  // namespace gls::launcher
