// Buffer objects as the tracker keeps them: what glGetBufferParameter* answers (size,
// usage, storage flags, immutability, the map state), by name, for one share group.
// Validation is Mesa 22.3's bufferobj.c (buffer_objects.cpp); contents are not state.
#pragma once
#include <cstddef>
#include <cstdint>
#include <map>

#include "glstream/gl_api.h"

namespace gls::state {

struct BufferObject {
  GLint64 size = 0;
  GLenum usage = GL_STATIC_DRAW;  // Mesa's initial usage
  GLbitfield storage_flags = 0;
  bool immutable = false;  // glBufferStorage
  // The application's mapping (Mesa's MAP_USER): access bits, range.
  bool mapped = false;
  GLbitfield access_flags = 0;
  GLint64 map_offset = 0, map_length = 0;
  // Changed by a call the tracker could not attribute (through AMD_pinned_memory's
  // target, whose binding is not kept) or whose outcome depends on memory (a huge
  // glBufferData): its queries and the errors of calls on it are GL's.
  bool opaque = false;
  bool operator==(const BufferObject&) const = default;
};

// The buffer objects of a share group: only names bound once (or made by glCreateBuffers)
// exist; a name glGenBuffers returned is none until bound (Mesa's DummyBufferObject:
// glIsBuffer false, the DSA forms GL_INVALID_OPERATION), as a name never generated in
// the compatibility profile.
class BufferObjects {
 public:
  BufferObject* find(GLuint name) {
    auto it = named_.find(name);
    return it == named_.end() ? nullptr : &it->second;
  }
  const BufferObject* find(GLuint name) const {
    auto it = named_.find(name);
    return it == named_.end() ? nullptr : &it->second;
  }
  BufferObject& create(GLuint name) { return named_[name]; }
  void erase(GLuint name) { named_.erase(name); }
  // Every object becomes opaque (a call changed one of them, the tracker cannot tell which).
  void make_all_opaque() {
    for (auto& [name, o] : named_) o.opaque = true;
  }

 private:
  std::map<GLuint, BufferObject> named_;
};

// The pnames glGetBufferParameter*/glGetNamedBufferParameter* are answered for (the
// oracles and `glstream api coverage --state` list them).
struct BufferParameterPname {
  GLenum pname;
  const char* name;
};
extern const BufferParameterPname kBufferParameterPnames[];
extern const size_t kBufferParameterPnameCount;

}  // namespace gls::state
