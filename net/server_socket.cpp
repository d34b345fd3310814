#include "glstream/net/server_socket.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

#include "glstream/net/envelope.h"
#include "glstream/net/shared_memory.h"
#include "monitor.h"
#include "socket_options.h"
#include "transport_opcodes.h"
#include "zap_handler.h"

namespace gls::net {
namespace {

std::span<const uint8_t> bytes_of(const zmq::message_t& m) { return {m.data<uint8_t>(), m.size()}; }
// The peer's address for logs; ZeroMQ has none for inproc (cppzmq's gets() would throw).
const char* peer_address(zmq::message_t& m) { return zmq_msg_gets(m.handle(), "Peer-Address"); }
int source_fd(zmq::message_t& m) { return zmq_msg_get(m.handle(), ZMQ_SRCFD); }
constexpr size_t kMaxRemembered = 4096;  // dropped routing ids kept to ignore their stragglers

// A message over `bytes` of a client's mapped segment (no copy) that keeps the mapping
// alive while it lives: a message may wait behind a barrier after its client is gone.
zmq::message_t in_mapping(const std::shared_ptr<SharedMapping>& mapping, std::span<const uint8_t> bytes) {
  if (bytes.empty()) return zmq::message_t();
  auto release = [](void*, void* keep) { delete static_cast<std::shared_ptr<SharedMapping>*>(keep); };
  return zmq::message_t(const_cast<uint8_t*>(bytes.data()), bytes.size(), release, new std::shared_ptr<SharedMapping>(mapping));
}

// ZeroMQ binds to interface names and addresses, not host names: "tcp://render1:0"
// becomes "tcp://10.0.0.5:0" (the host name's first IPv4 address), so a server binds to
// the address the config names instead of every interface.
std::string bindable_address(const std::string& address) {
  if (address.rfind("tcp://", 0) != 0) return address;
  size_t colon = address.rfind(':');
  std::string host = address.substr(6, colon == std::string::npos || colon < 6 ? std::string::npos : colon - 6);
  if (host.empty() || host == "*" || host.find_first_not_of("0123456789.") == std::string::npos || host.front() == '[')
    return address;
  addrinfo hints{}, *found = nullptr;
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || !found) return address;
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr, text, sizeof text);
  freeaddrinfo(found);
  return "tcp://" + std::string(text) + (colon == std::string::npos ? "" : address.substr(colon));
}

}  // namespace

ServerSocket::ServerSocket(const ServerOptions& options, zmq::context_t& context)
    : options_(options), context_(context), socket_(context, zmq::socket_type::router) {}

ServerSocket::~ServerSocket() = default;

Result<std::unique_ptr<ServerSocket>> ServerSocket::bind(const ServerOptions& options) {
  auto own = options.context ? nullptr : std::make_unique<zmq::context_t>(1);
  zmq::context_t& context = options.context ? *options.context : *own;
  std::unique_ptr<ServerSocket> s;
  try {
    std::unique_ptr<ZapHandler> zap;
    if (options.curve.enabled()) {
      if (!zmq_has("curve")) return Error{"CURVE is configured but this libzmq has no CURVE support"};
      zap = std::make_unique<ZapHandler>(context, options.curve.allowed_clients,
                                         options.log ? options.log : [](const std::string&) {});
    }
    s.reset(new ServerSocket(options, context));
    s->own_context_ = std::move(own);
    s->zap_ = std::move(zap);
    apply_common_options(s->socket_, options.heartbeat);
    apply_server_curve(s->socket_, options.curve);
    s->socket_.set(zmq::sockopt::router_mandatory, 1);
    s->socket_.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(options.max_part_bytes));
    s->socket_.set(zmq::sockopt::linger, 500);
    s->monitor_ = std::make_unique<SocketMonitor>(context, s->socket_,
                                                  ZMQ_EVENT_ACCEPTED | ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH);
    s->socket_.bind(bindable_address(options.address));
    s->endpoint_ = s->socket_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return Error{fmt::format("cannot listen on {}: {}", options.address, e.what())};
  }
  return s;
}

