// refused_queries: queries GL refuses (an unknown pname, a bad name, an index or level
// out of range, no object bound, a negative buffer size) and queries GL answers only in
// part, each into outputs pre-filled with a pattern, printed as bytes with the
// glGetError that follows. Natively GL writes nothing into the outputs of a refused
// query, so the pattern must survive. The oracle of net.send_leaves_refused_outputs_alone
// (tests/net/net-scenario refused-queries): through configs/send.toml, with and without
// local answers, every line equals the native one (docs/wire-protocol.md §3a: the server
// says which output bytes GL wrote, the client copies only those).
#include <cstdio>
#include <cstring>
#include <string>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                      \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                              \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                              \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                  \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                      \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                  \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                        \
  X(PFNGLGETSHADERSOURCEPROC, glGetShaderSource)                          \
  X(PFNGLGETATTACHEDSHADERSPROC, glGetAttachedShaders)                    \
  X(PFNGLGETACTIVEUNIFORMPROC, glGetActiveUniform)                        \
  X(PFNGLGETACTIVEATTRIBPROC, glGetActiveAttrib)                          \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, glGetActiveUniformsiv)                  \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, glGetActiveUniformBlockiv)          \
  X(PFNGLGETBUFFERPARAMETERIVPROC, glGetBufferParameteriv)                \
  X(PFNGLGETBUFFERSUBDATAPROC, glGetBufferSubData)                        \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                    \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                    \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                    \
  X(PFNGLGETVERTEXATTRIBIVPROC, glGetVertexAttribiv)                      \
  X(PFNGLGETQUERYOBJECTUIVPROC, glGetQueryObjectuiv)                      \
  X(PFNGLGETINTEGERI_VPROC, glGetIntegeri_v)                              \
  X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, glGetRenderbufferParameteriv)    \
  X(PFNGLGETSAMPLERPARAMETERIVPROC, glGetSamplerParameteriv)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;

constexpr unsigned char kPattern = 0xC3;
unsigned char out[4][64];  // the outputs of one query, pre-filled with kPattern

void fill() { std::memset(out, kPattern, sizeof out); }

// The first `bytes` bytes of each of the `count` outputs, and the error GL raised.
void print(const char* what, int count = 1, int bytes = 16) {
  std::printf("%s:", what);
  for (int k = 0; k < count; ++k) {
    std::printf(" [");
    for (int i = 0; i < bytes; ++i) std::printf("%02x", out[k][i]);
    std::printf("]");
  }
  std::printf(" glGetError 0x%x\n", glGetError());
}

template <class T>
T* as(int k) {
  return reinterpret_cast<T*>(out[k]);
}

GLuint shader(GLenum kind, const char* source) {
  GLuint s = gl.glCreateShader(kind);
  gl.glShaderSource(s, 1, &source, nullptr);
  gl.glCompileShader(s);
  return s;
}

const char* kVertex = R"(#version 330
in vec4 position;
uniform vec4 offset;
void main() { gl_Position = position + offset; })";
const char* kFragment = R"(#version 330
uniform vec4 tint;
out vec4 color;
void main() { color = tint; })";

