// buffer_errors: buffer maps that GL refuses (a second map, a range past the end, no
// access bit, an unmap of an unmapped buffer), each followed by glGetError, and the same
// buffer calls through ARB_vertex_buffer_object's names (glGenBuffersARB,
// glBindBufferARB, glBufferDataARB, glMapBufferARB...), then buffer queries and a
// texture level's size. One line per answer. The oracle of net.send_buffer_errors_as_native:
// through configs/send.toml the lines equal the native run's (the send SPU maps a client
// shadow and never sends the maps, so their errors must come from its state tracker),
// and the send SPU's statistics report no lost sync.
#include <cstdio>
#include <string>

#include "app_common.h"

namespace {

using BindBuffer = void (*)(GLenum, GLuint);
using BufferData = void (*)(GLenum, GLsizeiptr, const void*, GLenum);
using MapBuffer = void* (*)(GLenum, GLenum);
using MapBufferRange = void* (*)(GLenum, GLintptr, GLsizeiptr, GLbitfield);
using UnmapBuffer = GLboolean (*)(GLenum);
using GenBuffers = void (*)(GLsizei, GLuint*);
using GetBufferParameteriv = void (*)(GLenum, GLenum, GLint*);
using IsBuffer = GLboolean (*)(GLuint);

void report(const char* what, bool returned) {
  const GLenum error = glGetError();
  std::printf("%s: %s, glGetError %#x\n", what, returned ? "returned" : "null/false", error);
}

// The map calls of one API (core or ARB names) on a 64-byte array buffer.
void maps(const char* suffix) {
  const std::string s = suffix;
  auto bind = apps::proc<BindBuffer>(("glBindBuffer" + s).c_str());
  auto data = apps::proc<BufferData>(("glBufferData" + s).c_str());
  auto map = apps::proc<MapBuffer>(("glMapBuffer" + s).c_str());
  auto unmap = apps::proc<UnmapBuffer>(("glUnmapBuffer" + s).c_str());
  auto gen = apps::proc<GenBuffers>(("glGenBuffers" + s).c_str());
  auto parameter = apps::proc<GetBufferParameteriv>(("glGetBufferParameteriv" + s).c_str());
  auto is_buffer = apps::proc<IsBuffer>(("glIsBuffer" + s).c_str());
  auto map_range = apps::proc<MapBufferRange>("glMapBufferRange");
  GLuint name = 0;
  gen(1, &name);
  std::printf("glGenBuffers%s: glIsBuffer before binding %d\n", suffix, is_buffer(name));
  bind(GL_ARRAY_BUFFER, name);
  data(GL_ARRAY_BUFFER, 64, nullptr, GL_DYNAMIC_DRAW);
  report("glBufferData", true);
  report("glMapBuffer", map(GL_ARRAY_BUFFER, GL_WRITE_ONLY) != nullptr);
  report("glMapBuffer again (mapped)", map(GL_ARRAY_BUFFER, GL_READ_ONLY) != nullptr);
  GLint mapped = -1, size = -1, access = -1;
  parameter(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
  parameter(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  parameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &access);
  std::printf("mapped %d size %d access %#x\n", mapped, size, access);
  report("glUnmapBuffer", unmap(GL_ARRAY_BUFFER));
  report("glUnmapBuffer again (unmapped)", unmap(GL_ARRAY_BUFFER));
  report("glMapBufferRange past the end", map_range(GL_ARRAY_BUFFER, 32, 64, GL_MAP_WRITE_BIT) != nullptr);
  report("glMapBufferRange without access", map_range(GL_ARRAY_BUFFER, 0, 16, 0) != nullptr);
  report("glMapBuffer bad access", map(GL_ARRAY_BUFFER, GL_RGBA) != nullptr);
  std::printf("glIsBuffer after binding %d\n", is_buffer(name));
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "buffer_errors");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "buffer_errors", window, error)) {
    std::fprintf(stderr, "buffer_errors: %s\n", error.c_str());
    return 1;
  }
  maps("");
  maps("ARB");
  // A texture level the state tracker can answer: its size, and the texture's
  // parameters, after the buffer calls above (answered locally only if it kept up).
  glBindTexture(GL_TEXTURE_2D, 5);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  GLint width = -1, height = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &height);
  std::printf("texture 5 level 0: %d x %d\n", width, height);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
