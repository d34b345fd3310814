// Framebuffer attachments in the state oracles: glGet{,Named}FramebufferAttachmentParameteriv
// of the default, the pool and the bound framebuffers, compared between Mesa and the
// tracker (values and errors).
#include <string>
#include <vector>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

// Every attachment point the tracker follows, those it refuses (past
// GL_MAX_COLOR_ATTACHMENTS, past GL_COLOR_ATTACHMENT15, not an attachment) and the
// default framebuffer's.
const GLenum kAllPoints[] = {
    GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,  GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT4,
    GL_COLOR_ATTACHMENT5, GL_COLOR_ATTACHMENT6, GL_COLOR_ATTACHMENT7,  GL_COLOR_ATTACHMENT8, GL_COLOR_ATTACHMENT15,
    GL_COLOR_ATTACHMENT16, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT,
    GL_FRONT_LEFT,        GL_BACK_LEFT,         GL_DEPTH,              GL_STENCIL,           GL_AUX1};
// What the random sequences attach to most (the random differential's quick look).
const GLenum kFewPoints[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT,
                             GL_DEPTH_STENCIL_ATTACHMENT, GL_BACK_LEFT};

bool format_pname(GLenum pname) {
  for (size_t k = kFramebufferAttachmentObjectPnameCount; k < kFramebufferAttachmentPnameCount; ++k)
    if (kFramebufferAttachmentPnames[k].pname == pname) return true;
  return false;
}

std::string name_of(GLenum e) {
  const char* n = gls_enum_name(e, nullptr);
  return n ? n : std::to_string(e);
}

struct Comparison {
  const GlsDispatch& gl;
  const Context& t;
  std::string& out;
  long compared = 0, forwarded = 0;

  // One query through both sides. `may_forward`: the tracker may leave it to GL (the
  // default framebuffer's visual, attachments it could not follow).
  template <typename Real, typename Mine>
  void one(const std::string& what, GLenum pname, bool may_forward, Real real, Mine mine) {
    if (out.size() > 2000) return;
    GLint r = 0x5a5a5a5a, m = 0x5a5a5a5a;
    real(&r);
    const bool answered = mine(&m);
    const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
    if (!answered) {
      ++forwarded;
      if (!may_forward && !format_pname(pname)) out += what + ": tracker does not answer\n";
      return;
    }
    ++compared;
    if (r != m) out += what + ": mesa " + std::to_string(r) + " tracker " + std::to_string(m) + "\n";
    if (real_error != mine_error)
      out += what + ": mesa raised " + name_of(real_error) + ", tracker " + name_of(mine_error) + "\n";
  }
};

// The tracker may leave framebuffer `name`'s attachments to GL: the default one's are
// its visual's, an object's after a call it could not follow.
bool left_to_gl(const Context& t, GLuint name) {
  if (!name) return true;
  const FramebufferObject* fb = t.framebuffer_objects().framebuffer(name);
  return fb && fb->attachments_unknown;
}

}  // namespace

std::string compare_framebuffer_attachments(const GlsDispatch& gl, const Context& t, const NamePools& pools, bool all,
                                            long* compared, long* forwarded) {
  std::string out;
  Comparison c{gl, t, out};
  std::vector<GLenum> points = all ? std::vector<GLenum>(std::begin(kAllPoints), std::end(kAllPoints))
                                   : std::vector<GLenum>(std::begin(kFewPoints), std::end(kFewPoints));
  std::vector<GLenum> pnames;
  for (size_t k = 0; k < (all ? kFramebufferAttachmentPnameCount : kFramebufferAttachmentObjectPnameCount); ++k)
    pnames.push_back(kFramebufferAttachmentPnames[k].pname);
  if (all) pnames.push_back(GL_TEXTURE_2D);  // not an attachment pname: GL_INVALID_ENUM
  std::vector<GLuint> names = {0};
  for (const auto& [key, list] : pools.at("framebuffer")) names.insert(names.end(), list.begin(), list.end());
  if (all) names.push_back(990);  // never generated: no framebuffer
  for (GLuint name : names) {
    GLboolean object = GL_FALSE;
    t.is_framebuffer(name, &object);
    // A name that is no object: one query, for the error.
    const size_t point_count = name && !object ? 1 : points.size(), pname_count = name && !object ? 1 : pnames.size();
    for (size_t i = 0; i < point_count; ++i)
      for (size_t k = 0; k < pname_count; ++k) {
        const GLenum a = points[i], p = pnames[k];
        c.one("glGetNamedFramebufferAttachmentParameteriv(" + std::to_string(name) + ", " + name_of(a) + ", " +
                  name_of(p) + ")",
              p, left_to_gl(t, name), [&](GLint* v) { gl.glGetNamedFramebufferAttachmentParameteriv(name, a, p, v); },
              [&](GLint* v) { return t.get_named_framebuffer_attachment_parameteriv(name, a, p, v); });
      }
  }
  std::vector<GLenum> targets = {GL_FRAMEBUFFER, GL_READ_FRAMEBUFFER};
  if (all) targets.insert(targets.end(), {GL_DRAW_FRAMEBUFFER, GL_TEXTURE_2D});
  for (GLenum target : targets) {
    const GLuint bound = target == GL_READ_FRAMEBUFFER ? t.values().read_framebuffer_binding[0]
                                                        : t.values().draw_framebuffer_binding[0];
    const bool refused = target == GL_TEXTURE_2D;
    for (size_t i = 0; i < (refused ? 1 : points.size()); ++i)
      for (size_t k = 0; k < (refused ? 1 : pnames.size()); ++k) {
        const GLenum a = points[i], p = pnames[k];
        c.one("glGetFramebufferAttachmentParameteriv(" + name_of(target) + ", " + name_of(a) + ", " + name_of(p) + ")",
              p, left_to_gl(t, bound), [&](GLint* v) { gl.glGetFramebufferAttachmentParameteriv(target, a, p, v); },
              [&](GLint* v) { return t.get_framebuffer_attachment_parameteriv(target, a, p, v); });
      }
  }
  if (compared) *compared += c.compared;
  if (forwarded) *forwarded += c.forwarded;
  return out;
}

}  // namespace gls::state::test
