// Queries whose value the driver's choice of a format decides, answered from a
// per-context cache of format facts (README.md "Local answers"): glGetTexLevelParameter*
// and glGetTextureLevelParameter* of the component sizes and types, glGet{,Named}
// RenderbufferParameteriv of the component sizes, and glGet* of the default
// framebuffer's visual (GL_*_BITS, GL_SAMPLES, GL_DOUBLEBUFFER...), and
// glGet{,Named}FramebufferAttachmentParameteriv of the sizes, component type and colour
// encoding of a framebuffer object's attachment (keyed on the attached image's key).
//
// Mesa chooses a texture image's format from its key (the object's target, the internal
// format, and glTexImage's format and type, or none for glTexStorage; a level of the
// internal format of the level below takes that one's), a renderbuffer's from its internal
// format (the tracker follows single-sampled storage only): the first query of an image
// or renderbuffer of a key fetches every pname's answer in one glsGetFormatFacts round
// trip, and every later object of that key is answered here. The default framebuffer's
// answers are fetched at its first query after a make-current. What the tracker does not
// know (an image it did not apply, an opaque object, a framebuffer object bound) goes
// to GL; the queries' errors stay the tracker's, which raises them as Mesa does.
#pragma once
#include <compare>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>

#include "glstream/format_facts.h"
#include "glstream/gl_api.h"

namespace gls::state {
class Context;
}

namespace gls::send {

// The visual the interposer gave with a drawable (GLS_RED_SIZE..GLS_SAMPLES,
// GLS_DOUBLEBUFFER; -1: not given): what the application's GLX says of its drawable, so
// what its native GL answers for GL_{RED,GREEN,BLUE,ALPHA,DEPTH,STENCIL}_BITS,
// GL_DOUBLEBUFFER, GL_SAMPLES and GL_SAMPLE_BUFFERS. The server's drawable may differ
// (OSMesa always stores alpha): those pnames are answered from this, the others from
// the server.
struct DrawableVisual {
  int red = -1, green = -1, blue = -1, alpha = -1, depth = -1, stencil = -1, doublebuffer = -1, samples = -1;
  // The visual's value for `pname`, or -1.
  int value(GLenum pname) const;
};
// A drawable's visual from its glsWindowCreate (or glsContextCreate) attribute list.
DrawableVisual drawable_visual(const GLint* attribs);

// One application context's facts (used by the thread it is current on).
class FormatCache {
 public:
  // What Mesa's choice of a format depends on; kind GL_TEXTURE or GL_RENDERBUFFER, or
  // wire::kAttachmentFactsKind for an attachment of an image of that format (target:
  // the texture's or GL_RENDERBUFFER; attachment: GL_COLOR_ATTACHMENT0 for every color
  // point, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT).
  struct Key {
    GLenum kind = 0, target = 0, internal_format = 0, format = 0, type = 0, attachment = 0;
    auto operator<=>(const Key&) const = default;
  };
  using Fetch = std::function<std::optional<wire::FormatFacts>()>;
  // `key`'s facts, fetched with `fetch` at the first ask; nullptr where GL must answer
  // (the fetch failed or the server's GL has no facts).
  const wire::FormatFacts* find(const Key& key, const Fetch& fetch);
  // The current drawable's default framebuffer, the same way.
  const wire::FormatFacts* default_framebuffer(const Fetch& fetch);
  // A make-current with a draw drawable of `visual`: the default framebuffer may be
  // another drawable's.
  void drawable_changed(const DrawableVisual& visual) {
    default_framebuffer_.reset();
    visual_ = visual;
  }
  const DrawableVisual& visual() const { return visual_; }
  size_t fetched_keys() const { return facts_.size(); }

 private:
  std::map<Key, std::optional<wire::FormatFacts>> facts_;  // nullopt: GL answers
  std::optional<std::optional<wire::FormatFacts>> default_framebuffer_;
  DrawableVisual visual_;
};

// The calling thread's current context's tracker (in sync) and cache, or nulls where
// every such query must go where it went before.
struct FormatCacheUse {
  const state::Context* state = nullptr;
  FormatCache* cache = nullptr;
};

// Wraps the level, renderbuffer and glGet queries of `local` (the tracker's query
// entries): the format pnames of what the tracker knows are answered from `current`'s
// cache, fetched through `server`; everything else goes to `local`'s entries as before.
void install_format_cache(GlsDispatch* local, const GlsDispatch* server, std::function<FormatCacheUse()> current);

}  // namespace gls::send
