// Options every glstream socket gets: heartbeats (ZMTP PING/PONG, answered by ZeroMQ's
// I/O thread, so a busy peer is not taken for a dead one), no ZeroMQ queue limits (our
// own bytes-in-flight accounting bounds memory), and CURVE when configured.
#pragma once
#include <chrono>

#include <zmq.hpp>

#include "glstream/net/curve_keys.h"
#include "glstream/net/heartbeat.h"

namespace gls::net {

void apply_common_options(zmq::socket_t& socket, const Heartbeat& heartbeat);
void apply_client_curve(zmq::socket_t& socket, const CurveClientKeys& keys);
void apply_server_curve(zmq::socket_t& socket, const CurveServerKeys& keys);

}  // namespace gls::net
