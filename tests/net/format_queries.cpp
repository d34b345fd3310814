// format_queries: makes texture images (1D, 2D, 3D, 2D array, rectangle, cube faces; the
// glTexImage formats and the glTexStorage formats the state tracker follows, unsized
// ones with several formats and types, integer, sRGB, float, levels 0 and 1, a level of
// the internal format of the level below but another format/type, a level without image,
// the default texture) and renderbuffers (every followed format, one never given
// storage), and prints every format pname (component sizes and types) of each with
// glGetTexLevelParameter{iv,fv}, glGetTextureLevelParameter{iv,fv},
// glGet{,Named}RenderbufferParameteriv, and the default framebuffer's values through
// glGet{Integer,Boolean,Float}v (the pnames a visual decides printed as "glx" where GL
// agrees with glXGetConfig of the window's visual: the interposer's visuals are not
// Mesa's), one line per object; then framebuffer objects' attachments (renderbuffers of
// every followed format at colour, depth, stencil and depth-stencil points, texture
// images of many formats at levels 0 and 1, cube faces, 3D and array layers, layered, a
// level given a new format while attached, an object bound for reading only) through
// glGet{,Named}FramebufferAttachmentParameteriv of the sizes, component type and colour
// encoding (one key per image key and attachment class). The oracle of
// net.send_answers_format_queries_locally (tests/net/net-scenario format-queries):
// - `--local` asks only what the send SPU's format cache answers: through
//   configs/send.toml the lines equal native ones and the SPU made exactly one round
//   trip per format key (the last line says how many: the app counts the keys it made);
// - without it also formats and objects the tracker does not follow (depth, stencil,
//   compressed, shared-exponent and multisample images, a bound framebuffer object),
//   errors (bad levels, targets, names, no renderbuffer bound; GL_NONE attachments, a bad
//   point), multisample and depth-texture attachments, an object bound to no target, the
//   colour-read format and type of read attachments, and glGetError after
//   each line: equal to native line for line.
#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                          \
  X(PFNGLTEXIMAGE3DPROC, glTexImage3D)                                        \
  X(PFNGLTEXSTORAGE2DPROC, glTexStorage2D)                                    \
  X(PFNGLTEXSTORAGE3DPROC, glTexStorage3D)                                    \
  X(PFNGLCOMPRESSEDTEXIMAGE2DPROC, glCompressedTexImage2D)                    \
  X(PFNGLGETTEXTURELEVELPARAMETERIVPROC, glGetTextureLevelParameteriv)        \
  X(PFNGLGETTEXTURELEVELPARAMETERFVPROC, glGetTextureLevelParameterfv)        \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                            \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                            \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                      \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
  X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, glGetRenderbufferParameteriv)        \
  X(PFNGLGETNAMEDRENDERBUFFERPARAMETERIVPROC, glGetNamedRenderbufferParameteriv) \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                              \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                              \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)              \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)                    \
  X(PFNGLFRAMEBUFFERTEXTURELAYERPROC, glFramebufferTextureLayer)              \
  X(PFNGLFRAMEBUFFERTEXTUREPROC, glFramebufferTexture)                        \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)                      \
  X(PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC, glGetFramebufferAttachmentParameteriv) \
  X(PFNGLGETNAMEDFRAMEBUFFERATTACHMENTPARAMETERIVPROC, glGetNamedFramebufferAttachmentParameteriv)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;
bool local_only = false;  // --local: only what the format cache answers
// The format keys made (what Mesa's choice depends on): one round trip each with --local.
std::set<std::tuple<GLenum, GLenum, GLenum, GLenum, GLenum>> keys;
// The attachment keys made: the attached image's (target, internal format, format, type)
// and the attachment class (color, depth, stencil): one round trip each with --local.
std::set<std::tuple<GLenum, GLenum, GLenum, GLenum, GLenum>> attachment_keys;

