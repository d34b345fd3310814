// Framebuffer attachments (glFramebufferTexture{,1D,2D,3D,Layer}, glFramebufferRenderbuffer,
// glNamedFramebufferTexture{,Layer}, glNamedFramebufferRenderbuffer) and
// glGet{,Named}FramebufferAttachmentParameteriv, validated in the order Mesa 22.3's
// fbobject.c checks them (framebuffer_texture_with_dims, frame_buffer_texture,
// framebuffer_renderbuffer) for llvmpipe's compatibility profile (geometry shaders,
// texture arrays, multisample and rectangle textures; no GLES rules). The texture's
// target is the tracker's (texture_objects.cpp); where the tracker cannot know what GL
// decides (an opaque texture's levels, a renderbuffer of unknown format), the framebuffer's
// attachments are left to GL.
#include "glstream/state/context.h"

namespace gls::state {

const FramebufferParameterPname kFramebufferAttachmentPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),     GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL),   GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER),   GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_LAYERED),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING),  GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE),        GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE),       GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE),
    GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),      GLS_PNAME(GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE),
#undef GLS_PNAME
};
const size_t kFramebufferAttachmentPnameCount = std::size(kFramebufferAttachmentPnames);
const size_t kFramebufferAttachmentObjectPnameCount = 6;

namespace {

constexpr int kLevelBad = 0, kLevelOk = 1, kLevelUnknown = 2;

bool depth_stencil_format(GLenum internal_format) {
  return internal_format == GL_DEPTH_STENCIL || internal_format == GL_DEPTH24_STENCIL8 ||
         internal_format == GL_DEPTH32F_STENCIL8;
}

// Mesa's check_textarget: GL_INVALID_ENUM for a textarget that is none, GL_INVALID_OPERATION
// for one of another dimension or another texture's; GL_NO_ERROR if it fits.
GLenum textarget_error(int dims, GLenum target, GLenum textarget) {
  bool bad;
  switch (textarget) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_1D_ARRAY: bad = dims != 1; break;
    case GL_TEXTURE_2D:
    case GL_TEXTURE_2D_ARRAY:
    case GL_TEXTURE_2D_MULTISAMPLE:
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
    case GL_TEXTURE_RECTANGLE: bad = dims != 2; break;
    case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_CUBE_MAP_ARRAY: bad = true; break;
    case GL_TEXTURE_3D: bad = dims != 3; break;
    default:
      if (!is_cube_face(textarget)) return GL_INVALID_ENUM;
      bad = dims != 2;
  }
  if (bad) return GL_INVALID_OPERATION;
  const bool mismatched = target == GL_TEXTURE_CUBE_MAP ? !is_cube_face(textarget) : target != textarget;
  return mismatched ? GL_INVALID_OPERATION : GL_NO_ERROR;
}

}  // namespace

// Mesa's _mesa_get_and_validate_attachment (get_attachment for a framebuffer object);
// nullptr with the error recorded. `fb` nullptr: the default framebuffer.
FramebufferAttachment* Context::attachment_point(FramebufferObject* fb, GLenum attachment) {
  if (!fb) {
    error(GL_INVALID_OPERATION);  // the window-system framebuffer is immutable
    return nullptr;
  }
  if (attachment >= GL_COLOR_ATTACHMENT0 && attachment <= GL_COLOR_ATTACHMENT15) {
    const int i = int(attachment - GL_COLOR_ATTACHMENT0);
    if (i >= limits_.max_color_attachments) {
      error(GL_INVALID_OPERATION);
      return nullptr;
    }
    return &fb->attachments[i];
  }
  switch (attachment) {
    case GL_DEPTH_STENCIL_ATTACHMENT:
    case GL_DEPTH_ATTACHMENT: return &fb->attachments[kDepthAttachmentPoint];
    case GL_STENCIL_ATTACHMENT: return &fb->attachments[kStencilAttachmentPoint];
    default: error(GL_INVALID_ENUM); return nullptr;
  }
}

