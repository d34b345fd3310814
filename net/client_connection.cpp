#include "glstream/net/client_connection.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <atomic>
#include <cstring>

#include <fmt/format.h>

#include "glstream/net/envelope.h"
#include "glstream/net/process_context.h"
#include "glstream/net/shared_memory.h"
#include "glstream/wire_format.h"
#include "monitor.h"
#include "socket_options.h"
#include "transport_opcodes.h"

namespace gls::net {
namespace {

using Clock = std::chrono::steady_clock;

std::span<const uint8_t> bytes_of(const zmq::message_t& m) { return {m.data<uint8_t>(), m.size()}; }

// A blocking send interrupted by a signal has sent nothing: it is made again. With no
// queue limit a send waits only while the socket has no pipe to the server, which
// happens once ZeroMQ has ended the session (a failed security handshake, a protocol
// error): it never comes back, so the socket's send timeout ends the wait (EAGAIN).
void send_retrying(zmq::socket_t& s, zmq::message_t& m, zmq::send_flags flags) {
  for (;;) {
    try {
      if (!s.send(m, flags)) throw zmq::error_t();  // zmq_errno() is EAGAIN
      return;
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw;
    }
  }
}

void send_bytes(zmq::socket_t& s, const std::vector<uint8_t>& bytes, bool more) {
  zmq::message_t m(bytes.data(), bytes.size());
  send_retrying(s, m, more ? zmq::send_flags::sndmore : zmq::send_flags::none);
}

}  // namespace

// Borrowed parts ZeroMQ still holds. Its free callbacks run on the I/O thread and count
// down here; the last one wakes send() through the eventfd, which wait_until() polls
// with the socket. Shared with every callback, so a connection gone first is no harm.
struct BorrowedParts {
  std::atomic<uint64_t> outstanding{0};
  int wake = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  ~BorrowedParts() {
    if (wake >= 0) ::close(wake);
  }
  struct Hint {
    void (*release)(void*, void*);
    void* owner;
    std::shared_ptr<BorrowedParts> parts;
  };
  static void free_part(void* data, void* hint) {
    auto* h = static_cast<Hint*>(hint);
    if (h->release) h->release(data, h->owner);
    std::shared_ptr<BorrowedParts> parts = std::move(h->parts);
    delete h;
    if (parts->outstanding.fetch_sub(1) == 1) {
      uint64_t one = 1;
      (void)!::write(parts->wake, &one, sizeof one);
    }
  }
  void drain_wake() {
    uint64_t count;
    (void)!::read(wake, &count, sizeof count);
  }
};

ClientConnection::ClientConnection(const ClientOptions& options)
    : options_(options),
      socket_(options.context ? *options.context : process_context(), zmq::socket_type::dealer),
      borrowed_(std::make_shared<BorrowedParts>()) {}

ClientConnection::~ClientConnection() = default;

std::string ClientConnection::describe_server() const {
  return fmt::format("{} at {}", options_.server_name, options_.address);
}

Result<std::unique_ptr<ClientConnection>> ClientConnection::open(const ClientOptions& options) {
  std::unique_ptr<ClientConnection> c(new ClientConnection(options));
  try {
    apply_common_options(c->socket_, options.heartbeat);
    apply_client_curve(c->socket_, options.curve);
    c->socket_.set(zmq::sockopt::linger, 2000);  // lets a goodbye leave at close
    c->socket_.set(zmq::sockopt::sndtimeo, static_cast<int>(options.connect_timeout.count()));
    c->monitor_ = std::make_unique<SocketMonitor>(options.context ? *options.context : process_context(), c->socket_,
                                                  ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH |
                                                      ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL);
    c->socket_.connect(options.address);
  } catch (const zmq::error_t& e) {
    return Error{fmt::format("cannot connect to {} at {}: {}", options.server_name, options.address, e.what())};
  }
  if (auto ok = c->handshake(); !ok) return ok.error();
  if (options.shared_memory && is_same_host_address(options.address)) {
    c->offer_shared_memory();
    if (!c->failure_.empty()) return Error{c->failure_};
  }
  return c;
}

Hello ClientConnection::own_hello() const {
  Hello h = local_hello(options_.client_name, options_.process_token);
  h.rank = options_.rank;
  h.ranks = options_.ranks;
  h.job = options_.job;
  return h;
}

Result<void> ClientConnection::handshake() {
  try {
    send_bytes(socket_, encode_hello(own_hello(), false), false);
  } catch (const zmq::error_t& e) {
    return send_failed(e, options_.connect_timeout);
  }
  auto ok = wait_until(options_.connect_timeout, "the handshake (wire.HelloReply)", [&] { return hello_received_; });
  if (!ok) return ok;
  socket_.set(zmq::sockopt::sndtimeo, static_cast<int>(options_.reply_timeout.count()));
  auto compatible = check_compatible(own_hello(), server_hello_, "client", "server");
  if (!compatible) {
    fail(compatible.error().message);
    return Error{fmt::format("{} refused: {}", describe_server(), compatible.error().message)};
  }
  return {};
}

// The server answers the offer before it reads any later message of this connection,
// so the wait is one round trip; until the answer, nothing is sent.
void ClientConnection::offer_shared_memory() {
  auto segment = SharedSegment::create(
      std::min({options_.shared_memory_bytes, options_.max_bytes_in_flight, kMaxSharedMemoryBytes - kSharedHeaderBytes}));
  if (!segment) return no_shared_memory(fmt::format("cannot create the segment: {}", segment.error().message));
  shared_ = std::move(segment.value());
  try {
    send_bytes(socket_, encode_shared_memory_offer(shared_->offer()), false);
  } catch (const zmq::error_t& e) {
    (void)send_failed(e, options_.reply_timeout);
    return;
  }
  (void)wait_until(options_.connect_timeout, "the answer to the shared-memory offer (wire.SharedMemoryAnswer)",
                   [&] { return shared_answered_; });
  if (shared_) shared_->close_descriptor();  // the server has its own now
}

void ClientConnection::no_shared_memory(std::string why) {
  shared_.reset();
  shared_refusal_ = std::move(why);
  if (options_.log)
    options_.log(fmt::format("{}: no shared memory, blobs go through the socket: {}", describe_server(), shared_refusal_));
}

void ClientConnection::fail(std::string reason) {
  if (failure_.empty()) failure_ = std::move(reason);
}

// A send that timed out found no session: the monitor's event, if ZeroMQ gave one,
// says why (a refused key, CURVE on one side only) better than EAGAIN does.
Error ClientConnection::send_failed(const zmq::error_t& e, std::chrono::milliseconds waited) {
  if (e.num() == EAGAIN) {
    (void)drain();
    fail(fmt::format("lost {}: no connection took a message within {} ms (ZeroMQ ended the session; the "
                     "server's log may say why)",
                     describe_server(), waited.count()));
  } else {
    fail(fmt::format("sending to {}: {}", describe_server(), e.what()));
  }
  return Error{failure_};
}

bool ClientConnection::drain() {
  while (failure_.empty()) {
    std::vector<zmq::message_t> parts;
    for (;;) {
      zmq::message_t part;
      auto got = socket_.recv(part, parts.empty() ? zmq::recv_flags::dontwait : zmq::recv_flags::none);
      if (!got) break;
      bool more = part.more();
      parts.push_back(std::move(part));
      if (!more) break;
    }
    if (parts.empty()) break;
    handle(parts);
  }
  // Data first: a server's last wire.Error explains the disconnect that follows it.
  MonitorEvent e;
  while (failure_.empty() && monitor_->next(e))
    if (hello_received_ || e.event != ZMQ_EVENT_DISCONNECTED)
      fail(fmt::format("lost {}: {}", describe_server(), describe_event(e)));
  // Before the HelloReply a disconnect is only a failed attempt; ZeroMQ retries until
  // connect_timeout, which covers a server that is still starting.
  return failure_.empty();
}

void ClientConnection::handle(std::vector<zmq::message_t>& parts) {
  auto head = bytes_of(parts[0]);
  if (parts.size() > 2) return fail(fmt::format("{} sent a {}-part message (at most 2)", describe_server(), parts.size()));
  switch (envelope_opcode(head)) {
    case kOpHelloReply: {
      auto h = decode_hello(head, true);
      if (!h) return fail(fmt::format("{} sent a bad handshake: {}", describe_server(), h.error().message));
      server_hello_ = *h;
      hello_received_ = true;
      return;
    }
    case kOpToken: {
      auto t = decode_token(head);
      if (!t) return fail(fmt::format("{}: {}", describe_server(), t.error().message));
      if (t->sequence < executed_ || t->sequence >= next_sequence_)
        return fail(fmt::format("{} acknowledged message {}, but {} were sent and {} acknowledged", describe_server(),
                                t->sequence, next_sequence_ - 1, executed_));
      executed_ = t->sequence;
      if (shared_) shared_->ring().release_through(executed_);
      while (!in_flight_.empty() && in_flight_.front().first <= executed_) {
        bytes_in_flight_ -= in_flight_.front().second;
        in_flight_.pop_front();
      }
      return;
    }
    case kOpReply: {
      auto r = decode_reply(head);
      if (!r) return fail(fmt::format("{}: {}", describe_server(), r.error().message));
      if (parts.size() != 2 || parts[1].size() != r->bytes)
        return fail(fmt::format("{} sent a reply without its {}-byte payload", describe_server(), r->bytes));
      stats_.replies++;
      stats_.reply_bytes += r->bytes;
      replies_.push_back({r->sequence, std::move(parts[1])});
      return;
    }
    case kOpSharedMemoryAnswer: {
      auto a = decode_shared_memory_answer(head);
      if (!a) return fail(fmt::format("{}: {}", describe_server(), a.error().message));
      if (!shared_ || shared_answered_) return fail(fmt::format("{} answered a shared-memory offer that was not made", describe_server()));
      shared_answered_ = true;
      if (a->code != 0) no_shared_memory(fmt::format("the server refused it: {}", a->reason));
      return;
    }
    case kOpError: {
      auto e = decode_error(head);
      if (!e) return fail(fmt::format("{} sent a bad wire.Error: {}", describe_server(), e.error().message));
      return fail(fmt::format("{} dropped this connection: {}", describe_server(), e->reason));
    }
    default:
      return fail(fmt::format("{} sent a message with opcode {}, which is not a transport record", describe_server(),
                              envelope_opcode(head)));
  }
}

Result<void> ClientConnection::wait_until(std::chrono::milliseconds timeout, const char* waiting_for, const auto& done) {
  auto finished = wait_for(timeout, done);
  if (!finished) return finished.error();
  if (!*finished) {
    std::string why = hello_received_
                          ? fmt::format("no answer from {} within {} ms while waiting for {} (a stalled server?)",
                                        describe_server(), timeout.count(), waiting_for)
                          : fmt::format("no answer from {} within {} ms while waiting for {} (is the server running, "
                                        "and is the address right?)",
                                        describe_server(), timeout.count(), waiting_for);
    fail(why);
    return Error{why};
  }
  return {};
}

Result<bool> ClientConnection::wait_for(std::chrono::milliseconds timeout, const auto& done) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (!drain()) return Error{failure_};
    if (done()) return true;
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return false;
    zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0},
                               {monitor_->socket().handle(), 0, ZMQ_POLLIN, 0},
                               {nullptr, borrowed_->wake, ZMQ_POLLIN, 0}};
    try {
      zmq::poll(items, borrowed_->wake >= 0 ? 3 : 2, left);
    } catch (const zmq::error_t& e) {
      // A signal the app handles (or the send SPU's SIGUSR1 for statistics) interrupts
      // the wait: the loop takes up the time left.
      if (e.num() != EINTR) throw;
      continue;
    }
    if (items[2].revents & ZMQ_POLLIN) borrowed_->drain_wake();
  }
}