struct Pname {
  GLenum pname;
  const char* name;
};
#define P(name) {name, #name}
const Pname kTexturePnames[] = {
    P(GL_TEXTURE_RED_SIZE),       P(GL_TEXTURE_GREEN_SIZE),     P(GL_TEXTURE_BLUE_SIZE),  P(GL_TEXTURE_ALPHA_SIZE),
    P(GL_TEXTURE_LUMINANCE_SIZE), P(GL_TEXTURE_INTENSITY_SIZE), P(GL_TEXTURE_DEPTH_SIZE), P(GL_TEXTURE_STENCIL_SIZE),
    P(GL_TEXTURE_SHARED_SIZE),    P(GL_TEXTURE_RED_TYPE),       P(GL_TEXTURE_GREEN_TYPE), P(GL_TEXTURE_BLUE_TYPE),
    P(GL_TEXTURE_ALPHA_TYPE),     P(GL_TEXTURE_LUMINANCE_TYPE), P(GL_TEXTURE_INTENSITY_TYPE), P(GL_TEXTURE_DEPTH_TYPE),
};
const Pname kRenderbufferPnames[] = {
    P(GL_RENDERBUFFER_RED_SIZE),   P(GL_RENDERBUFFER_GREEN_SIZE), P(GL_RENDERBUFFER_BLUE_SIZE),
    P(GL_RENDERBUFFER_ALPHA_SIZE), P(GL_RENDERBUFFER_DEPTH_SIZE), P(GL_RENDERBUFFER_STENCIL_SIZE),
};
const Pname kFramebufferPnames[] = {
    P(GL_RED_BITS),        P(GL_GREEN_BITS),       P(GL_BLUE_BITS),        P(GL_ALPHA_BITS),       P(GL_DEPTH_BITS),
    P(GL_STENCIL_BITS),    P(GL_ACCUM_RED_BITS),   P(GL_ACCUM_GREEN_BITS), P(GL_ACCUM_BLUE_BITS),  P(GL_ACCUM_ALPHA_BITS),
    P(GL_INDEX_BITS),      P(GL_SAMPLES),          P(GL_SAMPLE_BUFFERS),   P(GL_DOUBLEBUFFER),     P(GL_STEREO),
    P(GL_AUX_BUFFERS),     P(GL_RGBA_MODE),        P(GL_INDEX_MODE),
};
const Pname kAttachmentPnames[] = {
    P(GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE),       P(GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE),
    P(GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE),      P(GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE),
    P(GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),     P(GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE),
    P(GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE), P(GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING),
};
#undef P

void print_error() {
  if (!local_only) std::printf("  glGetError: 0x%x\n", glGetError());
}

// Every texture pname of one level through the four query forms, on one line.
void print_level(const char* what, GLenum target, GLuint texture, GLint level) {
  std::printf("%s, level %d:", what, level);
  for (const Pname& p : kTexturePnames) {
    GLint iv = -7, dsa_iv = -7;
    GLfloat fv = -7.0f, dsa_fv = -7.0f;
    glGetTexLevelParameteriv(target, level, p.pname, &iv);
    glGetTexLevelParameterfv(target, level, p.pname, &fv);
    if (texture) {
      gl.glGetTextureLevelParameteriv(texture, level, p.pname, &dsa_iv);
      gl.glGetTextureLevelParameterfv(texture, level, p.pname, &dsa_fv);
    }
    std::printf(" %s=%d/%g/%d/%g", p.name + 11, iv, double(fv), dsa_iv, double(dsa_fv));
  }
  std::printf("\n");
  print_error();
}

GLenum object_target(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z ? GL_TEXTURE_CUBE_MAP
                                                                                                : target;
}

