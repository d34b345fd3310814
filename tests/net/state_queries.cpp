// state_queries: sets state with calls the state tracker follows, then prints the answers
// of state and constant queries (glGet* in every form, glGet*i_v, glIsEnabled,
// glGetLight*, glGetTexParameter*, glGetTextureParameteriv, glIsTexture,
// glGetBufferParameter*, glGetNamedBufferParameter*, glIsBuffer, the default vertex
// array object's arrays (glGetVertexAttrib*, glGetVertexArrayIndexediv), the window's and a
// framebuffer object's draw and read buffers and its attachments, the attribute stacks'
// depths, glGetString,
// glGetStringi), one line each. The oracle of
// net.send_answers_queries_locally: through configs/send.toml the lines equal the native
// run's and the send SPU reports 0 round trips. No glGetError, glFinish or readback: those
// ask the server by design.
#include <cinttypes>
#include <cstdio>
#include <string>

#include "app_common.h"

namespace {

using GetInteger64v = void (*)(GLenum, GLint64*);
using GetIntegeri_v = void (*)(GLenum, GLuint, GLint*);
using GetFloati_v = void (*)(GLenum, GLuint, GLfloat*);
using GetStringi = const GLubyte* (*)(GLenum, GLuint);
using IsEnabledi = GLboolean (*)(GLenum, GLuint);

struct Pname {
  GLenum pname;
  const char* name;
  int count;
};

#define P(name, count) {name, #name, count}
// State the tracker covers, and constants the server reports in its handshake.
const Pname kPnames[] = {
    P(GL_VIEWPORT, 4), P(GL_SCISSOR_BOX, 4), P(GL_COLOR_CLEAR_VALUE, 4), P(GL_DEPTH_CLEAR_VALUE, 1),
    P(GL_BLEND_SRC_RGB, 1), P(GL_BLEND_DST_ALPHA, 1), P(GL_BLEND_COLOR, 4), P(GL_DEPTH_FUNC, 1),
    P(GL_DEPTH_WRITEMASK, 1), P(GL_COLOR_WRITEMASK, 4), P(GL_CULL_FACE_MODE, 1), P(GL_FRONT_FACE, 1),
    P(GL_LINE_WIDTH, 1), P(GL_POINT_SIZE, 1), P(GL_POLYGON_MODE, 2), P(GL_POLYGON_OFFSET_FACTOR, 1), P(GL_POLYGON_OFFSET_CLAMP, 1),
    P(GL_STENCIL_FUNC, 1), P(GL_STENCIL_REF, 1), P(GL_STENCIL_VALUE_MASK, 1), P(GL_STENCIL_WRITEMASK, 1),
    P(GL_UNPACK_ALIGNMENT, 1), P(GL_PACK_ROW_LENGTH, 1), P(GL_MATRIX_MODE, 1), P(GL_MODELVIEW_MATRIX, 16),
    P(GL_PROJECTION_MATRIX, 16), P(GL_MODELVIEW_STACK_DEPTH, 1), P(GL_CURRENT_COLOR, 4), P(GL_CURRENT_NORMAL, 3),
    P(GL_SHADE_MODEL, 1), P(GL_FOG_COLOR, 4), P(GL_FOG_DENSITY, 1), P(GL_LIGHT_MODEL_AMBIENT, 4),
    P(GL_ACTIVE_TEXTURE, 1), P(GL_DEPTH_RANGE, 2), P(GL_ATTRIB_STACK_DEPTH, 1), P(GL_CLIENT_ATTRIB_STACK_DEPTH, 1),
    // constants
    P(GL_MAX_TEXTURE_SIZE, 1), P(GL_MAX_VIEWPORT_DIMS, 2), P(GL_ALIASED_LINE_WIDTH_RANGE, 2),
    P(GL_POINT_SIZE_RANGE, 2), P(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, 1), P(GL_MAX_LIGHTS, 1),
    P(GL_MAX_TEXTURE_UNITS, 1), P(GL_MAX_DRAW_BUFFERS, 1), P(GL_MAX_VERTEX_ATTRIBS, 1),
    P(GL_MAX_UNIFORM_BLOCK_SIZE, 1), P(GL_MAX_TEXTURE_LOD_BIAS, 1), P(GL_MAX_TEXTURE_MAX_ANISOTROPY, 1),
    P(GL_MAJOR_VERSION, 1), P(GL_MINOR_VERSION, 1), P(GL_NUM_EXTENSIONS, 1), P(GL_CONTEXT_PROFILE_MASK, 1),
    P(GL_SUBPIXEL_BITS, 1), P(GL_MAX_ELEMENTS_VERTICES, 1), P(GL_MAX_SAMPLES, 1), P(GL_SHADER_COMPILER, 1),
};
const Pname kCaps[] = {P(GL_DEPTH_TEST, 1), P(GL_BLEND, 1), P(GL_CULL_FACE, 1), P(GL_LIGHTING, 1),
                       P(GL_LIGHT0, 1), P(GL_LIGHT1, 1), P(GL_FOG, 1), P(GL_SCISSOR_TEST, 1),
                       P(GL_STENCIL_TEST, 1), P(GL_NORMALIZE, 1)};
#undef P

void set_state(int width, int height) {
  glViewport(3, 5, width - 10, height - 20);
  glScissor(1, 2, 30, 40);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClearDepth(0.5);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_CULL_FACE);
  glDrawBuffer(GL_BACK_LEFT);  // the window's draw and read buffers (print_framebuffer_queries)
  glReadBuffer(GL_FRONT);
  glCullFace(GL_FRONT);
  glFrontFace(GL_CW);
  glLineWidth(2.5f);
  glPointSize(4.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPolygonOffset(1.5f, 2.0f);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NOTEQUAL, 3, 0x0F);
  glStencilMask(0xF0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 17);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -2, 2, 0.5, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.5f, -0.25f, -3.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glPushMatrix();
  glScalef(2.0f, 2.0f, 2.0f);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glShadeModel(GL_FLAT);
  glEnable(GL_FOG);
  const GLfloat fog[4] = {0.3f, 0.3f, 0.4f, 1.0f};
  glFogfv(GL_FOG_COLOR, fog);
  glFogf(GL_FOG_DENSITY, 0.35f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT1);
  const GLfloat diffuse[4] = {0.9f, 0.8f, 0.7f, 1.0f}, position[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT1, GL_POSITION, position);
  const GLfloat ambient[4] = {0.05f, 0.1f, 0.15f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  // A texture object (a name never generated: the compatibility profile takes it).
  glBindTexture(GL_TEXTURE_2D, 7);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 4.5f);
  const GLfloat border[4] = {0.5f, 0.25f, 1.0f, 0.75f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  // Two level images (print_texture_queries asks their sizes).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, 7);
  glDepthRange(0.1, 0.9);
  // Raster position calls (tracked: raster_position.cpp; GL_CURRENT_RASTER_* not asked
  // here): the answers stay local after them.
  glRasterPos3f(0.25f, 0.5f, -1.0f);
  glBitmap(0, 0, 0.0f, 0.0f, 5.0f, 3.0f, nullptr);
  apps::proc<void (*)(GLint, GLint)>("glWindowPos2i")(4, 6);
  // An image unit (the 2D texture: layered and layer read back as GL_FALSE, 0) and the
  // polygon offset clamp.
  apps::proc<void (*)(GLuint, GLuint, GLint, GLboolean, GLint, GLenum, GLenum)>("glBindImageTexture")(
      3, 7, 1, GL_TRUE, 2, GL_READ_WRITE, GL_RGBA8);
  apps::proc<void (*)(GLfloat, GLfloat, GLfloat)>("glPolygonOffsetClamp")(1.5f, 2.0f, 0.125f);
  // Buffer objects (names never generated): data through a binding, immutable storage
  // by name. (No maps: the send SPU maps a client shadow, the server's buffer never, so
  // the server's own answers would differ from native ones.)
  using BindBuffer = void (*)(GLenum, GLuint);
  using BufferData = void (*)(GLenum, GLsizeiptr, const void*, GLenum);
  using NamedBufferStorage = void (*)(GLuint, GLsizeiptr, const void*, GLbitfield);
  apps::proc<BindBuffer>("glBindBuffer")(GL_ARRAY_BUFFER, 11);
  apps::proc<BufferData>("glBufferData")(GL_ARRAY_BUFFER, 96, nullptr, GL_STREAM_COPY);
  apps::proc<BindBuffer>("glBindBuffer")(GL_UNIFORM_BUFFER, 12);
  apps::proc<NamedBufferStorage>("glNamedBufferStorage")(12, 48, nullptr, GL_MAP_READ_BIT | GL_DYNAMIC_STORAGE_BIT);
  // The default vertex array object: an array in buffer 11 (the array buffer), a format
  // read through binding 2 (buffer 12), the element array buffer.
  using VertexAttribPointer = void (*)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*);
  using VertexAttribIFormat = void (*)(GLuint, GLint, GLenum, GLuint);
  using UintUint = void (*)(GLuint, GLuint);
  using BindVertexBuffer = void (*)(GLuint, GLuint, GLintptr, GLsizei);
  apps::proc<VertexAttribPointer>("glVertexAttribPointer")(3, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, 20,
                                                           reinterpret_cast<const void*>(8));
  apps::proc<void (*)(GLuint)>("glEnableVertexAttribArray")(3);
  apps::proc<VertexAttribIFormat>("glVertexAttribIFormat")(5, 2, GL_SHORT, 6);
  apps::proc<UintUint>("glVertexAttribBinding")(5, 2);
  apps::proc<BindVertexBuffer>("glBindVertexBuffer")(2, 12, 32, 24);
  apps::proc<UintUint>("glVertexBindingDivisor")(2, 3);
  apps::proc<BindBuffer>("glBindBuffer")(GL_ELEMENT_ARRAY_BUFFER, 12);
  // Attribute stacks: groups changed after a push come back at the pop (the tracker
  // follows both), and one push is left on each stack.
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_FOG_BIT | GL_POLYGON_BIT);
  glDisable(GL_FOG);
  glShadeModel(GL_SMOOTH);
  glCullFace(GL_BACK);
  glEnable(GL_NORMALIZE);
  glFogf(GL_FOG_DENSITY, 0.75f);
  glPopAttrib();
  glPushAttrib(GL_LINE_BIT | GL_DEPTH_BUFFER_BIT);
  glLineWidth(1.5f);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPopClientAttrib();
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
}

