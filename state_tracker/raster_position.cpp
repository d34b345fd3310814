// The current raster position, as Mesa 22.3 sets it: glWindowPos* (rastpos.c's
// window_pos3f/window_pos4f), glRasterPos* through the fixed-function path that
// st_RasterPos takes when no vertex program or shader is bound (_mesa_RasterPos), and
// glBitmap's move (drawpix.c). The float math is Mesa's, operation for operation, so
// the answers are bit-exact (StateRasterPosition.*, tests/state/raster_position_test.cpp,
// compares them with OSMesa bit for bit). What the tracker does not mirror makes the
// raster state unknown, and its queries go to GL: glRasterPos with lighting, texgen,
// user clip planes or any program (ARB vertex program, GLSL program, pipeline) in use,
// and a glBitmap whose error or move depends on what the tracker does not hold (a
// framebuffer object's completeness, a program's validity, a pixel unpack buffer).
#include <cmath>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

// Mesa's TRANSFORM_POINT: q = m * p, m column-major, summed left to right in float.
void transform_point(GLfloat q[4], const GLfloat m[16], const GLfloat p[4]) {
  for (int i = 0; i < 4; ++i) q[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i] * p[3];
}

// Mesa's CLAMP macro, (x > lo ? (x > hi ? hi : x) : lo): a NaN gives lo, and a range whose
// hi is below lo gives lo for x == lo (a far plane nearer than the near one; tested).
GLfloat mesa_clamp(GLfloat x, GLfloat lo, GLfloat hi) { return x > lo ? (x > hi ? hi : x) : lo; }

}  // namespace

#define GLS_PNAME(p) {p, #p}
const LegacyPname kRasterPnames[] = {
    GLS_PNAME(GL_CURRENT_RASTER_POSITION),       GLS_PNAME(GL_CURRENT_RASTER_POSITION_VALID),
    GLS_PNAME(GL_CURRENT_RASTER_DISTANCE),       GLS_PNAME(GL_CURRENT_RASTER_COLOR),
    GLS_PNAME(GL_CURRENT_RASTER_SECONDARY_COLOR), GLS_PNAME(GL_CURRENT_RASTER_INDEX),
    GLS_PNAME(GL_CURRENT_RASTER_TEXTURE_COORDS),
};
#undef GLS_PNAME
const size_t kRasterPnameCount = std::size(kRasterPnames);

// window_pos3f, then window_pos4f's w: z clamped to [0, 1] and mapped through viewport
// 0's depth range in float; the colors clamped; distance 0 or the fog coordinate.
void Context::window_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  attrib_group_set(GL_CURRENT_BIT);  // Mesa's FLUSH_VERTICES(ctx, 0, GL_CURRENT_BIT)
  RasterPosition& r = raster_;
  const GLfloat n = v.depth_range[0][0], f = v.depth_range[0][1];
  r.known = true;
  r.position[0] = x;
  r.position[1] = y;
  r.position[2] = mesa_clamp(z, 0, 1) * (f - n) + n;
  r.position[3] = w;
  r.valid = true;
  r.distance = v.fog_coord_src[0] == GL_FOG_COORD ? v.current_fog_coord[0] : 0.0f;
  for (int i = 0; i < 4; ++i) {
    r.color[i] = mesa_clamp(v.current_color[i], 0, 1);
    r.secondary_color[i] = mesa_clamp(v.current_secondary_color[i], 0, 1);
  }
  for (int u = 0; u < kRasterTextureCoordSets; ++u)
    for (int i = 0; i < 4; ++i) r.texture_coords[u][i] = v.current_texture_coords[u][i];
}

