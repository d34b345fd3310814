// Shared by the state oracles: real Mesa contexts prepared with the same object names,
// and the comparison of every covered pname between a real context and a tracker.
#pragma once
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>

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
// Context 0 replaced by a new one (its own share group, current, the objects made again:
// `pools` takes their names) and destroyed: state that no reset can be shown to restore
// starts from Mesa's defaults again.
bool renew_real_context(RealGl& real, std::string& error);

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
// Buffer objects (buffer_oracle.cpp): glIsBuffer of 0 and every pool name, every covered
// pname through glGetNamedBufferParameter{iv,i64v} of every pool buffer and through
// glGetBufferParameter{iv,i64v} of every tracked target (and one GL refuses), errors
// included; "" if all agree. Objects the tracker leaves to GL (opaque) are counted in
// `stats` as forwarded, the others as compared.
struct BufferComparison {
  long compared = 0, forwarded = 0;
};
std::string compare_buffer_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools,
                                   BufferComparison* stats = nullptr);
// One random call of those that touch buffer objects and their bindings.
void random_buffer_call(RandomArgs& r, const GlsDispatch* table);
// Buffer objects outlive a sequence in the real context: deletes the pool buffers
// through `table` (the tracking dispatch, both sides).
void reset_buffer_objects(const GlsDispatch* table, const NamePools& pools);
// Vertex array objects (vertex_array_oracle.cpp): the bound VAO through
// glGetVertexAttrib{i,f,d,Ii,Iui,Ld}v, glGetVertexAttribPointerv and glGet*i_v of every
// binding; the default and every pool VAO through glGetVertexArray{,Indexed,Indexed64}iv;
// glIsVertexArray of each; values, errors and whether each side wrote; "" if all agree.
std::string compare_vertex_arrays(const GlsDispatch& gl, const Context& t, const NamePools& pools);
// VAOs outlive a sequence in the real context. Gives the default VAO (bound, with
// GL_ARRAY_BUFFER_BINDING 0) its initial state through `d`; deletes and generates again
// the pool VAOs through `table` (the tracking dispatch: new names replace the pool's).
void reset_default_vertex_array(const GlsDispatch* d);
bool remake_pool_vertex_arrays(const GlsDispatch* table, NamePools& pools, std::string& error);
// Framebuffer and renderbuffer objects (framebuffer_oracle.cpp): glIs{Framebuffer,
// Renderbuffer} of 0 and every pool name, the default parameters through
// glGetNamedFramebufferParameteriv of those and glGetFramebufferParameteriv of every
// target (and one GL refuses), errors included; the draw and read buffers of the default
// and every pool framebuffer object (bound in Mesa alone for the query) and glGet of
// GL_DRAW_BUFFER(i)/GL_READ_BUFFER; glGet{,Named}RenderbufferParameteriv of the bound and
// every pool renderbuffer; "" if all agree.
std::string compare_framebuffer_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools);
// Mesa's default framebuffer's draw and read buffers back to its defaults (object state
// Switch leaves alone; the default framebuffer bound).
void reset_window_buffers(const GlsDispatch& gl);
// They outlive a sequence in the real context: deleted through `table` (the tracking
// dispatch), new names generated in `gl` (no objects yet) replace the pool's.
bool remake_pool_framebuffers(const GlsDispatch& gl, const GlsDispatch* table, NamePools& pools, std::string& error);
// Framebuffer attachments (attachment_oracle.cpp): glGetNamedFramebufferAttachmentParameteriv
// of 0, every pool framebuffer and one name that is none, and
// glGetFramebufferAttachmentParameteriv of every target (and one GL refuses), for the
// attachment points and pnames the tracker answers (`all`: every point and pname, else
// a few), values and errors; "" if all agree. The format-dependent pnames of an attached
// image, the default framebuffer's visual and framebuffers the tracker left to GL are
// counted in `*forwarded`, the others in `*compared`.
std::string compare_framebuffer_attachments(const GlsDispatch& gl, const Context& t, const NamePools& pools, bool all,
                                            long* compared = nullptr, long* forwarded = nullptr);
// The current raster position (kRasterPnames, raster_position.cpp) through the five
// glGet*v, while the tracker knows it (after a glRasterPos it does not mirror, GL answers);
// "" if all agree. Not in compare_state: Diff and Switch leave it to the stream.
std::string compare_raster_position(const GlsDispatch& gl, const Context& t);
// The tracked values of two contexts, field by field (all units); "" if equal.
std::string compare_values(const Context& a, const Context& b);

// A tracker in the state a fresh real context has.
inline Context fresh_context() {
  Limits limits;
  limits.doublebuffer = 0;  // OSMesa's visual (StateFramebuffers.LimitsAreMesas checks GL_DOUBLEBUFFER)
  Context c(Context::kDefaultDestinations, limits);
  c.set_initial_drawable(OsMesa::kWidth, OsMesa::kHeight);
  return c;
}

