// The ZeroMQ context a process's connections share (one I/O thread, created on first use).
#pragma once
#include <zmq.hpp>

namespace gls::net {

zmq::context_t& process_context();

}  // namespace gls::net
