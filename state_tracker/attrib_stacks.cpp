// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib, as Mesa 22.3's
// attrib.c restores them: which tracked item each attribute bit brings back, over which
// units, through which calls (the blend functions and the fog color go through the
// setters, as Mesa's pop calls _mesa_BlendFuncSeparate and _mesa_Fogfv), and Mesa's
// "only what changed since the push" rule (ctx->PopAttribState). A pop that restores
// state the tracker does not hold (texture objects) is flagged: take_inexact_pop() tells
// the send SPU to stop answering locally.
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

// Mesa's MAX_ATTRIB_STACK_DEPTH and MAX_CLIENT_ATTRIB_STACK_DEPTH.
constexpr size_t kMaxAttribStackDepth = 16;

struct Rule {
  GLbitfield bits = 0;                // the glPushAttrib bits that restore the item
  GLbitfield client_bits = 0;         // the glPushClientAttrib bits
  bool fixed_function_units = false;  // only units below GL_MAX_TEXTURE_UNITS
  GLbitfield changed_bits = 0;        // the ctx->PopAttribState bits a change sets (Rules)
};

Rule rule_of(unsigned item) {
  constexpr GLbitfield E = GL_ENABLE_BIT;
  switch (item) {
    // The enables pop_enable_group restores, with the group that restores them too.
    case kItem_enable_alpha_test: case kItem_enable_color_logic_op: case kItem_enable_index_logic_op:
    case kItem_enable_dither: case kItem_enable_framebuffer_srgb: case kItem_enable_blend:
      return {E | GL_COLOR_BUFFER_BIT};
    case kItem_enable_auto_normal:
    case kItem_enable_map1_color_4: case kItem_enable_map1_index: case kItem_enable_map1_normal:
    case kItem_enable_map1_texture_coord_1: case kItem_enable_map1_texture_coord_2:
    case kItem_enable_map1_texture_coord_3: case kItem_enable_map1_texture_coord_4:
    case kItem_enable_map1_vertex_3: case kItem_enable_map1_vertex_4:
    case kItem_enable_map2_color_4: case kItem_enable_map2_index: case kItem_enable_map2_normal:
    case kItem_enable_map2_texture_coord_1: case kItem_enable_map2_texture_coord_2:
    case kItem_enable_map2_texture_coord_3: case kItem_enable_map2_texture_coord_4:
    case kItem_enable_map2_vertex_3: case kItem_enable_map2_vertex_4:
      return {E | GL_EVAL_BIT};
    case kItem_enable_cull_face: case kItem_enable_polygon_offset_fill: case kItem_enable_polygon_offset_line:
    case kItem_enable_polygon_offset_point: case kItem_enable_polygon_smooth: case kItem_enable_polygon_stipple:
      return {E | GL_POLYGON_BIT};
    case kItem_enable_depth_clamp: case kItem_enable_normalize: case kItem_enable_rescale_normal:
    case kItem_enable_clip_distance0: case kItem_enable_clip_distance1: case kItem_enable_clip_distance2:
    case kItem_enable_clip_distance3: case kItem_enable_clip_distance4: case kItem_enable_clip_distance5:
    case kItem_enable_clip_distance6: case kItem_enable_clip_distance7:
      return {E | GL_TRANSFORM_BIT};
    case kItem_enable_depth_test: return {E | GL_DEPTH_BUFFER_BIT};
    case kItem_enable_fog: return {E | GL_FOG_BIT};
    case kItem_enable_lighting: case kItem_enable_color_material: return {E | GL_LIGHTING_BIT};
    // Mesa 22.3's pop_enable_group leaves the light enables alone (tested: a
    // glEnable(GL_LIGHTi) under GL_ENABLE_BIT survives its pop); the lighting group's pop
    // restores them.
    case kItem_enable_light0: case kItem_enable_light1: case kItem_enable_light2: case kItem_enable_light3:
    case kItem_enable_light4: case kItem_enable_light5: case kItem_enable_light6: case kItem_enable_light7:
      return {GL_LIGHTING_BIT};
    case kItem_enable_line_smooth: case kItem_enable_line_stipple: return {E | GL_LINE_BIT};
    case kItem_enable_point_smooth: case kItem_enable_point_sprite: return {E | GL_POINT_BIT};
    case kItem_enable_stencil_test: case kItem_enable_stencil_test_two_side_ext: return {E | GL_STENCIL_BUFFER_BIT};
    case kItem_enable_multisample: case kItem_enable_sample_alpha_to_coverage: case kItem_enable_sample_alpha_to_one:
    case kItem_enable_sample_coverage:
      return {E | GL_MULTISAMPLE_BIT};
    case kItem_enable_scissor_test: return {E | GL_SCISSOR_BIT};
    case kItem_enable_raster_position_unclipped_ibm: case kItem_enable_vertex_program_arb:
    case kItem_enable_program_point_size: case kItem_enable_vertex_program_two_side:
    case kItem_enable_fragment_program_arb:
      return {E};
    // Fixed-function texture unit state: Mesa keeps it for GL_MAX_TEXTURE_UNITS units.
    case kItem_enable_texture_1d: case kItem_enable_texture_2d: case kItem_enable_texture_3d:
    case kItem_enable_texture_cube_map: case kItem_enable_texture_rectangle: case kItem_enable_texture_gen_s:
    case kItem_enable_texture_gen_t: case kItem_enable_texture_gen_r: case kItem_enable_texture_gen_q:
      return {E | GL_TEXTURE_BIT, 0, true};
    case kItem_coord_replace: return {GL_POINT_BIT};  // ctx->Point.CoordReplace
    case kItem_viewport: case kItem_depth_range: return {GL_VIEWPORT_BIT};
    case kItem_scissor_box: return {GL_SCISSOR_BIT};
    case kItem_color_clear_value: case kItem_index_clear_value: case kItem_color_writemask: case kItem_index_writemask:
    case kItem_blend_color:
    case kItem_alpha_func: case kItem_logic_op_mode: case kItem_clamp_fragment_color: case kItem_clamp_read_color:
      return {GL_COLOR_BUFFER_BIT};
    case kItem_blend_func: case kItem_blend_equation: return {};  // restore_blend()
    case kItem_depth_clear_value: case kItem_depth_writemask: case kItem_depth_func: return {GL_DEPTH_BUFFER_BIT};
    case kItem_stencil_clear_value: case kItem_stencil_writemask: case kItem_stencil_back_writemask:
    case kItem_stencil_func_front: case kItem_stencil_op_front: case kItem_stencil_func_back:
    case kItem_stencil_op_back:
      return {GL_STENCIL_BUFFER_BIT};
    case kItem_accum_clear_value: return {GL_ACCUM_BUFFER_BIT};
    case kItem_cull_face_mode: case kItem_front_face: case kItem_polygon_mode_front: case kItem_polygon_offset:
      return {GL_POLYGON_BIT};
    case kItem_line_width: case kItem_line_stipple: return {GL_LINE_BIT};
    case kItem_point_size: case kItem_point_size_min: case kItem_point_size_max:
    case kItem_point_distance_attenuation: case kItem_point_fade_threshold_size:
    case kItem_point_sprite_coord_origin:
      return {GL_POINT_BIT};
    case kItem_shade_model: case kItem_clamp_vertex_color: return {GL_LIGHTING_BIT};
    case kItem_sample_coverage: return {GL_MULTISAMPLE_BIT};
    case kItem_perspective_correction_hint: case kItem_point_smooth_hint: case kItem_line_smooth_hint:
    case kItem_polygon_smooth_hint: case kItem_fog_hint: case kItem_texture_compression_hint:
      return {GL_HINT_BIT};
    case kItem_fog_mode: case kItem_fog_density: case kItem_fog_start: case kItem_fog_end: case kItem_fog_index:
      return {GL_FOG_BIT};
    case kItem_fog_color: return {};  // restore_fog_color()
    case kItem_matrix_mode: case kItem_clip_control: case kItem_clip_plane: return {GL_TRANSFORM_BIT};
    case kItem_list_base: return {GL_LIST_BIT};
    case kItem_active_texture: case kItem_texture_lod_bias: return {GL_TEXTURE_BIT, 0, item == kItem_texture_lod_bias};
    // GL_TEXTURE_BINDING_2D_MULTISAMPLE(_ARRAY) and sampler bindings are not in the group.
    case kItem_texture_binding_2d_multisample: case kItem_texture_binding_2d_multisample_array:
    case kItem_sampler_binding:
      return {};
    // ctx->Pack/Unpack: copy_pixelstore copies these and the buffer binding, not the
    // compressed block sizes.
    case kItem_pack_swap_bytes: case kItem_pack_lsb_first: case kItem_pack_row_length: case kItem_pack_image_height:
    case kItem_pack_skip_rows: case kItem_pack_skip_pixels: case kItem_pack_skip_images: case kItem_pack_alignment:
    case kItem_pack_invert_mesa: case kItem_unpack_swap_bytes: case kItem_unpack_lsb_first:
    case kItem_unpack_row_length: case kItem_unpack_image_height: case kItem_unpack_skip_rows:
    case kItem_unpack_skip_pixels: case kItem_unpack_skip_images: case kItem_unpack_alignment:
    case kItem_pixel_pack_buffer_binding: case kItem_pixel_unpack_buffer_binding:
      return {0, GL_CLIENT_PIXEL_STORE_BIT};
    // copy_array_attrib: the client active texture and primitive restart (the vertex
    // array object: restore_client_vertex_array).
    case kItem_client_active_texture: case kItem_enable_primitive_restart:
    case kItem_enable_primitive_restart_fixed_index: case kItem_primitive_restart_index:
      return {0, GL_CLIENT_VERTEX_ARRAY_BIT};
    default: break;
  }
  switch (kItems[item].group) {
    case kGroup_pixel_transfer: return {GL_PIXEL_MODE_BIT};
    case kGroup_evaluator: return {GL_EVAL_BIT};
    case kGroup_lighting: case kGroup_light: case kGroup_material: return {GL_LIGHTING_BIT};
    case kGroup_tex_gen: case kGroup_texture_env: return {GL_TEXTURE_BIT, 0, true};
    case kGroup_current: case kGroup_current_texture: case kGroup_vertex_attrib: return {GL_CURRENT_BIT};
    case kGroup_texture_binding: return {GL_TEXTURE_BIT};
    default: return {};
  }
}

