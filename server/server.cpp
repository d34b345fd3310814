#include "glstream/server.h"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <deque>
#include <map>
#include <set>

#include <fmt/format.h>

#include "client_ids.h"
#include "glstream/client_memory_layer.h"
#include "glstream/net/envelope.h"
#include "record_decoder.h"
#include "stream_layer.h"
#include "sync_objects.h"

namespace gls::server {
namespace {

using Clock = std::chrono::steady_clock;

// What the server tells jobs apart by (docs/network.md §7): the Hello's job id and rank
// count. Clients without an id (ranks set by hand) form one job per rank count.
struct JobKey {
  net::JobId id;
  uint32_t ranks = 0;
  auto operator<=>(const JobKey&) const = default;
};

std::string describe(const JobKey& job) {
  // Eight hex digits tell jobs apart in a log; the whole id would let a reader join one.
  if (job.id.empty()) return fmt::format("the {}-rank job without a job id", job.ranks);
  return fmt::format("job {}", net::format_job_id(job.id).substr(0, 8));
}

struct Binding {
  GLuint draw = 0, read = 0, context = 0;
  bool operator==(const Binding&) const = default;
};

struct Connection {
  net::PeerId peer;
  StreamId id = 0;
  uint64_t process = 0;
  uint32_t rank = 0, ranks = 0;  // from the Hello; ranks 0: not part of a parallel job
  JobKey job;
  std::string name;
  std::deque<net::ServerEvent> queue;  // received, not yet fully executed
  size_t offset = 0;                   // where the front message resumes
  uint64_t queued_bytes = 0;
  std::vector<uint64_t> aligned;       // 8-aligned copy of the front record part, if needed
  std::unique_ptr<RecordDecoder> decoder;
  bool blocked = false;                // waiting on a barrier or semaphore
  Binding binding;                     // the stream's current drawables and context (server ids)
  int problems_reported = 0;
  int deadlocks_reported = 0;  // releases by break_deadlock() logged
};

// One job's clients (same JobKey): its barriers and semaphores, and for a parallel job
// the ranks the server has seen connect. Until every rank came (or rank_wait ran out), a
// blocked stream may be waiting for a rank that is only late, so the deadlock breaker
// must not release it.
struct Job {
  uint64_t number = 0;  // the server's own, for ClientIds (a job's shared window)
  SyncObjects sync;
  std::set<uint32_t> seen;
  Clock::time_point first;  // the job's first rank connected
  size_t live = 0;          // its connections now
  bool given_up = false;    // rank_wait ran out: the missing ranks were taken for dead
  bool complete(uint32_t ranks) const { return seen.size() >= ranks; }
  // Ranks are still awaited: the job's streams must not be taken for deadlocked.
  bool awaiting(uint32_t ranks) const { return ranks && !given_up && !complete(ranks); }
};

uint64_t message_bytes(const net::ServerEvent& e) {
  uint64_t n = 0;
  for (const auto& p : e.parts) n += p.size();
  return n;
}

}  // namespace

struct Server::Impl final : StreamHandler {
  Impl(const ServerConfig& c, const GlsDispatch& ch) : config(c), chain(ch), ids(c.shared_window) {
    make_stream_layer(chain, &layer);
    // Client arrays, pixel data and maps arrive as glstream records; the layer turns them
    // back into the application's calls in front of the stream layer.
    if (auto m = client_memory::make_client_memory_layer(layer)) memory = std::move(m.value());
    else log(fmt::format("client-memory records cannot be executed: {}", m.error().message));
  }
  // What the decoders feed: the client-memory layer over the stream layer.
  const GlsDispatch& decoder_target() const { return memory ? memory->dispatch() : layer; }
  ServerConfig config;
  const GlsDispatch& chain;
  GlsDispatch layer{};
  std::unique_ptr<client_memory::ClientMemoryLayer> memory;
  std::map<uint64_t, std::shared_ptr<ProcessNames>> names_per_process;
  std::unique_ptr<net::ServerSocket> socket;
  std::map<StreamId, Connection> connections;
  std::map<net::PeerId, StreamId> by_peer;
  std::map<uint64_t, int> live_per_process;
  std::map<JobKey, Job> jobs;
  ClientIds ids;
  Connection* running = nullptr;
  StreamId current = 0;
  Binding chain_binding;
  StreamId next_stream = 1;
  uint64_t next_job = 1;
  bool seen_client = false;
  ServerStats stats;
  std::vector<net::ServerEvent> events;

