// The state tracker: one GL context's state as an object (no globals), fed by setter
// calls that mirror GL's, answering glGet* locally, and differenced against another
// context to emit only the calls a destination lacks. See state_tracker/README.md.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/state/bits.h"
#include "glstream/state/server_strings.h"
#include "glstream/state/texture_objects.h"
#include "glstream/state/framebuffer_objects.h"
#include "glstream/state/legacy_state.h"
#include "glstream/state/evaluator_maps.h"
#include "glstream/state/raster_position.h"
#include "glstream/state/vertex_arrays.h"
#include "glstream/state/values.h"

namespace gls::state {

// Implementation limits the setters validate against and the getters depend on. The
// defaults are Mesa llvmpipe's (22.3, 4.5 compatibility profile).
// Counts of per-index state are clamped to their storage bounds (values.h: kMax...).
struct Limits {
  int max_combined_texture_image_units = 192;  // at most kMaxTextureUnits
  int max_texture_units = 8;                   // fixed-function units (texture enables)
  int max_texture_coords = 8;                  // texture matrix stacks
  int max_program_matrices = 8;                // GL_MATRIXi_ARB stacks
  int max_lights = 8;
  int max_draw_buffers = 8;
  int max_viewports = 16;
  int max_uniform_buffer_bindings = 90;
  int max_shader_storage_buffer_bindings = 80;
  int max_atomic_counter_buffer_bindings = 16;
  int max_transform_feedback_buffers = 4;
  int max_sample_mask_words = 1;
  int uniform_buffer_offset_alignment = 16;
  int shader_storage_buffer_offset_alignment = 16;
  float viewport_bounds[2] = {-32768.0f, 32767.0f};  // GL_VIEWPORT_BOUNDS_RANGE
  int max_patch_vertices = 32;
  int max_viewport_dims[2] = {16384, 16384};
  int stencil_bits = 8;
  // The default framebuffer's visual: 1 double-buffered (GL_DRAW_BUFFER starts as
  // GL_BACK), 0 single (GL_FRONT), -1 unknown: its draw/read buffers are left to GL.
  int doublebuffer = -1;
  int max_color_attachments = 8;  // GL_MAX_COLOR_ATTACHMENTS (glDrawBuffer(s)' valid attachments)
  int max_renderbuffer_size = 16384;  // GL_MAX_RENDERBUFFER_SIZE
  // Mesa's MaxTextureLevels, Max3DTextureLevels, MaxCubeTextureLevels (log2 of
  // GL_MAX_TEXTURE_SIZE, GL_MAX_3D_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE, plus 1) and
  // GL_MAX_ARRAY_TEXTURE_LAYERS: glFramebufferTexture*'s level and layer bounds.
  int max_texture_levels = 15, max_3d_texture_levels = 12, max_cube_texture_levels = 15;
  int max_array_texture_layers = 2048;
  float max_point_size = 255.0f;  // GL_POINT_SIZE_MAX starts here
  int material_faces = 2;         // front and back (not a GL limit: the material units)
  float max_shininess = 128.0f;   // GL_SHININESS is refused above it (Mesa's MaxShininess)
  int max_clip_planes = 8;
  int max_vertex_attribs = 16;
  int max_image_units = 192;                     // GL_MAX_IMAGE_UNITS (at most kMaxImageUnits)
  int max_vertex_attrib_bindings = 16;           // at most kVertexAttribArrays
  int max_vertex_attrib_stride = 2048;           // GL_MAX_VERTEX_ATTRIB_STRIDE
  int max_vertex_attrib_relative_offset = 2047;  // GL_MAX_VERTEX_ATTRIB_RELATIVE_OFFSET
  int max_framebuffer_width = 16384, max_framebuffer_height = 16384;  // glFramebufferParameteri's bounds
  int max_framebuffer_layers = 2048, max_framebuffer_samples = 4;
  float max_texture_max_anisotropy = 16.0f;  // GL_MAX_TEXTURE_MAX_ANISOTROPY (glTexParameter clamps to it)
  // Texture environment extensions (llvmpipe has them all).
  bool ext_texture_env_dot3 = true;
  bool ati_texture_env_combine3 = true;
  bool nv_texture_env_combine4 = true;
  // The draw framebuffer has fixed-point color: GL_FIXED_ONLY clamping applies to the
  // clear/blend/fog colors that glGet returns.
  bool fixed_point_color = true;
  int max_name_stack_depth = 64;  // GL_MAX_NAME_STACK_DEPTH (glPushName overflows past it)
  int max_pixel_map_table = 256;  // GL_MAX_PIXEL_MAP_TABLE (at most kMaxPixelMapTable)
  int max_eval_order = kMaxEvalOrder;  // GL_MAX_EVAL_ORDER (glMap* refuses orders above it)
};

// What Diff/Switch emitted: calls, and bytes as a packer would encode them (4-byte
// opcode, arguments at their sizes; see ItemInfo::wire_bytes).
struct EmitStats {
  uint64_t calls = 0;
  uint64_t bytes = 0;
  EmitStats& operator+=(const EmitStats& o) {
    calls += o.calls;
    bytes += o.bytes;
    return *this;
  }
};

// Which texture unit the destination has active while Diff/Switch emit per-unit calls.
class UnitCursor {
 public:
  explicit UnitCursor(GLenum active) : active(active) {}
  void select(const GlsDispatch* d, unsigned unit) {
    if (active != GL_TEXTURE0 + unit) {
      active = GL_TEXTURE0 + unit;
      d->glActiveTexture(active);
      ++switches;
    }
  }
  GLenum active;
  uint64_t switches = 0;  // glActiveTexture calls emitted
};

// A pname answered from state other fields hold (the matrix of the current matrix mode,
// transposed matrices) or from server constants; for the oracles and coverage.
struct DerivedPname {
  GLenum pname;
  const char* name;
  int count;
  bool approximate;  // a matrix: float math redone by the tracker
};

class Context {
 public:
  static const DerivedPname kDerivedPnames[];
  static const size_t kDerivedPnameCount;
  static constexpr unsigned kDefaultDestinations = 256;
  explicit Context(unsigned destinations = kDefaultDestinations, const Limits& limits = {});

  // What GL does at a context's first MakeCurrent: viewport and scissor box become the
  // drawable's size. Not a change a destination needs (it does the same itself).
  void set_initial_drawable(int width, int height);