// The groups a change of the item marks in Mesa's ctx->PopAttribState beyond those that
// restore it (Mesa's setters name the group of the struct the value lives in).
GLbitfield changed_only_bits(unsigned item) {
  switch (item) {
    case kItem_provoking_vertex: return GL_LIGHTING_BIT;  // ctx->Light.ProvokingVertex
    case kItem_clamp_fragment_color: return GL_ENABLE_BIT;  // (tested, as glClampColor's others)
    // glEnable(GL_LIGHTi) marks GL_ENABLE_BIT too (tested: it makes the enable group's pop
    // restore another enable changed inside a nested push/pop).
    case kItem_enable_light0: case kItem_enable_light1: case kItem_enable_light2: case kItem_enable_light3:
    case kItem_enable_light4: case kItem_enable_light5: case kItem_enable_light6: case kItem_enable_light7:
      return GL_ENABLE_BIT;
    case kItem_enable_color_sum: return GL_ENABLE_BIT | GL_FOG_BIT;
    case kItem_fog_coord_src: return GL_FOG_BIT;
    case kItem_generate_mipmap_hint: case kItem_fragment_shader_derivative_hint: return GL_HINT_BIT;
    case kItem_min_sample_shading: case kItem_sample_mask_value: return GL_MULTISAMPLE_BIT;
    case kItem_enable_sample_shading: case kItem_enable_sample_mask: return GL_ENABLE_BIT | GL_MULTISAMPLE_BIT;
    case kItem_enable_rasterizer_discard: case kItem_enable_texture_cube_map_seamless:
    case kItem_enable_primitive_restart: case kItem_enable_primitive_restart_fixed_index:
      return GL_ENABLE_BIT;
    case kItem_enable_blend_advanced_coherent_khr: return GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT;
    case kItem_texture_binding_2d_multisample: case kItem_texture_binding_2d_multisample_array:
    case kItem_sampler_binding:
      return GL_TEXTURE_BIT;
    case kItem_blend_func: case kItem_blend_equation: return GL_COLOR_BUFFER_BIT;  // restore_blend()
    case kItem_fog_color: return GL_FOG_BIT;                                        // the pop's glFogfv
    default: return 0;
  }
}