  void log(const std::string& line) {
    if (config.log) config.log(line);
    else std::fprintf(stderr, "glstream server: %s\n", line.c_str());
  }
  void problem(const std::string& what) {
    // A client's mistake that is not a protocol error: logged (a few times), call skipped.
    if (running && running->problems_reported++ < 20) log(fmt::format("{}: {}", running->name, what));
  }

  // --- events from the network ---
  void handle(net::ServerEvent& e) {
    using K = net::ServerEvent::Kind;
    if (e.kind == K::Connected) {
      Connection c;
      c.peer = e.peer;
      c.id = next_stream++;
      c.process = e.hello.process_token;
      c.rank = e.hello.rank;
      c.ranks = e.hello.ranks;
      c.job = {e.hello.job, e.hello.ranks};
      c.name = e.who;
      by_peer[e.peer] = c.id;
      live_per_process[c.process]++;
      auto& names = names_per_process[c.process];
      if (!names) names = make_process_names();
      c.decoder = std::make_unique<RecordDecoder>(decoder_target(), names);
      seen_client = true;
      stats.connections++;
      log(fmt::format("{} connected", c.name));
      job_connected(c);
      connections.emplace(c.id, std::move(c));
      return;
    }
    auto it = by_peer.find(e.peer);
    if (it == by_peer.end()) return;
    Connection& c = connections.at(it->second);
    if (e.kind == K::Closed) {
      remove(c, e.reason, !e.goodbye);
      return;
    }
    uint64_t bytes = message_bytes(e);
    c.queued_bytes += bytes;
    stats.messages++;
    stats.bytes += bytes;
    if (c.queued_bytes > config.max_queued_bytes) {
      std::string why = fmt::format("{} bytes queued unexecuted (limit {}): the client ignores flow control",
                                    c.queued_bytes, config.max_queued_bytes);
      socket->drop(c.peer, net::kProtocolError, why);
      remove(c, why);
      return;
    }
    c.queue.push_back(std::move(e));
  }

  // `abnormal`: without a goodbye (killed, crashed, dropped); see sync_objects.h.
  void remove(Connection& c, const std::string& reason, bool abnormal = true) {
    log(fmt::format("{} is gone: {}", c.name, reason));
    stats.dropped++;
    uint64_t process = c.process;
    Job& j = jobs.at(c.job);
    for (StreamId r : j.sync.remove_stream(c.id, abnormal)) unblock(r);
    // The job is over once its last connection is gone and no rank is awaited: a job that
    // comes with the same key later (the id-less job of a size) starts afresh.
    if (--j.live == 0 && !j.awaiting(c.ranks)) jobs.erase(c.job);
    by_peer.erase(c.peer);
    if (current == c.id) current = 0;
    connections.erase(c.id);
    if (--live_per_process[process] == 0) {
      live_per_process.erase(process);
      names_per_process.erase(process);
      release_process(process);
    }
  }

  // The last connection of a process is gone: its contexts and windows go too.
  void release_process(uint64_t process) {
    for (uint32_t ctx : ids.contexts_of(process)) {
      if (chain_binding.context == ctx) bind_chain({});
      chain.glsContextDestroy(ctx);
    }
    for (uint32_t client_window : ids.client_windows_of(process))
      if (auto w = ids.remove_window(process, client_window); w && w->second) chain.glsWindowDestroy(w->first);
    ids.forget_process(process);
  }

  // --- jobs and the ranks of parallel jobs ---
  void job_connected(const Connection& c) {
    auto [it, created] = jobs.try_emplace(c.job);
    Job& j = it->second;
    if (created) {
      j.first = Clock::now();
      j.number = next_job++;
    }
    j.live++;
    if (!c.ranks) return;
    if (j.given_up && !j.seen.count(c.rank)) {
      j.sync.late_stream_connected();
      log(fmt::format("{}: rank {} of {} ({}) connected after the server stopped waiting for it ({} ms): re-added, "
                      "barriers count it again from its next glBarrierExecCR on (a barrier released without it "
                      "stays released: its first glBarrierExecCR joins the round the others wait at then)",
                      c.name, c.rank, c.ranks, describe(c.job), config.rank_wait.count()));
    }
    j.seen.insert(c.rank);
  }

