// name_queries: queries whose answers are object names, asked where the server's names
// differ from the application's. Through glstream the client chooses every name and the
// server's GL its own (docs/decisions.md "Object names"); here the server's shader and
// program names run one ahead of the client's (glCreateShaderProgramv makes a shader of
// its own first, which the client cannot know), its buffer names one ahead (a draw
// whose indirect commands lie in client memory makes the server a scratch buffer), and
// with the render SPU's egl backend its framebuffer and renderbuffer names too (the
// window's own framebuffer object). Every answer is printed as the object the
// application made under that name ("buffer#2"), so the lines compare with the native
// run's even where native GL numbered its objects otherwise (the oracle of
// net.send_translates_returned_names, tests/net/net-scenario returned-names): they
// must equal native line for line, with and without the send SPU's local answers.
// Covered: glGetAttachedShaders, glGet{Integer,Integer64,Float,Double}v of every binding
// the app sets, glGet{Integer,Integer64,Float}i_v of indexed bindings, glGetVertexAttrib
// {i,f,d,Ii}v and glGetVertexArray{,Indexed}iv of array buffers, glGetProgramPipelineiv,
// glGetQueryiv(GL_CURRENT_QUERY), glGetTransformFeedbacki_v,
// glGet{Tex,Texture}LevelParameteriv(GL_TEXTURE_BUFFER_DATA_STORE_BINDING) and
// glGet{,Named}FramebufferAttachmentParameteriv(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) of
// a texture and a renderbuffer attachment; glGetError last.
#include <cstdio>
#include <string>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                                       \
  X(PFNGLCREATESHADERPROGRAMVPROC, glCreateShaderProgramv)                                 \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                                 \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                                 \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                                               \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                               \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                                 \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                                   \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                                     \
  X(PFNGLGETATTACHEDSHADERSPROC, glGetAttachedShaders)                                     \
  X(PFNGLGENPROGRAMPIPELINESPROC, glGenProgramPipelines)                                   \
  X(PFNGLBINDPROGRAMPIPELINEPROC, glBindProgramPipeline)                                   \
  X(PFNGLUSEPROGRAMSTAGESPROC, glUseProgramStages)                                         \
  X(PFNGLACTIVESHADERPROGRAMPROC, glActiveShaderProgram)                                   \
  X(PFNGLGETPROGRAMPIPELINEIVPROC, glGetProgramPipelineiv)                                 \
  X(PFNGLMULTIDRAWARRAYSINDIRECTPROC, glMultiDrawArraysIndirect)                           \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                                     \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                                     \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                                     \
  X(PFNGLBINDBUFFERBASEPROC, glBindBufferBase)                                             \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                                           \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                                           \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                                   \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, glVertexAttribIPointer)                                 \
  X(PFNGLBINDVERTEXBUFFERPROC, glBindVertexBuffer)                                         \
  X(PFNGLGETVERTEXATTRIBIVPROC, glGetVertexAttribiv)                                       \
  X(PFNGLGETVERTEXATTRIBFVPROC, glGetVertexAttribfv)                                       \
  X(PFNGLGETVERTEXATTRIBDVPROC, glGetVertexAttribdv)                                       \
  X(PFNGLGETVERTEXATTRIBIIVPROC, glGetVertexAttribIiv)                                     \
  X(PFNGLGETVERTEXARRAYIVPROC, glGetVertexArrayiv)                                         \
  X(PFNGLGETVERTEXARRAYINDEXEDIVPROC, glGetVertexArrayIndexediv)                           \
  X(PFNGLGETINTEGERI_VPROC, glGetIntegeri_v)                                               \
  X(PFNGLGETINTEGER64I_VPROC, glGetInteger64i_v)                                           \
  X(PFNGLGETFLOATI_VPROC, glGetFloati_v)                                                   \
  X(PFNGLGETINTEGER64VPROC, glGetInteger64v)                                               \
  X(PFNGLGENTRANSFORMFEEDBACKSPROC, glGenTransformFeedbacks)                               \
  X(PFNGLBINDTRANSFORMFEEDBACKPROC, glBindTransformFeedback)                               \
  X(PFNGLGETTRANSFORMFEEDBACKI_VPROC, glGetTransformFeedbacki_v)                           \
  X(PFNGLTEXBUFFERPROC, glTexBuffer)                                                       \
  X(PFNGLGETTEXTURELEVELPARAMETERIVPROC, glGetTextureLevelParameteriv)                     \
  X(PFNGLTEXSTORAGE2DPROC, glTexStorage2D)                                                 \
  X(PFNGLBINDIMAGETEXTUREPROC, glBindImageTexture)                                         \
  X(PFNGLGENSAMPLERSPROC, glGenSamplers)                                                   \
  X(PFNGLBINDSAMPLERPROC, glBindSampler)                                                   \
  X(PFNGLGENQUERIESPROC, glGenQueries)                                                     \
  X(PFNGLBEGINQUERYPROC, glBeginQuery)                                                     \
  X(PFNGLENDQUERYPROC, glEndQuery)                                                         \
  X(PFNGLGETQUERYIVPROC, glGetQueryiv)                                                     \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                                           \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                                           \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)                                 \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)                           \
  X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC, glGetFramebufferAttachmentParameteriv)   \
  X(PFNGLGETNAMEDFRAMEBUFFERATTACHMENTPARAMETERIVPROC, glGetNamedFramebufferAttachmentParameteriv) \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                                         \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                                         \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;

