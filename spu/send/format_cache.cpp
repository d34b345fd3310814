#include "format_cache.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "glstream/state/context.h"

namespace gls::send {

const wire::FormatFacts* FormatCache::find(const Key& key, const Fetch& fetch) {
  auto it = facts_.find(key);
  if (it == facts_.end()) it = facts_.emplace(key, fetch()).first;
  return it->second ? &*it->second : nullptr;
}

const wire::FormatFacts* FormatCache::default_framebuffer(const Fetch& fetch) {
  if (!default_framebuffer_) default_framebuffer_ = fetch();
  return *default_framebuffer_ ? &**default_framebuffer_ : nullptr;
}

int DrawableVisual::value(GLenum pname) const {
  switch (pname) {
    case GL_RED_BITS: return red;
    case GL_GREEN_BITS: return green;
    case GL_BLUE_BITS: return blue;
    case GL_ALPHA_BITS: return alpha;
    case GL_DEPTH_BITS: return depth;
    case GL_STENCIL_BITS: return stencil;
    case GL_DOUBLEBUFFER: return doublebuffer < 0 ? -1 : doublebuffer != 0;
    case GL_SAMPLES: return samples;
    case GL_SAMPLE_BUFFERS: return samples < 0 ? -1 : samples > 0;
    default: return -1;
  }
}

DrawableVisual drawable_visual(const GLint* attribs) {
  DrawableVisual v;
  for (int i = 0; attribs && attribs[i] != GLS_NONE && i < 256; i += 2) {
    const GLint value = attribs[i + 1];
    if (value < 0) continue;
    switch (attribs[i]) {
      case GLS_RED_SIZE: v.red = value; break;
      case GLS_GREEN_SIZE: v.green = value; break;
      case GLS_BLUE_SIZE: v.blue = value; break;
      case GLS_ALPHA_SIZE: v.alpha = value; break;
      case GLS_DEPTH_SIZE: v.depth = value; break;
      case GLS_STENCIL_SIZE: v.stencil = value; break;
      case GLS_DOUBLEBUFFER: v.doublebuffer = value; break;
      case GLS_SAMPLES: v.samples = value; break;
      default: break;
    }
  }
  return v;
}

namespace {

GlsDispatch previous{};  // the tracker's entries this layer wraps
const GlsDispatch* server = nullptr;
std::function<FormatCacheUse()> current;

bool is_one_of(std::span<const uint32_t> pnames, GLenum pname) {
  return std::find(pnames.begin(), pnames.end(), pname) != pnames.end();
}

// The facts from the server: one round trip. A reply the decoder refuses is a server
// whose answer is wrong: named once, and the queries of that key go to it.
std::optional<wire::FormatFacts> fetch(GLenum kind, GLenum target, GLuint texture, GLuint renderbuffer, GLint level) {
  std::vector<uint8_t> reply(wire::kMaxFormatFactsBytes, 0);
  GLsizei written = -1;
  server->glsGetFormatFacts(kind, target, texture, renderbuffer, level, GLsizei(reply.size()), &written, reply.data());
  Result<wire::FormatFacts> facts =
      written >= 0 && size_t(written) <= reply.size()
          ? wire::decode_format_facts(std::span<const uint8_t>(reply.data(), size_t(written)), kind)
          : Result<wire::FormatFacts>(Error{"glsGetFormatFacts reply: " + std::to_string(written) +
                                            " bytes did not fit the reply"});
  if (!facts) {
    static std::atomic<bool> said{false};
    if (!said.exchange(true))
      std::fprintf(stderr, "glstream send: warning: %s; format queries of that kind go to the server\n",
                   facts.error().message.c_str());
    return std::nullopt;
  }
  if (facts->values.empty()) return std::nullopt;  // the server's GL cannot answer them all
  return std::move(*facts);
}

// A level pname of a texture image: true where answered here (from the cache, or the
// tracker's error or no-image answer, whose value for these pnames is Mesa's 0 as for
// GL_TEXTURE_BORDER); false: GL answers.
template <class T, class TrackerQuery>
bool texture_fact(GLenum target, GLuint texture, bool dsa, GLint level, GLenum pname, T* out,
                  TrackerQuery tracker_query) {
  if (!out || !is_one_of(wire::kTextureFormatPnames, pname)) return false;
  const FormatCacheUse use = current();
  if (!use.state || !use.cache) return false;
  const state::QueriedTexLevel q = use.state->queried_tex_level(target, texture, dsa, level);
  if (!q.level) return tracker_query(GL_TEXTURE_BORDER);
  // (An empty image's format is left to GL: whether Mesa keeps one for it is not tested.)
  if (!q.level->format_key_known || q.level->width == 0 || q.level->height == 0 || q.level->depth == 0) return false;
  const FormatCache::Key key{GL_TEXTURE, q.target, q.level->internal_format, q.level->format, q.level->type};
  const wire::FormatFacts* facts = use.cache->find(key, [&] {
    return fetch(GL_TEXTURE, dsa ? 0 : target, dsa ? texture : 0, 0, level);
  });
  if (!facts) return false;
  *out = static_cast<T>(*facts->value(pname));
  return true;
}

void GLAPIENTRY GetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* out) {
  if (!texture_fact(target, 0, false, level, pname, out, [&](GLenum p) {
        return current().state->get_tex_level_parameteriv(target, level, p, out);
      }))
    previous.glGetTexLevelParameteriv(target, level, pname, out);
}
void GLAPIENTRY GetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* out) {
  if (!texture_fact(target, 0, false, level, pname, out, [&](GLenum p) {
        return current().state->get_tex_level_parameterfv(target, level, p, out);
      }))
    previous.glGetTexLevelParameterfv(target, level, pname, out);
}
void GLAPIENTRY GetTextureLevelParameteriv(GLuint texture, GLint level, GLenum pname, GLint* out) {
  if (!texture_fact(0, texture, true, level, pname, out, [&](GLenum p) {
        return current().state->get_texture_level_parameteriv(texture, level, p, out);
      }))
    previous.glGetTextureLevelParameteriv(texture, level, pname, out);
}
void GLAPIENTRY GetTextureLevelParameterfv(GLuint texture, GLint level, GLenum pname, GLfloat* out) {
  if (!texture_fact(0, texture, true, level, pname, out, [&](GLenum p) {
        return current().state->get_texture_level_parameterfv(texture, level, p, out);
      }))
    previous.glGetTextureLevelParameterfv(texture, level, pname, out);
}

