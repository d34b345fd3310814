// glGetString, glGetStringi and GL_NUM_EXTENSIONS answered from the strings a server gave
// in its handshake (ServerStrings), with GL's errors for names and indices.
#include "glstream/state/context.h"

namespace gls::state {

void Context::set_server_strings(const ServerStrings& strings) {
  strings_ = std::make_shared<const ServerStrings>(strings);
}

const GLubyte* Context::get_string(GLenum name, bool* answered) const {
  *answered = strings_ != nullptr;
  if (!strings_) return nullptr;
  const std::string* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = &strings_->vendor; break;
    case GL_RENDERER: s = &strings_->renderer; break;
    case GL_VERSION: s = &strings_->version; break;
    case GL_SHADING_LANGUAGE_VERSION: s = &strings_->shading_language_version; break;
    case GL_EXTENSIONS: s = &strings_->extensions_string; break;
    default: error(GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s->c_str());
}

const GLubyte* Context::get_stringi(GLenum name, GLuint index, bool* answered) const {
  // The indexed shading language versions (GL 4.3) are not in the handshake.
  *answered = strings_ != nullptr && name != GL_SHADING_LANGUAGE_VERSION;
  if (!*answered) return nullptr;
  if (name != GL_EXTENSIONS) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  if (index >= strings_->extensions.size()) {
    error(GL_INVALID_VALUE);
    return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(strings_->extensions[index].c_str());
}

}  // namespace gls::state