  // A job whose first rank connected rank_wait ago still misses ranks: they are taken
  // for dead (vanished before they connected), so the others stop waiting for them.
  void give_up_missing_ranks(Clock::time_point now) {
    for (auto it = jobs.begin(); it != jobs.end();) {
      auto& [key, j] = *it;
      if (!j.awaiting(key.ranks) || now - j.first < config.rank_wait) {
        ++it;
        continue;
      }
      j.given_up = true;
      for (uint32_t r = 0; r < key.ranks; ++r) {
        if (j.seen.count(r)) continue;
        log(fmt::format("rank {} of a {}-rank job has not connected within {} ms of the job's first rank ({}): taken "
                        "for dead (it exited before it connected, or never started)",
                        r, key.ranks, config.rank_wait.count(), describe(key)));
        for (StreamId s : j.sync.stream_never_connected()) unblock(s);
      }
      it = j.live == 0 ? jobs.erase(it) : std::next(it);  // every rank that came is gone already
    }
  }

  // How long a poll may sleep before give_up_missing_ranks() is due.
  std::chrono::milliseconds until_rank_wait_ends(std::chrono::milliseconds at_most) const {
    auto now = Clock::now();
    auto wait = at_most;
    for (const auto& [key, j] : jobs) {
      if (!j.awaiting(key.ranks)) continue;
      auto left = std::chrono::ceil<std::chrono::milliseconds>(j.first + config.rank_wait - now);
      wait = std::clamp(left, std::chrono::milliseconds(0), wait);
    }
    return wait;
  }

  void unblock(StreamId s) {
    if (auto it = connections.find(s); it != connections.end()) it->second.blocked = false;
  }

  // --- the serializer ---
  bool runnable(const Connection& c) const { return !c.blocked && !c.queue.empty(); }

  Connection* pick() {
    if (auto it = connections.find(current); it != connections.end() && runnable(it->second)) return &it->second;
    // Round robin from the one after the current.
    for (auto it = connections.upper_bound(current); it != connections.end(); ++it)
      if (runnable(it->second)) return &it->second;
    for (auto& [id, c] : connections)
      if (runnable(c)) return &c;
    return nullptr;
  }

  void bind_chain(const Binding& b) {
    if (chain_binding == b) return;
    chain.glsMakeCurrent(b.draw, b.read, b.context);
    chain_binding = b;
  }

  void run_ready() {
    for (;;) {
      while (Connection* c = pick()) {
        if (c->id != current) {
          if (current != 0) stats.switches++;
          current = c->id;
        }
        bind_chain(c->binding);
        execute_front(*c);
      }
      if (!break_deadlock()) return;
    }
  }

  // Every live stream of a job waits on a barrier or semaphore, after one of the job's
  // clients vanished: only the job's own streams could wake them (sync_objects.h), and
  // none can, so they all continue, each with a log line.
  bool break_deadlock() {
    bool any = false;
    for (auto& [key, j] : jobs) {
      // A rank not connected yet may be the one they wait for: it is late, not dead.
      if (j.live == 0 || j.awaiting(key.ranks)) continue;
      bool all_blocked = std::all_of(connections.begin(), connections.end(),
                                     [&](const auto& entry) { return entry.second.job != key || entry.second.blocked; });
      if (all_blocked) any |= release_deadlocked(j.sync.break_deadlock());
    }
    return any;
  }

  bool release_deadlocked(const std::vector<SyncObjects::Release>& released) {
    for (const auto& r : released) {
      auto it = connections.find(r.stream);
      if (it == connections.end()) continue;
      if (it->second.deadlocks_reported++ < 3)
        log(fmt::format("{}: released from {}: every remaining client of its job waits, and a client that vanished "
                        "would have been the one to continue them{}",
                        it->second.name, r.waited_on, it->second.deadlocks_reported == 3 ? " (not logged again)" : ""));
      it->second.blocked = false;
    }
    return !released.empty();
  }

