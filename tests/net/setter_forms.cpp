// setter_forms: sets the current attributes and other state through the many forms legacy
// applications use (glColor3ub, glColor4s, glSecondaryColor3b, glNormal3s, glTexCoord2i,
// glMultiTexCoord3dv, glIndexub, glFogCoordd, glEdgeFlagv, glVertexAttrib4Nub and friends,
// glLightModeliv, glTexGend, glMapGrid1d/2d, glPointParameteriv, glLoadTransposeMatrixd,
// glMultTransposeMatrixd), deletes shaders, a program in use, a sync and queries, makes
// the multi-binds and unit-binds (glBindTextures, glBindTextureUnit, glBindMultiTextureEXT,
// glBindSamplers, glBindBuffersBase/Range) and deletes samplers, pipelines and transform
// feedback objects, and prints after each step what those calls set. The oracle of
// net.send_answers_setter_forms_locally: through configs/send.toml the lines equal the
// native run's and the send SPU reports 0 round trips (each of these calls used to end
// local answers). No glGetError, glFinish or readback: those ask the server by design.
#include <array>
#include <cstdio>
#include <string>

#include "app_common.h"

namespace {

struct Gl {
  PFNGLSECONDARYCOLOR3BPROC glSecondaryColor3b = apps::proc<PFNGLSECONDARYCOLOR3BPROC>("glSecondaryColor3b");
  PFNGLSECONDARYCOLOR3USVPROC glSecondaryColor3usv = apps::proc<PFNGLSECONDARYCOLOR3USVPROC>("glSecondaryColor3usv");
  PFNGLFOGCOORDDPROC glFogCoordd = apps::proc<PFNGLFOGCOORDDPROC>("glFogCoordd");
  PFNGLVERTEXATTRIB4NUBPROC glVertexAttrib4Nub = apps::proc<PFNGLVERTEXATTRIB4NUBPROC>("glVertexAttrib4Nub");
  PFNGLVERTEXATTRIB4NSVPROC glVertexAttrib4Nsv = apps::proc<PFNGLVERTEXATTRIB4NSVPROC>("glVertexAttrib4Nsv");
  PFNGLVERTEXATTRIB2SPROC glVertexAttrib2s = apps::proc<PFNGLVERTEXATTRIB2SPROC>("glVertexAttrib2s");
  PFNGLVERTEXATTRIB4UIVPROC glVertexAttrib4uiv = apps::proc<PFNGLVERTEXATTRIB4UIVPROC>("glVertexAttrib4uiv");
  PFNGLGETVERTEXATTRIBFVPROC glGetVertexAttribfv = apps::proc<PFNGLGETVERTEXATTRIBFVPROC>("glGetVertexAttribfv");
  PFNGLPOINTPARAMETERIVPROC glPointParameteriv = apps::proc<PFNGLPOINTPARAMETERIVPROC>("glPointParameteriv");
  PFNGLCREATESHADERPROC glCreateShader = apps::proc<PFNGLCREATESHADERPROC>("glCreateShader");
  PFNGLSHADERSOURCEPROC glShaderSource = apps::proc<PFNGLSHADERSOURCEPROC>("glShaderSource");
  PFNGLCOMPILESHADERPROC glCompileShader = apps::proc<PFNGLCOMPILESHADERPROC>("glCompileShader");
  PFNGLCREATEPROGRAMPROC glCreateProgram = apps::proc<PFNGLCREATEPROGRAMPROC>("glCreateProgram");
  PFNGLATTACHSHADERPROC glAttachShader = apps::proc<PFNGLATTACHSHADERPROC>("glAttachShader");
  PFNGLLINKPROGRAMPROC glLinkProgram = apps::proc<PFNGLLINKPROGRAMPROC>("glLinkProgram");
  PFNGLUSEPROGRAMPROC glUseProgram = apps::proc<PFNGLUSEPROGRAMPROC>("glUseProgram");
  PFNGLDELETESHADERPROC glDeleteShader = apps::proc<PFNGLDELETESHADERPROC>("glDeleteShader");
  PFNGLDELETEPROGRAMPROC glDeleteProgram = apps::proc<PFNGLDELETEPROGRAMPROC>("glDeleteProgram");
  PFNGLFENCESYNCPROC glFenceSync = apps::proc<PFNGLFENCESYNCPROC>("glFenceSync");
  PFNGLDELETESYNCPROC glDeleteSync = apps::proc<PFNGLDELETESYNCPROC>("glDeleteSync");
  PFNGLGENQUERIESPROC glGenQueries = apps::proc<PFNGLGENQUERIESPROC>("glGenQueries");
  PFNGLDELETEQUERIESPROC glDeleteQueries = apps::proc<PFNGLDELETEQUERIESPROC>("glDeleteQueries");
  PFNGLBINDBUFFERPROC glBindBuffer = apps::proc<PFNGLBINDBUFFERPROC>("glBindBuffer");
  PFNGLBUFFERDATAPROC glBufferData = apps::proc<PFNGLBUFFERDATAPROC>("glBufferData");
  PFNGLGETINTEGERI_VPROC glGetIntegeri_v = apps::proc<PFNGLGETINTEGERI_VPROC>("glGetIntegeri_v");
  PFNGLBINDTEXTURESPROC glBindTextures = apps::proc<PFNGLBINDTEXTURESPROC>("glBindTextures");
  PFNGLBINDTEXTUREUNITPROC glBindTextureUnit = apps::proc<PFNGLBINDTEXTUREUNITPROC>("glBindTextureUnit");
  PFNGLBINDMULTITEXTUREEXTPROC glBindMultiTextureEXT = apps::proc<PFNGLBINDMULTITEXTUREEXTPROC>("glBindMultiTextureEXT");
  PFNGLBINDSAMPLERSPROC glBindSamplers = apps::proc<PFNGLBINDSAMPLERSPROC>("glBindSamplers");
  PFNGLDELETESAMPLERSPROC glDeleteSamplers = apps::proc<PFNGLDELETESAMPLERSPROC>("glDeleteSamplers");
  PFNGLBINDBUFFERSBASEPROC glBindBuffersBase = apps::proc<PFNGLBINDBUFFERSBASEPROC>("glBindBuffersBase");
  PFNGLBINDBUFFERSRANGEPROC glBindBuffersRange = apps::proc<PFNGLBINDBUFFERSRANGEPROC>("glBindBuffersRange");
  PFNGLDELETEPROGRAMPIPELINESPROC glDeleteProgramPipelines =
      apps::proc<PFNGLDELETEPROGRAMPIPELINESPROC>("glDeleteProgramPipelines");
  PFNGLDELETETRANSFORMFEEDBACKSPROC glDeleteTransformFeedbacks =
      apps::proc<PFNGLDELETETRANSFORMFEEDBACKSPROC>("glDeleteTransformFeedbacks");
};

void print_floats(const char* what, const GLfloat* f, int count) {
  std::printf("  %s:", what);
  for (int k = 0; k < count; ++k) std::printf(" %.9g", f[k]);
  std::printf("\n");
}

void print_get(const char* what, GLenum pname, int count) {
  GLfloat f[16] = {};
  glGetFloatv(pname, f);
  print_floats(what, f, count);
}

void print_state(const Gl& gl, const char* after) {
  std::printf("after %s\n", after);
  print_get("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
  print_get("GL_CURRENT_SECONDARY_COLOR", GL_CURRENT_SECONDARY_COLOR, 4);
  print_get("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  print_get("GL_CURRENT_INDEX", GL_CURRENT_INDEX, 1);
  print_get("GL_CURRENT_FOG_COORD", GL_CURRENT_FOG_COORD, 1);
  print_get("GL_EDGE_FLAG", GL_EDGE_FLAG, 1);
  for (int unit = 0; unit < 3; ++unit) {
    glActiveTexture(GL_TEXTURE0 + unit);
    std::printf("  unit %d", unit);
    print_get("GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
  }
  glActiveTexture(GL_TEXTURE0);
  for (GLuint index = 1; index < 4; ++index) {
    GLfloat f[4] = {};
    gl.glGetVertexAttribfv(index, GL_CURRENT_VERTEX_ATTRIB, f);
    std::printf("  attribute %u", index);
    print_floats("GL_CURRENT_VERTEX_ATTRIB", f, 4);
  }
  print_get("GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
  print_get("GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, 1);
  GLfloat plane[4] = {};
  glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE, plane);
  print_floats("glGetTexGenfv(GL_S, GL_TEXTURE_GEN_MODE)", plane, 1);
  glGetTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
  print_floats("glGetTexGenfv(GL_T, GL_OBJECT_PLANE)", plane, 4);
  print_get("GL_MAP1_GRID_DOMAIN", GL_MAP1_GRID_DOMAIN, 2);
  print_get("GL_MAP1_GRID_SEGMENTS", GL_MAP1_GRID_SEGMENTS, 1);
  print_get("GL_MAP2_GRID_DOMAIN", GL_MAP2_GRID_DOMAIN, 4);
  print_get("GL_MAP2_GRID_SEGMENTS", GL_MAP2_GRID_SEGMENTS, 2);
  print_get("GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3);
  print_get("GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1);
  print_get("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
}

void set_current_attributes(const Gl& gl) {
  glColor3ub(255, 128, 7);
  glColor4s(32767, -32768, 5, -1);
  glColor3iv(std::array<GLint, 3>{2147483647, -7, 1 << 20}.data());
  gl.glSecondaryColor3b(127, -128, 3);
  const GLushort secondary[3] = {65535, 1, 32768};
  gl.glSecondaryColor3usv(secondary);
  glNormal3s(-32768, 100, 32767);
  glTexCoord2i(3, -4);
  const GLdouble coords[3] = {0.1, -0.2, 1e10};
  glMultiTexCoord3dv(GL_TEXTURE1, coords);
  glMultiTexCoord2s(GL_TEXTURE2, -7, 9);
  glIndexub(200);
  gl.glFogCoordd(0.3333333333333);
  const GLboolean flag = GL_FALSE;
  glEdgeFlagv(&flag);
  gl.glVertexAttrib4Nub(1, 0, 51, 255, 128);
  const GLshort normalized[4] = {-32768, 0, 1, 32767};
  gl.glVertexAttrib4Nsv(2, normalized);
  gl.glVertexAttrib2s(3, -5, 6);
  const GLuint plain[4] = {0, 1, 4000000000u, 7};
  gl.glVertexAttrib4uiv(3, plain);
}

void set_other_forms(const Gl& gl) {
  const GLint ambient[4] = {2147483647, 0, -2147483647 - 1, 1 << 30};
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, ambient);
  const GLint two_side = 1;
  glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, &two_side);
  glTexGend(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  const GLdouble plane[4] = {0.5, -1.25, 3.0, 1e-3};
  glTexGendv(GL_T, GL_OBJECT_PLANE, plane);
  glMapGrid1d(7, -0.25, 1.75);
  glMapGrid2d(3, 0.1, 0.9, 5, -2.0, 2.0);
  const GLint attenuation[3] = {1, 2, 3};
  gl.glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  const GLint size_min = 2;
  gl.glPointParameteriv(GL_POINT_SIZE_MIN, &size_min);
  const GLdouble m[16] = {1, 2, 0, 0.5, 0, 1, 0, 0.25, 0, 0, 1, 0, 3, 0, 0, 1};
  glLoadTransposeMatrixd(m);
  glMultTransposeMatrixd(m);
}

const char* kVertex = "#version 120\nvoid main() { gl_Position = ftransform(); }\n";
const char* kFragment = "#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n";

// Shaders deleted once linked, the program deleted while in use (it stays current), a
// fence and queries deleted: what an application does at every start.
void delete_objects(const Gl& gl) {
  const GLuint vertex = gl.glCreateShader(GL_VERTEX_SHADER), fragment = gl.glCreateShader(GL_FRAGMENT_SHADER);
  gl.glShaderSource(vertex, 1, &kVertex, nullptr);
  gl.glShaderSource(fragment, 1, &kFragment, nullptr);
  gl.glCompileShader(vertex);
  gl.glCompileShader(fragment);
  const GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vertex);
  gl.glAttachShader(program, fragment);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vertex);
  gl.glDeleteShader(fragment);
  gl.glUseProgram(program);
  gl.glDeleteProgram(program);
  GLint current = -1;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  std::printf("  GL_CURRENT_PROGRAM after glDeleteProgram is the program: %d\n", GLuint(current) == program);
  gl.glUseProgram(0);
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  std::printf("  GL_CURRENT_PROGRAM after glUseProgram(0): %d\n", current);
  gl.glDeleteSync(gl.glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0));
  GLuint queries[2] = {};
  gl.glGenQueries(2, queries);
  gl.glDeleteQueries(2, queries);
}

// The multi-binds and unit-binds of modern engines (state_tracker/multi_binds.cpp), then
// the texture and indexed buffer bindings they set.
void multi_binds(const Gl& gl) {
  const GLuint textures[3] = {501, 502, 503}, buffers[2] = {511, 512};
  glBindTexture(GL_TEXTURE_2D, textures[0]);  // the compatibility profile makes any name
  glBindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
  glBindTexture(GL_TEXTURE_3D, textures[2]);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  glBindTexture(GL_TEXTURE_3D, 0);
  gl.glBindTextures(1, 3, textures);
  gl.glBindTextureUnit(5, textures[1]);
  gl.glBindMultiTextureEXT(GL_TEXTURE6, GL_TEXTURE_3D, textures[2]);
  gl.glBindTextureUnit(2, 0);
  gl.glBindSamplers(0, 4, nullptr);
  gl.glDeleteSamplers(1, &textures[0]);  // no samplers: nothing changes
  for (GLuint b : buffers) {
    gl.glBindBuffer(GL_ARRAY_BUFFER, b);
    gl.glBufferData(GL_ARRAY_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
  }
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
  gl.glBindBuffersBase(GL_UNIFORM_BUFFER, 1, 2, buffers);
  const GLintptr offsets[2] = {0, 256};
  const GLsizeiptr sizes[2] = {64, 128};
  gl.glBindBuffersRange(GL_SHADER_STORAGE_BUFFER, 0, 2, buffers, offsets, sizes);
  const GLuint unused = 777;
  gl.glDeleteProgramPipelines(1, &unused);
  gl.glDeleteTransformFeedbacks(1, &unused);
  const struct { GLenum pname; const char* name; } bindings[] = {
      {GL_TEXTURE_BINDING_2D, "GL_TEXTURE_BINDING_2D"}, {GL_TEXTURE_BINDING_CUBE_MAP, "GL_TEXTURE_BINDING_CUBE_MAP"},
      {GL_TEXTURE_BINDING_3D, "GL_TEXTURE_BINDING_3D"}, {GL_SAMPLER_BINDING, "GL_SAMPLER_BINDING"}};
  for (int unit = 0; unit < 7; ++unit) {
    glActiveTexture(GL_TEXTURE0 + unit);
    std::printf("  unit %d", unit);
    for (const auto& b : bindings) {
      GLint value = -1;
      glGetIntegerv(b.pname, &value);
      std::printf(" %s %d", b.name, value);
    }
    std::printf("\n");
  }
  glActiveTexture(GL_TEXTURE0);
  GLint value = -1;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &value);
  std::printf("  GL_ACTIVE_TEXTURE 0x%x\n", value);
  glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &value);
  std::printf("  GL_UNIFORM_BUFFER_BINDING (generic, unchanged) %d\n", value);
  const GLenum indexed[] = {GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE,
                            GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START,
                            GL_SHADER_STORAGE_BUFFER_SIZE};
  for (GLenum pname : indexed)
    for (GLuint index = 0; index < 3; ++index) {
      gl.glGetIntegeri_v(pname, index, &value);
      std::printf("  glGetIntegeri_v(0x%x, %u) %d\n", pname, index, value);
    }
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "setter_forms");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "setter_forms", window, error)) {
    std::fprintf(stderr, "setter_forms: %s\n", error.c_str());
    return 1;
  }
  const Gl gl;
  print_state(gl, "nothing");
  set_current_attributes(gl);
  print_state(gl, "the current attributes' forms");
  set_other_forms(gl);
  print_state(gl, "glLightModeliv, glTexGend, glMapGrid*d, glPointParameteriv, transposed double matrices");
  delete_objects(gl);
  print_state(gl, "deleting shaders, a program in use, a sync and queries");
  std::printf("after the multi-binds and unit-binds\n");
  multi_binds(gl);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