// Mesa's check_level: immutable textures by their level count, others by
// _mesa_max_texture_levels of `target`. An opaque texture's count is GL's (level 0 is
// valid in every texture).
int Context::texture_level_check(const TextureObject& tex, GLenum target, GLint level) {
  int max_levels;
  if (tex.opaque) {
    max_levels = level == 0 ? 1 : -1;
  } else if (tex.immutable) {
    max_levels = tex.immutable_levels;
  } else {
    switch (target) {
      case GL_TEXTURE_1D:
      case GL_TEXTURE_2D:
      case GL_TEXTURE_1D_ARRAY:
      case GL_TEXTURE_2D_ARRAY: max_levels = limits_.max_texture_levels; break;
      case GL_TEXTURE_3D: max_levels = limits_.max_3d_texture_levels; break;
      case GL_TEXTURE_CUBE_MAP:
      case GL_TEXTURE_CUBE_MAP_ARRAY: max_levels = limits_.max_cube_texture_levels; break;
      case GL_TEXTURE_RECTANGLE:
      case GL_TEXTURE_2D_MULTISAMPLE:
      case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
      case GL_TEXTURE_BUFFER: max_levels = 1; break;
      default: max_levels = is_cube_face(target) ? limits_.max_cube_texture_levels : 0;
    }
  }
  if (level < 0 || (max_levels >= 0 && level >= max_levels)) {
    error(GL_INVALID_VALUE);
    return kLevelBad;
  }
  return max_levels < 0 ? kLevelUnknown : kLevelOk;
}

// Mesa's check_layer.
bool Context::texture_layer_ok(GLenum target, GLint layer) {
  bool ok = layer >= 0;
  if (ok && target == GL_TEXTURE_3D) ok = layer < (1 << (limits_.max_3d_texture_levels - 1));
  if (ok && (target == GL_TEXTURE_1D_ARRAY || target == GL_TEXTURE_2D_ARRAY || target == GL_TEXTURE_CUBE_MAP_ARRAY ||
             target == GL_TEXTURE_2D_MULTISAMPLE_ARRAY))
    ok = layer < limits_.max_array_texture_layers;
  if (ok && target == GL_TEXTURE_CUBE_MAP) ok = layer < 6;
  if (!ok) error(GL_INVALID_VALUE);
  return ok;
}

// Mesa's _mesa_framebuffer_texture (validated): `tex` nullptr detaches. Attaching the
// image the other of depth and stencil holds shares its attachment (Mesa's
// reuse_framebuffer_texture_attachment, wrapper and layered flag included).
void Context::attach_texture(FramebufferObject* fb, GLenum attachment, FramebufferAttachment* att, GLuint texture,
                             const TextureObject* tex, GLenum textarget, GLint level, GLint layer, GLboolean layered) {
  FramebufferAttachment& depth = fb->attachments[kDepthAttachmentPoint];
  FramebufferAttachment& stencil = fb->attachments[kStencilAttachmentPoint];
  if (!tex) {
    *att = FramebufferAttachment{};
    if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) stencil = FramebufferAttachment{};
    return;
  }
  const GLint face = face_of(textarget);
  const auto same_image = [&](const FramebufferAttachment& a) {
    return a.type == GL_TEXTURE && a.name == texture && !a.deleted && a.level == level && a.face == face &&
           a.layer == layer;
  };
  if (attachment == GL_DEPTH_ATTACHMENT && same_image(stencil)) {
    depth = stencil;
    return;
  }
  if (attachment == GL_STENCIL_ATTACHMENT && same_image(depth)) {
    stencil = depth;
    return;
  }
  // Mesa's set_texture_attachment: the same texture keeps its wrapper.
  if (att->type != GL_TEXTURE || att->name != texture || att->deleted) {
    *att = FramebufferAttachment{};
    att->type = GL_TEXTURE;
    att->name = texture;
    att->texture_target = tex->target;
    att->image = framebuffer_objects_.new_identity();
  }
  att->level = level;
  att->face = face;
  att->layer = layer;
  att->layered = layered;
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) stencil = depth;
}

