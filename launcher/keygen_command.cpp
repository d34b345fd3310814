// glstream keygen NAME: a CURVE key pair for a server or a client (docs/network.md §CURVE).
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "glstream/net/curve_keys.h"

namespace gls::launcher {

void add_keygen_command(CLI::App& app, Action& action) {
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("keygen", "Make a CURVE key pair: NAME.key (keep private) and NAME.pub (give to the peer)");
  cmd->add_option("name", *name, "Path and base name of the two files, e.g. keys/server")->required();
  cmd->footer("A server names its NAME.key (--curve-key) and its clients' .pub files (--curve-allow); a send SPU\n"
              "names the server's .pub (curve_server_key) and its own .key (curve_client_key).");
  cmd->callback([name, &action] {
    action = [name] {
      auto keys = net::generate_curve_keys();
      if (!keys) {
        print_error(keys.error().message);
        return kExitFailure;
      }
      if (auto ok = net::write_curve_key_files(*name, *keys); !ok) {
        print_error(ok.error().message);
        return kExitFailure;
      }
      print_note(fmt::format("wrote {0}.key (private) and {0}.pub (public key {1})", *name, keys->public_key));
      return kExitOk;
    };
  });
}

}  // namespace gls::launcher
