// What a server tells its clients about its GL in the handshake (net/gl_constants.h):
// gathered once at start, before the server listens, from a probe context its chain
// creates without context attributes (what a plain glXCreateContext gets) on a 1x1
// pbuffer, then destroys. docs/network.md §3 gives the rule.
#pragma once
#include <string>

#include "glstream/gl_api.h"
#include "glstream/net/gl_constants.h"

namespace gls::server {

// The chain's answers. `present` is false (and `problem` says why) when the chain has no
// GL to ask (glGetString(GL_VERSION) gives NULL): clients then ask the server each time.
net::GlConstants probe_gl_constants(const GlsDispatch& chain, std::string* problem);

// The pnames probed, for tests and docs: implementation limits and other values that
// do not change for the life of a context and do not depend on its drawable.
struct ConstantPname {
  GLenum pname;
  const char* name;
  int count;          // components; 0: as many as count_pname says
  GLenum count_pname;  // for variable-length lists (GL_COMPRESSED_TEXTURE_FORMATS)
};
extern const ConstantPname kConstantPnames[];
extern const size_t kConstantPnameCount;

}  // namespace gls::server