// A renderbuffer's component size: from the cache for a format Mesa chose, 0 for no
// storage yet (MESA_FORMAT_NONE's); errors: the tracker's, as for GL_RENDERBUFFER_WIDTH.
template <class TrackerQuery>
bool renderbuffer_fact(GLenum target, GLuint renderbuffer, GLenum pname, GLint* out, TrackerQuery tracker_query) {
  if (!out || !is_one_of(wire::kRenderbufferFormatPnames, pname)) return false;
  const FormatCacheUse use = current();
  if (!use.state || !use.cache) return false;
  const state::RenderbufferObject* rb = use.state->queried_renderbuffer(target, renderbuffer);
  if (!rb) {
    GLint ignored = 0;  // (an error writes nothing)
    return tracker_query(&ignored);
  }
  using Format = state::RenderbufferObject::Format;
  if (rb->format == Format::none) {
    *out = 0;
    return true;
  }
  if (rb->format != Format::chosen) return false;
  const FormatCache::Key key{GL_RENDERBUFFER, GL_RENDERBUFFER, rb->internal_format, 0, 0};
  const wire::FormatFacts* facts =
      use.cache->find(key, [&] { return fetch(GL_RENDERBUFFER, GL_RENDERBUFFER, 0, renderbuffer, 0); });
  if (!facts) return false;
  *out = *facts->value(pname);
  return true;
}

void GLAPIENTRY GetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* out) {
  if (!renderbuffer_fact(target, 0, pname, out, [&](GLint* ignored) {
        return current().state->get_renderbuffer_parameteriv(target, GL_RENDERBUFFER_WIDTH, ignored);
      }))
    previous.glGetRenderbufferParameteriv(target, pname, out);
}
void GLAPIENTRY GetNamedRenderbufferParameteriv(GLuint renderbuffer, GLenum pname, GLint* out) {
  if (!renderbuffer_fact(0, renderbuffer, pname, out, [&](GLint* ignored) {
        return current().state->get_named_renderbuffer_parameteriv(renderbuffer, GL_RENDERBUFFER_WIDTH, ignored);
      }))
    previous.glGetNamedRenderbufferParameteriv(renderbuffer, pname, out);
}