void state_queries() {
  fill(), glGetIntegerv(0xDEAD, as<GLint>(0)), print("glGetIntegerv 0xDEAD");
  fill(), glGetFloatv(GL_TRIANGLES, as<GLfloat>(0)), print("glGetFloatv GL_TRIANGLES");
  fill(), glGetBooleanv(GL_MAX_MESH_OUTPUT_VERTICES_NV, as<GLboolean>(0)), print("glGetBooleanv GL_MAX_MESH_OUTPUT_VERTICES_NV");
  fill(), glGetIntegerv(GL_MAX_MESH_OUTPUT_VERTICES_NV, as<GLint>(0)), print("glGetIntegerv GL_MAX_MESH_OUTPUT_VERTICES_NV");
  fill(), glGetDoublev(GL_SAMPLE_LOCATION_ARB, as<GLdouble>(0)), print("glGetDoublev GL_SAMPLE_LOCATION_ARB");
  fill(), gl.glGetIntegeri_v(GL_VIEWPORT, 9999, as<GLint>(0)), print("glGetIntegeri_v GL_VIEWPORT 9999");
  fill(), gl.glGetIntegeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 9999, as<GLint>(0)),
      print("glGetIntegeri_v GL_TRANSFORM_FEEDBACK_BUFFER_BINDING 9999");
  fill(), glGetLightfv(GL_LIGHT0, GL_TEXTURE_2D, as<GLfloat>(0)), print("glGetLightfv GL_LIGHT0 GL_TEXTURE_2D");
  fill(), glGetLightfv(GL_LIGHT0 + 99, GL_AMBIENT, as<GLfloat>(0)), print("glGetLightfv GL_LIGHT0+99 GL_AMBIENT");
  fill(), glGetMaterialfv(GL_FRONT, GL_TEXTURE_2D, as<GLfloat>(0)), print("glGetMaterialfv GL_FRONT GL_TEXTURE_2D");
  fill(), glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_2D, as<GLint>(0)), print("glGetTexEnviv GL_TEXTURE_2D");
  fill(), glGetTexGeniv(GL_S, GL_TEXTURE_2D, as<GLint>(0)), print("glGetTexGeniv GL_S GL_TEXTURE_2D");
  fill(), glGetClipPlane(GL_CLIP_PLANE0 + 99, as<GLdouble>(0)), print("glGetClipPlane GL_CLIP_PLANE0+99", 1, 32);
  fill(), gl.glGetVertexAttribiv(9999, GL_VERTEX_ATTRIB_ARRAY_SIZE, as<GLint>(0)), print("glGetVertexAttribiv 9999");
  fill(), gl.glGetVertexAttribiv(0, GL_TEXTURE_2D, as<GLint>(0)), print("glGetVertexAttribiv 0 GL_TEXTURE_2D");
  fill(), gl.glGetQueryObjectuiv(4711, GL_QUERY_RESULT, as<GLuint>(0)), print("glGetQueryObjectuiv 4711");
  fill(), gl.glGetSamplerParameteriv(4711, GL_TEXTURE_MIN_FILTER, as<GLint>(0)), print("glGetSamplerParameteriv 4711");
  fill(), gl.glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, as<GLint>(0)),
      print("glGetRenderbufferParameteriv none bound");
}