// glFramebufferTexture{1D,2D,3D}: Mesa's framebuffer_texture_with_dims (the texture's
// checks before the attachment's).
void Context::framebuffer_texture_dims(int dims, GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                       GLint level, GLint layer) {
  FramebufferObject* fb = nullptr;
  if (!attachment_framebuffer_of_target(target, &fb)) return;
  const TextureObject* tex = texture ? objects_.textures().find(texture) : nullptr;
  if (texture && (!tex || !tex->target)) return error(GL_INVALID_OPERATION);  // no such texture
  int level_check = kLevelOk;
  if (tex) {
    if (GLenum e = textarget_error(dims, tex->target, textarget)) return error(e);
    if (dims == 3 && !texture_layer_ok(tex->target, layer)) return;
    level_check = texture_level_check(*tex, textarget, level);
    if (level_check == kLevelBad) return;
  }
  FramebufferAttachment* att = attachment_point(fb, attachment);
  if (!att) return;
  if (level_check == kLevelUnknown) {
    ++attachment_calls_left_to_gl_;
    fb->attachments_unknown = true;
    return;
  }
  attach_texture(fb, attachment, att, texture, tex, textarget, level, dims == 3 ? layer : 0, GL_FALSE);
}

// glFramebufferTexture, glFramebufferTextureLayer and their glNamedFramebuffer* forms (the
// framebuffer looked up): Mesa's frame_buffer_texture (the attachment's checks before the
// texture's).
void Context::framebuffer_texture(FramebufferObject* fb, GLenum attachment, GLuint texture, GLint level, GLint layer,
                                  bool layered_call) {
  const TextureObject* tex = texture ? objects_.textures().find(texture) : nullptr;
  if (texture && (!tex || !tex->target)) return error(layered_call ? GL_INVALID_VALUE : GL_INVALID_OPERATION);
  FramebufferAttachment* att = attachment_point(fb, attachment);
  if (!att) return;
  GLboolean layered = GL_FALSE;
  int level_check = kLevelOk;
  if (tex) {
    const GLenum t = tex->target;
    if (layered_call) {  // check_layered_texture_target
      switch (t) {
        case GL_TEXTURE_3D:
        case GL_TEXTURE_1D_ARRAY:
        case GL_TEXTURE_2D_ARRAY:
        case GL_TEXTURE_CUBE_MAP:
        case GL_TEXTURE_CUBE_MAP_ARRAY:
        case GL_TEXTURE_2D_MULTISAMPLE_ARRAY: layered = GL_TRUE; break;
        case GL_TEXTURE_1D:
        case GL_TEXTURE_2D:
        case GL_TEXTURE_RECTANGLE:
        case GL_TEXTURE_2D_MULTISAMPLE: break;
        default: return error(GL_INVALID_OPERATION);
      }
    } else {  // check_texture_target (a cube map too: Mesa 22.3 takes it in the compatibility profile)
      switch (t) {
        case GL_TEXTURE_3D:
        case GL_TEXTURE_1D_ARRAY:
        case GL_TEXTURE_2D_ARRAY:
        case GL_TEXTURE_CUBE_MAP_ARRAY:
        case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
        case GL_TEXTURE_CUBE_MAP: break;
        default: return error(GL_INVALID_OPERATION);
      }
      if (!texture_layer_ok(t, layer)) return;
    }
    level_check = texture_level_check(*tex, t, level);
    if (level_check == kLevelBad) return;
  }
  if (level_check == kLevelUnknown) {
    ++attachment_calls_left_to_gl_;
    fb->attachments_unknown = true;
    return;
  }
  // A cube map's layer is its face.
  if (tex && !layered_call && tex->target == GL_TEXTURE_CUBE_MAP)
    return attach_texture(fb, attachment, att, texture, tex, GL_TEXTURE_CUBE_MAP_POSITIVE_X + GLenum(layer), level, 0,
                          GL_FALSE);
  attach_texture(fb, attachment, att, texture, tex, 0, level, layered_call ? 0 : layer, layered);
}

// The framebuffer bound to `target` for an attachment call: false (GL_INVALID_ENUM
// recorded for a target that is none) where the call is not followed.
bool Context::attachment_framebuffer_of_target(GLenum target, FramebufferObject** fb) {
  if (objects_left_to_gl_ || !framebuffer_of_target(target, fb)) return false;
  const GLuint bound = target == GL_READ_FRAMEBUFFER ? v.read_framebuffer_binding[0] : v.draw_framebuffer_binding[0];
  return !bound || *fb;  // (a bound name is an object)
}

