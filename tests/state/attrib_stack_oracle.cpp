// The attribute stacks in the random oracles: glPushAttrib/glPopAttrib and
// glPushClientAttrib/glPopClientAttrib calls mixed into the random sequences (one call
// in 12, random_call), with masks of every group but those whose every pop is flagged
// inexact (take_inexact_pop: the send SPU stops answering locally there): GL_TEXTURE_BIT
// restores objects the tracker does not hold, GL_COLOR_BUFFER_BIT
// and GL_PIXEL_MODE_BIT the draw and read buffers (StateAttribStacks.* checks that those
// pops are flagged, and the blend restore). GL_CURRENT_BIT and GL_LIGHTING_BIT are in:
// their pops are flagged only when current values or materials changed since the push
// (whether Mesa restores those depends on its flushes); the differential leaves exactly
// those sequences uncompared and counts them.
#include "state_oracle.h"

namespace gls::state::test {

GLbitfield random_attrib_mask(RandomArgs& r) {
  static const GLbitfield kBits[] = {GL_CURRENT_BIT, GL_LIGHTING_BIT, GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT,
                                     GL_POLYGON_STIPPLE_BIT, GL_FOG_BIT,
                                     GL_DEPTH_BUFFER_BIT, GL_ACCUM_BUFFER_BIT, GL_STENCIL_BUFFER_BIT,
                                     GL_VIEWPORT_BIT, GL_TRANSFORM_BIT, GL_ENABLE_BIT,
                                     GL_HINT_BIT, GL_EVAL_BIT, GL_LIST_BIT, GL_SCISSOR_BIT, GL_MULTISAMPLE_BIT};
  constexpr int n = int(sizeof kBits / sizeof kBits[0]);
  if (r.below(6) == 0) {  // every group of kBits
    GLbitfield all = 0;
    for (GLbitfield b : kBits) all |= b;
    return all;
  }
  GLbitfield mask = 0;
  for (int k = 1 + r.below(3); k > 0; --k) mask |= kBits[r.below(n)];
  return mask;
}

void random_attrib_stack_call(RandomArgs& r, const GlsDispatch* table) {
  switch (r.below(8)) {
    case 0: case 1: case 2: {
      const GLbitfield mask = random_attrib_mask(r);
      r.log("glPushAttrib", {r.show(GLuint(mask))});
      table->glPushAttrib(mask);
      return;
    }
    case 3: case 4: case 5:
      r.log("glPopAttrib", {});
      table->glPopAttrib();
      return;
    case 6: {
      static const GLbitfield kClientMasks[] = {0, GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT,
                                                GL_CLIENT_ALL_ATTRIB_BITS};
      const GLbitfield mask = kClientMasks[r.below(4)];
      r.log("glPushClientAttrib", {r.show(GLuint(mask))});
      table->glPushClientAttrib(mask);
      return;
    }
    default:
      r.log("glPopClientAttrib", {});
      table->glPopClientAttrib();
  }
}

std::string compare_attrib_stack_depths(const GlsDispatch& gl, const Context& t) {
  std::string out;
  for (GLenum pname : {GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH}) {
    GLint real = -1, mine = -2;
    gl.glGetIntegerv(pname, &real);
    if (!t.get_integerv(pname, &mine) || real != mine)
      out += std::string(pname == GL_ATTRIB_STACK_DEPTH ? "GL_ATTRIB_STACK_DEPTH" : "GL_CLIENT_ATTRIB_STACK_DEPTH") +
             ": mesa " + std::to_string(real) + " tracker " + std::to_string(mine) + "\n";
  }
  return out;
}

void pop_attrib_stacks(const GlsDispatch& gl, Context& t, RandomArgs& r) {
  Tracking& tr = current_tracking();
  const Tracking before = tr;
  tr = {&t, &gl};
  GLint depth = 0;
  gl.glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
  for (; depth > 0; --depth) {
    r.log("glPopAttrib", {});
    tracking_table()->glPopAttrib();
  }
  gl.glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
  for (; depth > 0; --depth) {
    r.log("glPopClientAttrib", {});
    tracking_table()->glPopClientAttrib();
  }
  tr = before;
}

}  // namespace gls::state::test
