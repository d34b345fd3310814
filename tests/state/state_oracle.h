// Shared by the state oracles: real Mesa contexts prepared with the same object names,
// and the comparison of every covered pname between a real context and a tracker.
#pragma once
#include <memory>
#include <string>

#include "glstream/state/context.h"
#include "osmesa_gl.h"
#include "random_args.h"

namespace gls::state::test {

struct RealGl {
  std::unique_ptr<OsMesa> mesa;
  NamePools pools;
  std::vector<int> contexts;
};
// Opens OSMesa and creates `count` contexts, each with the same object names made
// (buffers, textures per target, samplers, VAOs, a linked program, pipelines,
// renderbuffers, framebuffers, transform feedbacks). Leaves context 0 current.
bool open_real_gl(RealGl& real, int count, std::string& error);

// Every covered pname read from the current real context (glGetBooleanv/Integerv/
// Integer64v/Floatv/Doublev, glIsEnabled for caps) and from `t`; "" if all agree, else
// a description of the first disagreements. Also fails if the real GL raises an error.
std::string compare_state(const GlsDispatch& gl, const Context& t);
// State of objects that are not bound outlives a sequence in the real context; a fresh
// tracker knows them as new. This clears what the tracker keeps per object (the indexed
// bindings of every transform feedback object in the pools), leaving the bindings as
// they were (the defaults).
void clear_unbound_object_state(const GlsDispatch& gl, const NamePools& pools);
// Texture objects (not in compare_state: Diff and Switch leave objects to the stream):
// glIsTexture of every pool name (and 0), every parameter pname the tracker covers
// through glGetTextureParameter{fv,iv,Iiv,Iuiv} of every pool name and through
// glGetTexParameter{fv,iv,Iiv,Iuiv} of every target on the active unit (and two targets
// GL refuses), errors included; "" if all agree.
std::string compare_texture_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools);
// Texture objects outlive a sequence in the real context. Through `table` (the tracking
// dispatch, a tracker that copied the previous one's objects current): deletes the pool
// textures and gives the default textures (name 0) their initial parameters, where GL
// takes them (a rectangle texture's max level, once 0, stays 0). `current`: the tracker's
// objects before. Needs the default bindings (0 everywhere, GL_TEXTURE0 active).
void reset_texture_objects(const GlsDispatch* table, const NamePools& pools, const Context& current);
// The tracked values of two contexts, field by field (all units); "" if equal.
std::string compare_values(const Context& a, const Context& b);

// A tracker in the state a fresh real context has.
inline Context fresh_context() {
  Context c;
  c.set_initial_drawable(OsMesa::kWidth, OsMesa::kHeight);
  return c;
}

// One random setter call (random_calls.inc) into `table`.
void random_call(RandomArgs& r, const GlsDispatch* table);
// A table whose setter slots feed current_tracking() (the others are null).
const GlsDispatch* tracking_table();
// Runs random_calls through the tracking dispatch into `t` (and `child` if not null).
void random_calls_tracked(RandomArgs& r, Context& t, const GlsDispatch* child, int count);

}  // namespace gls::state::test
