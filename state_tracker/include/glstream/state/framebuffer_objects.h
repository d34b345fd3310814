// Framebuffer and renderbuffer objects as the tracker keeps them: which names are
// objects (glIsFramebuffer, glIsRenderbuffer) and each framebuffer's default parameters
// (glFramebufferParameteri: ARB_framebuffer_no_attachments, MESA_framebuffer_flip_y).
// and each framebuffer's draw and read buffers (glDrawBuffer(s), glReadBuffer and the
// glNamedFramebuffer* forms: framebuffer_buffers.cpp, as Mesa 22.3's buffers.c).
// Each framebuffer's attachments (glFramebufferTexture*, glFramebufferRenderbuffer and
// the glNamedFramebuffer* forms: framebuffer_attachments.cpp) and renderbuffer storage
// (renderbuffer_storage.cpp). Validation is Mesa 22.3's fbobject.c.
#pragma once
#include <cstddef>
#include <cstdint>
#include <map>

#include "glstream/gl_api.h"

namespace gls::state {

// A pname with its name (the oracles and the coverage lists).
struct FramebufferParameterPname {
  GLenum pname;
  const char* name;
};

// Storage for a framebuffer's draw buffers: at least llvmpipe's GL_MAX_DRAW_BUFFERS
// (kMaxDrawBuffers; Limits::max_draw_buffers holds the run-time count).
constexpr int kFramebufferDrawBuffers = 8;

// Mesa's ColorDrawBuffer[] and ColorReadBuffer of one framebuffer: the enums as given
// (glDrawBuffer(GL_FRONT_AND_BACK) keeps GL_FRONT_AND_BACK); a framebuffer object's start
// as GL_COLOR_ATTACHMENT0 (the default framebuffer's: Context::window_buffers_).
struct FramebufferBuffers {
  GLenum draw[kFramebufferDrawBuffers] = {GL_COLOR_ATTACHMENT0};  // the others GL_NONE
  GLenum read = GL_COLOR_ATTACHMENT0;
  // False after a glPopAttrib restored them (Mesa's pop goes through glDrawBuffers/
  // glReadBuffer with the pushed values): left to GL until set again.
  bool draw_known = true, read_known = true;
  bool operator==(const FramebufferBuffers&) const = default;
};

// One attachment point as Mesa's gl_renderbuffer_attachment keeps it: the object's
// name and what glGetFramebufferAttachmentParameteriv answers.
struct FramebufferAttachment {
  GLenum type = GL_NONE;  // GL_NONE, GL_TEXTURE or GL_RENDERBUFFER
  GLuint name = 0;        // the texture's or renderbuffer's
  GLenum texture_target = 0;  // the attached texture's target (fixed at its first binding)
  GLint level = 0, face = 0, layer = 0;  // Mesa's TextureLevel, CubeMapFace, Zoffset
  GLboolean layered = GL_FALSE;
  // Mesa's att->Renderbuffer, by identity: the renderbuffer object's, or the wrapper Mesa
  // makes for a texture attachment (shared by depth and stencil when one texture image
  // is attached to both), which GL_DEPTH_STENCIL_ATTACHMENT queries compare.
  uint64_t image = 0;
  // The object was deleted while attached here (a framebuffer not bound then, which
  // keeps it): no later object of that name is the same one.
  bool deleted = false;
  bool operator==(const FramebufferAttachment&) const = default;
};
// Attachment points: GL_COLOR_ATTACHMENT0-7, then depth and stencil
// (GL_DEPTH_STENCIL_ATTACHMENT sets both).
constexpr int kFramebufferColorAttachments = 8;
constexpr int kDepthAttachmentPoint = kFramebufferColorAttachments, kStencilAttachmentPoint = kDepthAttachmentPoint + 1;
constexpr int kAttachmentPoints = kStencilAttachmentPoint + 1;

struct FramebufferObject {
  FramebufferBuffers buffers;
  FramebufferAttachment attachments[kAttachmentPoints];
  // Changed by an attachment call the tracker could not follow exactly (an opaque texture's
  // levels, a renderbuffer of unknown format): attachment queries go to GL.
  bool attachments_unknown = false;
  GLint default_width = 0, default_height = 0, default_layers = 0, default_samples = 0;
  GLint default_fixed_sample_locations = 0;  // the low 8 bits of the value given (Mesa's GLboolean)
  GLint flip_y = 0;
  bool operator==(const FramebufferObject&) const = default;
};

// A renderbuffer's storage as Mesa 22.3 keeps it (fbobject.c, st_cb_fbo.c): the size and
// internal format as given, the sample count; a new object's is 0 x 0, GL_RGBA, 0.
// Opaque: storage the tracker cannot follow (a format outside kRenderbufferFormats, a
// multisample count llvmpipe may round, a size that may not fit in memory): its
// queries go to GL until a storage call the tracker follows.
struct RenderbufferObject {
  GLint width = 0, height = 0, samples = 0;
  GLenum internal_format = GL_RGBA;
  bool opaque = false;
  // Mesa's rb->Format: none until a storage call changed the storage (one giving a new
  // object GL_RGBA 0 x 0 changes nothing), unknown after storage the tracker did not follow.
  enum class Format : uint8_t { none, chosen, unknown } format = Format::none;
  uint64_t identity = 0;  // FramebufferAttachment::image of this object
  bool operator==(const RenderbufferObject&) const = default;
};

// The internal formats whose renderbuffer storage the tracker follows (Mesa's
// _mesa_base_fbo_format accepts each in the compatibility profile on llvmpipe; the random
// oracle checks); glGet{,Named}RenderbufferParameteriv's answered pnames.
extern const GLenum kRenderbufferFormats[];
extern const size_t kRenderbufferFormatCount;
extern const FramebufferParameterPname kRenderbufferParameterPnames[];
extern const size_t kRenderbufferParameterPnameCount;

// Mesa keeps both kinds per share group; a name glGen* returned is no object until its
// first binding (Mesa's dummy objects), glCreate* makes objects at once.
class FramebufferObjects {
 public:
  FramebufferObject* framebuffer(GLuint name) {
    auto it = framebuffers_.find(name);
    return it == framebuffers_.end() ? nullptr : &it->second;
  }
  const FramebufferObject* framebuffer(GLuint name) const {
    return const_cast<FramebufferObjects*>(this)->framebuffer(name);
  }
  FramebufferObject& create_framebuffer(GLuint name) { return framebuffers_[name]; }
  void erase_framebuffer(GLuint name) { framebuffers_.erase(name); }
  bool renderbuffer(GLuint name) const { return renderbuffers_.count(name) != 0; }
  RenderbufferObject* renderbuffer_object(GLuint name) {
    auto it = renderbuffers_.find(name);
    return it == renderbuffers_.end() ? nullptr : &it->second;
  }
  void create_renderbuffer(GLuint name) {
    if (auto [it, made] = renderbuffers_.try_emplace(name); made) it->second.identity = new_identity();
  }
  // A new attachment image identity (FramebufferAttachment::image).
  uint64_t new_identity() { return ++identities_; }
  std::map<GLuint, FramebufferObject>& all_framebuffers() { return framebuffers_; }
  void erase_renderbuffer(GLuint name) { renderbuffers_.erase(name); }