// A texture of `target` with one image per level (each the same internal format, format
// and type), bound, its levels printed; the key counted once per distinct key.
GLuint image(GLenum target, GLenum internal, GLenum format, GLenum type, GLsizei size, int levels, const char* what) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(object_target(target), t);
  const GLenum face = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_NEGATIVE_Z : target;
  for (int level = 0; level < levels; ++level) {
    const GLsizei s = std::max(1, size >> level);
    if (target == GL_TEXTURE_1D) glTexImage1D(target, level, GLint(internal), s, 0, format, type, nullptr);
    else if (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY)
      gl.glTexImage3D(target, level, GLint(internal), s, s, target == GL_TEXTURE_3D ? s : 3, 0, format, type, nullptr);
    else glTexImage2D(face, level, GLint(internal), s, s, 0, format, type, nullptr);
  }
  keys.insert({GL_TEXTURE, object_target(target), internal, format, type});
  char line[160];
  for (int level = 0; level < levels; ++level) {
    std::snprintf(line, sizeof line, "%s 0x%x 0x%x/0x%x/0x%x %d", what, target, internal, format, type, size);
    print_level(line, face, t, level);
  }
  return t;
}

GLuint storage(GLenum target, GLenum internal, GLsizei size, int levels) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(target, t);
  if (target == GL_TEXTURE_2D_ARRAY) gl.glTexStorage3D(target, levels, internal, size, size, 4);
  else gl.glTexStorage2D(target, levels, internal, size, size);
  keys.insert({GL_TEXTURE, target, internal, 0, 0});
  char line[160];
  std::snprintf(line, sizeof line, "storage 0x%x 0x%x %d", target, internal, size);
  const GLenum face = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_Y : target;
  for (int level = 0; level < levels; ++level) print_level(line, face, t, level);
  return t;
}

void print_renderbuffer(const char* what, GLuint rb) {
  std::printf("renderbuffer %s:", what);
  for (const Pname& p : kRenderbufferPnames) {
    GLint bound = -7, named = -7;
    gl.glGetRenderbufferParameteriv(GL_RENDERBUFFER, p.pname, &bound);
    if (rb) gl.glGetNamedRenderbufferParameteriv(rb, p.pname, &named);
    std::printf(" %s=%d/%d", p.name + 16, bound, named);
  }
  std::printf("\n");
  print_error();
}

GLuint renderbuffer(GLenum internal, GLsizei width, GLsizei height) {
  GLuint rb = 0;
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, internal, width, height);
  keys.insert({GL_RENDERBUFFER, GL_RENDERBUFFER, internal, 0, 0});
  char line[80];
  std::snprintf(line, sizeof line, "0x%x %dx%d", internal, width, height);
  print_renderbuffer(line, rb);
  return rb;
}

// What the application's GLX says of its visual (glXGetConfig of the visual
// create_legacy_window chose, chosen again the same way) for the pnames a visual decides;
// -1 for the others. Through glstream the visual is the interposer's (its configs all
// have alpha), natively Mesa's: these pnames are printed as "glx" where GL agrees with
// GLX, so the lines compare GL's consistency with the visual, not two visuals.
Display* display = nullptr;
int glx_value(GLenum pname) {
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                      GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, None};
  static XVisualInfo* visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  int attribute = 0;
  switch (pname) {
    case GL_RED_BITS: attribute = GLX_RED_SIZE; break;
    case GL_GREEN_BITS: attribute = GLX_GREEN_SIZE; break;
    case GL_BLUE_BITS: attribute = GLX_BLUE_SIZE; break;
    case GL_ALPHA_BITS: attribute = GLX_ALPHA_SIZE; break;
    case GL_DEPTH_BITS: attribute = GLX_DEPTH_SIZE; break;
    case GL_STENCIL_BITS: attribute = GLX_STENCIL_SIZE; break;
    case GL_DOUBLEBUFFER: attribute = GLX_DOUBLEBUFFER; break;
    case GL_SAMPLES: attribute = GLX_SAMPLES; break;
    case GL_SAMPLE_BUFFERS: attribute = GLX_SAMPLE_BUFFERS; break;
    default: return -1;
  }
  int value = -1;
  if (!visual || glXGetConfig(display, visual, attribute, &value) != 0) return -2;  // (printed: differs)
  return value;
}