void object_queries() {
  fill(), glGetTexLevelParameteriv(GL_TEXTURE_2D, 99, GL_TEXTURE_WIDTH, as<GLint>(0)),
      print("glGetTexLevelParameteriv level 99");
  fill(), glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_2D, as<GLint>(0)),
      print("glGetTexLevelParameteriv GL_TEXTURE_2D");
  fill(), glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_2D, as<GLint>(0)), print("glGetTexParameteriv GL_TEXTURE_2D");
  fill(), glGetTexParameteriv(GL_TRIANGLES, GL_TEXTURE_MIN_FILTER, as<GLint>(0)), print("glGetTexParameteriv target GL_TRIANGLES");
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
  fill(), gl.glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, as<GLint>(0)),
      print("glGetBufferParameteriv none bound");
  fill(), gl.glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, out[0]), print("glGetBufferSubData none bound");
  GLuint buffer = 0;
  gl.glGenBuffers(1, &buffer);
  gl.glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const unsigned char data[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  fill(), gl.glGetBufferSubData(GL_ARRAY_BUFFER, 8, 16, out[0]), print("glGetBufferSubData past the end");
  fill(), gl.glGetBufferSubData(GL_ARRAY_BUFFER, 4, 8, out[0]), print("glGetBufferSubData 4..12");
  fill(), gl.glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, as<GLint>(0)),
      print("glGetBufferParameteriv GL_TEXTURE_2D");
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void program_queries() {
  const GLuint vs = shader(GL_VERTEX_SHADER, kVertex);
  const GLuint p = gl.glCreateProgram();
  gl.glAttachShader(p, vs);
  gl.glAttachShader(p, shader(GL_FRAGMENT_SHADER, kFragment));
  gl.glLinkProgram(p);
  for (GLuint name : {GLuint(4711), vs}) {
    std::printf("name %s:\n", name == vs ? "of a shader" : "4711");
    fill(), gl.glGetProgramiv(name, GL_LINK_STATUS, as<GLint>(0)), print("  glGetProgramiv GL_LINK_STATUS");
    fill(), gl.glGetProgramInfoLog(name, 16, as<GLsizei>(0), as<GLchar>(1)), print("  glGetProgramInfoLog", 2);
    fill(), gl.glGetActiveUniform(name, 0, 16, as<GLsizei>(0), as<GLint>(1), as<GLenum>(2), as<GLchar>(3)),
        print("  glGetActiveUniform", 4);
    fill(), gl.glGetAttachedShaders(name, 4, as<GLsizei>(0), as<GLuint>(1)), print("  glGetAttachedShaders", 2);
  }
  for (GLuint name : {GLuint(4711), p}) {
    std::printf("name %s:\n", name == p ? "of a program" : "4711");
    fill(), gl.glGetShaderiv(name, GL_COMPILE_STATUS, as<GLint>(0)), print("  glGetShaderiv GL_COMPILE_STATUS");
    fill(), gl.glGetShaderInfoLog(name, 16, as<GLsizei>(0), as<GLchar>(1)), print("  glGetShaderInfoLog", 2);
    fill(), gl.glGetShaderSource(name, 16, as<GLsizei>(0), as<GLchar>(1)), print("  glGetShaderSource", 2);
  }
  std::printf("linked program:\n");
  fill(), gl.glGetProgramiv(p, GL_TEXTURE_2D, as<GLint>(0)), print("  glGetProgramiv GL_TEXTURE_2D");
  fill(), gl.glGetActiveUniform(p, 99, 16, as<GLsizei>(0), as<GLint>(1), as<GLenum>(2), as<GLchar>(3)),
      print("  glGetActiveUniform 99", 4);
  fill(), gl.glGetActiveAttrib(p, 99, 16, as<GLsizei>(0), as<GLint>(1), as<GLenum>(2), as<GLchar>(3)),
      print("  glGetActiveAttrib 99", 4);
  fill(), gl.glGetActiveUniform(p, 0, -1, as<GLsizei>(0), as<GLint>(1), as<GLenum>(2), as<GLchar>(3)),
      print("  glGetActiveUniform bufSize -1", 4);
  fill(), gl.glGetProgramInfoLog(p, -1, as<GLsizei>(0), as<GLchar>(1)), print("  glGetProgramInfoLog bufSize -1", 2);
  fill(), gl.glGetShaderInfoLog(vs, -1, as<GLsizei>(0), as<GLchar>(1)), print("  glGetShaderInfoLog bufSize -1", 2);
  fill(), gl.glGetShaderiv(vs, GL_TEXTURE_2D, as<GLint>(0)), print("  glGetShaderiv GL_TEXTURE_2D");
  // Partly answered: two of three indices exist (GL checks them all first: nothing).
  const GLuint indices[3] = {0, 1, 99};
  fill(), gl.glGetActiveUniformsiv(p, 3, indices, GL_UNIFORM_TYPE, as<GLint>(0)), print("  glGetActiveUniformsiv 0 1 99");
  fill(), gl.glGetActiveUniformsiv(p, 2, indices, GL_UNIFORM_TYPE, as<GLint>(0)), print("  glGetActiveUniformsiv 0 1");
  fill(), gl.glGetActiveUniformBlockiv(p, 0, GL_UNIFORM_BLOCK_DATA_SIZE, as<GLint>(0)),
      print("  glGetActiveUniformBlockiv 0 (no blocks)");
  // A short info log: GL writes its bytes and the NUL, the rest stays.
  fill(), gl.glGetShaderSource(vs, 8, as<GLsizei>(0), as<GLchar>(1)), print("  glGetShaderSource in 8", 2);
  fill(), gl.glGetAttachedShaders(p, 1, as<GLsizei>(0), as<GLuint>(1)), print("  glGetAttachedShaders 1 of 2", 2);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "refused_queries");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "refused_queries", window, error)) {
    std::fprintf(stderr, "refused_queries: %s\n", error.c_str());
    return 1;
  }
  gl.load();
  state_queries();
  object_queries();
  program_queries();
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