// The application's objects by kind, in creation order: an answer is printed as the
// object it names.
struct Objects {
  const char* kind;
  std::vector<GLuint> names;
  GLuint add(GLuint name) {
    names.push_back(name);
    return name;
  }
};
Objects shaders{"shader"}, programs{"program"}, buffers{"buffer"}, textures{"texture"}, arrays{"vertex array"},
    framebuffers{"framebuffer"}, renderbuffers{"renderbuffer"}, samplers{"sampler"}, queries{"query"},
    feedbacks{"transform feedback"}, pipelines{"pipeline"};

std::string label(const Objects& o, double value) {
  if (value == 0) return "0";
  for (size_t i = 0; i < o.names.size(); ++i)
    if (double(o.names[i]) == value) return std::string(o.kind) + "#" + std::to_string(i);
  // A name the application never got (the server's own object shows as this).
  return std::string("not a ") + o.kind + " of the application";
}

// glGetIntegerv, glGetInteger64v, glGetFloatv and glGetDoublev of one pname.
void print_get(const char* what, GLenum pname, const Objects& o) {
  GLint i = -1;
  GLint64 l = -1;
  GLfloat f = -1;
  GLdouble d = -1;
  glGetIntegerv(pname, &i);
  gl.glGetInteger64v(pname, &l);
  glGetFloatv(pname, &f);
  glGetDoublev(pname, &d);
  std::printf("%s: %s / %s / %s / %s\n", what, label(o, i).c_str(), label(o, double(l)).c_str(), label(o, f).c_str(),
              label(o, d).c_str());
}

void print_indexed(const char* what, GLenum pname, GLuint index, const Objects& o) {
  GLint i = -1;
  GLint64 l = -1;
  GLfloat f = -1;
  gl.glGetIntegeri_v(pname, index, &i);
  gl.glGetInteger64i_v(pname, index, &l);
  gl.glGetFloati_v(pname, index, &f);
  std::printf("%s[%u]: %s / %s / %s\n", what, index, label(o, i).c_str(), label(o, double(l)).c_str(),
              label(o, f).c_str());
}

void print_value(const char* what, GLint value, const Objects& o) {
  std::printf("%s: %s\n", what, label(o, value).c_str());
}

const char* kVertex = "#version 450\nlayout(location = 0) in vec4 p;\nout gl_PerVertex { vec4 gl_Position; };\n"
                      "void main() { gl_Position = p; }\n";
const char* kFragment = "#version 450\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