  // Queries for the pnames the tracker covers, with GL's conversions between types.
  // Each returns false, writing nothing, for a pname it does not cover (the caller asks
  // the real GL). `out` must hold the pname's component count. A covered pname that GL
  // refuses in the current state (a fixed-function texture enable on a unit past
  // GL_MAX_TEXTURE_UNITS) records GL_INVALID_OPERATION and writes nothing, as GL does.
  bool get_booleanv(GLenum pname, GLboolean* out) const;
  bool get_integerv(GLenum pname, GLint* out) const;
  bool get_integer64v(GLenum pname, GLint64* out) const;
  bool get_floatv(GLenum pname, GLfloat* out) const;
  bool get_doublev(GLenum pname, GLdouble* out) const;
  bool is_enabled(GLenum cap, GLboolean* out) const;
  // glGet*i_v and glIsEnabledi for the per-index pnames the tracker covers (viewports,
  // draw buffers, indexed buffer bindings, sample mask words), as Mesa converts them.
  // False for a pname not covered; an index past the implementation's count records
  // GL_INVALID_VALUE and writes nothing.
  bool get_booleani_v(GLenum pname, GLuint index, GLboolean* out) const;
  bool get_integeri_v(GLenum pname, GLuint index, GLint* out) const;
  bool get_integer64i_v(GLenum pname, GLuint index, GLint64* out) const;
  bool get_floati_v(GLenum pname, GLuint index, GLfloat* out) const;
  bool get_doublei_v(GLenum pname, GLuint index, GLdouble* out) const;
  bool is_enabledi(GLenum cap, GLuint index, GLboolean* out) const;
  // glGetLightfv/glGetLightiv (colors normalized, the rest truncated, as Mesa): false if
  // pname is not a light parameter the tracker covers (GL_INVALID_ENUM is GL's answer
  // then too, left to it); a light past GL_MAX_LIGHTS records GL_INVALID_ENUM.
  bool get_lightfv(GLenum light, GLenum pname, GLfloat* out) const;
  bool get_lightiv(GLenum light, GLenum pname, GLint* out) const;
  // glGetMaterialfv/glGetMaterialiv (colors normalized, shininess and color indexes
  // rounded, as Mesa): false if pname is not a material parameter the tracker covers; a
  // face other than GL_FRONT or GL_BACK records GL_INVALID_ENUM.
  bool get_materialfv(GLenum face, GLenum pname, GLfloat* out) const;
  bool get_materialiv(GLenum face, GLenum pname, GLint* out) const;
  // glGetClipPlane: the plane in eye coordinates; false (nothing recorded) for a plane
  // past GL_MAX_CLIP_PLANES, GL's GL_INVALID_ENUM then too (left to it).
  bool get_clip_plane(GLenum plane, GLdouble* equation) const;
  // glGetTexEnvfv/glGetTexEnviv for the active unit, and the same for any unit
  // (glGetMultiTexEnv{f,i}vEXT's `texunit` - GL_TEXTURE0), as Mesa: false for a target
  // or pname not covered; a pname of another target records GL_INVALID_ENUM;
  // GL_TEXTURE_ENV on a unit past GL_MAX_TEXTURE_COORDS writes nothing, raises nothing;
  // GL_COORD_REPLACE there records GL_INVALID_OPERATION.
  bool get_tex_envfv(GLenum target, GLenum pname, GLfloat* out) const;
  bool get_tex_enviv(GLenum target, GLenum pname, GLint* out) const;
  bool get_multi_tex_envfv(unsigned unit, GLenum target, GLenum pname, GLfloat* out) const;
  bool get_multi_tex_enviv(unsigned unit, GLenum target, GLenum pname, GLint* out) const;
  // glGetTexGenfv/iv/dv for the active unit, as Mesa: false for a pname not covered; a
  // unit past GL_MAX_TEXTURE_COORDS records GL_INVALID_OPERATION, a bad coordinate
  // GL_INVALID_ENUM (nothing written).
  bool get_tex_genfv(GLenum coord, GLenum pname, GLfloat* out) const;
  bool get_tex_geniv(GLenum coord, GLenum pname, GLint* out) const;
  bool get_tex_gendv(GLenum coord, GLenum pname, GLdouble* out) const;
  // glGetVertexAttribfv/iv/dv for the covered pnames (GL_CURRENT_VERTEX_ATTRIB), as
  // Mesa: false for others; index 0 records GL_INVALID_OPERATION (the position), an
  // index past GL_MAX_VERTEX_ATTRIBS GL_INVALID_VALUE (nothing written). The bound VAO's
  // array pnames too (vertex_arrays.cpp: one value; 0 written with an index error).
  bool get_vertex_attribfv(GLuint index, GLenum pname, GLfloat* out) const;
  bool get_vertex_attribiv(GLuint index, GLenum pname, GLint* out) const;
  bool get_vertex_attribdv(GLuint index, GLenum pname, GLdouble* out) const;
  // glGetTexParameter{fv,iv,Iiv,Iuiv} for the texture bound to `target` on the active
  // unit, and glGetTextureParameter{fv,iv,Iiv,Iuiv} by name, as Mesa (texture_objects.cpp):
  // false (the caller asks GL) for a pname not covered and for an object changed by a
  // call the tracker does not follow (immutable storage, views); a bad target records
  // GL_INVALID_ENUM, a name that is no texture with parameters GL_INVALID_OPERATION.
  bool get_tex_parameterfv(GLenum target, GLenum pname, GLfloat* out) const;
  bool get_tex_parameteriv(GLenum target, GLenum pname, GLint* out) const;
  bool get_tex_parameter_iiv(GLenum target, GLenum pname, GLint* out) const;
  bool get_tex_parameter_iuiv(GLenum target, GLenum pname, GLuint* out) const;
  bool get_texture_parameterfv(GLuint texture, GLenum pname, GLfloat* out) const;
  bool get_texture_parameteriv(GLuint texture, GLenum pname, GLint* out) const;
  bool get_texture_parameter_iiv(GLuint texture, GLenum pname, GLint* out) const;
  bool get_texture_parameter_iuiv(GLuint texture, GLenum pname, GLuint* out) const;
  // Components of a texture parameter pname the tracker answers, 0 if not covered.
  static int tex_parameter_component_count(GLenum pname);
  // glIsTexture: a name bound once (or made by a tracked call) and not deleted.
  bool is_texture(GLuint texture, GLboolean* out) const;
  // glGetTexLevelParameter{iv,fv} for the texture bound to `target` on the active unit
  // and glGetTextureLevelParameter{iv,fv} by name (texture_levels.cpp): false (the caller
  // asks GL) for a pname not in kTexLevelPnames, a proxy or buffer target, a level past
  // kKnownLevels and a level or object changed by a call the tracker did not follow; a
  // bad target records GL_INVALID_ENUM, a bad level GL_INVALID_VALUE, a name that is no
  // texture GL_INVALID_OPERATION.
  bool get_tex_level_parameteriv(GLenum target, GLint level, GLenum pname, GLint* out) const;
  bool get_tex_level_parameterfv(GLenum target, GLint level, GLenum pname, GLfloat* out) const;
  bool get_texture_level_parameteriv(GLuint texture, GLint level, GLenum pname, GLint* out) const;
  bool get_texture_level_parameterfv(GLuint texture, GLint level, GLenum pname, GLfloat* out) const;
  // The known image that a query of `level` (of the texture bound to `target`, or of
  // `texture` by name where `dsa`) reads for a pname Mesa accepts without raising an
  // error; level null otherwise (the query's errors and unknown images: the calls above).
  QueriedTexLevel queried_tex_level(GLenum target, GLuint texture, bool dsa, GLint level) const;
  // Texture calls whose effect and errors the tracker left to GL (level changes it does
  // not apply, calls on opaque objects): the oracles compare GL's error with the
  // tracker's only for the others.
  uint64_t texture_calls_left_to_gl() const { return texture_calls_left_to_gl_; }
  // glGetBufferParameter{iv,i64v} for the buffer bound to `target`, and
  // glGetNamedBufferParameter{iv,i64v} by name, as Mesa (buffer_objects.cpp): false (the
  // caller asks GL) for a pname not covered, an opaque object and AMD_pinned_memory's
  // target (its binding is not kept); a bad target records GL_INVALID_ENUM, no buffer bound or
  // a name that is no buffer GL_INVALID_OPERATION.
  bool get_buffer_parameteriv(GLenum target, GLenum pname, GLint* out) const;
  bool get_buffer_parameteri64v(GLenum target, GLenum pname, GLint64* out) const;
  bool get_named_buffer_parameteriv(GLuint buffer, GLenum pname, GLint* out) const;
  bool get_named_buffer_parameteri64v(GLuint buffer, GLenum pname, GLint64* out) const;
  // glIsBuffer: a name bound once (or made by glCreateBuffers) and not deleted.
  bool is_buffer(GLuint buffer, GLboolean* out) const;
  const BufferObjects& buffer_objects() const { return objects_.buffers(); }
  // Contexts of one share group see the same objects (a copy of a context has its own).
  void share_objects_with(const Context& other) { objects_.share_with(other.objects_); }
  const TextureObjects& texture_objects() const { return objects_.textures(); }
  // A copy of `other`'s objects (this context's own from now on).
  void copy_objects_from(const Context& other) { objects_ = other.objects_; }
  // For a context whose share group has contexts this tracker does not see (the send
  // SPU's shared contexts): texture names are not validated, object queries go to GL.
  void leave_objects_to_gl() { objects_left_to_gl_ = true; }
  // Vertex array objects (vertex_arrays.cpp), as Mesa: glGetVertexAttrib{Iiv,Iuiv,Ldv}
  // for the array pnames of the bound VAO (GL_CURRENT_VERTEX_ATTRIB is left to GL; the
  // f/i/d forms are get_vertex_attribfv...), glGetVertexAttribPointerv,
  // glGetVertexArrayiv/Indexediv/Indexed64iv by name, glIsVertexArray. False (GL answers)
  // for a pname not covered; errors recorded (index, name, pname) as Mesa raises them.
  bool get_vertex_attrib_iiv(GLuint index, GLenum pname, GLint* out) const;
  bool get_vertex_attrib_iuiv(GLuint index, GLenum pname, GLuint* out) const;
  bool get_vertex_attrib_ldv(GLuint index, GLenum pname, GLdouble* out) const;
  bool get_vertex_attrib_pointerv(GLuint index, GLenum pname, void** out) const;
  // glGetPointerv of kLegacyPointerPnames (legacy_arrays.cpp); false for other pnames.
  bool get_pointerv(GLenum pname, void** out) const;
  bool get_vertex_arrayiv(GLuint vaobj, GLenum pname, GLint* out) const;
  bool get_vertex_array_indexediv(GLuint vaobj, GLuint index, GLenum pname, GLint* out) const;
  bool get_vertex_array_indexed64iv(GLuint vaobj, GLuint index, GLenum pname, GLint64* out) const;
  bool is_vertex_array(GLuint array, GLboolean* out) const;
  const VertexArrays& vertex_arrays() const { return vertex_arrays_; }
  // Framebuffer and renderbuffer objects (framebuffer_objects.cpp), as Mesa: glIsFramebuffer,
  // glIsRenderbuffer, glGet{,Named}FramebufferParameteriv of the default parameters (false:
  // GL answers, for the other pnames and objects left to GL).
  bool is_framebuffer(GLuint framebuffer, GLboolean* out) const;
  bool is_renderbuffer(GLuint renderbuffer, GLboolean* out) const;
  bool get_framebuffer_parameteriv(GLenum target, GLenum pname, GLint* out) const;
  bool get_named_framebuffer_parameteriv(GLuint framebuffer, GLenum pname, GLint* out) const;
  // glGet{,Named}RenderbufferParameteriv of WIDTH, HEIGHT, INTERNAL_FORMAT, SAMPLES
  // (renderbuffer_storage.cpp; an opaque renderbuffer's and the other pnames: false).
  bool get_renderbuffer_parameteriv(GLenum target, GLenum pname, GLint* out) const;
  bool get_named_renderbuffer_parameteriv(GLuint renderbuffer, GLenum pname, GLint* out) const;
  // The followed (not opaque) renderbuffer glGet{,Named}RenderbufferParameteriv reads
  // (the bound one where `renderbuffer` is 0) without raising an error; null otherwise.
  const RenderbufferObject* queried_renderbuffer(GLenum target, GLuint renderbuffer) const;
  // GL_DRAW_BUFFER, GL_DRAW_BUFFERi, GL_READ_BUFFER of the bound framebuffers (false:
  // not this pname, or a value the tracker cannot know).
  bool framebuffer_buffer_query(GLenum pname, double* value) const;
  // A later MakeCurrent of this context, which Mesa does not skip (another context or
  // drawable was current): the window's draw buffers become the context's
  // (ctx->Color.DrawBuffer) and its read buffer is the drawable's. Both are left to GL
  // until the application sets them again.
  void made_current_again() { window_draw_buffers_known_ = window_read_buffer_known_ = false; }
  // glPopAttrib of GL_COLOR_BUFFER_BIT / GL_PIXEL_MODE_BIT (attrib_stacks.cpp): the bound
  // draw framebuffer's draw buffers / read framebuffer's read buffer are left to GL.
  void forget_popped_framebuffer_buffers(GLbitfield mask);
  // A framebuffer's draw and read buffers as kept (0: the default framebuffer; nullptr:
  // left to GL, or no object).
  const FramebufferBuffers* framebuffer_buffers(GLuint framebuffer) const {
    return const_cast<Context*>(this)->buffers_of(framebuffer);
  }
  const FramebufferObjects& framebuffer_objects() const { return framebuffer_objects_; }
  // glGet{,Named}FramebufferAttachmentParameteriv (framebuffer_attachments.cpp), as Mesa:
  // false (GL answers) for the default framebuffer's attachments (but for the errors its
  // visual does not decide), the format-dependent pnames of an attachment that is not
  // GL_NONE, and framebuffers whose attachments the tracker could not follow.
  bool get_framebuffer_attachment_parameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* out) const;
  bool get_named_framebuffer_attachment_parameteriv(GLuint framebuffer, GLenum attachment, GLenum pname,
                                                    GLint* out) const;
  // Attachment calls whose effect and errors the tracker left to GL (a level of an opaque
  // texture, a renderbuffer of unknown format at GL_DEPTH_STENCIL_ATTACHMENT).
  uint64_t attachment_calls_left_to_gl() const { return attachment_calls_left_to_gl_; }
  const VertexArrayObject& bound_vertex_array() const;
  // glPushAttrib/glPopAttrib, glPushClientAttrib/glPopClientAttrib (attrib_stacks.cpp), as
  // Mesa 22.3's attrib.c. True once after a pop that restored state the tracker does not
  // hold (texture objects, vertex array objects, draw/read buffers): its answers may be
  // wrong from then on (the send SPU stops answering locally).
  bool take_inexact_pop() {
    const bool was = inexact_pop_;
    inexact_pop_ = false;
    return was;
  }
  // GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH; false for other pnames.
  bool attrib_stack_query(GLenum pname, double* value) const;
  // Display lists (display_lists.cpp, as Mesa 22.3's dlist.c). While a list is compiled
  // (and no list is being executed), the tracking entries of the commands Mesa compiles
  // pack their call into list_recorder() and apply it only in GL_COMPILE_AND_EXECUTE
  // (list_recorded(packed) says whether to apply: false in GL_COMPILE).
  wire::Writer* list_recorder() const { return list_.name && !list_.call_depth ? list_.writer.get() : nullptr; }
  GLuint compiled_list() const { return list_.name; }  // GL_LIST_INDEX: 0 outside glNewList
  bool list_recorded(bool packed) {
    list_.followed = list_.followed && packed;
    return list_.mode == GL_COMPILE_AND_EXECUTE;
  }
  // True once after glCallList(s) executed a list the tracker could not record, or any
  // list while objects are left to GL (a list another context compiled): its answers
  // may be wrong from then on (the send SPU stops answering locally).
  // A compiled call whose effect the tracker cannot know (display_lists.py LOST_IF).
  void lose_list_state() {
    list_.followed = false;
    lost_list_ = true;
  }
  bool take_lost_list() {
    const bool was = lost_list_;
    lost_list_ = false;
    return was;
  }
  // GL_LIST_INDEX, GL_LIST_MODE; false for other pnames.
  bool list_query(GLenum pname, double* value) const;
  // glIsList: a list glEndList defined or glGenLists made (empty); false (GL answers)
  // while objects are left to GL.
  bool is_list(GLuint list, GLboolean* out) const;
  const DisplayLists& display_lists() const { return objects_.lists(); }
  // kLegacyPnames (render_modes.cpp, pixel_maps.cpp): the render mode, selection and
  // feedback buffer sizes and type, the name stack depth, the pixel map sizes; false
  // for other pnames and for a pixel map left to GL.
  bool legacy_query(GLenum pname, double* value) const;
  // glGetPixelMap{fv,uiv,usv} (pixel_maps.cpp), as Mesa converts the stored floats:
  // false (GL answers) for a map left to GL and while a pixel pack buffer is bound (GL
  // writes the buffer); a bad map records GL_INVALID_ENUM. `out` holds the map's size.
  bool get_pixel_mapfv(GLenum map, GLfloat* out) const;
  bool get_pixel_mapuiv(GLenum map, GLuint* out) const;
  bool get_pixel_mapusv(GLenum map, GLushort* out) const;
  // glGetMap{f,d,i}v (evaluator_maps.cpp): every target and query answered as Mesa
  // converts its floats. glGetnMap{f,d,i}v are left to GL (Mesa 22.3's compatibility
  // context raises GL_INVALID_OPERATION for them whatever bufSize: tested).
  bool get_mapfv(GLenum target, GLenum query, GLfloat* out) const;
  bool get_mapiv(GLenum target, GLenum query, GLint* out) const;
  bool get_mapdv(GLenum target, GLenum query, GLdouble* out) const;
  // glPixelMap* calls through a pixel unpack buffer: their effect and errors are GL's.
  uint64_t pixel_map_calls_left_to_gl() const { return pixel_map_calls_left_to_gl_; }
  // glBitmap calls under a program, pipeline or framebuffer object: their errors (a
  // program's validity, completeness) are GL's, and the raster position is left to it.
  uint64_t raster_calls_left_to_gl() const { return raster_calls_left_to_gl_; }
  // glRasterPos/glBitmap with a framebuffer object bound for drawing: Mesa validates it
  // there (lazily, as at a draw), and from then on reads clamped colors (GL_COLOR_CLEAR_VALUE
  // under GL_FIXED_ONLY) by its color buffers' formats, which the tracker does not follow
  // (state_tracker/README.md "Known limits"); the random differential compares no values
  // of a sequence that made one.
  uint64_t framebuffer_validations() const { return framebuffer_validations_; }
  const RenderModeState& render_mode_state() const { return render_mode_; }
  // The current raster position (raster_position.cpp, Mesa 22.3's rastpos.c and
  // drawpix.c): glWindowPos* (w: GL_MESA_window_pos's 4-component forms), glRasterPos*
  // (computed where Mesa's fixed-function path is mirrored exactly, else unknown),
  // glBitmap's move.
  void window_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void raster_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
  void bitmap(GLsizei width, GLsizei height, GLfloat xmove, GLfloat ymove);
  const RasterPosition& raster_position() const { return raster_; }
  // kRasterPnames: true if answered (`*count` floats in `values`, 0: refused with the
  // error recorded; `*normalized`: a color); false for other pnames and while unknown.
  bool raster_query(GLenum pname, double* values, int* count, bool* normalized) const;
  static const GLfloat kIdentityMatrix[16];
  // The constant strings of the destination's GL (from its handshake). Until they are
  // set, glGetString/glGetStringi and GL_NUM_EXTENSIONS are not answered locally.
  void set_server_strings(const ServerStrings& strings);
  bool has_server_strings() const { return strings_ != nullptr; }
  // glGetString / glGetStringi as GL answers them (nullptr and GL_INVALID_ENUM for an
  // unknown name, GL_INVALID_VALUE for an index past the list). `answered` is false,
  // and nothing recorded, when the strings are not set or the name is one the tracker
  // leaves to the real GL (glGetStringi(GL_SHADING_LANGUAGE_VERSION, i)).
  const GLubyte* get_string(GLenum name, bool* answered) const;
  const GLubyte* get_stringi(GLenum name, GLuint index, bool* answered) const;
  // Components a covered pname returns, 0 if not covered.
  static int component_count(GLenum pname);
  static int indexed_component_count(GLenum pname);
  // How many units of a kind this implementation has (Limits, clamped to storage).
  unsigned unit_limit(unsigned kind) const { return kind ? unsigned(limits_.*kUnitLimits[kind]) : 1u; }
  // The first error a covered setter raised since the last call, as glGetError.
  GLenum get_error() const {
    GLenum e = error_;
    error_ = GL_NO_ERROR;
    return e;
  }

