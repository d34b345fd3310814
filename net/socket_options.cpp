#include "socket_options.h"

namespace gls::net {

void apply_common_options(zmq::socket_t& s, const Heartbeat& hb) {
  s.set(zmq::sockopt::sndhwm, 0);
  s.set(zmq::sockopt::rcvhwm, 0);
  s.set(zmq::sockopt::heartbeat_ivl, static_cast<int>(hb.interval.count()));
  s.set(zmq::sockopt::heartbeat_timeout, static_cast<int>(hb.timeout.count()));
  s.set(zmq::sockopt::heartbeat_ttl, static_cast<int>(hb.timeout.count()));
  // Large socket buffers: ipc reaches ~7.6 GB/s with 4 MiB (DESIGN §4c).
  s.set(zmq::sockopt::sndbuf, 4 << 20);
  s.set(zmq::sockopt::rcvbuf, 4 << 20);
}

void apply_client_curve(zmq::socket_t& s, const CurveClientKeys& keys) {
  if (!keys.enabled()) return;
  s.set(zmq::sockopt::curve_serverkey, keys.server_public);
  s.set(zmq::sockopt::curve_publickey, keys.client.public_key);
  s.set(zmq::sockopt::curve_secretkey, keys.client.secret_key);
}

void apply_server_curve(zmq::socket_t& s, const CurveServerKeys& keys) {
  if (!keys.enabled()) return;
  s.set(zmq::sockopt::curve_server, 1);
  s.set(zmq::sockopt::curve_secretkey, keys.server.secret_key);
  s.set(zmq::sockopt::zap_domain, "glstream");
}

}  // namespace gls::net