// Attributes 3 and 5 of the default VAO through glGetVertexAttrib{i,f}v and
// glGetVertexArrayIndexediv, bindings 2 and 3 through glGetIntegeri_v, the element array
// buffer, glIsVertexArray(0).
void print_vertex_array_queries() {
  using GetVertexAttribiv = void (*)(GLuint, GLenum, GLint*);
  using GetVertexAttribfv = void (*)(GLuint, GLenum, GLfloat*);
  using GetVertexArrayIndexediv = void (*)(GLuint, GLuint, GLenum, GLint*);
  using GetIntegeri_v = void (*)(GLenum, GLuint, GLint*);
  for (GLuint index : {3u, 5u}) {
    for (GLenum pname : {GL_VERTEX_ATTRIB_ARRAY_ENABLED, GL_VERTEX_ATTRIB_ARRAY_SIZE, GL_VERTEX_ATTRIB_ARRAY_STRIDE,
                         GL_VERTEX_ATTRIB_ARRAY_TYPE, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED,
                         GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, GL_VERTEX_ATTRIB_ARRAY_INTEGER,
                         GL_VERTEX_ATTRIB_ARRAY_DIVISOR, GL_VERTEX_ATTRIB_BINDING, GL_VERTEX_ATTRIB_RELATIVE_OFFSET}) {
      GLint i = -1, named = -1;
      GLfloat f = -1;
      apps::proc<GetVertexAttribiv>("glGetVertexAttribiv")(index, pname, &i);
      apps::proc<GetVertexAttribfv>("glGetVertexAttribfv")(index, pname, &f);
      apps::proc<GetVertexArrayIndexediv>("glGetVertexArrayIndexediv")(0, index, pname, &named);
      std::printf("glGetVertexAttrib(%u, %#x): i %d f %.9g VAO 0: %d\n", index, pname, i, f, named);
    }
  }
  for (GLuint binding : {2u, 3u})
    for (GLenum pname : {GL_VERTEX_BINDING_OFFSET, GL_VERTEX_BINDING_STRIDE, GL_VERTEX_BINDING_DIVISOR,
                         GL_VERTEX_BINDING_BUFFER}) {
      GLint i = -1;
      apps::proc<GetIntegeri_v>("glGetIntegeri_v")(pname, binding, &i);
      std::printf("glGetIntegeri_v(%#x, %u): %d\n", pname, binding, i);
    }
  GLint element = -1;
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &element);
  std::printf("GL_ELEMENT_ARRAY_BUFFER_BINDING: %d glIsVertexArray(0): %d\n", element,
              apps::proc<GLboolean (*)(GLuint)>("glIsVertexArray")(0));
}