void Context::framebuffer_texture_target(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer,
                                         bool layered_call) {
  FramebufferObject* fb = nullptr;
  if (attachment_framebuffer_of_target(target, &fb))
    framebuffer_texture(fb, attachment, texture, level, layer, layered_call);
}

void Context::framebuffer_texture_named(GLuint framebuffer, GLenum attachment, GLuint texture, GLint level,
                                        GLint layer, bool layered_call) {
  if (objects_left_to_gl_) return;
  FramebufferObject* fb = framebuffer ? framebuffer_objects_.framebuffer(framebuffer) : nullptr;
  if (!fb) return error(GL_INVALID_OPERATION);  // _mesa_lookup_framebuffer_err (0 too)
  framebuffer_texture(fb, attachment, texture, level, layer, layered_call);
}

// Mesa's framebuffer_renderbuffer and _mesa_FramebufferRenderbuffer_sw (the framebuffer
// looked up; nullptr: the default one).
void Context::framebuffer_renderbuffer(FramebufferObject* fb, GLenum attachment, GLenum renderbuffertarget,
                                       GLuint renderbuffer) {
  if (renderbuffertarget != GL_RENDERBUFFER) return error(GL_INVALID_ENUM);
  const RenderbufferObject* rb = renderbuffer ? framebuffer_objects_.renderbuffer_object(renderbuffer) : nullptr;
  if (renderbuffer && !rb) return error(GL_INVALID_OPERATION);  // _mesa_lookup_renderbuffer_err
  FramebufferAttachment* att = attachment_point(fb, attachment);
  if (!att) return;
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT && rb) {
    if (rb->opaque || rb->format == RenderbufferObject::Format::unknown) {
      ++attachment_calls_left_to_gl_;
      fb->attachments_unknown = true;
      return;
    }
    if (rb->format == RenderbufferObject::Format::chosen && !depth_stencil_format(rb->internal_format))
      return error(GL_INVALID_OPERATION);  // not a depth/stencil format
  }
  FramebufferAttachment a;
  if (rb) {
    a.type = GL_RENDERBUFFER;
    a.name = renderbuffer;
    a.image = rb->identity;
  }
  *att = a;
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) fb->attachments[kStencilAttachmentPoint] = a;
}

void Context::framebuffer_renderbuffer_target(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                              GLuint renderbuffer) {
  FramebufferObject* fb = nullptr;
  if (attachment_framebuffer_of_target(target, &fb))
    framebuffer_renderbuffer(fb, attachment, renderbuffertarget, renderbuffer);
}

void Context::framebuffer_renderbuffer_named(GLuint framebuffer, GLenum attachment, GLenum renderbuffertarget,
                                             GLuint renderbuffer) {
  if (objects_left_to_gl_) return;
  FramebufferObject* fb = framebuffer ? framebuffer_objects_.framebuffer(framebuffer) : nullptr;
  if (!fb) return error(GL_INVALID_OPERATION);
  framebuffer_renderbuffer(fb, attachment, renderbuffertarget, renderbuffer);
}

// glDeleteTextures/glDeleteRenderbuffers of an object: Mesa detaches it from the bound
// draw and read framebuffers only (unbind_texobj_from_fbo, _mesa_detach_renderbuffer);
// other framebuffers keep the deleted object.
void Context::detach_deleted_object(GLenum type, GLuint name) {
  const GLuint draw = v.draw_framebuffer_binding[0], read = v.read_framebuffer_binding[0];
  for (auto& [fb_name, fb] : framebuffer_objects_.all_framebuffers())
    for (FramebufferAttachment& a : fb.attachments) {
      if (a.type != type || a.name != name || a.deleted) continue;
      if (fb_name == draw || fb_name == read) a = FramebufferAttachment{};
      else a.deleted = true;
    }
}