  void execute_front(Connection& c) {
    net::ServerEvent& m = c.queue.front();
    const zmq::message_t& part = m.parts[0];
    std::span<const uint8_t> records(part.data<uint8_t>(), part.size());
    if (reinterpret_cast<uintptr_t>(records.data()) % 8 != 0) {
      // ZeroMQ keeps small messages inside its own struct; the decoder needs 8-alignment.
      if (c.offset == 0) {
        c.aligned.assign((records.size() + 7) / 8, 0);
        std::memcpy(c.aligned.data(), records.data(), records.size());
      }
      records = {reinterpret_cast<const uint8_t*>(c.aligned.data()), records.size()};
    }
    std::vector<std::span<const uint8_t>> parts{records};
    for (size_t i = 1; i < m.parts.size(); ++i) parts.emplace_back(m.parts[i].data<uint8_t>(), m.parts[i].size());
    running = &c;
    set_stream_handler(this);
    ReplyTarget target{this, &c, m.sequence};
    // Blobs in the client's segment are flagged: the decoder copies the ones it or GL
    // interprets, GL reads the others in place.
    auto reached = c.decoder->decode(parts, m.shared, c.offset, send_reply, &target);
    running = nullptr;
    if (reached && memory) {
      if (std::string refused = memory->take_error(); !refused.empty()) reached = Error{refused};
    }
    if (!reached) {
      std::string why = fmt::format("protocol error in message {}: {}", m.sequence, reached.error().message);
      socket->drop(c.peer, net::kProtocolError, why);
      remove(c, why);
      return;
    }
    c.offset = *reached;
    if (c.offset >= records.size()) {
      socket->acknowledge(c.peer, m.sequence);
      c.queued_bytes -= message_bytes(m);
      c.queue.pop_front();
      c.offset = 0;
    }
  }

  struct ReplyTarget {
    Impl* impl;
    Connection* connection;
    uint64_t sequence;
  };
  static void send_reply(void* user, std::span<const uint8_t> payload) {
    auto* t = static_cast<ReplyTarget*>(user);
    t->impl->socket->reply(t->connection->peer, t->sequence, payload);
  }

  // --- StreamHandler: the commands the server executes itself ---
  uint64_t process() const { return running->process; }