// GL_DRAW_BUFFER(i) and GL_READ_BUFFER of the window, then of framebuffer object 21 (made
// by its binding) after glDrawBuffers and glReadBuffer, through glGetIntegerv/Floatv.
void print_framebuffer_queries() {
  using BindFramebuffer = void (*)(GLenum, GLuint);
  using DrawBuffers = void (*)(GLsizei, const GLenum*);
  auto bind_framebuffer = apps::proc<BindFramebuffer>("glBindFramebuffer");
  const auto print = [](const char* which) {
    for (GLenum pname : {GLenum(GL_DRAW_BUFFER), GLenum(GL_DRAW_BUFFER1), GLenum(GL_DRAW_BUFFER2),
                         GLenum(GL_READ_BUFFER)}) {
      GLint i = -1;
      GLfloat f = -1;
      glGetIntegerv(pname, &i);
      glGetFloatv(pname, &f);
      std::printf("%s glGetIntegerv(%#x): %#x f %.9g\n", which, pname, i, f);
    }
  };
  print("window");
  bind_framebuffer(GL_FRAMEBUFFER, 21);
  const GLenum buffers[3] = {GL_COLOR_ATTACHMENT1, GL_NONE, GL_COLOR_ATTACHMENT0};
  apps::proc<DrawBuffers>("glDrawBuffers")(3, buffers);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  print("framebuffer 21");
  // Its attachments: texture 7's level 1 (once it exists) at GL_COLOR_ATTACHMENT1, none at
  // GL_DEPTH_ATTACHMENT (the object pnames; other pnames of GL_NONE raise errors).
  using FramebufferTexture2D = void (*)(GLenum, GLenum, GLenum, GLuint, GLint);
  using GetAttachment = void (*)(GLenum, GLenum, GLenum, GLint*);
  using GetNamedAttachment = void (*)(GLuint, GLenum, GLenum, GLint*);
  // (Before, the texture pnames of GL_NONE would raise errors: a forwarded query's reply
  // then writes 0 where GL writes nothing.)
  const bool attached = glIsTexture(7);
  if (attached)
    apps::proc<FramebufferTexture2D>("glFramebufferTexture2D")(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, 7,
                                                               1);
  for (GLenum pname : {GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                       GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
                       GL_FRAMEBUFFER_ATTACHMENT_LAYERED}) {
    if (!attached && pname != GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE && pname != GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME)
      continue;
    GLint color = -1, named = -1;
    apps::proc<GetAttachment>("glGetFramebufferAttachmentParameteriv")(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, pname,
                                                                       &color);
    apps::proc<GetNamedAttachment>("glGetNamedFramebufferAttachmentParameteriv")(21, GL_COLOR_ATTACHMENT1, pname,
                                                                                 &named);
    std::printf("framebuffer 21 GL_COLOR_ATTACHMENT1 %#x: %d named %d\n", pname, color, named);
  }
  for (GLenum pname : {GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME}) {
    GLint depth = -1;
    apps::proc<GetAttachment>("glGetFramebufferAttachmentParameteriv")(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, pname,
                                                                       &depth);
    std::printf("framebuffer 21 GL_DEPTH_ATTACHMENT %#x: %d\n", pname, depth);
  }
  bind_framebuffer(GL_FRAMEBUFFER, 0);
}

