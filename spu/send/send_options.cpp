#include "send_options.h"

#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

namespace gls::send {

const GlsOptionDecl kOptions[] = {
    {.name = "server", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "the server's address (tcp://HOST:PORT, ipc://PATH); glstream run sets it for the config's edge"},
    {.name = "server_name", .type = GLS_OPTION_STRING, .default_value = "\"server\"",
     .help = "how messages name the server (glstream run sets the server node's name)"},
    {.name = "flush_bytes", .type = GLS_OPTION_INT, .default_value = "1048576",
     .help = "send a message once this many bytes are packed (also at swaps, glFlush, glFinish and queries)",
     .min_value = 64, .max_value = 1 << 30},
    {.name = "zero_copy_bytes", .type = GLS_OPTION_INT, .default_value = "1048576",
     .help = "arrays of at least this many bytes (texture images, buffer data) are sent from the application's memory "
             "without a copy; the call returns once the socket has them (0: always copy)",
     .min_value = 0, .max_value = 1 << 30},
    {.name = "shared_memory", .type = GLS_OPTION_ENUM, .default_value = "\"auto\"",
     .help = "auto (the default): a server on this host (ipc, tcp to a loopback address) gets large arrays "
             "through shared memory (a ring of shared_memory_bytes), one copy and no socket; off: always the socket",
     .choices = "auto|off"},
    {.name = "shared_memory_bytes", .type = GLS_OPTION_INT, .default_value = "8388608",
     .help = "the shared-memory ring per connection (at most max_bytes_in_flight); larger arrays take the socket",
     .min_value = 65536, .max_value = 1 << 30},
    {.name = "max_bytes_in_flight", .type = GLS_OPTION_INT, .default_value = "67108864",
     .help = "unexecuted bytes allowed per connection; beyond it the app waits for the server (back-pressure)",
     .min_value = 4096, .max_value = 1e12},
    {.name = "max_frames_in_flight", .type = GLS_OPTION_INT, .default_value = "2",
     .help = "at a swap, wait until the server has executed the frame this many swaps back (0: never wait)",
     .min_value = 0, .max_value = 1000},
    {.name = "connect_timeout_ms", .type = GLS_OPTION_INT, .default_value = "10000",
     .help = "how long the handshake may take (the server may still be starting)", .min_value = 1, .max_value = 3.6e6},
    {.name = "reply_timeout_ms", .type = GLS_OPTION_INT, .default_value = "60000",
     .help = "longest wait for a reply, an acknowledgement or back-pressure to ease", .min_value = 1, .max_value = 3.6e7},
    {.name = "heartbeat_ms", .type = GLS_OPTION_INT, .default_value = "1000",
     .help = "heartbeat interval (ZMTP PING)", .min_value = 10, .max_value = 600000},
    {.name = "heartbeat_timeout_ms", .type = GLS_OPTION_INT, .default_value = "3000",
     .help = "a server silent for this long is taken for dead", .min_value = 10, .max_value = 3.6e6},
    {.name = "curve_server_key", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "CURVE: the server's public key file (NAME.pub from glstream keygen); \"\" is off"},
    {.name = "curve_client_key", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "CURVE: this client's key file (NAME.key from glstream keygen)"},
    {.name = "exit_after_frames", .type = GLS_OPTION_INT, .default_value = "0",
     .help = "end the app with exit(0) after this many frames, once the server has executed them (0: never)",
     .min_value = 0, .max_value = 1e12},
    {.name = "statistics", .type = GLS_OPTION_BOOL, .default_value = "true",
     .help = "print calls, bytes, messages and round trips per frame at exit (and on SIGUSR1)"},
    {.name = "local_queries", .type = GLS_OPTION_BOOL, .default_value = "true",
     .help = "answer state queries from the state tracker and the server's constants, without a round trip"},
};
const size_t kOptionCount = sizeof kOptions / sizeof kOptions[0];

namespace {

bool parse_number(const char* text, uint32_t& out) {
  const char* end = text + std::strlen(text);
  auto [at, ec] = std::from_chars(text, end, out);
  return ec == std::errc() && at == end && at != text;
}

// The rank an MPI or Slurm launcher gave this process (rank variable, size variable or
// null), for a job whose ranks the program started (start_ranks = "program").
struct MpiRank {
  const char* rank;
  const char* size;
};
constexpr MpiRank kMpiRanks[] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                 {"PMI_RANK", "PMI_SIZE"},
                                 {"PMIX_RANK", nullptr},
                                 {"SLURM_PROCID", "SLURM_NTASKS"}};

// GLSTREAM_RANK, else the first MPI/Slurm rank variable set, checked against its size
// variable.
Result<uint32_t> rank_of_process(uint32_t ranks) {
  if (const char* rank = std::getenv("GLSTREAM_RANK")) {
    uint32_t r = 0;
    if (!parse_number(rank, r) || r >= ranks)
      return Error{fmt::format("GLSTREAM_RANK='{}' is not a rank of the GLSTREAM_RANKS={} ranks (0..{})", rank, ranks,
                               ranks - 1)};
    return r;
  }
  for (const MpiRank& m : kMpiRanks) {
    const char* rank = std::getenv(m.rank);
    if (!rank) continue;
    uint32_t r = 0, size = 0;
    if (!parse_number(rank, r) || r >= ranks)
      return Error{fmt::format("{}='{}' is not a rank of the GLSTREAM_RANKS={} ranks (0..{})", m.rank, rank, ranks,
                               ranks - 1)};
    const char* size_text = m.size ? std::getenv(m.size) : nullptr;
    if (size_text && (!parse_number(size_text, size) || size != ranks))
      return Error{fmt::format("{}='{}' differs from the app node's count (GLSTREAM_RANKS={}): start as many ranks as "
                               "the config's count",
                               m.size, size_text, ranks)};
    return r;
  }
  return Error{fmt::format("GLSTREAM_RANKS={} is set but no rank: neither GLSTREAM_RANK nor an MPI/Slurm rank "
                           "(OMPI_COMM_WORLD_RANK, PMI_RANK, PMIX_RANK, SLURM_PROCID) is in the environment",
                           ranks)};
}

// A parallel job's rank, from what `glstream run` sets for an app node with count = N
// (launcher/app_ranks.cpp), or from mpirun/srun when the program starts the ranks
// (start_ranks = "program"); the Hello carries it so the server can wait for every rank.
Result<void> read_rank(net::ClientOptions& c) {
  const char* ranks = std::getenv("GLSTREAM_RANKS");
  if (!ranks || !*ranks) return {};  // not part of a job
  uint32_t n = 0;
  if (!parse_number(ranks, n) || n == 0 || n > net::kMaxRanks)
    return Error{fmt::format("GLSTREAM_RANKS='{}' is not a rank count (1..{})", ranks, net::kMaxRanks)};
  auto rank = rank_of_process(n);
  if (!rank) return rank.error();
  const uint32_t r = *rank;
  c.rank = r;
  c.ranks = n;
  c.client_name += fmt::format(" rank {} of {}", r, n);
  return {};
}

// The job it belongs to (net/job_id.h): GLSTREAM_JOB, which glstream run sets for every
// process it starts (and mpirun/srun under it pass on). Without it the process is a job
// of its own, unless its ranks were set by hand: then the ranks of that rank count are
// one job, as before the job id existed (the empty id).
Result<void> read_job(net::ClientOptions& c) {
  const char* job = std::getenv(net::kJobEnvironmentVariable);
  if (job && *job) {
    auto id = net::parse_job_id(job);
    if (!id) return Error{fmt::format("{}: {}", net::kJobEnvironmentVariable, id.error().message)};
    c.job = *id;
    return {};
  }
  if (c.ranks) return {};
  auto own = net::new_job_id();
  if (!own) return own.error();
  c.job = *own;
  return {};
}

}  // namespace