struct Rules {
  Rule r[kItemCount];
  Rules() {
    for (unsigned i = 0; i < kItemCount; ++i) {
      r[i] = rule_of(i);
      r[i].changed_bits = r[i].bits | changed_only_bits(i);
      // glMaterial goes through Mesa's vbo module like the current values and marks no
      // group: a material set after the push alone does not make the pop restore it.
      if (kItems[i].group == kGroup_material) r[i].changed_bits = 0;
    }
  }
};
const Rule& rule(unsigned item) {
  static const Rules rules;
  return rules.r[item];
}

size_t type_size(Type t) {
  switch (t) {
    case Type::Bool: return 1;
    case Type::Double: case Type::Int64: return 8;
    default: return 4;
  }
}

// Whether unit `unit` of `item` differs between two value sets.
bool item_differs(const Values& a, const Values& b, unsigned item, unsigned unit) {
  const ItemInfo& it = kItems[item];
  const auto* pa = reinterpret_cast<const uint8_t*>(&a);
  const auto* pb = reinterpret_cast<const uint8_t*>(&b);
  for (unsigned f = it.first_field; f < unsigned(it.first_field + it.field_count); ++f) {
    const FieldInfo& fi = kFields[f];
    const size_t at = fi.offset + size_t(fi.unit_stride) * unit, size = fi.count * type_size(fi.type);
    if (std::memcmp(pa + at, pb + at, size) != 0) return true;
  }
  return false;
}

}  // namespace