std::string ServerSocket::describe(const PeerId& peer) const {
  auto it = peers_.find(peer);
  if (it == peers_.end()) return "an unknown client";
  if (it->second.hello.peer_name.empty())
    return fmt::format("a client without a handshake ({}connection {})", it->second.address.empty() ? "" : it->second.address + ", ",
                       it->second.number);
  return fmt::format("client '{}' ({}connection {})", it->second.hello.peer_name,
                     it->second.address.empty() ? "" : it->second.address + ", ", it->second.number);
}

void ServerSocket::poll(std::chrono::milliseconds timeout, std::vector<ServerEvent>& out, int wake_fd) {
  zmq::pollitem_t items[] = {{socket_.handle(), 0, ZMQ_POLLIN, 0},
                             {monitor_->socket().handle(), 0, ZMQ_POLLIN, 0},
                             {nullptr, wake_fd, ZMQ_POLLIN, 0}};
  try {
    zmq::poll(items, wake_fd >= 0 ? 3 : 2, timeout);
  } catch (const zmq::error_t& e) {
    if (e.num() != EINTR) throw;
  }
  events_ = &out;
  receive_all(out);
  watch_monitor(out);
  events_ = nullptr;
}

void ServerSocket::receive_all(std::vector<ServerEvent>& out) {
  for (;;) {
    std::vector<zmq::message_t> parts;
    bool too_many = false;
    for (;;) {
      zmq::message_t part;
      if (!socket_.recv(part, parts.empty() ? zmq::recv_flags::dontwait : zmq::recv_flags::none)) break;
      bool more = part.more();
      if (parts.size() <= options_.max_parts + 1) parts.push_back(std::move(part));
      else too_many = true;  // read on to the message's end, keeping nothing
      if (!more) break;
    }
    if (parts.empty()) return;
    if (too_many) {
      if (!dropped_.count(parts[0].to_string()))
        drop(parts[0].to_string(), kProtocolError, fmt::format("a message of more than {} parts", options_.max_parts));
      continue;
    }
    handle(parts, out);
  }
}

void ServerSocket::handle(std::vector<zmq::message_t>& parts, std::vector<ServerEvent>& out) {
  PeerId peer = parts[0].to_string();
  if (dropped_.count(peer)) return;
  if (parts.size() < 2) return drop(peer, kProtocolError, "an empty message");
  auto head = bytes_of(parts[1]);
  uint32_t opcode = envelope_opcode(head);
  auto it = peers_.find(peer);
  if (it == peers_.end()) {
    // A new connection: its first message must be the handshake.
    auto fail = [&](const std::string& why) {
      Peer p;
      p.number = ++connections_seen_;
      const char* address = peer_address(parts[1]);
      p.address = address ? address : "";
      peers_[peer] = p;
      drop(peer, kRefused, why);
    };
    if (opcode != kOpHello || parts.size() != 2)
      return fail(fmt::format("the first message must be the handshake (wire.Hello), not opcode {}", opcode));
    auto hello = decode_hello(head, false);
    if (!hello) return fail(hello.error().message);
    Hello self = local_hello(options_.server_name, 0);
    auto compatible = check_compatible(self, *hello, "server", "client");
    Peer p;
    p.hello = *hello;
    p.number = ++connections_seen_;
    const char* address = peer_address(parts[1]);
    p.address = address ? address : "";
    p.fd = source_fd(parts[1]);
    if (p.fd >= 0) {
      // The monitor said ACCEPTED for this descriptor before the connection's first data
      // could arrive: read it now, so the connection gets the right generation.
      watch_monitor(out);
      p.generation = accepted_[p.fd];
      peer_of_connection_[{p.fd, p.generation}] = peer;
    }
    peers_[peer] = p;
    if (!compatible) return drop(peer, kRefused, compatible.error().message);
    peers_[peer].connected = true;
    self.constants = options_.constants;
    auto reply = encode_hello(self, true);
    send_parts(peer, {reply});
    ServerEvent e;
    e.kind = ServerEvent::Kind::Connected;
    e.peer = peer;
    e.hello = *hello;
    e.who = describe(peer);
    out.push_back(std::move(e));
    return;
  }
  switch (opcode) {
    case kOpSharedMemoryOffer:
      if (parts.size() != 2 || it->second.offered || it->second.last_sequence != 0)
        return drop(peer, kProtocolError, "a shared-memory offer that is not the single message after the handshake");
      return answer_shared_memory(peer, it->second, head);
    case kOpSharedToken:
    case kOpToken: {
      std::vector<uint8_t> shared;
      auto token = opcode == kOpToken ? decode_token(head) : resolve_references(it->second, head, parts, shared);
      if (!token) return drop(peer, kProtocolError, token.error().message);
      if (token->sequence != it->second.last_sequence + 1)
        return drop(peer, kProtocolError, fmt::format("message {} after message {}", token->sequence, it->second.last_sequence));
      if (parts.size() < 3) return drop(peer, kProtocolError, "a wire message without its record part");
      it->second.last_sequence = token->sequence;
      ServerEvent e;
      e.kind = ServerEvent::Kind::Message;
      e.peer = peer;
      e.sequence = token->sequence;
      e.parts.reserve(parts.size() - 2);
      for (size_t i = 2; i < parts.size(); ++i) e.parts.push_back(std::move(parts[i]));
      e.shared = std::move(shared);
      out.push_back(std::move(e));
      return;
    }
    case kOpError: {
      auto error = decode_error(head);
      std::string why = !error ? "a bad wire.Error: " + error.error().message
                        : error->code == kGoodbye ? "said goodbye"
                                                  : "gave up: " + error->reason;
      out.push_back({ServerEvent::Kind::Closed, peer, {}, {}, 0, {}, why, error && error->code == kGoodbye});
      forget(peer);
      dropped_.insert(peer);
      return;
    }
    default:
      return drop(peer, kProtocolError, fmt::format("a message whose envelope has opcode {} (expected wire.Token)", opcode));
  }
}