void print_framebuffer(const char* what, bool default_framebuffer) {
  std::printf("framebuffer %s:", what);
  for (const Pname& p : kFramebufferPnames) {
    GLint i = -7;
    GLboolean b = 7;
    GLfloat f = -7.0f;
    glGetIntegerv(p.pname, &i);
    glGetBooleanv(p.pname, &b);
    glGetFloatv(p.pname, &f);
    const int glx = default_framebuffer ? glx_value(p.pname) : -1;
    if (glx >= 0 && i == glx && int(b) == (glx != 0) && f == GLfloat(glx)) std::printf(" %s=glx", p.name + 3);
    else std::printf(" %s=%d/%d/%g", p.name + 3, i, int(b), double(f));
  }
  std::printf("\n");
  print_error();
}

struct Format {
  GLenum internal, format, type;
};
// The glTexImage triples the state tracker follows (texture_levels.cpp's kTexImageFormats).
const Format kImageFormats[] = {
    {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE},          {GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE},            {GL_RGB, GL_RGB, GL_UNSIGNED_BYTE},
    {GL_R8, GL_RED, GL_UNSIGNED_BYTE},              {GL_RG8, GL_RG, GL_UNSIGNED_BYTE},
    {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT},           {GL_RGBA32F, GL_RGBA, GL_FLOAT},
    {GL_R32F, GL_RED, GL_FLOAT},                    {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGBA8UI, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE}, {GL_RGBA, GL_BGRA, GL_UNSIGNED_BYTE},
    {GL_RGBA8, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV}, {GL_LUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE}};
const GLenum kStorageFormats[] = {GL_RGBA8,   GL_RGB8,          GL_R8,   GL_RG8,    GL_RGBA16F,
                                  GL_RGBA32F, GL_SRGB8_ALPHA8, GL_R32F, GL_RGBA8UI};
const GLenum kRenderbufferFormats[] = {
    GL_RGBA, GL_RGB, GL_RGBA8, GL_RGB8, GL_RGBA4, GL_RGB5_A1, GL_RGB565, GL_RGB10_A2, GL_RGBA16F, GL_RGBA32F,
    GL_R8, GL_RG8, GL_R16F, GL_R32F, GL_R11F_G11F_B10F, GL_SRGB8_ALPHA8, GL_RGBA8UI, GL_RGBA16I, GL_R32UI,
    GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32F,
    GL_DEPTH_STENCIL, GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_STENCIL_INDEX8,
};