// glGetBufferParameter{iv,i64v} of GL_ARRAY_BUFFER, glGetNamedBufferParameteriv of
// buffer 12 (once it exists), glIsBuffer of 11, 12 and 13.
void print_buffer_queries() {
  using IsBuffer = GLboolean (*)(GLuint);
  using GetBufferParameteriv = void (*)(GLenum, GLenum, GLint*);
  using GetBufferParameteri64v = void (*)(GLenum, GLenum, GLint64*);
  using GetNamedBufferParameteriv = void (*)(GLuint, GLenum, GLint*);
  auto is_buffer = apps::proc<IsBuffer>("glIsBuffer");
  const bool exists = is_buffer(12);
  std::printf("glIsBuffer(11): %d glIsBuffer(12): %d glIsBuffer(13): %d\n", is_buffer(11), exists, is_buffer(13));
  GLint bound = 0;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &bound);
  for (GLenum pname : {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED, GL_BUFFER_ACCESS_FLAGS,
                       GL_BUFFER_MAP_OFFSET, GL_BUFFER_MAP_LENGTH, GL_BUFFER_IMMUTABLE_STORAGE,
                       GL_BUFFER_STORAGE_FLAGS}) {
    GLint i = 0, named = 0;
    GLint64 l = 0;
    if (bound) {  // (none bound: GL_INVALID_OPERATION, an error this program never reads)
      apps::proc<GetBufferParameteriv>("glGetBufferParameteriv")(GL_ARRAY_BUFFER, pname, &i);
      apps::proc<GetBufferParameteri64v>("glGetBufferParameteri64v")(GL_ARRAY_BUFFER, pname, &l);
    }
    if (exists) apps::proc<GetNamedBufferParameteriv>("glGetNamedBufferParameteriv")(12, pname, &named);
    std::printf("glGetBufferParameter(GL_ARRAY_BUFFER, %#x): i %d i64 %" PRId64 " buffer 12: %d\n", pname, i,
                static_cast<int64_t>(l), named);
  }
}

