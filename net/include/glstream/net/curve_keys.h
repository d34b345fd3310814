// ZeroMQ CURVE keys (docs/network.md §CURVE): key files, generation, and the settings
// a client and a server take. Keys are Z85 text (40 characters).
//
// Files written by `glstream keygen NAME`:
//   NAME.key  public = "..." and secret = "..."   (mode 0600: keep it private)
//   NAME.pub  public = "..."                        (give it to the other side)
// Lines starting with '#' are comments.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::net {

struct CurveKeyPair {
  std::string public_key;  // Z85
  std::string secret_key;  // Z85; empty when read from a .pub file
};

Result<CurveKeyPair> generate_curve_keys();
// Writes STEM.key and STEM.pub; refuses to overwrite existing files.
Result<void> write_curve_key_files(const std::filesystem::path& stem, const CurveKeyPair& keys);
// Reads a .key or .pub file; errors name the file and line.
Result<CurveKeyPair> read_curve_key_file(const std::filesystem::path& file);

struct CurveClientKeys {
  std::string server_public;  // empty: CURVE off
  CurveKeyPair client;
  bool enabled() const { return !server_public.empty(); }
};

struct CurveServerKeys {
  CurveKeyPair server;                      // empty secret: CURVE off
  std::vector<std::string> allowed_clients; // Z85 public keys; only these get in
  bool enabled() const { return !server.secret_key.empty(); }
};

// Loads a client's settings: the server's public key file and the client's .key file.
Result<CurveClientKeys> load_client_keys(const std::filesystem::path& server_public_file,
                                         const std::filesystem::path& client_key_file);
// Loads a server's settings: its .key file and the accepted clients' .pub files.
Result<CurveServerKeys> load_server_keys(const std::filesystem::path& server_key_file,
                                         const std::vector<std::filesystem::path>& allowed_client_files);

}  // namespace gls::net
