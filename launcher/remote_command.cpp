#include "remote_command.h"

#include <unistd.h>

#include <cstdlib>

#include <fmt/format.h>

namespace gls::launcher {

bool is_local_host(const std::string& host) {
  if (host.empty() || host == "localhost") return true;
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 && host == name;
}

std::string shell_quote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./:=,@%+") ==
                           std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

Result<std::vector<std::string>> remote_argv(const std::string& host, const std::vector<std::string>& argv,
                                             std::string engine) {
  if (engine.empty()) {
    const char* e = std::getenv("GLSTREAM_REMOTE");
    engine = e && *e ? e : (std::getenv("SLURM_JOB_ID") ? "srun" : "ssh");
  }
  if (engine == "ssh") {
    std::string command = "exec";
    for (const auto& a : argv) command += " " + shell_quote(a);
    return std::vector<std::string>{"ssh", "-T", "-o", "BatchMode=yes", host, command};
  }
  std::vector<std::string> out;
  if (engine == "srun") out = {"srun", "--nodes=1", "--ntasks=1", "--nodelist=" + host};
  else if (engine == "mpirun") out = {"mpirun", "-np", "1", "-host", host};
  else return Error{fmt::format("GLSTREAM_REMOTE={}: expected ssh, srun or mpirun", engine)};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

}  // namespace gls::launcher