Result<Settings> read_settings(const GlsHost& host, const GlsOptions* o, const char* node) {
  Settings s;
  auto& c = s.connection;
  c.address = host.option_string(o, "server");
  if (c.address.empty())
    return Error{"option server is empty: name the server's address (tcp://HOST:PORT or ipc://PATH), or run through "
                 "glstream run with an edge from this node to a server node"};
  c.server_name = host.option_string(o, "server_name");
  char hostname[256] = "?";
  gethostname(hostname, sizeof hostname - 1);
  c.client_name = fmt::format("{}[{}]@{}", node && *node ? node : "app", getpid(), hostname);
  c.connect_timeout = std::chrono::milliseconds(host.option_int(o, "connect_timeout_ms"));
  c.reply_timeout = std::chrono::milliseconds(host.option_int(o, "reply_timeout_ms"));
  c.heartbeat.interval = std::chrono::milliseconds(host.option_int(o, "heartbeat_ms"));
  c.heartbeat.timeout = std::chrono::milliseconds(host.option_int(o, "heartbeat_timeout_ms"));
  c.max_bytes_in_flight = static_cast<uint64_t>(host.option_int(o, "max_bytes_in_flight"));
  c.shared_memory = host.option_string(o, "shared_memory") == std::string("auto");
  c.shared_memory_bytes = static_cast<uint64_t>(host.option_int(o, "shared_memory_bytes"));
  c.log = [h = &host](const std::string& line) { h->log(GLS_LOG_INFO, "send", line.c_str()); };
  if (auto ranked = read_rank(c); !ranked) return ranked.error();
  if (auto job = read_job(c); !job) return job.error();
  auto keys = net::load_client_keys(host.option_string(o, "curve_server_key"), host.option_string(o, "curve_client_key"));
  if (!keys) return Error{fmt::format("option curve_server_key/curve_client_key: {}", keys.error().message)};
  c.curve = *keys;
  s.flush_bytes = static_cast<uint64_t>(host.option_int(o, "flush_bytes"));
  s.zero_copy_bytes = static_cast<uint64_t>(host.option_int(o, "zero_copy_bytes"));
  s.max_frames_in_flight = static_cast<int>(host.option_int(o, "max_frames_in_flight"));
  s.statistics = host.option_bool(o, "statistics");
  s.local_queries = host.option_bool(o, "local_queries");
  s.exit_after_frames = static_cast<uint64_t>(host.option_int(o, "exit_after_frames"));
  return s;
}

}  // namespace gls::send