// glGetTexParameter{iv,fv} of the active unit's 2D texture and glGetTextureParameteriv of
// texture 7 (once it exists), glIsTexture of 7 and 8, glGetTexLevelParameter{iv,fv} of
// the 2D texture's first levels.
void print_texture_queries() {
  using GetTextureParameteriv = void (*)(GLuint, GLenum, GLint*);
  auto get_texture_parameteriv = apps::proc<GetTextureParameteriv>("glGetTextureParameteriv");
  const bool exists = glIsTexture(7);
  std::printf("glIsTexture(7): %d glIsTexture(8): %d\n", exists, glIsTexture(8));
  for (GLenum pname : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_BASE_LEVEL,
                       GL_TEXTURE_MAX_LOD, GL_TEXTURE_BORDER_COLOR}) {
    GLint i[4] = {}, dsa[4] = {};
    GLfloat f[4] = {};
    glGetTexParameteriv(GL_TEXTURE_2D, pname, i);
    glGetTexParameterfv(GL_TEXTURE_2D, pname, f);
    if (exists) get_texture_parameteriv(7, pname, dsa);
    std::printf("glGetTexParameter(GL_TEXTURE_2D, %#x): i %d %d %d %d f %.9g %.9g %.9g %.9g texture 7: %d %d %d %d\n",
                pname, i[0], i[1], i[2], i[3], f[0], f[1], f[2], f[3], dsa[0], dsa[1], dsa[2], dsa[3]);
  }
  for (GLint level : {0, 1, 2})
    for (GLenum pname : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT}) {
      GLint i = -1;
      GLfloat f = -1;
      glGetTexLevelParameteriv(GL_TEXTURE_2D, level, pname, &i);
      glGetTexLevelParameterfv(GL_TEXTURE_2D, level, pname, &f);
      std::printf("glGetTexLevelParameter(GL_TEXTURE_2D, %d, %#x): i %d f %.9g\n", level, pname, i, f);
    }
}