void Context::raster_pos(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  if (v.draw_framebuffer_binding[0] != 0) ++framebuffer_validations_;
  attrib_group_set(GL_CURRENT_BIT);  // _mesa_RasterPos: ctx->PopAttribState |= GL_CURRENT_BIT
  RasterPosition& r = raster_;
  // Not mirrored: lighting (shade_rastpos), texgen (compute_texgen), user clip planes,
  // and st_RasterPos's draw-module path for a vertex program or shader.
  bool mirrored = !v.lighting[0] && !v.vertex_program_arb[0] && v.current_program[0] == 0 &&
                  v.program_pipeline_binding[0] == 0;
  const GLboolean* clip_planes[] = {v.clip_distance0, v.clip_distance1, v.clip_distance2, v.clip_distance3,
                                    v.clip_distance4, v.clip_distance5, v.clip_distance6, v.clip_distance7};
  for (const GLboolean* enabled : clip_planes) mirrored = mirrored && !enabled[0];
  for (int u = 0; u < kRasterTextureCoordSets; ++u)
    mirrored = mirrored && !v.texture_gen_s[u][0] && !v.texture_gen_t[u][0] && !v.texture_gen_r[u][0] &&
               !v.texture_gen_q[u][0];
  if (!mirrored) {
    r.known = false;
    return;
  }
  const GLfloat object[4] = {x, y, z, w};
  GLfloat eye[4], clip[4];
  transform_point(eye, v.modelview_top, object);
  transform_point(clip, v.projection_top, eye);
  // GL_DEPTH_CLAMP sets Mesa's DepthClampNear and DepthClampFar alike.
  const bool depth_clamp = v.depth_clamp[0];
  if (!depth_clamp && (clip[2] < -clip[3] || clip[2] > clip[3])) {
    r.valid = false;
    return;
  }
  if (!v.raster_position_unclipped_ibm[0] &&
      (clip[0] > clip[3] || clip[0] < -clip[3] || clip[1] > clip[3] || clip[1] < -clip[3])) {
    r.valid = false;
    return;
  }
  const GLfloat d = clip[3] == 0.0f ? 1.0f : 1.0f / clip[3];
  const GLfloat ndc[3] = {clip[0] * d, clip[1] * d, clip[2] * d};
  // _mesa_get_viewport_xform: x and y in float, the depth terms from double near/far.
  const GLfloat* vp = v.viewport[0];
  const GLfloat half_width = 0.5f * vp[2], half_height = 0.5f * vp[3];
  const double n = v.depth_range[0][0], f = v.depth_range[0][1];
  const bool zero_to_one = v.clip_depth_mode[0] == GL_ZERO_TO_ONE;
  const GLfloat scale[3] = {half_width, v.clip_origin[0] == GL_UPPER_LEFT ? -half_height : half_height,
                            GLfloat(zero_to_one ? f - n : 0.5 * (f - n))};
  const GLfloat translate[3] = {half_width + vp[0], half_height + vp[1], GLfloat(zero_to_one ? n : 0.5 * (n + f))};
  r.known = true;
  for (int i = 0; i < 3; ++i) r.position[i] = ndc[i] * scale[i] + translate[i];
  r.position[3] = clip[3];
  // Mesa clamps w (not z) to the depth range under depth clamping.
  if (depth_clamp) r.position[3] = mesa_clamp(r.position[3], v.depth_range[0][0], v.depth_range[0][1]);
  r.distance = v.fog_coord_src[0] == GL_FOG_COORD ? v.current_fog_coord[0]
                                                  : std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
  for (int i = 0; i < 4; ++i) {
    r.color[i] = v.current_color[i];  // not clamped, unlike glWindowPos
    r.secondary_color[i] = v.current_secondary_color[i];
  }
  for (int u = 0; u < kRasterTextureCoordSets; ++u)
    transform_point(r.texture_coords[u], v.texture_top[u], v.current_texture_coords[u]);
  r.valid = true;
}

// _mesa_Bitmap: the size checked, then nothing without a valid position; a valid one
// moves by (xmove, ymove) in every render mode once Mesa's draw checks passed.
void Context::bitmap(GLsizei width, GLsizei height, GLfloat xmove, GLfloat ymove) {
  if (width < 0 || height < 0) return error(GL_INVALID_VALUE);
  if (v.rasterizer_discard[0]) return;  // Mesa's glBitmap does nothing then, no move either
  if (v.draw_framebuffer_binding[0] != 0) ++framebuffer_validations_;
  RasterPosition& r = raster_;
  if (!r.known || !r.valid) return;
  // _mesa_valid_to_render (a program's validity), the draw framebuffer's completeness
  // and, when it draws, the pixel unpack buffer's bounds and map: GL's errors, and no move.
  const bool draws = render_mode_.mode == GL_RENDER && width > 0 && height > 0;
  if (v.current_program[0] != 0 || v.program_pipeline_binding[0] != 0 || v.vertex_program_arb[0] ||
      v.fragment_program_arb[0] || v.fragment_shader_ati[0] || v.draw_framebuffer_binding[0] != 0 ||
      (draws && v.pixel_unpack_buffer_binding[0] != 0)) {
    r.known = false;
    ++raster_calls_left_to_gl_;
    return;
  }
  attrib_group_set(GL_CURRENT_BIT);
  r.position[0] += xmove;
  r.position[1] += ymove;
}

bool Context::raster_query(GLenum pname, double* values, int* count, bool* normalized) const {
  const RasterPosition& r = raster_;
  *normalized = false;
  const GLfloat* from = nullptr;
  switch (pname) {
    // Mesa 22.3 keeps no raster color index (color index mode is gone): always 1.
    case GL_CURRENT_RASTER_INDEX:
      values[0] = 1.0;
      *count = 1;
      return true;
    case GL_CURRENT_RASTER_POSITION: from = r.position, *count = 4; break;
    case GL_CURRENT_RASTER_DISTANCE: from = &r.distance, *count = 1; break;
    case GL_CURRENT_RASTER_COLOR: from = r.color, *count = 4, *normalized = true; break;
    case GL_CURRENT_RASTER_SECONDARY_COLOR: from = r.secondary_color, *count = 4, *normalized = true; break;
    case GL_CURRENT_RASTER_TEXTURE_COORDS: {
      const unsigned unit = active_unit();
      if (unit >= unsigned(std::min(limits_.max_texture_coords, kRasterTextureCoordSets))) {
        if (!r.known) return false;
        error(GL_INVALID_OPERATION);  // Mesa: the active unit has no coordinate set
        *count = 0;
        return true;
      }
      from = r.texture_coords[unit], *count = 4;
      break;
    }
    case GL_CURRENT_RASTER_POSITION_VALID:
      if (!r.known) return false;
      values[0] = r.valid ? 1.0 : 0.0;
      *count = 1;
      return true;
    default: return false;
  }
  if (!r.known) return false;
  for (int i = 0; i < *count; ++i) values[i] = from[i];
  return true;
}

}  // namespace gls::state
