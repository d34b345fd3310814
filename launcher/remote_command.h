// How a server node's command is started on its host (docs/network.md §Launcher):
//   local host ("localhost", "" or this machine's hostname): run directly;
//   another host, by the engine named in $GLSTREAM_REMOTE (default: srun inside a Slurm
//   allocation, i.e. when $SLURM_JOB_ID is set, else ssh):
//     ssh     ssh -T -o BatchMode=yes HOST exec 'ARGV...'     (one quoted shell string)
//     srun    srun --nodes=1 --ntasks=1 --nodelist=HOST ARGV...
//     mpirun  mpirun -np 1 -host HOST ARGV...
// The glstream binary is expected at the same path on every host (a shared install).
#pragma once
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::launcher {

bool is_local_host(const std::string& host);

// Quotes one word for a POSIX shell ('...' with embedded quotes escaped).
std::string shell_quote(const std::string& word);

// The argv that runs `argv` on `host`. `engine` is "ssh", "srun" or "mpirun" ("" picks
// as described above).
Result<std::vector<std::string>> remote_argv(const std::string& host, const std::vector<std::string>& argv,
                                             std::string engine);

}  // namespace gls::launcher