unsigned Context::restore_units(unsigned item, bool fixed_function_units) const {
  unsigned n = kItems[item].units;
  if (fixed_function_units) n = std::min(n, unsigned(limits_.max_texture_units));
  return n;
}

void Context::restore_item(const Values& saved, unsigned item, unsigned unit) {
  if (!item_differs(saved, v, item, unit)) return;
  const ItemInfo& it = kItems[item];
  auto* to = reinterpret_cast<uint8_t*>(&v);
  const auto* from = reinterpret_cast<const uint8_t*>(&saved);
  for (unsigned f = it.first_field; f < unsigned(it.first_field + it.field_count); ++f) {
    const FieldInfo& fi = kFields[f];
    const size_t at = fi.offset + size_t(fi.unit_stride) * unit;
    std::memcpy(to + at, from + at, fi.count * type_size(fi.type));
  }
  mark(it.first_instance + unit, kGroups[it.group].first_instance + unit, it.group);
}

// Current values and materials go through Mesa's vbo module, which marks
// GL_CURRENT_BIT when it flushes them, not at each call: left to comparing values.
GLbitfield Context::attrib_bits_marked_by(unsigned item) {
  if (rule(item).bits == GL_CURRENT_BIT) return 0;
  return rule(item).changed_bits;
}

GLbitfield Context::attrib_bits_changed_since_event() const {
  GLbitfield bits = attrib_event_bits_;
  if (!attrib_event_values_) return bits;
  for (unsigned i = 0; i < kItemCount; ++i) {
    const GLbitfield b = rule(i).changed_bits;
    if (!b || (bits & b) == b) continue;
    for (unsigned u = 0; u < restore_units(i, rule(i).fixed_function_units); ++u)
      if (item_differs(*attrib_event_values_, v, i, u)) {
        bits |= b;
        break;
      }
  }
  return bits;
}

void Context::push_attrib(GLbitfield mask) {
  if (attrib_stack_.size() >= kMaxAttribStackDepth) return error(GL_STACK_OVERFLOW);
  AttribFrame f;
  f.mask = mask;
  f.old_pop_state = attrib_bits_changed_since_event();
  f.values = std::make_shared<const Values>(v);
  // Texture objects and their bindings: restored by Mesa's pop_texture_group from copies
  // of the objects, which the tracker does not make.
  f.texture_objects_untracked = (mask & GL_TEXTURE_BIT) != 0;
  f.raster = raster_;  // (raster_position.cpp)
  attrib_event_values_ = f.values;
  attrib_event_bits_ = 0;
  attrib_stack_.push_back(std::move(f));
}

void Context::restore_blend(const Values& saved) {
  const bool per_buffer = blend_func_per_buffer_ || blend_equation_per_buffer_;
  if (per_buffer) {
    for (unsigned buf = 0; buf < unsigned(limits_.max_draw_buffers); ++buf) {
      glBlendFuncSeparatei(buf, saved.blend_src_rgb[buf][0], saved.blend_dst_rgb[buf][0],
                           saved.blend_src_alpha[buf][0], saved.blend_dst_alpha[buf][0]);
      glBlendEquationSeparatei(buf, saved.blend_equation_rgb[buf][0], saved.blend_equation_alpha[buf][0]);
    }
    return;
  }
  glBlendFuncSeparate(saved.blend_src_rgb[0][0], saved.blend_dst_rgb[0][0], saved.blend_src_alpha[0][0],
                      saved.blend_dst_alpha[0][0]);
  // As Mesa: one equation compares only the RGB part (glBlendEquation cannot take two).
  const GLenum rgb = saved.blend_equation_rgb[0][0], alpha = saved.blend_equation_alpha[0][0];
  if (rgb == alpha) {
    if (v.blend_equation_rgb[0][0] != rgb) glBlendEquation(rgb);
  } else if (v.blend_equation_rgb[0][0] != rgb || v.blend_equation_alpha[0][0] != alpha) {
    glBlendEquationSeparate(rgb, alpha);
  }
}