void textures() {
  for (const Format& f : kImageFormats) {
    // The same key twice (another size, other levels): the second from the cache.
    image(GL_TEXTURE_2D, f.internal, f.format, f.type, 8, 2, "2D");
    image(GL_TEXTURE_2D, f.internal, f.format, f.type, 32, 1, "2D again");
    image(GL_TEXTURE_1D, f.internal, f.format, f.type, 16, 1, "1D");
    image(GL_TEXTURE_CUBE_MAP, f.internal, f.format, f.type, 8, 2, "cube");
  }
  for (const Format& f : {kImageFormats[0], kImageFormats[1], kImageFormats[11], kImageFormats[10]}) {
    image(GL_TEXTURE_3D, f.internal, f.format, f.type, 4, 2, "3D");
    image(GL_TEXTURE_2D_ARRAY, f.internal, f.format, f.type, 4, 1, "2D array");
    image(GL_TEXTURE_RECTANGLE, f.internal, f.format, f.type, 16, 1, "rectangle");
  }
  // Level 1 of level 0's unsized internal format with another format: Mesa gives it level
  // 0's format, so its key is level 0's (no new key).
  GLuint t = image(GL_TEXTURE_2D, GL_RGBA, GL_BGRA, GL_UNSIGNED_BYTE, 8, 1, "2D, then level 1 RGBA from RGBA");
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  print_level("  its level 1", GL_TEXTURE_2D, t, 1);
  // Level 2 without image (Mesa's zeros), level 0 again after another internal format.
  print_level("  its level 2 (no image)", GL_TEXTURE_2D, t, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  keys.insert({GL_TEXTURE, GL_TEXTURE_2D, GL_RGB, GL_RGB, GL_UNSIGNED_BYTE});
  print_level("  its level 0 as RGB", GL_TEXTURE_2D, t, 0);
  print_level("  its level 1 again", GL_TEXTURE_2D, t, 1);
  // The default texture.
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  print_level("default 2D texture RGBA8", GL_TEXTURE_2D, 0, 0);
  for (GLenum f : kStorageFormats) storage(GL_TEXTURE_2D, f, 8, 2);
  storage(GL_TEXTURE_2D_ARRAY, GL_RGBA8, 8, 1);
  storage(GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 8, 1);
  storage(GL_TEXTURE_2D, GL_RGBA8, 64, 3);  // a key seen
}

void renderbuffers() {
  GLuint none = 0;
  gl.glGenRenderbuffers(1, &none);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, none);
  print_renderbuffer("never given storage", none);
  for (GLenum f : kRenderbufferFormats) renderbuffer(f, 16, 8);
  renderbuffer(GL_RGBA8, 3, 5);
  renderbuffer(GL_DEPTH24_STENCIL8, 64, 64);
  renderbuffer(GL_RGB565, 0, 0);  // (Mesa chooses the format at a size of 0 too)
}

// The attachment class of a key (Mesa's COMPONENT_TYPE of a depth-stencil format
// depends on the point; GL_DEPTH_STENCIL_ATTACHMENT's sizes are the depth point's).
GLenum key_point(GLenum attachment) {
  if (attachment == GL_DEPTH_ATTACHMENT || attachment == GL_DEPTH_STENCIL_ATTACHMENT) return GL_DEPTH_ATTACHMENT;
  if (attachment == GL_STENCIL_ATTACHMENT) return GL_STENCIL_ATTACHMENT;
  return GL_COLOR_ATTACHMENT0;
}

// Every attachment format pname of `attachment` of `fbo` (bound for reading, and for
// drawing where `draw_bound`) through glGetFramebufferAttachmentParameteriv of each bound
// target and glGetNamedFramebufferAttachmentParameteriv, on one line.
void print_attachment(const char* what, GLuint fbo, GLenum attachment, bool draw_bound = true) {
  std::printf("attachment %s 0x%x:", what, attachment);
  for (const Pname& p : kAttachmentPnames) {
    GLint draw = -7, read = -7, named = -7;
    if (draw_bound) gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, p.pname, &draw);
    gl.glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, attachment, p.pname, &read);
    gl.glGetNamedFramebufferAttachmentParameteriv(fbo, attachment, p.pname, &named);
    std::printf(" %s=%d/%d/%d", p.name + 26, draw, read, named);
  }
  std::printf("\n");
  print_error();
}

// A texture of `target` with images at `levels` levels (every face of a cube map), not
// queried (no level key fetched).
GLuint attachable_texture(GLenum target, GLenum internal, GLenum format, GLenum type, GLsizei size, int levels) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(target, t);
  for (int level = 0; level < levels; ++level) {
    const GLsizei s = std::max(1, size >> level);
    if (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY)
      gl.glTexImage3D(target, level, GLint(internal), s, s, target == GL_TEXTURE_3D ? s : 4, 0, format, type, nullptr);
    else if (target == GL_TEXTURE_CUBE_MAP)
      for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; ++face)
        glTexImage2D(face, level, GLint(internal), s, s, 0, format, type, nullptr);
    else glTexImage2D(target, level, GLint(internal), s, s, 0, format, type, nullptr);
  }
  glBindTexture(target, 0);
  return t;
}

