// Parallel clients: an app node with `count = N` runs N copies of the program, rank 0..N-1,
// each with GLSTREAM_RANK and GLSTREAM_RANKS in its environment (a program started by
// mpirun instead finds its rank in OMPI_COMM_WORLD_RANK / PMI_RANK). Terminal signals
// reach every rank; others are forwarded. The result is the first failing rank's end (in
// rank order), else success.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "child_process.h"
#include "glstream/result.h"

namespace gls::launcher {

Result<ChildEnd> run_ranks(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env, int count,
                           ForwardedSignals& signals);

}  // namespace gls::launcher