void Context::pop_attrib() {
  if (attrib_stack_.empty()) return error(GL_STACK_UNDERFLOW);
  AttribFrame f = std::move(attrib_stack_.back());
  attrib_stack_.pop_back();
  // Mesa restores only the groups changed since the push (or the last nested pop).
  const GLbitfield mask = f.mask & attrib_bits_changed_since_event();
  const Values& saved = *f.values;
  if (mask & GL_COLOR_BUFFER_BIT) restore_blend(saved);
  if (mask & GL_FOG_BIT) {
    // _mesa_Fogfv(GL_FOG_COLOR, attr->Fog.Color): the clamped color goes back.
    GLfloat c[4];
    for (int i = 0; i < 4; ++i) c[i] = clamp01(saved.fog_color[i]);
    glFogfv(GL_FOG_COLOR, c);
  }
  for (unsigned i = 0; i < kItemCount; ++i) {
    const Rule& r = rule(i);
    if (r.bits == GL_CURRENT_BIT || kItems[i].group == kGroup_material) {
      // Current values and materials: whether Mesa 22.3 restores them depends on when
      // its vbo module flushed them into ctx (a glIndexf after the push is not restored:
      // tested), which the tracker cannot see. Kept, and flagged when they differ.
      if (f.mask & r.bits)
        for (unsigned u = 0; u < kItems[i].units && !inexact_pop_; ++u)
          inexact_pop_ = item_differs(saved, v, i, u);
      continue;
    }
    if (!(r.bits & mask)) continue;
    for (unsigned u = 0; u < restore_units(i, r.fixed_function_units); ++u) restore_item(saved, i, u);
  }
  // Flagged by the pushed mask, not the changed groups: the changes to objects and draw
  // buffers that make Mesa restore them are not in the values compared.
  // The raster position is part of Mesa's gl_current_attrib: restored with it when
  // GL_CURRENT_BIT changed since the push (every raster change sets it), so not after a
  // change under a nested push that was popped since (Mesa's OldPopAttribStateMask).
  if (mask & GL_CURRENT_BIT) raster_ = f.raster;
  if (f.texture_objects_untracked) inexact_pop_ = true;
  // Draw and read buffers (framebuffer_buffers.cpp): Mesa's pop applies the buffers
  // saved from the draw framebuffer of the push to the one bound now, through
  // glDrawBuffers and glReadBuffer's checks; not mirrored.
  if (f.mask & (GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)) inexact_pop_ = true;
  forget_popped_framebuffer_buffers(f.mask);  // (framebuffer_buffers.cpp: left to GL)
  attrib_event_values_ = attrib_stack_.empty() ? nullptr : std::make_shared<const Values>(v);
  attrib_event_bits_ = f.old_pop_state;
}

void Context::push_client_attrib(GLbitfield mask) {
  if (client_attrib_stack_.size() >= kMaxAttribStackDepth) return error(GL_STACK_OVERFLOW);
  AttribFrame f;
  f.mask = mask;
  f.values = std::make_shared<const Values>(v);
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) f.vertex_array = std::make_shared<const VertexArrayObject>(bound_vertex_array());
  client_attrib_stack_.push_back(std::move(f));
}

// Mesa's restore_array_attrib: a VAO deleted since the push (or never bound: not
// glIsVertexArray) is not made again, and nothing of the bit is restored, not even the
// client active texture; otherwise it is bound, and unless GL_ARRAY_BUFFER's buffer at
// the push is gone (a named VAO), its arrays, bindings and enables come back from the
// copy and that buffer is bound again (a deleted name made again, as glBindBuffer makes
// it); the element array buffer is bound again when it still exists (or in the default
// VAO). Mesa's copy holds the buffer objects, not their names: a binding to a buffer
// deleted since the push comes back as the deleted object (inexact).
void Context::restore_client_vertex_array(const AttribFrame& f) {
  const Values& saved = *f.values;
  const VertexArrayObject& copy = *f.vertex_array;
  const GLuint name = saved.vertex_array_binding[0];
  const GLuint array_buffer = saved.array_buffer_binding[0];
  GLboolean array_buffer_live = GL_FALSE, element_live = GL_FALSE;
  if (copy.opaque || bound_vertex_array().opaque || !is_buffer(array_buffer, &array_buffer_live) ||
      !is_buffer(copy.element_array_buffer, &element_live)) {
    inexact_pop_ = true;  // buffers or bindings left to GL
    return;
  }
  glBindVertexArray(name);
  if (name == 0 || array_buffer == 0 || array_buffer_live) {
    VertexArrayObject& o = bound_vertex_array();
    o.attribs = copy.attribs;
    o.bindings = copy.bindings;
    o.legacy = copy.legacy;
    o.legacy_bindings = copy.legacy_bindings;
    glBindBuffer(GL_ARRAY_BUFFER, array_buffer);
    if (f.vertex_array_buffer_deleted) inexact_pop_ = true;
  }
  if (name == 0 || copy.element_array_buffer == 0 || element_live)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, copy.element_array_buffer);
}