GLuint shader(GLenum type, const char* source) {
  GLuint s = shaders.add(gl.glCreateShader(type));
  gl.glShaderSource(s, 1, &source, nullptr);
  gl.glCompileShader(s);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "name_queries");
  apps::Window window;
  std::string error;
  // A compatibility context: indirect draw commands may lie in client memory there.
  if (!apps::create_legacy_window(options, "name_queries", window, error)) return apps::fail("name_queries", error);
  gl.load();

  // The server makes a shader of its own here (deleted at once): its shader and program
  // names run one ahead of the client's from now on.
  const GLuint separable = programs.add(gl.glCreateShaderProgramv(GL_FRAGMENT_SHADER, 1, &kFragment));
  const GLuint vs = shader(GL_VERTEX_SHADER, kVertex), fs = shader(GL_FRAGMENT_SHADER, kFragment);
  const GLuint program = programs.add(gl.glCreateProgram());
  gl.glAttachShader(program, vs);
  gl.glAttachShader(program, fs);
  gl.glLinkProgram(program);
  {
    GLuint attached[4] = {0, 0, 0, 0};
    GLsizei count = -1;
    gl.glGetAttachedShaders(program, 4, &count, attached);
    std::printf("glGetAttachedShaders(program#1): %d: %s %s\n", count, label(shaders, attached[0]).c_str(),
                label(shaders, attached[1]).c_str());
  }
  gl.glUseProgram(program);
  print_get("GL_CURRENT_PROGRAM", GL_CURRENT_PROGRAM, programs);

  GLuint pipeline = 0;
  gl.glGenProgramPipelines(1, &pipeline);
  pipelines.add(pipeline);
  gl.glUseProgramStages(pipeline, GL_FRAGMENT_SHADER_BIT, separable);
  gl.glActiveShaderProgram(pipeline, separable);
  gl.glUseProgram(0);
  gl.glBindProgramPipeline(pipeline);
  print_get("GL_PROGRAM_PIPELINE_BINDING", GL_PROGRAM_PIPELINE_BINDING, pipelines);
  for (GLenum pname : {GL_FRAGMENT_SHADER, GL_VERTEX_SHADER, GL_ACTIVE_PROGRAM}) {
    GLint value = -1;
    gl.glGetProgramPipelineiv(pipeline, pname, &value);
    std::printf("glGetProgramPipelineiv(%#x): %s\n", pname, label(programs, value).c_str());
  }
  gl.glBindProgramPipeline(0);

  // Indirect commands in client memory: the server draws them from a scratch buffer of
  // its own, so its buffer names run one ahead from here.
  const GLuint draw[4] = {0, 1, 0, 0};
  gl.glMultiDrawArraysIndirect(GL_POINTS, draw, 1, 0);
  GLuint b[4];
  gl.glGenBuffers(4, b);
  for (GLuint name : b) buffers.add(name);
  GLuint vao = 0;
  gl.glGenVertexArrays(1, &vao);
  arrays.add(vao);
  gl.glBindVertexArray(vao);
  print_get("GL_VERTEX_ARRAY_BINDING", GL_VERTEX_ARRAY_BINDING, arrays);
  gl.glBindBuffer(GL_ARRAY_BUFFER, b[1]);
  gl.glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  gl.glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl.glBindBuffer(GL_ARRAY_BUFFER, b[2]);
  gl.glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  gl.glVertexAttribIPointer(1, 1, GL_INT, 0, nullptr);
  gl.glBindVertexBuffer(2, b[3], 0, 16);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[3]);
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  print_get("GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING, buffers);
  print_get("GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING, buffers);
  for (GLuint index : {0u, 1u}) {
    GLint i = -1, ii = -1;
    GLfloat f = -1;
    GLdouble d = -1;
    gl.glGetVertexAttribiv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &i);
    gl.glGetVertexAttribfv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &f);
    gl.glGetVertexAttribdv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &d);
    gl.glGetVertexAttribIiv(index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &ii);
    std::printf("glGetVertexAttrib*v(%u, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING): %s / %s / %s / %s\n", index,
                label(buffers, i).c_str(), label(buffers, f).c_str(), label(buffers, d).c_str(),
                label(buffers, ii).c_str());
    GLint v = -1;
    gl.glGetVertexArrayIndexediv(vao, index, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &v);
    std::printf("glGetVertexArrayIndexediv(vertex array#0, %u): %s\n", index, label(buffers, v).c_str());
  }
  print_indexed("GL_VERTEX_BINDING_BUFFER", GL_VERTEX_BINDING_BUFFER, 2, buffers);
  GLint element = -1;
  gl.glGetVertexArrayiv(vao, GL_ELEMENT_ARRAY_BUFFER_BINDING, &element);
  print_value("glGetVertexArrayiv(GL_ELEMENT_ARRAY_BUFFER_BINDING)", element, buffers);

  gl.glBindBuffer(GL_UNIFORM_BUFFER, b[0]);
  gl.glBufferData(GL_UNIFORM_BUFFER, 256, nullptr, GL_STATIC_DRAW);
  gl.glBindBufferBase(GL_UNIFORM_BUFFER, 1, b[0]);
  gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, b[0]);
  gl.glBindBuffer(GL_COPY_READ_BUFFER, b[2]);
  gl.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[1]);
  gl.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  print_get("GL_UNIFORM_BUFFER_BINDING", GL_UNIFORM_BUFFER_BINDING, buffers);
  print_get("GL_COPY_READ_BUFFER_BINDING", GL_COPY_READ_BUFFER_BINDING, buffers);
  print_get("GL_PIXEL_UNPACK_BUFFER_BINDING", GL_PIXEL_UNPACK_BUFFER_BINDING, buffers);
  print_indexed("GL_UNIFORM_BUFFER_BINDING", GL_UNIFORM_BUFFER_BINDING, 1, buffers);
  print_indexed("GL_SHADER_STORAGE_BUFFER_BINDING", GL_SHADER_STORAGE_BUFFER_BINDING, 2, buffers);

  GLuint xfb = 0;
  gl.glGenTransformFeedbacks(1, &xfb);
  feedbacks.add(xfb);
  gl.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, xfb);
  gl.glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, b[2]);
  print_get("GL_TRANSFORM_FEEDBACK_BINDING", GL_TRANSFORM_FEEDBACK_BINDING, feedbacks);
  GLint xfb_buffer = -1;
  gl.glGetTransformFeedbacki_v(xfb, GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, &xfb_buffer);
  print_value("glGetTransformFeedbacki_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0)", xfb_buffer, buffers);
  print_indexed("GL_TRANSFORM_FEEDBACK_BUFFER_BINDING", GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 0, buffers);
  gl.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);

  GLuint t[3];
  glGenTextures(3, t);
  for (GLuint name : t) textures.add(name);
  gl.glBindBuffer(GL_TEXTURE_BUFFER, b[0]);
  glBindTexture(GL_TEXTURE_BUFFER, t[0]);
  gl.glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, b[0]);
  GLint store = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_BUFFER, 0, GL_TEXTURE_BUFFER_DATA_STORE_BINDING, &store);
  print_value("glGetTexLevelParameteriv(GL_TEXTURE_BUFFER_DATA_STORE_BINDING)", store, buffers);
  gl.glGetTextureLevelParameteriv(t[0], 0, GL_TEXTURE_BUFFER_DATA_STORE_BINDING, &store);
  print_value("glGetTextureLevelParameteriv(GL_TEXTURE_BUFFER_DATA_STORE_BINDING)", store, buffers);
  print_get("GL_TEXTURE_BINDING_BUFFER", GL_TEXTURE_BINDING_BUFFER, textures);
  print_get("GL_TEXTURE_BUFFER_BINDING", GL_TEXTURE_BUFFER, buffers);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8);
  print_get("GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, textures);
  gl.glBindImageTexture(3, t[1], 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA8);
  print_indexed("GL_IMAGE_BINDING_NAME", GL_IMAGE_BINDING_NAME, 3, textures);
  GLuint sampler = 0;
  gl.glGenSamplers(1, &sampler);
  samplers.add(sampler);
  gl.glBindSampler(0, sampler);
  print_get("GL_SAMPLER_BINDING", GL_SAMPLER_BINDING, samplers);

  GLuint query = 0;
  gl.glGenQueries(1, &query);
  queries.add(query);
  gl.glBeginQuery(GL_SAMPLES_PASSED, query);
  GLint current = -1;
  gl.glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
  print_value("glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY)", current, queries);
  gl.glEndQuery(GL_SAMPLES_PASSED);

  GLuint fbo[2], rb = 0;
  gl.glGenFramebuffers(2, fbo);
  for (GLuint name : fbo) framebuffers.add(name);
  gl.glGenRenderbuffers(1, &rb);
  renderbuffers.add(rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 8, 8);
  print_get("GL_RENDERBUFFER_BINDING", GL_RENDERBUFFER_BINDING, renderbuffers);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t[1], 0);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb);
  print_get("GL_DRAW_FRAMEBUFFER_BINDING", GL_DRAW_FRAMEBUFFER_BINDING, framebuffers);
  print_get("GL_READ_FRAMEBUFFER_BINDING", GL_READ_FRAMEBUFFER_BINDING, framebuffers);
  GLint color = -1, depth = -1;
  gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &color);
  gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &depth);
  std::printf("glGetFramebufferAttachmentParameteriv(OBJECT_NAME): color %s, depth %s\n", label(textures, color).c_str(),
              label(renderbuffers, depth).c_str());
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  color = depth = -1;
  gl.glGetNamedFramebufferAttachmentParameteriv(fbo[1], GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &color);
  gl.glGetNamedFramebufferAttachmentParameteriv(fbo[1], GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &depth);
  std::printf("glGetNamedFramebufferAttachmentParameteriv(OBJECT_NAME): color %s, depth %s\n",
              label(textures, color).c_str(), label(renderbuffers, depth).c_str());
  print_get("GL_DRAW_FRAMEBUFFER_BINDING after binding 0", GL_DRAW_FRAMEBUFFER_BINDING, framebuffers);
  std::printf("glGetError: %#x\n", glGetError());
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