// The key of the image attached at `att` whose format the tracker knows (as the level
// and renderbuffer queries above need it), for the attachment class `point`; nullopt
// where GL must answer (an object deleted while attached, an unknown or empty image,
// storage the tracker did not follow).
std::optional<FormatCache::Key> attached_image_key(const state::Context& state, const state::FramebufferAttachment& att,
                                                   GLenum point) {
  if (att.deleted) return std::nullopt;
  if (att.type == GL_TEXTURE) {
    const state::TextureObject* o = state.texture_objects().find(att.name);
    if (!o || o->opaque || o->levels_unknown) return std::nullopt;
    const auto it = o->levels.find(state::texture_level_key(att.face, att.level));
    if (it == o->levels.end()) return std::nullopt;
    const state::TextureLevel& l = it->second;
    if (!l.known || !l.format_key_known || l.width == 0 || l.height == 0 || l.depth == 0) return std::nullopt;
    return FormatCache::Key{wire::kAttachmentFactsKind, o->target, l.internal_format, l.format, l.type, point};
  }
  if (att.type == GL_RENDERBUFFER) {
    const state::RenderbufferObject* rb = state.queried_renderbuffer(0, att.name);
    if (!rb || rb->identity != att.image || rb->format != state::RenderbufferObject::Format::chosen)
      return std::nullopt;
    return FormatCache::Key{wire::kAttachmentFactsKind, GL_RENDERBUFFER, rb->internal_format, 0, 0, point};
  }
  return std::nullopt;
}

// A format pname of a framebuffer object's attachment (`framebuffer` bound to `target`,
// GL_DRAW_FRAMEBUFFER or GL_READ_FRAMEBUFFER, on the server too): from the cache of the
// attached image's key. `tracker_query(pname, out)` is the tracker's query of the same
// framebuffer and attachment: its errors (a GL_NONE attachment, a bad pname or attachment)
// are answered first; where it leaves even GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE to GL
// (the default framebuffer, attachments it could not follow) GL answers.
template <class TrackerQuery>
bool attachment_fact(GLenum target, GLuint framebuffer, GLenum attachment, GLenum pname, GLint* out,
                     TrackerQuery tracker_query) {
  if (!out || !is_one_of(wire::kAttachmentFormatPnames, pname)) return false;
  const FormatCacheUse use = current();
  if (!use.state || !use.cache) return false;
  if (tracker_query(pname, out)) return true;
  GLint type = GL_NONE;
  if (!tracker_query(GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type) || framebuffer == 0) return false;
  const state::FramebufferObject* fb = use.state->framebuffer_objects().framebuffer(framebuffer);
  if (!fb) return false;
  int index;
  GLenum point, asked = attachment;
  if (attachment >= GL_COLOR_ATTACHMENT0 && attachment < GL_COLOR_ATTACHMENT0 + state::kFramebufferColorAttachments) {
    index = int(attachment - GL_COLOR_ATTACHMENT0);
    point = GL_COLOR_ATTACHMENT0;
  } else if (attachment == GL_DEPTH_ATTACHMENT || attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
    // (Of GL_DEPTH_STENCIL_ATTACHMENT, the tracker let through only the pnames whose
    // values are the depth point's: one image at both points, no COMPONENT_TYPE.)
    index = state::kDepthAttachmentPoint;
    point = asked = GL_DEPTH_ATTACHMENT;
  } else if (attachment == GL_STENCIL_ATTACHMENT) {
    index = state::kStencilAttachmentPoint;
    point = GL_STENCIL_ATTACHMENT;
  } else {
    return false;
  }
  const state::FramebufferAttachment& att = fb->attachments[index];
  if (GLenum(type) != att.type) return false;  // (the tracker's two answers disagree: no guess)
  const std::optional<FormatCache::Key> key = attached_image_key(*use.state, att, point);
  if (!key) return false;
  const wire::FormatFacts* facts = use.cache->find(
      *key, [&] { return fetch(wire::kAttachmentFactsKind, target, 0, 0, GLint(asked)); });
  if (!facts) return false;
  *out = *facts->value(pname);
  return true;
}

// The target a framebuffer object is bound to (GL_DRAW_FRAMEBUFFER first), where the
// server's glGetFramebufferAttachmentParameteriv reads it; 0 where it is bound to none.
GLenum bound_target(const state::Context& state, GLuint framebuffer) {
  GLint draw = -1, read = -1;
  if (!state.get_integerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw) || !state.get_integerv(GL_READ_FRAMEBUFFER_BINDING, &read))
    return 0;
  if (GLuint(draw) == framebuffer) return GL_DRAW_FRAMEBUFFER;
  if (GLuint(read) == framebuffer) return GL_READ_FRAMEBUFFER;
  return 0;
}

