#include "glstream/net/process_context.h"

namespace gls::net {

zmq::context_t& process_context() {
  // Never destroyed: zmq_ctx_term at exit would wait on sockets other threads still own.
  // Reachable through this pointer, so leak checkers do not report it.
  static zmq::context_t* context = new zmq::context_t(1);
  return *context;
}

}  // namespace gls::net
