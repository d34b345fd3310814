#include "glstream/net/curve_keys.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <zmq.h>

namespace gls::net {
namespace {

bool valid_z85_key(const std::string& k) {
  if (k.size() != 40) return false;
  uint8_t binary[32];
  return zmq_z85_decode(binary, k.c_str()) != nullptr;
}

Result<void> write_file(const std::filesystem::path& path, const std::string& text, mode_t mode) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) return Error{fmt::format("cannot create {}: {}", path.string(), std::strerror(errno))};
  ssize_t n = ::write(fd, text.data(), text.size());
  int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) return Error{fmt::format("cannot write {}: {}", path.string(), std::strerror(err))};
  return {};
}

}  // namespace

Result<CurveKeyPair> generate_curve_keys() {
  if (!zmq_has("curve")) return Error{"this libzmq was built without CURVE support"};
  char pub[41], sec[41];
  if (zmq_curve_keypair(pub, sec) != 0) return Error{fmt::format("zmq_curve_keypair: {}", zmq_strerror(zmq_errno()))};
  return CurveKeyPair{pub, sec};
}

Result<void> write_curve_key_files(const std::filesystem::path& stem, const CurveKeyPair& keys) {
  std::filesystem::path key = stem.string() + ".key", pub = stem.string() + ".pub";
  for (const auto& p : {key, pub})
    if (std::filesystem::exists(p)) return Error{fmt::format("{} exists already; remove it or choose another name", p.string())};
  auto k = write_file(key, fmt::format("# glstream CURVE key pair: keep this file private\npublic = \"{}\"\nsecret = \"{}\"\n",
                                       keys.public_key, keys.secret_key), 0600);
  if (!k) return k;
  return write_file(pub, fmt::format("# glstream CURVE public key\npublic = \"{}\"\n", keys.public_key), 0644);
}

Result<CurveKeyPair> read_curve_key_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return Error{fmt::format("cannot read the CURVE key file {}: {}", file.string(), std::strerror(errno))};
  CurveKeyPair keys;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    size_t eq = line.find('=');
    std::string name = eq == std::string::npos ? "" : line.substr(start, line.find_last_not_of(" \t", eq - 1) + 1 - start);
    size_t q1 = line.find('"', eq == std::string::npos ? 0 : eq), q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
    if ((name != "public" && name != "secret") || q2 == std::string::npos)
      return Error{fmt::format("{}:{}: expected public = \"KEY\" or secret = \"KEY\"", file.string(), number)};
    std::string value = line.substr(q1 + 1, q2 - q1 - 1);
    if (!valid_z85_key(value))
      return Error{fmt::format("{}:{}: {} is not a 40-character Z85 CURVE key", file.string(), number, name)};
    (name == "public" ? keys.public_key : keys.secret_key) = value;
  }
  if (keys.public_key.empty()) return Error{fmt::format("{}: no public = \"KEY\" line", file.string())};
  return keys;
}

Result<CurveClientKeys> load_client_keys(const std::filesystem::path& server_public_file,
                                         const std::filesystem::path& client_key_file) {
  CurveClientKeys keys;
  if (server_public_file.empty()) return keys;
  auto server = read_curve_key_file(server_public_file);
  if (!server) return server.error();
  if (client_key_file.empty())
    return Error{fmt::format("CURVE: the server key {} is set but no client key file (make one with glstream keygen NAME)",
                             server_public_file.string())};
  auto client = read_curve_key_file(client_key_file);
  if (!client) return client.error();
  if (client->secret_key.empty())
    return Error{fmt::format("{}: has no secret key (name the .key file, not the .pub)", client_key_file.string())};
  keys.server_public = server->public_key;
  keys.client = *client;
  return keys;
}

Result<CurveServerKeys> load_server_keys(const std::filesystem::path& server_key_file,
                                         const std::vector<std::filesystem::path>& allowed_client_files) {
  CurveServerKeys keys;
  if (server_key_file.empty()) return keys;
  auto server = read_curve_key_file(server_key_file);
  if (!server) return server.error();
  if (server->secret_key.empty())
    return Error{fmt::format("{}: has no secret key (the server needs its .key file)", server_key_file.string())};
  if (allowed_client_files.empty())
    return Error{"CURVE is on but no client public key is accepted (give --curve-allow CLIENT.pub)"};
  keys.server = *server;
  for (const auto& f : allowed_client_files) {
    auto client = read_curve_key_file(f);
    if (!client) return client.error();
    keys.allowed_clients.push_back(client->public_key);
  }
  return keys;
}

}  // namespace gls::net