void Context::note_buffer_deleted_under_client_attribs(GLuint buffer) {
  for (AttribFrame& f : client_attrib_stack_) {
    if (!f.vertex_array || f.vertex_array_buffer_deleted) continue;
    for (const VertexBufferBinding& b : f.vertex_array->bindings) f.vertex_array_buffer_deleted |= b.buffer == buffer;
    for (const VertexBufferBinding& b : f.vertex_array->legacy_bindings)
      f.vertex_array_buffer_deleted |= b.buffer == buffer;
  }
}

void Context::pop_client_attrib() {
  if (client_attrib_stack_.empty()) return error(GL_STACK_UNDERFLOW);
  AttribFrame f = std::move(client_attrib_stack_.back());
  client_attrib_stack_.pop_back();
  const Values& saved = *f.values;
  GLbitfield mask = f.mask;
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    // Mesa's restore_array_attrib returns at once for a VAO that is no longer one.
    const GLuint name = saved.vertex_array_binding[0];
    const VertexArrayObject* o = name ? vertex_arrays_.find(name) : nullptr;
    if (name != 0 && (!o || !o->ever_bound)) mask &= ~GLbitfield(GL_CLIENT_VERTEX_ARRAY_BIT);
  }
  for (unsigned i = 0; i < kItemCount; ++i) {
    if (!(rule(i).client_bits & mask)) continue;
    for (unsigned u = 0; u < kItems[i].units; ++u) restore_item(saved, i, u);
  }
  // (Mesa restores the pixel store first, then the arrays.) Pixel store buffers: Mesa
  // keeps a reference to the object, which may have been deleted since.
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) restore_client_vertex_array(f);
  if (f.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    for (GLuint name : {saved.pixel_pack_buffer_binding[0], saved.pixel_unpack_buffer_binding[0]}) {
      GLboolean live = GL_FALSE;
      if (name != 0 && (!is_buffer(name, &live) || !live)) inexact_pop_ = true;
    }
  }
}

bool Context::attrib_stack_query(GLenum pname, double* value) const {
  switch (pname) {
    case GL_ATTRIB_STACK_DEPTH: *value = double(attrib_stack_.size()); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: *value = double(client_attrib_stack_.size()); return true;
    default: return false;
  }
}

// Mesa's _BlendFuncPerBuffer/_BlendEquationPerBuffer, which choose how glPopAttrib
// restores the blend state: an indexed call that changes its buffer sets one, a
// non-indexed call that changes anything (every buffer while it is set, else buffer 0)
// clears it. `same(b)`: buffer b already holds the call's values.
template <typename Same>
static void note_per_buffer(int buf, unsigned buffers, bool& per_buffer, Same same) {
  if (buf >= 0) {
    if (!same(unsigned(buf))) per_buffer = true;
    return;
  }
  for (unsigned b = 0; b < (per_buffer ? buffers : 1u); ++b)
    if (!same(b)) {
      per_buffer = false;
      return;
    }
}

void Context::note_blend_func(int buf, GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  note_per_buffer(buf, unsigned(limits_.max_draw_buffers), blend_func_per_buffer_, [&](unsigned b) {
    return v.blend_src_rgb[b][0] == src_rgb && v.blend_dst_rgb[b][0] == dst_rgb && v.blend_src_alpha[b][0] == src_alpha &&
           v.blend_dst_alpha[b][0] == dst_alpha;
  });
}

void Context::note_blend_equation(int buf, GLenum rgb, GLenum alpha) {
  note_per_buffer(buf, unsigned(limits_.max_draw_buffers), blend_equation_per_buffer_, [&](unsigned b) {
    return v.blend_equation_rgb[b][0] == rgb && v.blend_equation_alpha[b][0] == alpha;
  });
}

}  // namespace gls::state