void GLAPIENTRY GetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* out) {
  const auto tracker_query = [&](GLenum p, GLint* o) {
    return current().state->get_framebuffer_attachment_parameteriv(target, attachment, p, o);
  };
  GLuint framebuffer = 0;
  const FormatCacheUse use = current();
  const GLenum server_target = target == GL_READ_FRAMEBUFFER ? GL_READ_FRAMEBUFFER : GL_DRAW_FRAMEBUFFER;
  if (use.state) {
    GLint bound = 0;
    if (use.state->get_integerv(server_target == GL_READ_FRAMEBUFFER ? GL_READ_FRAMEBUFFER_BINDING
                                                                     : GL_DRAW_FRAMEBUFFER_BINDING,
                                &bound))
      framebuffer = GLuint(bound);
  }
  // (A bad target: the tracker's error, raised before the binding matters.)
  if (!attachment_fact(server_target, framebuffer, attachment, pname, out, tracker_query))
    previous.glGetFramebufferAttachmentParameteriv(target, attachment, pname, out);
}
void GLAPIENTRY GetNamedFramebufferAttachmentParameteriv(GLuint framebuffer, GLenum attachment, GLenum pname,
                                                         GLint* out) {
  const auto tracker_query = [&](GLenum p, GLint* o) {
    return current().state->get_named_framebuffer_attachment_parameteriv(framebuffer, attachment, p, o);
  };
  const FormatCacheUse use = current();
  const GLenum target = use.state && framebuffer ? bound_target(*use.state, framebuffer) : 0;
  // An object bound to neither target: the server has no query of the same object that
  // this record's layout can name: the tracker's entry (its errors, else GL).
  if (!target || !attachment_fact(target, framebuffer, attachment, pname, out, tracker_query))
    previous.glGetNamedFramebufferAttachmentParameteriv(framebuffer, attachment, pname, out);
}

// A default framebuffer pname while the default framebuffer is bound for drawing (the
// framebuffer Mesa reads them from): its drawable's value, as glGet*'s conversions of
// an integer (or boolean) give it.
template <class T>
bool framebuffer_fact(GLenum pname, T* out) {
  if (!out || !is_one_of(wire::kDefaultFramebufferPnames, pname)) return false;
  const FormatCacheUse use = current();
  GLint draw = -1;
  if (!use.state || !use.cache || !use.state->get_integerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw) || draw != 0)
    return false;
  int32_t v = use.cache->visual().value(pname);
  if (v < 0) {
    const wire::FormatFacts* facts =
        use.cache->default_framebuffer([] { return fetch(GL_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER, 0, 0, 0); });
    if (!facts) return false;
    v = *facts->value(pname);
  }
  if constexpr (std::is_same_v<T, GLboolean>) *out = v != 0 ? GL_TRUE : GL_FALSE;
  else *out = static_cast<T>(v);
  return true;
}

#define GLS_GET(Name, Type)                                  \
  void GLAPIENTRY Name(GLenum pname, Type* out) {            \
    if (!framebuffer_fact(pname, out)) previous.gl##Name(pname, out); \
  }
GLS_GET(GetBooleanv, GLboolean)
GLS_GET(GetIntegerv, GLint)
GLS_GET(GetInteger64v, GLint64)
GLS_GET(GetFloatv, GLfloat)
GLS_GET(GetDoublev, GLdouble)
#undef GLS_GET

}  // namespace

void install_format_cache(GlsDispatch* local, const GlsDispatch* s, std::function<FormatCacheUse()> c) {
  previous = *local;
  server = s;
  current = std::move(c);
  local->glGetTexLevelParameteriv = GetTexLevelParameteriv;
  local->glGetTexLevelParameterfv = GetTexLevelParameterfv;
  local->glGetTextureLevelParameteriv = GetTextureLevelParameteriv;
  local->glGetTextureLevelParameterfv = GetTextureLevelParameterfv;
  local->glGetRenderbufferParameteriv = GetRenderbufferParameteriv;
  local->glGetNamedRenderbufferParameteriv = GetNamedRenderbufferParameteriv;
  local->glGetFramebufferAttachmentParameteriv = GetFramebufferAttachmentParameteriv;
  local->glGetNamedFramebufferAttachmentParameteriv = GetNamedFramebufferAttachmentParameteriv;
  local->glGetBooleanv = GetBooleanv;
  local->glGetIntegerv = GetIntegerv;
  local->glGetInteger64v = GetInteger64v;
  local->glGetFloatv = GetFloatv;
  local->glGetDoublev = GetDoublev;
}

}  // namespace gls::send