 private:
  std::map<GLuint, FramebufferObject> framebuffers_;
  std::map<GLuint, RenderbufferObject> renderbuffers_;
  uint64_t identities_ = 0;
};

// The glGet{,Named}FramebufferParameteriv pnames answered (the oracles and the coverage
// list); the others (GL_SAMPLES, GL_DOUBLEBUFFER... of the attachments or the visual) go
// to GL.
extern const FramebufferParameterPname kFramebufferParameterPnames[];
extern const size_t kFramebufferParameterPnameCount;
// The glGet*v pnames of the bound framebuffers' draw and read buffers (GL_DRAW_BUFFER,
// GL_DRAW_BUFFER0-7, GL_READ_BUFFER), answered locally (framebuffer_buffers.cpp).
extern const FramebufferParameterPname kFramebufferBufferPnames[];
extern const size_t kFramebufferBufferPnameCount;
// The glGet{,Named}FramebufferAttachmentParameteriv pnames (framebuffer_attachments.cpp):
// the first kFramebufferAttachmentObjectPnameCount (type, name, level, cube map face,
// layer, layered) answered for every attachment of a framebuffer object; the
// format-dependent ones after them (COLOR_ENCODING, COMPONENT_TYPE, *_SIZE) only for
// their errors (a GL_NONE attachment, GL_DEPTH_STENCIL_ATTACHMENT), else GL's.
extern const FramebufferParameterPname kFramebufferAttachmentPnames[];
extern const size_t kFramebufferAttachmentPnameCount;
extern const size_t kFramebufferAttachmentObjectPnameCount;

}  // namespace gls::state