  void context_create(GLuint context, GLuint share, const GLint* attribs) override {
    auto server_share = ids.context(process(), share);
    if (!server_share) return problem(fmt::format("glsContextCreate({}, share {}): unknown share context", context, share));
    auto id = ids.add_context(process(), context);
    if (!id) return problem(fmt::format("glsContextCreate({}): context id 0 or in use", context));
    chain.glsContextCreate(*id, *server_share, attribs);
  }
  void context_destroy(GLuint context) override {
    auto id = ids.context(process(), context);
    if (!id || *id == 0) return problem(fmt::format("glsContextDestroy({}): unknown context", context));
    if (chain_binding.context == *id) bind_chain({});
    for (auto& [sid, c] : connections)
      if (c.binding.context == *id) c.binding = {};
    ids.remove_context(process(), context);
    chain.glsContextDestroy(*id);
  }
  void window_create(GLuint window, GLuint64, const GLchar* display, const GLint* attribs) override {
    auto added = ids.add_window(process(), window, jobs.at(running->job).number);
    if (!added) return problem(fmt::format("glsWindowCreate({}): window id 0 or in use", window));
    // The client's native window belongs to its own X display: the server draws in its own.
    if (added->create) chain.glsWindowCreate(added->server_id, 0, display, attribs);
  }
  void window_destroy(GLuint window) override {
    auto removed = ids.remove_window(process(), window);
    if (!removed) return problem(fmt::format("glsWindowDestroy({}): unknown window", window));
    if (!removed->second) return;
    if (chain_binding.draw == removed->first || chain_binding.read == removed->first) bind_chain({});
    chain.glsWindowDestroy(removed->first);
  }
  std::optional<uint32_t> window_id(GLuint window, const char* call) {
    auto id = ids.window(process(), window);
    if (!id) problem(fmt::format("{}({}): unknown window", call, window));
    return id;
  }
  void window_size(GLuint window, GLint w, GLint h) override {
    if (auto id = window_id(window, "glsWindowSize")) chain.glsWindowSize(*id, w, h);
  }
  void window_position(GLuint window, GLint x, GLint y) override {
    if (auto id = window_id(window, "glsWindowPosition")) chain.glsWindowPosition(*id, x, y);
  }
  void window_show(GLuint window, GLboolean visible) override {
    if (auto id = window_id(window, "glsWindowShow")) chain.glsWindowShow(*id, visible);
  }
  void make_current(GLuint draw, GLuint read, GLuint context) override {
    auto d = window_id(draw, "glsMakeCurrent"), r = window_id(read, "glsMakeCurrent");
    auto c = ids.context(process(), context);
    if (!c) problem(fmt::format("glsMakeCurrent: unknown context {}", context));
    if (!d || !r || !c) return;
    running->binding = {*d, *r, *c};
    bind_chain(running->binding);
  }
  void swap_buffers(GLuint window) override {
    if (auto id = window_id(window, "glsSwapBuffers")) chain.glsSwapBuffers(*id);
  }
  void swap_interval(GLuint window, GLint interval) override {
    if (auto id = window_id(window, "glsSwapInterval")) chain.glsSwapInterval(*id, interval);
  }
  void sync(Sync what, GLuint name, GLuint count) override {
    SyncObjects::Outcome o;
    StreamId s = running->id;
    // Names are the job's own: another job's barrier 7 is another barrier (decisions.md).
    Job& job = jobs.at(running->job);
    SyncObjects& sync_objects = job.sync;
    switch (what) {
      case Sync::BarrierCreate: o = sync_objects.barrier_create(s, name, count, job.live); break;
      case Sync::BarrierExec: o = sync_objects.barrier_exec(s, name); break;
      case Sync::BarrierDestroy: o = sync_objects.barrier_destroy(s, name); break;
      case Sync::SemaphoreCreate: o = sync_objects.semaphore_create(s, name, count); break;
      case Sync::SemaphoreP: o = sync_objects.semaphore_p(s, name); break;
      case Sync::SemaphoreV: o = sync_objects.semaphore_v(s, name); break;
      case Sync::SemaphoreDestroy: o = sync_objects.semaphore_destroy(s, name); break;
    }
    if (!o.problem.empty()) problem(o.problem);
    for (StreamId r : o.released) unblock(r);
    if (o.blocked) {
      running->blocked = true;
      running->decoder->pause();
    }
  }

  void step(std::chrono::milliseconds timeout, int stop_fd) {
    events.clear();
    socket->poll(until_rank_wait_ends(timeout), events, stop_fd);
    for (auto& e : events) handle(e);
    give_up_missing_ranks(Clock::now());
    run_ready();
  }
};

Result<std::unique_ptr<Server>> Server::start(const ServerConfig& config, const GlsDispatch& chain) {
  std::unique_ptr<Server> s(new Server());
  s->impl_ = std::make_unique<Impl>(config, chain);
  net::ServerOptions options = config.net;
  if (!options.log) options.log = [impl = s->impl_.get()](const std::string& line) { impl->log(line); };
  auto socket = net::ServerSocket::bind(options);
  if (!socket) return socket.error();
  s->impl_->socket = std::move(socket.value());
  return s;
}

Server::~Server() {
  if (!impl_) return;
  for (auto& [id, c] : impl_->connections) impl_->socket->drop(c.peer, net::kServerStopping, "the server is stopping");
  impl_->log(fmt::format("served {} connections, {} messages, {} bytes; {} stream switches", impl_->stats.connections,
                         impl_->stats.messages, impl_->stats.bytes, impl_->stats.switches));
  set_stream_handler(nullptr);
}

const std::string& Server::endpoint() const { return impl_->socket->endpoint(); }
const ServerStats& Server::stats() const { return impl_->stats; }
bool Server::idle_exit_due() const { return impl_->config.exit_when_idle && impl_->seen_client && impl_->connections.empty(); }
void Server::step(std::chrono::milliseconds timeout) { impl_->step(timeout, -1); }

void Server::run(int stop_fd) {
  for (;;) {
    if (idle_exit_due()) return;
    if (stop_fd >= 0) {
      pollfd p{stop_fd, POLLIN, 0};
      if (::poll(&p, 1, 0) > 0) return;
    }
    // The timeout only bounds how long a stop request waits; traffic wakes us at once.
    impl_->step(std::chrono::milliseconds(1000), stop_fd);
  }
}

}  // namespace gls::server
