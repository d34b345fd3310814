// Local answers to queries (README.md "Local answers"): one state tracker Context per
// application context, fed by every tracked setter on its way to the packer, answers
// glGet*, glIsEnabled*, glGetLight*, glGetString* for the pnames it covers; the server's
// constants from the handshake (strings, GL_MAX_* limits) answer the limits it does not.
// Everything else goes to the server as before (a round trip).
//
// A context is answered locally only while the tracker can follow it:
// - created without context attributes (version, profile, flags): the server's
//   constants describe exactly such a context (server/gl_constants_probe.h);
// - the server sent constants, and the drawable's size was known at the first
//   make-current (the tracker's initial viewport);
// - no call the tracker cannot follow has passed (a display list, glPopAttrib, an
//   untracked variant of a tracked setter such as glColor3ub, glDelete*, ...): from
//   such a call on, the context's state queries round-trip (constants stay local).
#pragma once
#include <cstdint>
#include <functional>

#include "glstream/net/gl_constants.h"
#include "glstream/result.h"
#include "glstream/spu.h"

namespace gls::send {

struct LocalStats {
  uint64_t local_answers = 0;  // queries answered without the server
  uint64_t untracked_contexts = 0;  // contexts whose queries all go to the server
  uint64_t lost_sync = 0;      // contexts that stopped being answered locally, and why (first)
  const char* first_lost_sync = nullptr;
};

// Installs the local answers into `self` (the SPU's table, already sending every slot).
// `constants` returns the calling thread's server's constants (opening its connection
// if needed); `round_trips` the calling thread's round-trip count (to tell local answers
// from answers the server gave).
Result<void> install_local_state(const GlsHost* host, GlsDispatch* self,
                                 std::function<const net::GlConstants&()> constants,
                                 std::function<uint64_t()> round_trips);
LocalStats local_stats();

}  // namespace gls::send
