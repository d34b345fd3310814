// Constant answers a server gives once (in its handshake): the glGetString strings and
// the indexed extension list. The tracker answers glGetString, glGetStringi and
// GL_NUM_EXTENSIONS from them, without a round trip.
#pragma once
#include <string>
#include <vector>

namespace gls::state {

struct ServerStrings {
  std::string vendor, renderer, version, shading_language_version;
  // glGetString(GL_EXTENSIONS) exactly as the server's GL returns it (Mesa: every name
  // followed by a space, in its own order), and glGetStringi(GL_EXTENSIONS, i)'s list,
  // which GL orders independently.
  std::string extensions_string;
  std::vector<std::string> extensions;
};

}  // namespace gls::state
