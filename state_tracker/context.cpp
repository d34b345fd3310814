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
    case Type::Int64: return sizeof(GLint64);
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
    case Type::Int64: return double(reinterpret_cast<const GLint64*>(p)[i]);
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

// Most fields are 1 to 16 bytes: compared inline (memcmp's call dominated Diff).
inline bool same_bytes(const uint8_t* a, const uint8_t* b, size_t n) {
  uint32_t x, y;
  uint64_t p[2], q[2];
  switch (n) {
    case 1: return *a == *b;
    case 4: std::memcpy(&x, a, 4), std::memcpy(&y, b, 4); return x == y;
    case 8: std::memcpy(p, a, 8), std::memcpy(q, b, 8); return p[0] == q[0];
    case 16: std::memcpy(p, a, 16), std::memcpy(q, b, 16); return p[0] == q[0] && p[1] == q[1];
    default: return std::memcmp(a, b, n) == 0;
  }
}

// Unit `ua` of `a` against unit `ub` of `b`.
bool units_equal(const Values& a, unsigned ua, const Values& b, unsigned ub, const ItemInfo& item) {
  for (unsigned k = 0; k < item.field_count; ++k) {
    const FieldInfo& f = kFields[item.first_field + k];
    if (!same_bytes(field_data(a, f, ua), field_data(b, f, ub), f.count * type_size(f.type))) return false;
  }
  return true;
}

bool item_equal(const Values& a, const Values& b, const ItemInfo& item, unsigned unit) {
  return units_equal(a, unit, b, unit, item);
}

void copy_item(Values& to, const Values& from, const ItemInfo& item, unsigned unit) {
  for (unsigned k = 0; k < item.field_count; ++k) {
    const FieldInfo& f = kFields[item.first_field + k];
    uint8_t* out = const_cast<uint8_t*>(field_data(to, f, unit));
    const uint8_t* in = field_data(from, f, unit);
    switch (const size_t n = f.count * type_size(f.type)) {  // small sizes inline, as in same_bytes
      case 1: *out = *in; break;
      case 4: std::memcpy(out, in, 4); break;
      case 16: std::memcpy(out, in, 16); break;
      default: std::memcpy(out, in, n); break;
    }
  }
}

// Marks a mirror's copy of an item as unknown: all bits set, which no tracked value has
// (a NaN pattern for floats, name 0xFFFFFFFF for objects), so it differs from any value.
void poison_item(Values& v, const ItemInfo& item, unsigned unit) {
  for (unsigned k = 0; k < item.field_count; ++k) {
    const FieldInfo& f = kFields[item.first_field + k];
    std::memset(const_cast<uint8_t*>(field_data(v, f, unit)), 0xFF, f.count * type_size(f.type));
  }
}

}  // namespace

Context::Context(unsigned destinations, const Limits& limits)
    : limits_(limits),
      dirty_(destinations, kItemInstanceCount, kGroupInstanceCount, kGroupCount),
      touched_items_(kItemInstanceCount),
      touched_groups_(kGroupInstanceCount),
      touched_kinds_(kGroupCount) {
  for (unsigned k = 1; k < kUnitKindCount; ++k)
    limits_.*kUnitLimits[k] = std::clamp<int>(limits_.*kUnitLimits[k], 0, int(kUnitBounds[k]));
  init_defaults(v);
  init_window_buffers();
  v.point_size_max[0] = limits_.max_point_size;
  const GLfloat white[4] = {1, 1, 1, 1};  // light 0's diffuse and specular
  std::memcpy(v.light_diffuse[0], white, sizeof white);
  std::memcpy(v.light_specular[0], white, sizeof white);
}

void Context::set_initial_drawable(int width, int height) {
  for (unsigned vp = 0; vp < kMaxViewports; ++vp) {
    const GLfloat viewport[4] = {0, 0, GLfloat(width), GLfloat(height)};
    const GLint box[4] = {0, 0, width, height};
    std::memcpy(v.viewport[vp], viewport, sizeof viewport);
    std::memcpy(v.scissor_box[vp], box, sizeof box);
  }
}