// Mesa's get_framebuffer_attachment_parameter for a framebuffer object (`fb`) or the
// default framebuffer (nullptr), desktop GL with ARB_framebuffer_object.
bool Context::read_attachment_parameter(const FramebufferObject* fb, GLenum attachment, GLenum pname,
                                        GLint* out) const {
  if (!fb) {
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) {
      error(GL_INVALID_ENUM);
      return true;
    }
    switch (attachment) {  // get_fb0_attachment's: what they hold is the visual's (GL's)
      case GL_FRONT_LEFT:
      case GL_FRONT_RIGHT:
      case GL_BACK_LEFT:
      case GL_BACK_RIGHT:
      case GL_BACK:
      case GL_AUX0:
      case GL_DEPTH:
      case GL_STENCIL: return false;
      default: error(GL_INVALID_ENUM); return true;
    }
  }
  if (fb->attachments_unknown) return false;
  const FramebufferAttachment* att;
  if (attachment >= GL_COLOR_ATTACHMENT0 && attachment <= GL_COLOR_ATTACHMENT15) {
    const int i = int(attachment - GL_COLOR_ATTACHMENT0);
    if (i >= limits_.max_color_attachments) {
      error(GL_INVALID_OPERATION);
      return true;
    }
    if (i >= kFramebufferColorAttachments) return false;  // past the tracker's storage
    att = &fb->attachments[i];
  } else if (attachment == GL_DEPTH_ATTACHMENT || attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
    att = &fb->attachments[kDepthAttachmentPoint];
  } else if (attachment == GL_STENCIL_ATTACHMENT) {
    att = &fb->attachments[kStencilAttachmentPoint];
  } else {
    error(GL_INVALID_ENUM);
    return true;
  }
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT &&
      (pname == GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE ||
       att->image != fb->attachments[kStencilAttachmentPoint].image)) {
    error(GL_INVALID_OPERATION);  // no single format, or depth and stencil differ
    return true;
  }
  const auto texture_only = [&](GLint value) {
    if (att->type == GL_TEXTURE) *out = value;
    else error(att->type == GL_NONE ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
    return true;
  };
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: *out = GLint(att->type); return true;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME: *out = GLint(att->name); return true;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL: return texture_only(att->level);
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
      return texture_only(att->texture_target == GL_TEXTURE_CUBE_MAP ? GLint(GL_TEXTURE_CUBE_MAP_POSITIVE_X) + att->face
                                                                     : 0);
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER: {  // Mesa: of 3D and 2D array textures only
      const bool layers = att->texture_target == GL_TEXTURE_3D || att->texture_target == GL_TEXTURE_2D_ARRAY;
      return texture_only(layers ? att->layer : 0);
    }
    case GL_FRAMEBUFFER_ATTACHMENT_LAYERED: return texture_only(att->layered);
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE:
      if (att->type != GL_NONE) return false;  // the format Mesa chose: GL's
      break;
    default: error(GL_INVALID_ENUM); return true;
  }
  error(GL_INVALID_OPERATION);  // a GL_NONE attachment has only a type and a name
  return true;
}

bool Context::get_framebuffer_attachment_parameteriv(GLenum target, GLenum attachment, GLenum pname,
                                                     GLint* out) const {
  if (objects_left_to_gl_) return false;
  FramebufferObject* fb = nullptr;
  if (!const_cast<Context*>(this)->framebuffer_of_target(target, &fb)) return true;
  const GLuint bound = target == GL_READ_FRAMEBUFFER ? v.read_framebuffer_binding[0] : v.draw_framebuffer_binding[0];
  if (bound && !fb) return false;  // (a bound name is an object)
  return read_attachment_parameter(fb, attachment, pname, out);
}

bool Context::get_named_framebuffer_attachment_parameteriv(GLuint framebuffer, GLenum attachment, GLenum pname,
                                                           GLint* out) const {
  if (objects_left_to_gl_) return false;
  FramebufferObject* fb = nullptr;
  if (!framebuffer_of_name(framebuffer, &fb)) return true;  // 0: the default draw framebuffer
  return read_attachment_parameter(fb, attachment, pname, out);
}

}  // namespace gls::state