void ServerSocket::answer_shared_memory(const PeerId& peer, Peer& p, std::span<const uint8_t> head) {
  p.offered = true;
  auto offer = decode_shared_memory_offer(head);
  if (!offer) return drop(peer, kProtocolError, offer.error().message);
  auto map = [&]() -> Result<std::shared_ptr<SharedMapping>> {
    if (!options_.shared_memory) return Error{"this server does not map clients' memory (shared memory is off)"};
    if (options_.address.rfind("tcp://", 0) == 0 && !is_loopback_host(p.address))
      return Error{fmt::format("the client is on another host ({})", p.address)};
    // On ipc the kernel names the peer: its user must be ours, its pid the offer's.
    uint32_t peer_pid = 0;
    ucred credentials{};
    socklen_t length = sizeof credentials;
    if (p.fd >= 0 && getsockopt(p.fd, SOL_SOCKET, SO_PEERCRED, &credentials, &length) == 0 && length == sizeof credentials &&
        credentials.pid > 0) {
      if (credentials.uid != geteuid())
        return Error{fmt::format("the client runs as uid {}, this server as uid {}", credentials.uid, geteuid())};
      peer_pid = static_cast<uint32_t>(credentials.pid);
    }
    return SharedMapping::open(*offer, peer_pid);
  };
  auto mapped = map();
  if (mapped) p.shared = std::move(mapped.value());
  else if (options_.log) options_.log(fmt::format("{}: shared memory refused: {}", describe(peer), mapped.error().message));
  auto answer = encode_shared_memory_answer(
      mapped ? ErrorRecord{0, fmt::format("mapped {} bytes", offer->size)} : ErrorRecord{kRefused, mapped.error().message});
  send_parts(peer, {answer});
}