  const Values& values() const { return v; }
  const Limits& limits() const { return limits_; }
  DirtyBits& dirty() { return dirty_; }
  const DirtyBits& dirty() const { return dirty_; }
  // Items changed since the defaults, at any time (Switch walks these).
  const BitVector& touched_items() const { return touched_items_; }
  const BitVector& touched_groups() const { return touched_groups_; }
  // A destination that starts (or restarts) with default state: everything this context
  // changed from the defaults becomes dirty for it.
  void add_destination(unsigned dest);
  unsigned active_unit() const { return v.active_texture[0] - GL_TEXTURE0; }

 private:
  friend EmitStats diff(Context& from, Context& to, const GlsDispatch* d, unsigned dest);
  friend EmitStats switch_context(const Context& from, const Context& to, const GlsDispatch* d);
  friend void invalidate_for(Context& from, Context& to, unsigned target, unsigned dest);
  void mark(uint32_t item_instance, uint32_t group_instance, uint32_t group) {
    dirty_.mark(item_instance, group_instance, group);
    touched_items_.set(item_instance);
    touched_groups_.set(group_instance);
    touched_kinds_.set(group);
  }
  void error(GLenum e) const {
    if (error_ == GL_NO_ERROR) error_ = e;
  }
  // Returns the field and where its components are for the active unit.
  const FieldInfo* locate(GLenum pname, const uint8_t** data) const;
  bool color_clamping() const;
  bool draw_buffer_fixed_point() const;
  int draw_buffer_stencil_bits() const;
  // The derived pnames (kDerivedPnames): true if answered now, `*count` components in
  // `values` (0: refused, error recorded); `*normalized`: integer queries map [-1,1].
  bool derived_query(GLenum pname, double* values, int* count, bool* normalized) const;
  // The stack glMatrixMode selects (for the active unit); false if there is none.
  struct MatrixStack {
    GLfloat* top;
    GLint* depth;
    GLfloat* saved;  // levels 0 .. depth-2, then zeros
    int max_depth;
    int item;
    unsigned unit;
  };
  bool current_matrix_stack(MatrixStack* s) const;
  bool matrix_for_change(MatrixStack* s);  // records GL_INVALID_OPERATION if none
  void matrix_changed(const MatrixStack& s);
  void matrix_load(const GLfloat* m);
  void matrix_multiply(const GLfloat* m);
  void matrix_translate(GLfloat x, GLfloat y, GLfloat z);
  void matrix_scale(GLfloat x, GLfloat y, GLfloat z);
  void matrix_rotate(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
  void matrix_frustum(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f);
  void matrix_ortho(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f);
  void matrix_push();
  void matrix_pop();
  static std::array<GLfloat, 16> to_float_matrix(const GLdouble* m);
  static std::array<GLfloat, 16> transposed(const GLfloat* m);
  // Component i of a located field as a double, after query-time clamping.
  double component(const FieldInfo& f, const uint8_t* data, int i) const;
  // The shared shape of the glGet* answers: locate pname, then out[i] = convert(field,
  // component i). False when pname is not covered (defined in context.cpp).
  template <typename T, typename Convert>
  bool read_components(GLenum pname, T* out, Convert convert) const;
  // The same for glGet*i_v. `floats_unanswered`: Mesa 22's glGetBooleani_v and
  // glGetInteger64i_v write nothing (and raise nothing) for float-valued pnames.
  template <typename T, typename Convert>
  bool read_indexed_components(GLenum pname, GLuint index, T* out, Convert convert,
                               bool floats_unanswered = false) const;
  // glMaterialfv with the values as floats (materials.cpp): validates as Mesa, leaves
  // the attributes GL_COLOR_MATERIAL tracks alone while it is on.
  void material(GLenum face, GLenum pname, const GLfloat* p);
  // While GL_COLOR_MATERIAL is on: the attributes glColorMaterial selects take the
  // current color (called after glColor*, glColorMaterial and glEnable).
  void color_material_follow();
  // glTexEnvfv for the active unit (texture_env.cpp), validated as Mesa.
  void tex_env(GLenum target, GLenum pname, const GLfloat* p);
  // The field of a glGetTexEnv pname, or nullptr (not covered; GL_INVALID_ENUM for a
  // pname of another covered target is recorded): shared by the two getters.
  const FieldInfo* tex_env_field(unsigned unit, GLenum target, GLenum pname, const uint8_t** data) const;
  // glTexGenfv for the active unit (planes.cpp), validated as Mesa.
  void tex_gen(GLenum coord, GLenum pname, const GLfloat* p);
  // The glGetTexGen field of (coord, pname) for the active unit; nullptr if pname is not
  // covered; `*data` nullptr when refused (error recorded).
  const FieldInfo* tex_gen_field(GLenum coord, GLenum pname, const uint8_t** data) const;
  // glClipPlane (planes.cpp): the equation times the inverse of the modelview.
  void clip_plane(GLenum plane, const GLdouble* equation);
  // `p` (a plane, a row vector) times the inverse of the modelview top, into `out`, as
  // Mesa's _mesa_transform_vector with the matrix's inverse (the identity if singular).
  void to_eye_plane(const GLfloat* p, GLfloat* out) const;
  // Texture objects (texture_objects.cpp). The name bound to a target (its index in
  // kTextureTargets) on a unit, and the tracked binding's setter.
  GLuint bound_texture(unsigned unit, int target_index) const;
  void set_bound_texture(unsigned unit, int target_index, GLuint name);
  // glBindTexture's object checks (the target is valid): false if GL refuses the name
  // (bound before to another target; recorded); makes the object at its first binding.
  bool bind_texture_object(GLenum target, GLuint texture);
  void gen_textures(GLsizei n, const GLuint* textures);  // after GL wrote the names
  void delete_textures(GLsizei n, const GLuint* textures);
  // Image units (image_units.cpp).
  void bind_image_texture(GLuint unit, GLuint texture, GLint level, GLboolean layered, GLint layer, GLenum access,
                          GLenum format);
  void unbind_deleted_image_texture(GLuint texture);
  // glTextureView: the object becomes opaque (see TextureObject::opaque).
  void texture_storage_named(GLuint texture);
  // Level images (texture_levels.cpp): glTexImage{1,2,3}D (`dims`), glTexStorage* by
  // the bound target or by name, and the calls that change levels the tracker does not
  // follow (by the bound target, or by name).
  void tex_image(int dims, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                 GLsizei depth, GLint border, GLenum format, GLenum type);
  void tex_storage_bound(int dims, GLenum target, GLsizei levels, GLenum internalformat, GLsizei width,
                         GLsizei height, GLsizei depth);
  void tex_storage_named(int dims, GLuint texture, GLsizei levels, GLenum internalformat, GLsizei width,
                         GLsizei height, GLsizei depth);
  void texture_levels_unknown_bound(GLenum target);
  void texture_levels_unknown_named(GLuint texture);
  TextureObject* level_object(GLenum target);  // the object of an image target (a face: the cube map)
  void tex_storage(int dims, TextureObject* o, GLenum target, GLsizei levels, GLenum internalformat, GLsizei width,
                   GLsizei height, GLsizei depth);
  // One level pname of the object bound to `target` (`dsa`: of the object named
  // `texture`): false for GL to answer; nothing written after an error (recorded);
  // `*object_found`: the target and name were valid (the error, if any, is the level's).
  bool tex_level_parameter(GLenum target, GLuint texture, bool dsa, GLint level, GLenum pname, GLint* out,
                           bool* object_found) const;
  bool read_tex_level_parameter(const TextureObject& o, GLenum target, GLint level, GLenum pname, GLint* out) const;
  enum class TexParamForm { f, fv, i, iv, Iiv, Iuiv };
  // The object glTexParameter* (target of the active unit) or glTextureParameter* (name)
  // changes; nullptr with the error recorded if GL refuses it.
  TextureObject* texture_of_target(GLenum target);
  TextureObject* texture_of_name(GLuint texture);
  void tex_parameter(TextureObject* o, GLenum pname, TexParamForm form, const void* params, bool dsa);
  void set_tex_parameteri(TextureObject& o, GLenum pname, const GLint* p, bool dsa);
  void set_tex_parameterf(TextureObject& o, GLenum pname, const GLfloat* p, bool dsa);
  const TextureObject* texture_for_query(GLenum target) const;
  const TextureObject* texture_for_query(GLuint texture, bool* refused) const;
  bool read_tex_parameter(const TextureObject& o, GLenum pname, TexParamForm form, void* out) const;
  bool query_tex_parameter(GLenum target, GLenum pname, TexParamForm form, void* out) const;
  bool query_texture_parameter(GLuint texture, GLenum pname, TexParamForm form, void* out) const;
  // glCreateTextures (after GL wrote the names): objects of `target` at once.
  void create_textures(GLenum target, GLsizei n, const GLuint* textures);
  // Buffer objects (buffer_objects.cpp). glBindBuffer*'s object: made at its first binding.
  void bind_buffer_object(GLuint buffer);
  void create_buffers(GLsizei n, const GLuint* buffers);  // after GL wrote the names
  // Unbinds each name from every binding point of the context (generic and indexed).
  void delete_buffers(GLsizei n, const GLuint* buffers);
  // The object a call by target / by name changes: nullptr when GL refuses it (recorded)
  // or when the tracker cannot tell (an untracked binding, objects left to GL).
  BufferObject* buffer_of_target(GLenum target);
  BufferObject* buffer_of_name(GLuint buffer);
  // The name bound to a buffer target this context tracks; false for others. The setter
  // of a generic binding by its index in buffer_objects.cpp's table.
  bool bound_buffer(GLenum target, GLuint* name) const;
  void set_bound_buffer(size_t binding, GLuint name);
  void buffer_data(BufferObject* o, GLsizeiptr size, GLenum usage);
  void buffer_storage(BufferObject* o, GLsizeiptr size, GLbitfield flags);
  // glMapBuffer's access as map bits (0: not an access).
  static GLbitfield map_access_flags(GLenum access);
  void map_buffer_range(BufferObject* o, GLintptr offset, GLsizeiptr length, GLbitfield access);
  void unmap_buffer(BufferObject* o);
  // glBindBufferBase/Range set slot `index` of the bound transform feedback object.
  void feedback_slot_bound(GLuint index);
  // The object a query asks about: nullptr when answered already (an error recorded)
  // or left to GL (`*forward`).
  const BufferObject* buffer_for_target_query(GLenum target, bool* forward) const;
  const BufferObject* buffer_for_name_query(GLuint buffer, bool* forward) const;
  bool read_buffer_parameter(const BufferObject* o, bool forward, GLenum pname, GLint64* out) const;
  // Framebuffer and renderbuffer objects (framebuffer_objects.cpp).
  void bind_framebuffer_object(GLuint framebuffer);
  void bind_renderbuffer_object(GLuint renderbuffer);
  void create_framebuffers(GLsizei n, const GLuint* framebuffers);  // after GL wrote the names
  void create_renderbuffers(GLsizei n, const GLuint* renderbuffers);
  void delete_framebuffers(GLsizei n, const GLuint* framebuffers);
  void delete_renderbuffers(GLsizei n, const GLuint* renderbuffers);
  bool framebuffer_of_target(GLenum target, FramebufferObject** fb);
  bool framebuffer_of_name(GLuint framebuffer, FramebufferObject** fb) const;
  void framebuffer_parameteri(FramebufferObject* fb, GLenum pname, GLint param);
  void framebuffer_parameteri_target(GLenum target, GLenum pname, GLint param);
  void framebuffer_parameteri_named(GLuint framebuffer, GLenum pname, GLint param);
  bool read_framebuffer_parameter(const FramebufferObject* fb, GLenum pname, GLint* out) const;
  // Draw and read buffers (framebuffer_buffers.cpp, as Mesa 22.3's buffers.c).
  void init_window_buffers();
  FramebufferBuffers* buffers_of(GLuint framebuffer);  // nullptr: not followed (unknown)
  bool draw_buffer_single_buffered() const;
  uint32_t supported_buffer_mask(GLuint framebuffer) const;
  uint32_t draw_buffer_mask(GLenum buffer) const;
  void set_draw_buffers(GLuint framebuffer, GLsizei n, const GLenum* buffers);
  void draw_buffer(GLuint framebuffer, GLenum buffer);
  void draw_buffers(GLuint framebuffer, GLsizei n, const GLenum* buffers);
  void read_buffer(GLuint framebuffer, GLenum buffer);
  bool named_framebuffer_for_buffers(GLuint framebuffer);
  // Renderbuffer storage (renderbuffer_storage.cpp).
  void renderbuffer_storage(RenderbufferObject* rb, GLenum internalformat, GLsizei samples, GLsizei width,
                            GLsizei height);
  void renderbuffer_storage_target(GLenum target, GLenum internalformat, GLsizei samples, GLsizei width,
                                   GLsizei height);
  void renderbuffer_storage_named(GLuint renderbuffer, GLenum internalformat, GLsizei samples, GLsizei width,
                                  GLsizei height);
  void renderbuffer_storage_plain(GLenum target, GLenum internalformat, GLsizei width, GLsizei height);
  void named_renderbuffer_storage_plain(GLuint renderbuffer, GLenum internalformat, GLsizei width, GLsizei height);
  bool read_renderbuffer_parameter(const RenderbufferObject& rb, GLenum pname, GLint* out) const;
  // Attachments (framebuffer_attachments.cpp, as Mesa 22.3's fbobject.c).
  FramebufferAttachment* attachment_point(FramebufferObject* fb, GLenum attachment);
  bool attachment_framebuffer_of_target(GLenum target, FramebufferObject** fb);
  int texture_level_check(const TextureObject& tex, GLenum target, GLint level);
  bool texture_layer_ok(GLenum target, GLint layer);
  void attach_texture(FramebufferObject* fb, GLenum attachment, FramebufferAttachment* att, GLuint texture,
                      const TextureObject* tex, GLenum textarget, GLint level, GLint layer, GLboolean layered);
  void framebuffer_texture_dims(int dims, GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                GLint level, GLint layer);
  void framebuffer_texture(FramebufferObject* fb, GLenum attachment, GLuint texture, GLint level, GLint layer,
                           bool layered_call);
  void framebuffer_texture_target(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer,
                                  bool layered_call);
  void framebuffer_texture_named(GLuint framebuffer, GLenum attachment, GLuint texture, GLint level, GLint layer,
                                 bool layered_call);
  void framebuffer_renderbuffer(FramebufferObject* fb, GLenum attachment, GLenum renderbuffertarget,
                                GLuint renderbuffer);
  void framebuffer_renderbuffer_target(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                       GLuint renderbuffer);
  void framebuffer_renderbuffer_named(GLuint framebuffer, GLenum attachment, GLenum renderbuffertarget,
                                      GLuint renderbuffer);
  void detach_deleted_object(GLenum type, GLuint name);  // GL_TEXTURE or GL_RENDERBUFFER, before it is erased
  bool read_attachment_parameter(const FramebufferObject* fb, GLenum attachment, GLenum pname, GLint* out) const;
  // Vertex array objects (vertex_arrays.cpp). DSA lookups record GL_INVALID_OPERATION
  // and return nullptr for a name GL refuses.
  enum class VertexAttribKind { floats, integer, doubles };
  VertexArrayObject& bound_vertex_array();
  VertexArrayObject* lookup_vertex_array(GLuint array) const;
  VertexArrayObject* vertex_array_for_dsa(GLuint vaobj) const;
  bool bind_vertex_array_object(GLuint array);
  void gen_vertex_arrays(GLsizei n, const GLuint* arrays, bool create);  // after GL wrote the names
  void delete_vertex_arrays(GLsizei n, const GLuint* arrays);
  void vertex_attrib_enable(VertexArrayObject* o, GLuint index, bool enabled);
  bool vertex_format_valid(VertexAttribKind kind, GLint size, GLenum type, bool normalized, GLuint relative_offset);
  bool array_format_valid(const ArrayFormatRule& rule, GLint size, GLenum type, bool normalized,
                          GLuint relative_offset);
  void record_array_pointer_errors(GLsizei stride, const void* pointer);
  void set_vertex_format(VertexArrayObject& o, GLuint index, VertexAttribKind kind, GLint size, GLenum type,
                         GLboolean normalized, GLuint relative_offset);
  void vertex_attrib_pointer(GLuint index, VertexAttribKind kind, GLint size, GLenum type, GLboolean normalized,
                             GLsizei stride, const void* pointer);
  void vertex_attrib_format(VertexArrayObject* o, GLuint index, VertexAttribKind kind, GLint size, GLenum type,
                            GLboolean normalized, GLuint relative_offset);
  void vertex_attrib_binding(VertexArrayObject* o, GLuint index, GLuint binding);
  void vertex_binding_divisor(VertexArrayObject* o, GLuint binding, GLuint divisor);
  void vertex_attrib_divisor(GLuint index, GLuint divisor);
  void bind_vertex_buffer(VertexArrayObject* o, GLuint binding, GLuint buffer, GLintptr offset, GLsizei stride);
  void bind_element_array_buffer(GLuint buffer);
  void unbind_buffer_from_vertex_array(GLuint buffer);  // glDeleteBuffers (buffer_objects.cpp)
  // The multi-binds and glVertexArrayElementBuffer (vertex_array_multi_binds.cpp).
  bool buffer_exists_for(VertexArrayObject* o, GLuint buffer);
  void bind_vertex_buffers(VertexArrayObject* o, GLuint first, GLsizei count, const GLuint* buffers,
                           const GLintptr* offsets, const GLsizei* strides);
  void vertex_array_element_buffer(GLuint vaobj, GLuint buffer);
  bool vertex_attrib_array_value(const VertexArrayObject& o, GLuint index, GLenum pname, GLuint* value) const;
  // glGet*i_v(GL_VERTEX_BINDING_*, index) of the bound VAO: false if pname is not one;
  // `*refused`: an index past the bindings (GL_INVALID_VALUE recorded, nothing written).
  bool vertex_binding_indexed(GLenum pname, GLuint index, GLint64* value, bool* refused) const;
  // glBindTransformFeedback: keeps the indexed bindings of the object unbound and loads
  // those of `id` (zero for an object not seen before).
  void switch_transform_feedback_object(GLuint id);
  // The multi-binds, unit-binds and deletes of bound objects (multi_binds.cpp).
  void unbind_texture_unit(unsigned unit);
  const TextureObject* texture_to_bind(GLuint texture);
  void bind_textures(GLuint first, GLsizei count, const GLuint* textures);
  void bind_texture_unit(GLuint unit, GLuint texture);
  void bind_multi_texture(GLenum texunit, GLenum target, GLuint texture);
  void bind_samplers(GLuint first, GLsizei count, const GLuint* samplers);
  void delete_samplers(GLsizei count, const GLuint* samplers);
  void bind_image_textures(GLuint first, GLsizei count, const GLuint* textures);
  void bind_buffers(GLenum target, GLuint first, GLsizei count, const GLuint* buffers, const GLintptr* offsets,
                    const GLsizeiptr* sizes, bool range);
  void bind_program_pipeline(GLuint pipeline);
  void use_program(GLuint program);
  void delete_program_pipelines(GLsizei n, const GLuint* pipelines);
  void delete_transform_feedbacks(GLsizei n, const GLuint* ids);
  // A binding group (GroupId) whose values the tracker could not follow: its queries go
  // to GL from then on (multi_binds.cpp).
  bool group_left_to_gl(unsigned group) const;
  void leave_group_to_gl(unsigned group);

  template <typename T>
  static T clamp01(T x) { return std::clamp<T>(x, T(0), T(1)); }
  template <typename T>
  static T clampm11(T x) { return std::clamp<T>(x, T(-1), T(1)); }
  // Float to GLenum/GLuint and GLint as Mesa's C casts compile on x86-64 (the low 32
  // bits of the 64-bit conversion; INT_MIN when out of range), without C++'s undefined
  // behaviour for values out of range.
  static GLint to_int(double f) { return f > -2147483649.0 && f < 2147483648.0 ? GLint(f) : GLint(-2147483647 - 1); }
  static GLenum to_enum(double f) {
    return f > -9.2e18 && f < 9.2e18 ? GLenum(uint64_t(int64_t(f))) : GLenum(0);
  }
  // Mesa's IROUND: lroundf, then the low 32 bits.
  static GLint iround(GLfloat f) { return GLint(uint32_t(uint64_t(std::lround(f)))); }
  // Mesa's INT_TO_FLOAT and UBYTE_TO_FLOAT (what glFogiv / glColor4ub store).
  static GLfloat int_to_float_norm(GLint i) { return GLfloat((2.0f * GLfloat(i) + 1.0f) * (1.0f / 4294967294.0)); }
  static GLfloat ubyte_to_float(GLubyte u) { return GLfloat(u) / 255.0f; }
  // Items GL stores every value of (Item.bitwise in state_items.py): -0 differs from +0.
  template <typename T>
  static bool same_bits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
  // The integer forms of normalized attributes (glColor3b, glNormal3s, glVertexAttrib4Nuiv),
  // as Mesa's BYTE_TO_FLOAT, SHORT_TO_FLOAT, USHORT_TO_FLOAT, UINT_TO_FLOAT: the spec's
  // pre-4.2 (2c + 1) / (2^b - 1) for signed values, in Mesa's float/double order.
  static GLfloat normalized_to_float(GLbyte b) { return (2.0f * GLfloat(b) + 1.0f) * (1.0f / 255.0f); }
  static GLfloat normalized_to_float(GLubyte u) { return ubyte_to_float(u); }
  static GLfloat normalized_to_float(GLshort s) { return (2.0f * GLfloat(s) + 1.0f) * (1.0f / 65535.0f); }
  static GLfloat normalized_to_float(GLushort u) { return GLfloat(u) * (1.0f / 65535.0f); }
  static GLfloat normalized_to_float(GLint i) { return int_to_float_norm(i); }
  static GLfloat normalized_to_float(GLuint u) { return GLfloat(double(u) * (1.0f / 4294967295.0)); }

  Values v;
  Limits limits_;
  mutable GLenum error_ = GL_NO_ERROR;  // queries raise errors too
  DirtyBits dirty_;
  BitVector touched_items_, touched_groups_;
  BitVector touched_kinds_;  // per group: any of its units touched (Switch skips the rest)
  // Indexed transform feedback bindings (buffer, start, size) of the objects not bound.
  struct TransformFeedbackSlots {
    std::array<GLuint, kMaxTransformFeedbackBuffers> buffer{};
    std::array<GLint64, kMaxTransformFeedbackBuffers> start{}, size{};
  };
  std::map<GLuint, TransformFeedbackSlots> transform_feedback_objects_;
  // Per transform feedback object, a bit per slot that holds a deleted buffer (deleted
  // while the object was not bound): Mesa keeps the object, not the name, so deleting a
  // new buffer of that name does not unbind it (buffer_objects.cpp).
  std::map<GLuint, uint32_t> stale_feedback_slots_;
  SharedObjects objects_;  // texture objects, per share group
  VertexArrays vertex_arrays_;  // this context's own (container objects are not shared)
  uint64_t attachment_calls_left_to_gl_ = 0;
  FramebufferObjects framebuffer_objects_;  // Mesa shares them: left to GL in share groups
  bool objects_left_to_gl_ = false;
  std::vector<unsigned> groups_left_to_gl_;  // GroupIds (group_left_to_gl)
  GLuint deleted_pipeline_bound_ = 0;  // a pipeline deleted while bound under a program (multi_binds.cpp)
  // Attribute stacks (attrib_stacks.cpp): each frame the values at its push (shared by
  // copies of the context: they never change).
  struct AttribFrame {
    GLbitfield mask = 0;
    GLbitfield old_pop_state = 0;  // Mesa's OldPopAttribStateMask
    bool texture_objects_untracked = false;
    std::shared_ptr<const Values> values;
    // GL_CLIENT_VERTEX_ARRAY_BIT: the bound VAO's copy (Mesa's head->VAO), and whether a
    // buffer one of its bindings names was deleted since (Mesa's copy keeps the object).
    std::shared_ptr<const VertexArrayObject> vertex_array;
    bool vertex_array_buffer_deleted = false;
    RasterPosition raster;  // GL_CURRENT_BIT: Mesa's gl_current_attrib holds it
  };
  std::vector<AttribFrame> attrib_stack_, client_attrib_stack_;
  // Mesa's ctx->PopAttribState (the groups changed since the last push or pop), kept as
  // the values at that event plus the bits known then.
  std::shared_ptr<const Values> attrib_event_values_;
  GLbitfield attrib_event_bits_ = 0;
  bool inexact_pop_ = false;
  RasterPosition raster_;  // (raster_position.cpp)
  ListCompilation list_;  // display_lists.cpp
  bool lost_list_ = false;
  void new_list(GLuint name, GLenum mode);
  void end_list();
  void call_list(GLuint name);
  void call_lists(GLsizei n, GLenum type, const void* lists);
  void delete_lists(GLuint first, GLsizei range);
  void gen_lists(GLsizei range, GLuint first);
  bool blend_func_per_buffer_ = false, blend_equation_per_buffer_ = false;  // Mesa's _Blend*PerBuffer
  void push_attrib(GLbitfield mask);
  void pop_attrib();
  void push_client_attrib(GLbitfield mask);
  void pop_client_attrib();
  void restore_client_vertex_array(const AttribFrame& f);
  void note_buffer_deleted_under_client_attribs(GLuint buffer);
  GLbitfield attrib_bits_changed_since_event() const;
  // A setter Mesa 22.3 lets mark its group changed for the next pop even when it stores
  // the same value (glClearDepth, glListBase...: the others mark only a change).
  void attrib_group_set(GLbitfield bits) { attrib_event_bits_ |= bits; }
  // Every item setter that stores a new value (generated): Mesa marks the group at each
  // change, so a value changed and set back under a push still counts (comparing values
  // with the push's, as attrib_bits_changed_since_event also does, misses that).
  void attrib_item_changed(unsigned item) {
    if (!attrib_stack_.empty()) attrib_event_bits_ |= attrib_bits_marked_by(item);
  }
  static GLbitfield attrib_bits_marked_by(unsigned item);
  unsigned restore_units(unsigned item, bool fixed_function_units) const;
  void restore_item(const Values& saved, unsigned item, unsigned unit);
  void restore_blend(const Values& saved);
  // Before a blend setter changes anything (buf -1: all buffers): Mesa's per-buffer flags.
  void note_blend_func(int buf, GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha);
  void note_blend_equation(int buf, GLenum rgb, GLenum alpha);
  uint64_t texture_calls_left_to_gl_ = 0;  // see texture_calls_left_to_gl()
  // Render mode, selection, feedback, name stack (render_modes.cpp); pixel maps
  // (pixel_maps.cpp): legacy_state.h.
  RenderModeState render_mode_;
  std::array<PixelMap, kPixelMapCount> pixel_maps_;
  uint64_t pixel_map_calls_left_to_gl_ = 0;
  // Evaluator maps (evaluator_maps.cpp): the MAP1 targets, then the MAP2 ones.
  std::array<EvaluatorMap, 2 * kEvaluatorTargets> evaluator_maps_ = initial_evaluator_maps();
  // glMap1{f,d} / glMap2{f,d}: the points of one form (the other null), as Mesa checks them.
  void map1(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* fpoints,
            const GLdouble* dpoints);
  void map2(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
            GLint vstride, GLint vorder, const GLfloat* fpoints, const GLdouble* dpoints);
  template <class T>
  bool get_map(GLenum target, GLenum query, T* out) const;
  uint64_t raster_calls_left_to_gl_ = 0;  // see raster_calls_left_to_gl()
  uint64_t framebuffer_validations_ = 0;  // see framebuffer_validations()
  void render_mode(GLenum mode);
  void select_buffer(GLsizei size, const void* buffer);
  void feedback_buffer(GLsizei size, GLenum type, const void* buffer);
  void init_names();
  void push_name();
  void pop_name();
  void load_name();
  // glPixelMap{fv,uiv,usv}: `values` of the form's type, converted to floats as Mesa.
  enum class PixelMapForm { f, ui, us };
  void pixel_map(GLenum map, GLsizei mapsize, PixelMapForm form, const void* values);
  // Client array enables of the bound VAO (client_arrays.cpp): glEnableClientState and
  // glEnable of the array caps; glInterleavedArrays; the cap's glIsEnabled/glGet answer.
  void client_state(GLenum cap, bool enabled);
  void client_state_unit(GLenum cap, GLuint unit, bool enabled);  // glEnableClientStateiEXT...
  void interleaved_arrays(GLenum format, GLsizei stride, const void* pointer);
  bool client_array_query(GLenum cap, double* value) const;
  // Their formats, strides, pointers and buffers (legacy_arrays.cpp).
  int legacy_array_slot_of(GLenum cap) const;
  void legacy_array_pointer(GLenum cap, GLint size, GLenum type, GLsizei stride, const void* pointer);
  bool legacy_array_query(GLenum pname, double* value) const;
  bool legacy_array_stride_unwritten_as_int64(GLenum pname) const;
  const PixelMap* pixel_map_for_query(GLenum map) const;
  // The default framebuffer's draw and read buffers (Mesa's window-system framebuffer),
  // each known until a make-current may have changed it (made_current_again()).
  FramebufferBuffers window_buffers_;
  bool window_draw_buffers_known_ = true, window_read_buffer_known_ = true;
  // Constant, shared by copies of the context (the same server).
  std::shared_ptr<const ServerStrings> strings_;

  // The generated setters (one per GL command covered) and per-item set_ helpers.
#include "glstream/state/context_methods.inc"
};

// Emits into `d` the calls that bring destination `dest`, whose state `from` mirrors,
// to `to`'s state: walks only groups and items dirty in `to` for dest, emits calls only
// for values that differ, copies them into `from` and clears to's bits for dest.
EmitStats diff(Context& from, Context& to, const GlsDispatch* d, unsigned dest);
// A server whose GL holds `from`'s state moves to `to`: emits every difference between
// the two (walking the items either ever changed). Changes neither context.
EmitStats switch_context(const Context& from, const Context& to, const GlsDispatch* d);
// Emits every item of `c` (all units), for a destination whose state is unknown: the
// "resend everything" baseline. The destination's active unit is assumed GL_TEXTURE0.
EmitStats emit_full(const Context& c, const GlsDispatch* d);

// Emits item `item` of unit `unit` from `v` (generated). `from`: what the destination
// has, if known (a matrix stack is rebuilt only when its lower levels differ); nullptr:
// the defaults.
void emit_item(unsigned item, unsigned unit, const Values& v, const Values* from, const GlsDispatch* d,
               UnitCursor& cursor);

// The tracking dispatch entries: each updates the calling thread's context (if any)
// and calls on to the child table (if any, and if it has the slot).
struct Tracking {
  Context* context = nullptr;
  const GlsDispatch* child = nullptr;
};
Tracking& current_tracking();
// Points the setter slots of `table` at the tracking entries (other slots untouched).
void install_tracking(GlsDispatch* table);
// Points glGet{Boolean,Integer,Integer64,Float,Double}v, their i_v forms,
// glGetLight{f,i}v, glGetMaterial{f,i}v, glGetClipPlane, glGetTexEnv{f,i}v, glGetTexGen{f,i,d}v,
// glGetVertexAttrib{f,i,d,Ii,Iui,Ld}v, glGetVertexAttribPointerv, glGetVertexArray{,Indexed,Indexed64}iv,
// glIsVertexArray, glGet{Tex,Texture}Parameter{fv,iv,Iiv,Iuiv}, glIsTexture,
// glGet{,Named}BufferParameter{iv,i64v}, glIsBuffer,
// glIsEnabled, glIsEnabledi, glGetString and glGetStringi (once the
// context has server strings) at entries that answer covered pnames from the tracked
// context and pass the others to the child.
// (glGetError stays the child's: install_local_error_query merges the tracker's errors.)
void install_local_queries(GlsDispatch* table);
// glGetError for a table with local queries (not installed by install_local_queries, to
// keep its behaviour). GL keeps the first error; the tracker knows those of the setters
// it covers, the real GL also those the tracker cannot know (object names, framebuffer
// completeness, draws, memory; state_tracker/README.md "Errors").
//   with_child: asks the child too (one round trip) and returns its error if it has one
//     (the same error as the tracker's, or an earlier one the tracker cannot know, which
//     GL's first-error rule puts first), else the tracker's; both flags end cleared.
//   tracker_only: the tracker's error or GL_NO_ERROR, never the child (no round trip;
//     untracked errors stay in the child until a with_child glGetError).
enum class ErrorSource { with_child, tracker_only };
void install_local_error_query(GlsDispatch* table, ErrorSource source);

}  // namespace gls::state