// Attaches level `level` (layer or cube face `layer`) of `t` at `attachment` of the bound
// framebuffer, prints it and counts its key.
void texture_attachment(GLuint fbo, GLenum attachment, GLenum target, GLuint t, const Format& f, int level, int layer,
                        const char* what) {
  if (target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY)
    gl.glFramebufferTextureLayer(GL_FRAMEBUFFER, attachment, t, level, layer);
  else if (target == GL_TEXTURE_CUBE_MAP)
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_CUBE_MAP_POSITIVE_X + GLenum(layer), t, level);
  else gl.glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, target, t, level);
  attachment_keys.insert({target, f.internal, f.format, f.type, key_point(attachment)});
  char line[160];
  std::snprintf(line, sizeof line, "%s 0x%x 0x%x/0x%x/0x%x level %d layer %d", what, target, f.internal, f.format,
                f.type, level, layer);
  print_attachment(line, fbo, attachment);
}

// Renderbuffers of every followed format and texture images (sized, unsized, sRGB,
// integer, float, luminance; glTexImage and glTexStorage; levels 0 and 1, cube faces,
// 3D and array layers, a layered attachment) attached to a framebuffer object.
void attachments() {
  GLuint fbo = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  int k = 0;
  for (GLenum f : kRenderbufferFormats) {
    GLuint rb = 0;
    gl.glGenRenderbuffers(1, &rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, f, 8, 8);
    const bool depth = f == GL_DEPTH_COMPONENT || f == GL_DEPTH_COMPONENT16 || f == GL_DEPTH_COMPONENT24 ||
                       f == GL_DEPTH_COMPONENT32 || f == GL_DEPTH_COMPONENT32F;
    const bool depth_stencil = f == GL_DEPTH_STENCIL || f == GL_DEPTH24_STENCIL8 || f == GL_DEPTH32F_STENCIL8;
    const GLenum point = depth           ? GL_DEPTH_ATTACHMENT
                         : depth_stencil ? GL_DEPTH_STENCIL_ATTACHMENT
                         : f == GL_STENCIL_INDEX8 ? GL_STENCIL_ATTACHMENT
                                                  : GL_COLOR_ATTACHMENT0 + GLenum(k++ % 4);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER, rb);
    char line[80];
    std::snprintf(line, sizeof line, "renderbuffer 0x%x", f);
    if (depth_stencil) {
      for (GLenum a : {GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT}) {
        attachment_keys.insert({GL_RENDERBUFFER, f, 0, 0, key_point(a)});
        print_attachment(line, fbo, a);
      }
    } else {
      attachment_keys.insert({GL_RENDERBUFFER, f, 0, 0, key_point(point)});
      print_attachment(line, fbo, point);
    }
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER, 0);
  }
  for (const Format& f : kImageFormats) {
    const GLuint t = attachable_texture(GL_TEXTURE_2D, f.internal, f.format, f.type, 8, 2);
    texture_attachment(fbo, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t, f, 0, 0, "2D");
    texture_attachment(fbo, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t, f, 1, 0, "2D");
    texture_attachment(fbo, GL_COLOR_ATTACHMENT6, GL_TEXTURE_2D, t, f, 1, 0, "2D at another point");
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT6, GL_TEXTURE_2D, 0, 0);
  }
  for (GLenum internal : kStorageFormats) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    gl.glTexStorage2D(GL_TEXTURE_2D, 2, internal, 8, 8);
    texture_attachment(fbo, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t, {internal, 0, 0}, 1, 0, "storage 2D");
  }
  const Format rgba8 = kImageFormats[0], rgba = kImageFormats[1], rgba8ui = kImageFormats[10], bgra = kImageFormats[11];
  const GLuint cube = attachable_texture(GL_TEXTURE_CUBE_MAP, rgba8.internal, rgba8.format, rgba8.type, 8, 2);
  texture_attachment(fbo, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP, cube, rgba8, 1, 3, "cube");
  texture_attachment(fbo, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP, cube, rgba8, 0, 5, "cube");
  const GLuint volume = attachable_texture(GL_TEXTURE_3D, rgba.internal, rgba.format, rgba.type, 4, 2);
  texture_attachment(fbo, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, volume, rgba, 0, 2, "3D");
  texture_attachment(fbo, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, volume, rgba, 1, 1, "3D");
  const GLuint array = attachable_texture(GL_TEXTURE_2D_ARRAY, rgba8ui.internal, rgba8ui.format, rgba8ui.type, 4, 1);
  texture_attachment(fbo, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_ARRAY, array, rgba8ui, 0, 3, "2D array");
  gl.glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, array, 0);  // layered
  print_attachment("layered 2D array", fbo, GL_COLOR_ATTACHMENT3);
  const GLuint rectangle = attachable_texture(GL_TEXTURE_RECTANGLE, bgra.internal, bgra.format, bgra.type, 8, 1);
  texture_attachment(fbo, GL_COLOR_ATTACHMENT4, GL_TEXTURE_RECTANGLE, rectangle, bgra, 0, 0, "rectangle");
  // An attached level given another format: the attachment's facts follow the image.
  const GLuint t = attachable_texture(GL_TEXTURE_2D, rgba8.internal, rgba8.format, rgba8.type, 8, 1);
  texture_attachment(fbo, GL_COLOR_ATTACHMENT5, GL_TEXTURE_2D, t, rgba8, 0, 0, "2D before a new image");
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 8, 8, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
  attachment_keys.insert({GL_TEXTURE_2D, GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, GL_COLOR_ATTACHMENT0});
  print_attachment("the same level as RGBA16F", fbo, GL_COLOR_ATTACHMENT5);
  // Bound for reading only (the named query goes to the read target).
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  print_attachment("read-bound", fbo, GL_COLOR_ATTACHMENT5, false);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Attachments the tracker leaves to GL or answers as errors, and the colour-read format
// and type (GL's) of framebuffer objects' read buffers.
void beyond_the_attachment_cache() {
  GLuint fbo = 0, other = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glGenFramebuffers(1, &other);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, other);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  print_attachment("none", fbo, GL_COLOR_ATTACHMENT7);
  print_attachment("bad point", fbo, GL_BACK);
  GLuint ms = 0, rb = 0;
  gl.glGenRenderbuffers(1, &ms);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, ms);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms);
  print_attachment("multisample RGBA8", fbo, GL_COLOR_ATTACHMENT0);
  const GLuint depth = attachable_texture(GL_TEXTURE_2D, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 8, 1);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  print_attachment("depth texture (not followed)", fbo, GL_DEPTH_ATTACHMENT);
  print_attachment("depth texture, depth-stencil point", fbo, GL_DEPTH_STENCIL_ATTACHMENT);
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGB565, 8, 8);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb);
  print_attachment("RGB565 renderbuffer", fbo, GL_COLOR_ATTACHMENT1);
  gl.glDeleteRenderbuffers(1, &rb);  // (detached from the bound framebuffer)
  print_attachment("its renderbuffer deleted", fbo, GL_COLOR_ATTACHMENT1);
  // An object bound to no target, queried by name.
  gl.glBindFramebuffer(GL_FRAMEBUFFER, other);
  const GLuint t = attachable_texture(GL_TEXTURE_2D, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 8, 1);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::printf("unbound object by name:");
  for (const Pname& p : kAttachmentPnames) {
    GLint v = -7;
    gl.glGetNamedFramebufferAttachmentParameteriv(other, GL_COLOR_ATTACHMENT0, p.pname, &v);
    std::printf(" %d", v);
  }
  std::printf("\n");
  print_error();
  // GL_IMPLEMENTATION_COLOR_READ_FORMAT/TYPE of one read attachment per format (left to GL:
  // they depend on the framebuffer's completeness too).
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
  for (const Format& f : kImageFormats) {
    const GLuint c = attachable_texture(GL_TEXTURE_2D, f.internal, f.format, f.type, 8, 1);
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c, 0);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    GLint format = -7, type = -7;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &format);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &type);
    std::printf("color read of 0x%x/0x%x/0x%x: 0x%x 0x%x\n", f.internal, f.format, f.type, format, type);
    print_error();
  }
  glReadBuffer(GL_NONE);
  GLint format = -7;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &format);
  std::printf("color read without a read buffer: 0x%x\n", format);
  print_error();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Formats, objects and errors the tracker leaves to GL or answers as errors.