void Context::switch_transform_feedback_object(GLuint id) {
  const GLuint bound = v.transform_feedback_binding[0];
  if (id == bound) return;
  TransformFeedbackSlots& old_slots = transform_feedback_objects_[bound];
  for (unsigned i = 0; i < kMaxTransformFeedbackBuffers; ++i) {
    old_slots.buffer[i] = v.transform_feedback_buffer_slot_binding[i][0];
    old_slots.start[i] = v.transform_feedback_buffer_slot_start[i][0];
    old_slots.size[i] = v.transform_feedback_buffer_slot_size[i][0];
  }
  set_transform_feedback_binding(id);
  const auto found = transform_feedback_objects_.find(id);
  const TransformFeedbackSlots fresh{};
  const TransformFeedbackSlots& slots = found != transform_feedback_objects_.end() ? found->second : fresh;
  for (unsigned i = 0; i < kMaxTransformFeedbackBuffers; ++i)
    set_transform_feedback_buffer_slot(i, slots.buffer[i], slots.start[i], slots.size[i]);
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

int Context::indexed_component_count(GLenum pname) {
  const int f = field_for_indexed_pname(pname);
  return f < 0 ? 0 : kFields[f].count;
}

const FieldInfo* Context::locate(GLenum pname, const uint8_t** data) const {
  const int index = field_for_pname(pname);
  if (index < 0) return nullptr;
  const FieldInfo& f = kFields[index];
  // Texture unit state answers for the active unit, per-index state for index 0.
  const bool per_active_unit = f.unit_kind == kUnits_texture || f.unit_kind == kUnits_texture_coord;
  if (f.fixed_function_unit && per_active_unit && active_unit() >= unsigned(limits_.max_texture_units)) {
    static const uint8_t zeros[16] = {};
    if (f.fixed_function_unit == 1) {
      *data = zeros;
    } else {
      error(f.fixed_function_unit == 2 ? GL_INVALID_VALUE : GL_INVALID_OPERATION);
      *data = nullptr;
    }
    return &f;
  }
  *data = field_data(v, f, per_active_unit ? active_unit() : 0);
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
  double derived[16];
  int count = 0;
  bool normalized = false;
  // The raster position (raster_position.cpp): floats, as Mesa's TYPE_FLOAT(N)_4.
  const bool raster = raster_query(pname, derived, &count, &normalized);
  if (raster || derived_query(pname, derived, &count, &normalized)) {
    const FieldInfo as = {"(derived)", pname, raster || normalized ? Type::Float : Type::Int, uint16_t(count),
                          normalized, false, 0, 0, 0, 0, 0, true, 0, normalized && !raster};
    for (int i = 0; i < count; ++i) out[i] = convert(as, derived[i]);
    return true;
  }
  const uint8_t* data;
  const FieldInfo* f = locate(pname, &data);
  if (!f) return false;
  if (group_left_to_gl(kItems[f->item].group)) return false;  // multi_binds.cpp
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
  if (legacy_array_stride_unwritten_as_int64(pname)) return true;  // (legacy_arrays.cpp)
  return read_components(pname, out, [](const FieldInfo& f, double x) -> GLint64 {
    // Matrices (the approximate fields): Mesa's TYPE_MATRIX maps onto the 64-bit range
    // (FLOAT_TO_INT64; out of range, as cvttsd2si gives it, INT64_MIN).
    if (f.approximate) {
      const double y = 9223372036854775807.0 * x;
      return y >= -9223372036854775808.0 && y < 9223372036854775808.0 ? GLint64(y) : INT64_MIN;
    }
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

// Mesa's indexed queries (find_value_indexed) hand out these values as int, int64,
// float or double: GLuint state as a signed int, floats rounded for glGetIntegeri_v
// (not normalized, unlike glGetIntegerv(GL_DEPTH_RANGE)).
template <typename T, typename Convert>
bool Context::read_indexed_components(GLenum pname, GLuint index, T* out, Convert convert,
                                      bool floats_unanswered) const {
  const int found = field_for_indexed_pname(pname);
  GLint64 binding_value = 0;
  bool refused = false;
  if (found < 0 && vertex_binding_indexed(pname, index, &binding_value, &refused)) {  // the bound VAO's
    // Mesa's INT64_TO_INT for glGetIntegeri_v of the offset; exact for the other forms.
    if (!refused) out[0] = convert(false, double(std::clamp<GLint64>(binding_value, INT_MIN, INT_MAX)));
    if (!refused && sizeof(T) == 8) out[0] = T(binding_value);
    return true;
  }
  if (found < 0) return false;
  const FieldInfo& f = kFields[found];
  // An image unit's texture may be a name only GL knows (image_units.cpp).
  if (f.unit_kind == kUnits_image_unit && objects_left_to_gl_) return false;
  if (group_left_to_gl(kItems[f.item].group)) return false;  // multi_binds.cpp
  if (f.indexed == 2) {  // glIsEnabledi only
    error(GL_INVALID_ENUM);
    return true;
  }
  if (index >= unit_limit(f.unit_kind)) {
    error(GL_INVALID_VALUE);
    return true;
  }
  const bool is_float = f.type == Type::Float || f.type == Type::Double;
  if (is_float && floats_unanswered) return true;
  const uint8_t* data = field_data(v, f, index);
  for (int i = 0; i < f.count; ++i) {
    double x = raw_component(f.type, data, i);
    if (f.type == Type::Uint) x = double(GLint(reinterpret_cast<const GLuint*>(data)[i]));
    out[i] = convert(is_float, x);
  }
  return true;
}

bool Context::get_booleani_v(GLenum pname, GLuint index, GLboolean* out) const {
  return read_indexed_components(
      pname, index, out, [](bool, double x) -> GLboolean { return x != 0.0 ? GL_TRUE : GL_FALSE; }, true);
}

bool Context::get_integeri_v(GLenum pname, GLuint index, GLint* out) const {
  return read_indexed_components(pname, index, out, [](bool is_float, double x) -> GLint {
    return is_float ? float_to_integer(x, false) : GLint(int64_t(x));
  });
}

bool Context::get_integer64i_v(GLenum pname, GLuint index, GLint64* out) const {
  return read_indexed_components(
      pname, index, out, [](bool, double x) -> GLint64 { return GLint64(x); }, true);
}

bool Context::get_floati_v(GLenum pname, GLuint index, GLfloat* out) const {
  return read_indexed_components(pname, index, out, [](bool, double x) { return GLfloat(x); });
}

bool Context::get_doublei_v(GLenum pname, GLuint index, GLdouble* out) const {
  return read_indexed_components(pname, index, out, [](bool, double x) { return x; });
}

namespace {
template <typename T, typename Convert>
bool read_light(const Context& c, const Values& v, GLenum light, GLenum pname, T* out, Convert convert) {
  const int found = field_for_light_pname(pname);
  if (found < 0) return false;
  const FieldInfo& f = kFields[found];
  const GLuint l = light - GL_LIGHT0;
  if (light < GL_LIGHT0 || l >= c.unit_limit(kUnits_light)) return false;
  const GLfloat* data = reinterpret_cast<const GLfloat*>(field_data(v, f, l));
  for (int i = 0; i < f.count; ++i) out[i] = convert(f, data[i]);
  return true;
}
}  // namespace

bool Context::get_lightfv(GLenum light, GLenum pname, GLfloat* out) const {
  if (field_for_light_pname(pname) >= 0 && (light < GL_LIGHT0 || light - GL_LIGHT0 >= unit_limit(kUnits_light))) {
    error(GL_INVALID_ENUM);
    return true;
  }
  return read_light(*this, v, light, pname, out, [](const FieldInfo&, GLfloat x) { return x; });
}

bool Context::get_lightiv(GLenum light, GLenum pname, GLint* out) const {
  if (field_for_light_pname(pname) >= 0 && (light < GL_LIGHT0 || light - GL_LIGHT0 >= unit_limit(kUnits_light))) {
    error(GL_INVALID_ENUM);
    return true;
  }
  return read_light(*this, v, light, pname, out, [](const FieldInfo& f, GLfloat x) {
    return f.normalized ? float_to_integer(x, true) : to_int_like_mesa(x);
  });
}

bool Context::is_enabledi(GLenum cap, GLuint index, GLboolean* out) const {
  const int found = field_for_indexed_pname(cap);
  if (found < 0 || !is_indexed_cap(cap)) return false;
  const FieldInfo& f = kFields[found];
  if (index >= unit_limit(f.unit_kind)) {
    error(GL_INVALID_VALUE);
    *out = GL_FALSE;
    return true;
  }
  *out = *field_data(v, f, index) ? GL_TRUE : GL_FALSE;
  return true;
}

namespace {
void count(EmitStats& stats, uint32_t wire_bytes) {
  if (wire_bytes == 0) return;  // the active unit: finish() emits it
  ++stats.calls;
  stats.bytes += wire_bytes;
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

// Whether one broadcast call (glBlendFunc: every draw buffer) beats per-unit calls for
// the units (below `limit`) of an item that differ between `from` and `to`. Returns the
// unit of `to` whose value (the most common one) the broadcast should set, or -1. The
// units holding another value then get per-unit calls after it.
int broadcast_source(const Values& from, const Values& to, const ItemInfo& item, unsigned limit) {
  if (item.broadcast_wire_bytes == 0 || limit < 2) return -1;
  unsigned differing = 0;
  bool uniform = true;
  for (unsigned u = 0; u < limit; ++u) {
    differing += !units_equal(from, u, to, u, item);
    uniform = uniform && (u == 0 || units_equal(to, u, to, 0, item));
  }
  if (differing < 2) return -1;
  if (uniform) return 0;  // the common case: glBlendFunc & co. set every unit alike
  unsigned best = 0, best_count = 0;
  for (unsigned u = 0; u < limit && best_count * 2 <= limit; ++u) {
    unsigned n = 0;
    for (unsigned w = 0; w < limit; ++w) n += units_equal(to, w, to, u, item);
    if (n > best_count) best = u, best_count = n;
  }
  const unsigned calls = 1 + (limit - best_count);
  return calls < differing ? int(best) : -1;
}

// Emits the broadcast of unit `source`, then every unit holding another value; updates
// `mirror` (if any) to `to`. False, emitting nothing, if the value has no broadcast form.
bool send_broadcast(const Values& to, unsigned i, unsigned source, unsigned limit, const GlsDispatch* d,
                    UnitCursor& cursor, EmitStats& stats, Values* mirror) {
  const ItemInfo& item = kItems[i];
  if (!emit_broadcast(i, source, to, d)) return false;
  count(stats, item.broadcast_wire_bytes);
  for (unsigned u = 0; u < limit; ++u) {
    if (!units_equal(to, u, to, source, item)) {
      emit_item(i, u, to, nullptr, d, cursor);
      count(stats, item.wire_bytes);
    }
    if (mirror) copy_item(*mirror, to, item, u);
  }
  return true;
}
}  // namespace

// The destination's copy of `target` (all units) changed as a side effect of a call Diff
// emitted: the mirror forgets it and `dest` needs it again (its group comes later in
// this walk, which the generator checks).
void invalidate_for(Context& from, Context& to, unsigned target, unsigned dest) {
  const ItemInfo& item = kItems[target];
  const GroupInfo& group = kGroups[item.group];
  for (unsigned u = 0; u < to.unit_limit(item.unit_kind); ++u) {
    poison_item(from.v, item, u);
    to.dirty_.mark_for(item.first_instance + u, group.first_instance + u, item.group, dest);
  }
}

EmitStats diff(Context& from, Context& to, const GlsDispatch* d, unsigned dest) {
  EmitStats stats;
  DirtyBits& bits = to.dirty_;
  if (!bits.context(dest)) return stats;
  UnitCursor cursor(from.v.active_texture[0]);
  for (unsigned g = 0; g < kGroupCount; ++g) {
    const GroupInfo& group = kGroups[g];
    if (!bits.kind(g, dest)) continue;
    bits.clear_kind(g, dest);
    const unsigned limit = to.unit_limit(group.unit_kind);
    for (unsigned u = 0; u < group.units; ++u) {
      if (!bits.group(group.first_instance + u, dest)) continue;
      bits.clear_group(group.first_instance + u, dest);
      for (unsigned i = group.first_item; i < unsigned(group.first_item + group.item_count); ++i) {
        const ItemInfo& item = kItems[i];
        if (!bits.item(item.first_instance + u, dest)) continue;
        bits.clear_item(item.first_instance + u, dest);
        if (item_equal(from.v, to.v, item, u)) continue;
        const int source = broadcast_source(from.v, to.v, item, limit);
        if (source >= 0 && send_broadcast(to.v, i, unsigned(source), limit, d, cursor, stats, &from.v)) {
          for (unsigned w = 0; w < limit; ++w) bits.clear_item(item.first_instance + w, dest);
        } else {
          emit_item(i, u, to.v, &from.v, d, cursor);
          count(stats, item.wire_bytes);
          copy_item(from.v, to.v, item, u);
        }
        if (item.invalidates >= 0) invalidate_for(from, to, unsigned(item.invalidates), dest);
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
  // Items whose destination value an emitted call changed (emitted whatever `from` has);
  // per item, whether it goes unit by unit (1) or was sent by a broadcast (2).
  bool forced[kItemCount] = {}, forced_group[kGroupCount] = {};
  uint8_t plan[kItemCount] = {};
  for (unsigned g = 0; g < kGroupCount; ++g) {
    const GroupInfo& group = kGroups[g];
    if (!forced_group[g] && !from.touched_kinds_.test(g) && !to.touched_kinds_.test(g)) continue;
    const unsigned limit = to.unit_limit(group.unit_kind);
    for (unsigned u = 0; u < group.units; ++u) {
      const uint32_t gi = group.first_instance + u;
      if (!forced_group[g] && !from.touched_groups_.test(gi) && !to.touched_groups_.test(gi)) continue;
      for (unsigned i = group.first_item; i < unsigned(group.first_item + group.item_count); ++i) {
        const ItemInfo& item = kItems[i];
        const uint32_t ii = item.first_instance + u;
        if (plan[i] == 2) continue;
        const bool force = forced[i] && u < limit;
        if (!force && !from.touched_items_.test(ii) && !to.touched_items_.test(ii)) continue;
        if (!force && item_equal(from.v, to.v, item, u)) continue;
        if (plan[i] == 0) {
          const int source = force ? -1 : broadcast_source(from.v, to.v, item, limit);
          plan[i] = source >= 0 && send_broadcast(to.v, i, unsigned(source), limit, d, cursor, stats, nullptr) ? 2 : 1;
          if (plan[i] == 2) continue;
        }
        {
          emit_item(i, u, to.v, &from.v, d, cursor);
          count(stats, item.wire_bytes);
        }
        if (item.invalidates >= 0) {
          forced[item.invalidates] = true;
          forced_group[kItems[item.invalidates].group] = true;
        }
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
    const unsigned limit = c.unit_limit(kItems[i].unit_kind);
    for (unsigned u = 0; u < limit; ++u) {
      if (kItems[i].wire_bytes == 0) continue;  // restored by finish()
      // Fixed-function per-unit state exists only on the first units.
      const FieldInfo& f = kFields[kItems[i].first_field];
      if (f.fixed_function_unit && u >= unsigned(c.limits().max_texture_units)) continue;
      emit_item(i, u, c.values(), nullptr, d, cursor);
      count(stats, kItems[i].wire_bytes);
    }
  }
  finish(cursor, c.values().active_texture[0], d, stats);
  return stats;
}

}  // namespace gls::state