// One query of one value through both sides: `real` and `mine` write a Value that
// starts as `unwritten`; `mine` returns false where the tracker leaves the query to GL
// (a defect for the queries the oracles ask). Appends the disagreements (value, NaN
// equal to NaN, and the error each side raised) to `out`, up to about 2,000 bytes.
template <typename Value, typename Real, typename Mine>
void compare_answer(const GlsDispatch& gl, const Context& t, const std::string& what, Value unwritten, Real real,
                    Mine mine, std::string& out) {
  if (out.size() > 2000) return;
  Value r = unwritten, m = unwritten;
  real(&r);
  const bool answered = mine(&m);
  const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
  if (!answered) {
    out += what + ": tracker does not answer\n";
    return;
  }
  bool same = r == m;
  if constexpr (std::is_floating_point_v<Value>) same = same || (std::isnan(r) && std::isnan(m));
  if (!same) out += what + ": mesa " + std::to_string(r) + " tracker " + std::to_string(m) + "\n";
  if (real_error != mine_error)
    out += what + ": mesa raised " + std::to_string(real_error) + ", tracker " + std::to_string(mine_error) + "\n";
}

// One random setter call (random_calls.inc) into `table`.
void random_call(RandomArgs& r, const GlsDispatch* table);
// Attribute stacks (attrib_stack_oracle.cpp): a random push or pop (masks the tracker
// restores exactly), the two stack depths compared, and every level popped (through the
// tracking dispatch into `t` and `gl`) so that a sequence leaves both stacks empty.
GLbitfield random_attrib_mask(RandomArgs& r);
void random_attrib_stack_call(RandomArgs& r, const GlsDispatch* table);
std::string compare_attrib_stack_depths(const GlsDispatch& gl, const Context& t);
void pop_attrib_stacks(const GlsDispatch& gl, Context& t, RandomArgs& r);
// Render mode, selection/feedback buffers, name stack, pixel maps (legacy_oracle.cpp): a
// random call of those (weighted to reach GL_SELECT and fill the name stack); every
// kLegacyPnames pname through the five glGet*v and every map through
// glGetPixelMap{fv,uiv,usv}, values and errors, "" if all agree (`*maps_forwarded` counts
// the queries the tracker left to GL: a map set through an unpack buffer, a pack buffer
// bound); Mesa's render mode, buffers, name stack and maps back to the defaults (the
// pixel unpack buffer unbound).
void random_legacy_call(RandomArgs& r, const GlsDispatch* table);
std::string compare_legacy_state(const GlsDispatch& gl, const Context& t, long* maps_forwarded);
void reset_legacy_state(const GlsDispatch& gl);
// Evaluator maps (evaluator_map_oracle.cpp): a random glMap1{f,d}/glMap2{f,d}; every
// target's GL_COEFF/GL_ORDER/GL_DOMAIN through glGetMap{f,i,d}v, values
// and errors, "" if all agree; Mesa's maps back to their initial values.
void random_evaluator_map_call(RandomArgs& r, const GlsDispatch* table);
std::string compare_evaluator_maps(const GlsDispatch& gl, const Context& t);
void reset_evaluator_maps(const GlsDispatch& gl);
// The legacy client arrays (legacy_array_oracle.cpp): glGetPointerv of every
// kLegacyPointerPnames pname from both sides (the formats and buffers are kLegacyPnames).
std::string compare_legacy_pointers(const GlsDispatch& gl, const Context& t);
// The generated random calls one command at a time (random_calls.inc): how many commands,
// the name of each, one call of it.
int random_call_kinds();
const char* random_call_name(int kind);
void random_call_of_kind(int kind, RandomArgs& r, const GlsDispatch* table);
// Display lists (display_list_oracle.cpp): a random glNewList, glEndList, glCallList(s)
// or glDeleteLists of the pool list names 1..kPoolLists (and 0, unknown names); and, after
// a sequence, the list left open ended through the tracking dispatch into `t` and `gl`
// (errors compared; "" if they agree). Lists are deleted before every sequence.
constexpr GLuint kPoolLists = 4;
void random_list_call(RandomArgs& r, const GlsDispatch* table);
std::string end_list_compilation(const GlsDispatch& gl, Context& t, RandomArgs& r);
// Every list `t` holds (and the pool names) deleted through `table` (both sides), so that
// a sequence's lists are its own; glIsList of the pool names, of every list `t` holds and
// of the name after each, through both; "" if they agree.
void delete_all_lists(const GlsDispatch* table, const Context& t);
std::string compare_lists(const GlsDispatch& gl, const Context& t);
// A table whose setter slots feed current_tracking() (the others are null).
const GlsDispatch* tracking_table();
// Runs random_calls through the tracking dispatch into `t` (and `child` if not null).
void random_calls_tracked(RandomArgs& r, Context& t, const GlsDispatch* child, int count);

}  // namespace gls::state::test