void print_queries() {
  auto get_integer64v = apps::proc<GetInteger64v>("glGetInteger64v");
  auto get_integeri_v = apps::proc<GetIntegeri_v>("glGetIntegeri_v");
  auto get_floati_v = apps::proc<GetFloati_v>("glGetFloati_v");
  auto get_stringi = apps::proc<GetStringi>("glGetStringi");
  auto is_enabledi = apps::proc<IsEnabledi>("glIsEnabledi");
  for (const Pname& p : kPnames) {
    GLint i[16] = {};
    GLint64 l[16] = {};
    GLfloat f[16] = {};
    GLdouble d[16] = {};
    GLboolean b[16] = {};
    glGetIntegerv(p.pname, i);
    get_integer64v(p.pname, l);
    glGetFloatv(p.pname, f);
    glGetDoublev(p.pname, d);
    glGetBooleanv(p.pname, b);
    std::printf("%s:", p.name);
    for (int k = 0; k < p.count; ++k)
      std::printf(" [i %d l %" PRId64 " f %.9g d %.17g b %d]", i[k], static_cast<int64_t>(l[k]), f[k], d[k], b[k]);
    std::printf("\n");
  }
  for (const Pname& c : kCaps) std::printf("glIsEnabled(%s): %d\n", c.name, glIsEnabled(c.pname));
  for (GLuint index : {0u, 1u, 3u}) {
    GLint v[4] = {};
    GLfloat f[4] = {};
    get_integeri_v(GL_VIEWPORT, index, v);
    get_floati_v(GL_VIEWPORT, index, f);
    std::printf("GL_VIEWPORT[%u]: %d %d %d %d / %.9g %.9g %.9g %.9g\n", index, v[0], v[1], v[2], v[3], f[0], f[1], f[2], f[3]);
    std::printf("glIsEnabledi(GL_SCISSOR_TEST, %u): %d\n", index, is_enabledi(GL_SCISSOR_TEST, index));
  }
  for (GLenum pname : {GL_IMAGE_BINDING_NAME, GL_IMAGE_BINDING_LEVEL, GL_IMAGE_BINDING_LAYERED, GL_IMAGE_BINDING_LAYER,
                       GL_IMAGE_BINDING_ACCESS, GL_IMAGE_BINDING_FORMAT})
    for (GLuint unit : {0u, 3u}) {
      GLint v = -1;
      get_integeri_v(pname, unit, &v);
      std::printf("glGetIntegeri_v(%#x, %u): %d\n", pname, unit, v);
    }
  print_texture_queries();
  print_buffer_queries();
  print_vertex_array_queries();
  print_framebuffer_queries();
  GLfloat light[4] = {};
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, light);
  std::printf("glGetLightfv(GL_LIGHT1, GL_DIFFUSE): %.9g %.9g %.9g %.9g\n", light[0], light[1], light[2], light[3]);
  GLint light_i[4] = {};
  glGetLightiv(GL_LIGHT1, GL_POSITION, light_i);
  std::printf("glGetLightiv(GL_LIGHT1, GL_POSITION): %d %d %d %d\n", light_i[0], light_i[1], light_i[2], light_i[3]);
  for (GLenum name : {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_SHADING_LANGUAGE_VERSION, GL_EXTENSIONS}) {
    const GLubyte* s = glGetString(name);
    std::printf("glGetString(%#x): %s\n", name, s ? reinterpret_cast<const char*>(s) : "(null)");
  }
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint k = 0; k < extensions; ++k) {
    const GLubyte* s = get_stringi(GL_EXTENSIONS, GLuint(k));
    std::printf("glGetStringi(GL_EXTENSIONS, %d): %s\n", k, s ? reinterpret_cast<const char*>(s) : "(null)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "state_queries");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "state_queries", window, error)) {
    std::fprintf(stderr, "state_queries: %s\n", error.c_str());
    return 1;
  }
  print_queries();  // the defaults
  set_state(window.width, window.height);
  print_queries();
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