void beyond_the_cache() {
  const Format others[] = {{GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT},
                           {GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8},
                           {GL_RGB9_E5, GL_RGB, GL_FLOAT},
                           {GL_RGBA16I, GL_RGBA_INTEGER, GL_SHORT},
                           {GL_INTENSITY8, GL_LUMINANCE, GL_UNSIGNED_BYTE},
                           {GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1},
                           {GL_SRGB8, GL_RGB, GL_UNSIGNED_BYTE}};
  for (const Format& f : others) image(GL_TEXTURE_2D, f.internal, f.format, f.type, 8, 1, "not followed");
  // A compressed image (S3TC where the GL has it; an error otherwise, also GL's).
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  const std::vector<unsigned char> blocks(8 * 4, 0);
  gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, 8, 0, GLsizei(blocks.size()),
                            blocks.data());
  print_error();
  print_level("compressed DXT1", GL_TEXTURE_2D, t, 0);
  // Errors: levels, targets, names.
  print_level("bad level -1", GL_TEXTURE_2D, t, -1);
  // (Not level 40: Mesa's fv forms convert an integer its level error leaves unset there,
  // natively and on the server alike, so the value is whatever the stack held.)
  print_level("bad target GL_FRONT", GL_FRONT, 0, 0);
  print_level("proxy", GL_PROXY_TEXTURE_2D, 0, 0);
  std::printf("name 4242:");
  for (const Pname& p : kTexturePnames) {
    GLint v = -7;
    gl.glGetTextureLevelParameteriv(4242, 0, p.pname, &v);
    std::printf(" %d", v);
  }
  std::printf("\n");
  print_error();
  GLuint ms = 0;
  gl.glGenRenderbuffers(1, &ms);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, ms);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
  print_renderbuffer("multisample RGBA8", ms);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
  print_renderbuffer("none bound", 0);
  std::printf("renderbuffer name 4242:");
  for (const Pname& p : kRenderbufferPnames) {
    GLint v = -7;
    gl.glGetNamedRenderbufferParameteriv(4242, p.pname, &v);
    std::printf(" %d", v);
  }
  std::printf("\n");
  print_error();
  // A framebuffer object bound for drawing: its values are its attachments'.
  GLuint fbo = 0, color = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glGenRenderbuffers(1, &color);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, color);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA4, 8, 8);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  print_framebuffer("object with an RGBA4 color attachment", false);
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  print_framebuffer("default for drawing, the object for reading", true);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  beyond_the_attachment_cache();
}

}  // namespace

int main(int argc, char** argv) {
  local_only = apps::take_flag(argc, argv, "--local");
  apps::Options options = apps::parse_options(argc, argv, "format_queries");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "format_queries", window, error)) {
    std::fprintf(stderr, "format_queries: %s\n", error.c_str());
    return 1;
  }
  gl.load();
  display = window.display;
  print_framebuffer("default", true);  // the first query of the drawable: one round trip
  textures();
  renderbuffers();
  print_framebuffer("default again", true);
  attachments();
  if (!local_only) beyond_the_cache();
  std::printf("format keys made: %zu (and the default framebuffer)\n", keys.size() + attachment_keys.size());
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
