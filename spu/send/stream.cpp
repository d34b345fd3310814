#include "stream.h"

#include <fmt/format.h>

namespace gls::send {
namespace {

// Moves the writer's pending records (and blobs) into a message for the transport:
// every part is handed over without a copy; ZeroMQ frees it when sent. Borrowed blobs
// (the application's own arrays, zero_copy_bytes) make send() wait until it has.
net::OutgoingMessage take_pending(wire::Writer& w) {
  net::OutgoingMessage out;
  auto message = w.take_message();
  using Message = decltype(message);
  for (size_t i = 0; i < message.part_count(); ++i) {
    const auto& p = message.part(i);
    out.parts.push_back({p.data, p.size, Message::free_part, message.release(i), p.borrowed});
  }
  return out;
}

size_t pending_bytes(const wire::Writer& w) { return w.pending_bytes(); }

}  // namespace

Stream::Stream(const Settings& settings, int number) : settings_(settings), number_(number) {}
Stream::~Stream() = default;

net::ClientConnection& Stream::connection() {
  if (!connection_) {
    net::ClientOptions options = settings_.connection;
    options.client_name += fmt::format(" thread {}", number_);
    auto opened = net::ClientConnection::open(options);
    if (!opened) transport_lost(opened.error().message);
    connection_ = std::move(opened.value());
  }
  return *connection_;
}

uint64_t Stream::send_pending() {
  net::ClientConnection& c = connection();
  auto sent = c.send(take_pending(context.writer));
  if (!sent) transport_lost(sent.error().message);
  return *sent;
}

void Stream::record_packed() {
  stats_.calls++;
  // A borrowed blob is the application's memory: it must be on its way before the GL
  // call returns.
  if (context.writer.borrowed_count() > 0 || pending_bytes(context.writer) >= settings_.flush_bytes) send_pending();
}

void Stream::flush() {
  if (pending_bytes(context.writer) > 0) send_pending();
}

void Stream::frame_end() {
  stats_.frames++;
  stats_.max_round_trips_per_frame = std::max(stats_.max_round_trips_per_frame, stats_.round_trips_this_frame);
  stats_.round_trips_this_frame = 0;
  uint64_t last = pending_bytes(context.writer) > 0 ? send_pending() : (connection_ ? connection_->last_sent() : 0);
  if (settings_.max_frames_in_flight <= 0 || last == 0) return;
  frame_messages_.push_back(last);
  while (frame_messages_.size() > static_cast<size_t>(settings_.max_frames_in_flight)) {
    auto ok = connection().wait_executed(frame_messages_.front());
    if (!ok) transport_lost(ok.error().message);
    frame_messages_.pop_front();
  }
}

Result<std::span<const uint8_t>> Stream::round_trip() {
  uint64_t request = send_pending();
  stats_.round_trips++;
  stats_.round_trips_this_frame++;
  return connection().wait_reply(request);
}

void Stream::close() {
  if (!connection_) {
    if (pending_bytes(context.writer) == 0) return;
  }
  flush();
  auto ok = connection_->close();
  if (!ok) transport_lost(ok.error().message);
}

}  // namespace gls::send