// The server never reads a length from the segment: offsets and lengths come from the
// reference parts, checked against the size it mapped (which the seals keep from
// shrinking). The blobs stay in the segment, marked shared: the decoder copies those it
// or GL interprets before decoding their record, and lets GL read the others (texels,
// buffer contents) in place (docs/network.md §2a).
Result<TokenRecord> ServerSocket::resolve_references(Peer& p, std::span<const uint8_t> head, std::vector<zmq::message_t>& parts,
                                                     std::vector<uint8_t>& shared) {
  if (!p.shared) return Error{"a wire.SharedToken on a connection without mapped shared memory"};
  if (parts.size() < 3) return Error{"a wire message without its record part"};
  auto token = decode_shared_token(head, parts.size() - 3);
  if (!token) return token.error();
  shared.assign(parts.size() - 2, 0);
  for (uint32_t blob : token->parts) {
    zmq::message_t& part = parts[2 + blob];
    auto span = p.shared->resolve(bytes_of(part));
    if (!span) return Error{fmt::format("blob part {} of message {}: {}", blob, token->sequence, span.error().message)};
    part = in_mapping(p.shared, *span);
    shared[blob] = 1;
  }
  return TokenRecord{token->sequence};
}

void ServerSocket::watch_monitor(std::vector<ServerEvent>& out) {
  // A descriptor number is reused by later connections, so connections are told apart
  // by (fd, generation): the n-th ACCEPTED of an fd opens generation n, the n-th
  // DISCONNECTED closes it (ZeroMQ reports both, in order, for every connection).
  MonitorEvent e;
  while (monitor_->next(e)) {
    int fd = static_cast<int>(e.value);
    if (e.event == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH) {
      if (options_.log) options_.log(fmt::format("a client from {} was refused: {}", e.address, describe_event(e)));
      continue;
    }
    if (e.event == ZMQ_EVENT_ACCEPTED) {
      accepted_[fd]++;
      continue;
    }
    if (e.event != ZMQ_EVENT_DISCONNECTED) continue;
    uint64_t generation = ++disconnected_[fd];
    auto it = peer_of_connection_.find({fd, generation});
    if (it == peer_of_connection_.end()) continue;
    std::string peer = it->second;
    peer_of_connection_.erase(it);
    if (!peers_.count(peer)) continue;
    bool connected = peers_[peer].connected;
    forget(peer);
    dropped_.insert(peer);
    if (connected)
      out.push_back({ServerEvent::Kind::Closed, peer, {}, {}, 0, {},
                     "the connection was closed (the client exited, was killed, or stopped answering heartbeats)"});
  }
}

void ServerSocket::forget(const PeerId& peer) {
  auto it = peers_.find(peer);
  if (it == peers_.end()) return;
  peers_.erase(it);
  if (dropped_.size() > kMaxRemembered) dropped_.clear();
}

void ServerSocket::send_parts(const PeerId& peer, std::initializer_list<std::span<const uint8_t>> parts) {
  try {
    socket_.send(zmq::buffer(peer), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    size_t i = 0;
    for (auto p : parts)
      socket_.send(zmq::buffer(p.data(), p.size()), ++i < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::dontwait);
  } catch (const zmq::error_t&) {
    // The peer is gone (EHOSTUNREACH): its Closed event comes from the monitor.
  }
}

void ServerSocket::acknowledge(const PeerId& peer, uint64_t sequence) {
  if (!peers_.count(peer)) return;
  auto token = encode_token({sequence});
  send_parts(peer, {token});
}

void ServerSocket::reply(const PeerId& peer, uint64_t sequence, std::span<const uint8_t> payload) {
  if (!peers_.count(peer)) return;
  auto head = encode_reply({sequence, payload.size()});
  send_parts(peer, {head, payload});
}

void ServerSocket::drop(const PeerId& peer, uint32_t code, const std::string& reason) {
  auto error = encode_error({code, reason});
  send_parts(peer, {error});
  auto it = peers_.find(peer);
  if (options_.log && it != peers_.end()) options_.log(fmt::format("dropped {}: {}", describe(peer), reason));
  // A connection the server was told about must be told gone too (the server's own
  // drop() calls happen outside poll(), where it knows already).
  if (events_ && it != peers_.end() && it->second.connected)
    events_->push_back({ServerEvent::Kind::Closed, peer, {}, {}, 0, {}, reason});
  forget(peer);
  dropped_.insert(peer);
}

}  // namespace gls::net
