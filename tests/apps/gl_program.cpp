#include "gl_program.h"

namespace apps {
namespace {

#define PROGRAM_FUNCTIONS(X)                              \
  X(PFNGLCREATESHADERPROC, glCreateShader)                \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)              \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                  \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)        \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)              \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation)    \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                  \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)
APPS_GL_TABLE(PROGRAM_FUNCTIONS);
#undef PROGRAM_FUNCTIONS

GLuint compile(const Gl& gl, GLenum kind, const char* source, const std::string& what, std::string& error) {
  GLuint shader = gl.glCreateShader(kind);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = 0;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[1024] = {};
  gl.glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  error = "compiling the " + what + " shader failed: " + log;
  gl.glDeleteShader(shader);
  return 0;
}

}  // namespace

GLuint link_program(const char* vertex, const char* fragment, const char* what,
                    const std::vector<std::pair<GLuint, const char*>>& attributes, std::string& error) {
  Gl gl;
  gl.load();
  GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex, std::string(what) + " vertex", error);
  GLuint fs = vs ? compile(gl, GL_FRAGMENT_SHADER, fragment, std::string(what) + " fragment", error) : 0;
  if (!fs) {
    if (vs) gl.glDeleteShader(vs);
    return 0;
  }
  GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vs);
  gl.glAttachShader(program, fs);
  for (const auto& [location, name] : attributes) gl.glBindAttribLocation(program, location, name);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vs);
  gl.glDeleteShader(fs);
  GLint ok = 0;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  char log[1024] = {};
  gl.glGetProgramInfoLog(program, sizeof log, nullptr, log);
  error = std::string("linking the ") + what + " program failed: " + log;
  return 0;
}

}  // namespace apps
