// Context construction, the glGet answers (GL's conversion rules, as Mesa applies them)
// and Diff/Switch. The setters and tables are generated (gen_state.py).
#include "glstream/state/context.h"

#include <climits>
#include <cstring>
#include <limits>

namespace gls::state {
namespace {

size_t type_size(Type t) {
  switch (t) {
    case Type::Bool: return sizeof(GLboolean);
    case Type::Int: return sizeof(GLint);
    case Type::Uint: return sizeof(GLuint);
    case Type::Enum: return sizeof(GLenum);
    case Type::Float: return sizeof(GLfloat);
    case Type::Double: return sizeof(GLdouble);
  }
  return 0;
}

double raw_component(Type t, const uint8_t* p, int i) {
  switch (t) {
    case Type::Bool: return reinterpret_cast<const GLboolean*>(p)[i];
    case Type::Int: return reinterpret_cast<const GLint*>(p)[i];
    case Type::Uint: return reinterpret_cast<const GLuint*>(p)[i];
    case Type::Enum: return reinterpret_cast<const GLenum*>(p)[i];
    case Type::Float: return reinterpret_cast<const GLfloat*>(p)[i];
    case Type::Double: return reinterpret_cast<const GLdouble*>(p)[i];
  }
  return 0;
}

// A double converted to GLint as Mesa's C casts behave on x86-64: out of range (and
// NaN) gives INT_MIN, the "integer indefinite" value of cvttsd2si.
GLint to_int_like_mesa(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return INT_MIN;
  return GLint(x);
}

// GL's rule for a float queried as an integer: normalized values map [-1,1] linearly
// onto the integer range (Mesa: FLOAT_TO_INT, also for glGetInteger64v), others round
// to nearest (Mesa: IROUND = lroundf cast to int, which keeps the low 32 bits, and
// IROUND64 = llroundf).
GLint float_to_integer(double x, bool normalized) {
  if (normalized) return to_int_like_mesa(2147483647.0 * x);
  return GLint(uint32_t(uint64_t(std::lround(x))));
}

GLint64 float_to_integer64(double x, bool normalized) {
  if (normalized) return to_int_like_mesa(2147483647.0 * x);
  return std::llround(x);
}

const uint8_t* field_data(const Values& v, const FieldInfo& f, unsigned unit) {
  return reinterpret_cast<const uint8_t*>(&v) + f.offset + (f.unit_stride ? size_t(unit) * f.unit_stride : 0);
}

bool item_equal(const Values& a, const Values& b, const ItemInfo& item, unsigned unit) {
  for (unsigned k = 0; k < item.field_count; ++k) {
    const FieldInfo& f = kFields[item.first_field + k];
    if (std::memcmp(field_data(a, f, unit), field_data(b, f, unit), f.count * type_size(f.type)) != 0) return false;
  }
  return true;
}

void copy_item(Values& to, const Values& from, const ItemInfo& item, unsigned unit) {
  for (unsigned k = 0; k < item.field_count; ++k) {
    const FieldInfo& f = kFields[item.first_field + k];
    std::memcpy(const_cast<uint8_t*>(field_data(to, f, unit)), field_data(from, f, unit), f.count * type_size(f.type));
  }
}

}  // namespace

Context::Context(unsigned destinations, const Limits& limits)
    : limits_(limits),
      dirty_(destinations, kItemInstanceCount, kGroupInstanceCount, kGroupCount),
      touched_items_(kItemInstanceCount),
      touched_groups_(kGroupInstanceCount) {
  limits_.max_combined_texture_image_units =
      std::min<int>(limits_.max_combined_texture_image_units, int(kMaxTextureUnits));
  init_defaults(v);
  v.point_size_max[0] = limits_.max_point_size;
}

void Context::set_initial_drawable(int width, int height) {
  const GLint box[4] = {0, 0, width, height};
  std::memcpy(v.viewport, box, sizeof box);
  std::memcpy(v.scissor_box, box, sizeof box);
}

void Context::add_destination(unsigned dest) {
  for (unsigned i = 0; i < kItemCount; ++i) {
    const ItemInfo& item = kItems[i];
    for (unsigned u = 0; u < item.units; ++u)
      if (touched_items_.test(item.first_instance + u))
        dirty_.mark_for(item.first_instance + u, kGroups[item.group].first_instance + u, item.group, dest);
  }
}

int Context::component_count(GLenum pname) {
  const int f = field_for_pname(pname);
  return f < 0 ? 0 : kFields[f].count;
}

const FieldInfo* Context::locate(GLenum pname, const uint8_t** data) const {
  const int index = field_for_pname(pname);
  if (index < 0) return nullptr;
  const FieldInfo& f = kFields[index];
  *data = field_data(v, f, active_unit());
  if (f.fixed_function_unit && active_unit() >= unsigned(limits_.max_texture_units)) {
    static const uint8_t zeros[16] = {};
    if (f.fixed_function_unit == 1) {
      *data = zeros;
    } else {
      error(GL_INVALID_VALUE);
      *data = nullptr;
    }
  }
  return &f;
}

bool Context::color_clamping() const {
  const GLenum c = v.clamp_fragment_color[0];
  return c == GL_TRUE || (c == GL_FIXED_ONLY && draw_buffer_fixed_point());
}

// Framebuffer objects' attachments are object state the tracker does not have yet: a
// bound FBO is taken to have none (no fixed-point color, no stencil bits), as Mesa
// answers for one.
bool Context::draw_buffer_fixed_point() const {
  return v.draw_framebuffer_binding[0] == 0 ? limits_.fixed_point_color : false;
}

int Context::draw_buffer_stencil_bits() const {
  return v.draw_framebuffer_binding[0] == 0 ? limits_.stencil_bits : 0;
}

double Context::component(const FieldInfo& f, const uint8_t* data, int i) const {
  double x = raw_component(f.type, data, i);
  if (f.clamped_color && color_clamping()) x = std::clamp(x, 0.0, 1.0);
  // Mesa returns the stencil reference clamped to the stencil buffer's range.
  if (f.pname == GL_STENCIL_REF || f.pname == GL_STENCIL_BACK_REF)
    x = std::clamp(x, 0.0, double((1u << draw_buffer_stencil_bits()) - 1));
  return x;
}

template <typename T, typename Convert>
bool Context::read_components(GLenum pname, T* out, Convert convert) const {
  const uint8_t* data;
  const FieldInfo* f = locate(pname, &data);
  if (!f) return false;
  if (!data) return true;  // refused: error recorded
  for (int i = 0; i < f->count; ++i) out[i] = convert(*f, component(*f, data, i));
  return true;
}

bool Context::get_booleanv(GLenum pname, GLboolean* out) const {
  // A stored GLboolean comes back as stored (Mesa keeps e.g. glSampleCoverage's `invert`
  // unnormalized); everything else is "nonzero is GL_TRUE".
  return read_components(pname, out, [](const FieldInfo& f, double x) -> GLboolean {
    return f.type == Type::Bool ? GLboolean(x) : x != 0.0 ? GL_TRUE : GL_FALSE;
  });
}

bool Context::get_integerv(GLenum pname, GLint* out) const {
  return read_components(pname, out, [](const FieldInfo& f, double x) -> GLint {
    switch (f.type) {
      case Type::Float:
      case Type::Double: return float_to_integer(x, f.normalized);
      case Type::Uint: return GLint(std::min(x, double(INT_MAX)));  // Mesa: MIN2(v, INT_MAX)
      default: return GLint(x);
    }
  });
}

bool Context::get_integer64v(GLenum pname, GLint64* out) const {
  return read_components(pname, out, [](const FieldInfo& f, double x) -> GLint64 {
    switch (f.type) {
      case Type::Float:
      case Type::Double: return float_to_integer64(x, f.normalized);
      default: return GLint64(x);
    }
  });
}

bool Context::get_floatv(GLenum pname, GLfloat* out) const {
  return read_components(pname, out, [](const FieldInfo& f, double x) -> GLfloat {
    return f.type == Type::Bool ? (x != 0.0 ? 1.0f : 0.0f) : GLfloat(x);  // Mesa: BOOLEAN_TO_FLOAT
  });
}

bool Context::get_doublev(GLenum pname, GLdouble* out) const {
  return read_components(pname, out, [](const FieldInfo&, double x) { return x; });
}

bool Context::is_enabled(GLenum cap, GLboolean* out) const {
  if (!is_enable_cap(cap)) return false;
  return get_booleanv(cap, out);
}

namespace {
// Emits one item if it differs; the per-item step of Diff, Switch and the full resend.
inline void emit_if_different(const Values& from, const Values& to, unsigned i, unsigned u, const GlsDispatch* d,
                              UnitCursor& cursor, EmitStats& stats) {
  const ItemInfo& item = kItems[i];
  if (item_equal(from, to, item, u)) return;
  emit_item(i, u, to, d, cursor);
  if (item.wire_bytes == 0) return;  // the active unit: finish() emits it
  ++stats.calls;
  stats.bytes += item.wire_bytes;
}

// Puts the destination's active unit back to `want` after per-unit items moved it.
void finish(UnitCursor& cursor, GLenum want, const GlsDispatch* d, EmitStats& stats) {
  if (cursor.active != want) {
    d->glActiveTexture(want);
    ++cursor.switches;
  }
  stats.calls += cursor.switches;
  stats.bytes += cursor.switches * 8;  // opcode + GLenum
}
}  // namespace

EmitStats diff(Context& from, Context& to, const GlsDispatch* d, unsigned dest) {
  EmitStats stats;
  DirtyBits& bits = to.dirty_;
  if (!bits.context(dest)) return stats;
  UnitCursor cursor(from.v.active_texture[0]);
  for (unsigned g = 0; g < kGroupCount; ++g) {
    const GroupInfo& group = kGroups[g];
    if (!bits.kind(g, dest)) continue;
    bits.clear_kind(g, dest);
    for (unsigned u = 0; u < group.units; ++u) {
      if (!bits.group(group.first_instance + u, dest)) continue;
      bits.clear_group(group.first_instance + u, dest);
      for (unsigned i = group.first_item; i < unsigned(group.first_item + group.item_count); ++i) {
        const ItemInfo& item = kItems[i];
        if (!bits.item(item.first_instance + u, dest)) continue;
        bits.clear_item(item.first_instance + u, dest);
        if (item_equal(from.v, to.v, item, u)) continue;
        emit_if_different(from.v, to.v, i, u, d, cursor, stats);
        copy_item(from.v, to.v, item, u);
      }
    }
  }
  // Per-unit items moved the destination's active unit: put back the one `to` has.
  finish(cursor, to.v.active_texture[0], d, stats);
  bits.clear_context(dest);
  return stats;
}

EmitStats switch_context(const Context& from, const Context& to, const GlsDispatch* d) {
  EmitStats stats;
  UnitCursor cursor(from.v.active_texture[0]);
  for (unsigned g = 0; g < kGroupCount; ++g) {
    const GroupInfo& group = kGroups[g];
    for (unsigned u = 0; u < group.units; ++u) {
      const uint32_t gi = group.first_instance + u;
      if (!from.touched_groups_.test(gi) && !to.touched_groups_.test(gi)) continue;
      for (unsigned i = group.first_item; i < unsigned(group.first_item + group.item_count); ++i) {
        const uint32_t ii = kItems[i].first_instance + u;
        if (!from.touched_items_.test(ii) && !to.touched_items_.test(ii)) continue;
        emit_if_different(from.v, to.v, i, u, d, cursor, stats);
      }
    }
  }
  finish(cursor, to.v.active_texture[0], d, stats);
  return stats;
}

EmitStats emit_full(const Context& c, const GlsDispatch* d) {
  EmitStats stats;
  UnitCursor cursor(GL_TEXTURE0);
  for (unsigned i = 0; i < kItemCount; ++i) {
    for (unsigned u = 0; u < kItems[i].units; ++u) {
      if (kItems[i].wire_bytes == 0) continue;  // restored by finish()
      // Fixed-function per-unit state exists only on the first units.
      const FieldInfo& f = kFields[kItems[i].first_field];
      if (f.fixed_function_unit && u >= unsigned(c.limits().max_texture_units)) continue;
      emit_item(i, u, c.values(), d, cursor);
      ++stats.calls;
      stats.bytes += kItems[i].wire_bytes;
    }
  }
  finish(cursor, c.values().active_texture[0], d, stats);
  return stats;
}

}  // namespace gls::state