Result<uint64_t> ClientConnection::send(OutgoingMessage&& message) {
  if (closed_) return Error{fmt::format("the connection to {} is closed", describe_server())};
  if (!drain()) return Error{failure_};
  const uint64_t bytes = message.bytes();
  if (bytes_in_flight_ > 0 && bytes_in_flight_ + bytes > options_.max_bytes_in_flight) {
    stats_.flow_control_waits++;
    auto ok = wait_until(options_.reply_timeout, "acknowledgements (more bytes in flight than max_bytes_in_flight)", [&] {
      return bytes_in_flight_ == 0 || bytes_in_flight_ + bytes <= options_.max_bytes_in_flight;
    });
    if (!ok) return ok.error();
  }
  std::vector<uint32_t> references;
  if (shared_) {
    auto placed = place_in_shared_memory(message);
    if (!placed) return placed.error();
    references = std::move(*placed);
  }
  if (borrowed_->wake < 0)  // no eventfd to wait with: copy what is borrowed
    for (size_t i = 0; i < message.parts.size(); ++i)
      if (message.parts[i].borrowed) {
        auto* p = static_cast<const uint8_t*>(message.parts[i].data);
        message.replace_part(i, std::vector<uint8_t>(p, p + message.parts[i].size));
      }
  const uint64_t sequence = next_sequence_++;
  uint64_t borrowed = 0;
  try {
    auto envelope = references.empty() ? encode_token({sequence}) : encode_shared_token({sequence, references});
    send_bytes(socket_, envelope, !message.parts.empty());
    for (size_t i = 0; i < message.parts.size(); ++i) {
      OutgoingPart& p = message.parts[i];
      void (*release)(void*, void*) = p.release;
      void* owner = p.owner;
      if (p.borrowed) {
        // Counted until ZeroMQ's free callback: then the socket has the bytes.
        owner = new BorrowedParts::Hint{p.release, p.owner, borrowed_};
        release = BorrowedParts::free_part;
        borrowed_->outstanding++;
        borrowed++;
        stats_.borrowed_bytes += p.size;
      }
      p.release = nullptr;  // ZeroMQ owns it now
      zmq::message_t m(const_cast<void*>(p.data), p.size, release, owner);
      send_retrying(socket_, m, i + 1 < message.parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
    }
  } catch (const zmq::error_t& e) {
    return send_failed(e, options_.reply_timeout);
  }
  if (!references.empty()) shared_->ring().assign_to(sequence);
  in_flight_.push_back({sequence, bytes});
  bytes_in_flight_ += bytes;
  stats_.messages++;
  stats_.bytes += bytes;
  if (borrowed) {
    stats_.borrowed_parts += borrowed;
    auto ok = wait_until(options_.reply_timeout, "the socket to take data the application owns (a stalled server?)",
                         [&] { return borrowed_->outstanding.load() == 0; });
    if (!ok) return ok.error();
  }
  return sequence;
}

// One copy into the segment, then the part is a reference and the caller's memory is
// free at once. A blob waits for room only while acknowledgements can still bring it;
// without room by then (a stalled server: reply_timeout) or ever, it takes the socket.
Result<std::vector<uint32_t>> ClientConnection::place_in_shared_memory(OutgoingMessage& message) {
  std::vector<uint32_t> references;
  for (size_t i = 1; i < message.parts.size(); ++i) {
    const OutgoingPart& p = message.parts[i];
    if (p.size < kSharedMinBlobBytes || !shared_->ring().could_ever_fit(p.size)) continue;
    std::optional<uint64_t> at = shared_->ring().allocate(p.size);
    if (!at) {
      stats_.shared_waits++;
      auto room = wait_for(options_.reply_timeout, [&] {
        at = shared_->ring().allocate(p.size);
        return at.has_value() || executed_ + 1 >= next_sequence_;
      });
      if (!room) return room.error();
      if (!at) continue;
    }
    std::memcpy(shared_->at(*at), p.data, p.size);
    std::vector<uint8_t> reference(kSharedReferenceBytes);
    wire::put_u64(&reference[0], *at);
    wire::put_u64(&reference[8], p.size);
    stats_.shared_parts++;
    stats_.shared_bytes += p.size;
    message.replace_part(i, std::move(reference));
    references.push_back(static_cast<uint32_t>(i));
  }
  return references;
}

Result<void> ClientConnection::wait_executed(uint64_t sequence) {
  return wait_until(options_.reply_timeout, "the execution of earlier messages", [&] { return executed_ >= sequence; });
}

Result<std::span<const uint8_t>> ClientConnection::wait_reply(uint64_t sequence) {
  auto ok = wait_until(options_.reply_timeout, "a reply", [&] { return !replies_.empty(); });
  if (!ok) return ok.error();
  if (replies_.front().sequence != sequence) {
    fail(fmt::format("{} answered message {} where the reply to {} was due", describe_server(),
                     replies_.front().sequence, sequence));
    return Error{failure_};
  }
  current_reply_ = std::move(replies_.front().payload);
  replies_.pop_front();
  return std::span<const uint8_t>(current_reply_.data<uint8_t>(), current_reply_.size());
}

Result<void> ClientConnection::close() {
  if (closed_) return failure_.empty() ? Result<void>{} : Result<void>{Error{failure_}};
  closed_ = true;
  if (!failure_.empty()) return Error{failure_};
  auto ok = wait_until(options_.reply_timeout, "the execution of the last messages", [&] { return executed_ + 1 >= next_sequence_; });
  // A courtesy: without a session to take it, it is not waited for.
  const std::vector<uint8_t> bytes = encode_error({kGoodbye, "goodbye"});
  zmq::message_t goodbye(bytes.data(), bytes.size());
  (void)socket_.send(goodbye, zmq::send_flags::dontwait);
  return ok;
}

}  // namespace gls::net
