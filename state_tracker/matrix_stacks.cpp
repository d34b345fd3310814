// The matrix stacks (modelview, projection, texture per coordinate set, program
// matrices): the operations glMatrixMode's stack receives, in float arithmetic in the
// order Mesa uses (so that results agree within rounding), and the derived queries
// (GL_CURRENT_MATRIX_ARB, its depth, the transposed matrices).
#include <cstring>
#include <numbers>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

using Matrix = std::array<GLfloat, 16>;

// Column-major, as GL stores matrices: element (row, col) is m[col * 4 + row].
inline GLfloat& at(GLfloat* m, int row, int col) { return m[col * 4 + row]; }
inline GLfloat at(const GLfloat* m, int row, int col) { return m[col * 4 + row]; }

// product = a * b (product may not alias b; a is copied first).
void multiply(GLfloat* product, const GLfloat* b) {
  GLfloat a[16];
  std::memcpy(a, product, sizeof a);
  for (int i = 0; i < 4; ++i) {
    const GLfloat ai0 = at(a, i, 0), ai1 = at(a, i, 1), ai2 = at(a, i, 2), ai3 = at(a, i, 3);
    for (int j = 0; j < 4; ++j)
      at(product, i, j) = ai0 * at(b, 0, j) + ai1 * at(b, 1, j) + ai2 * at(b, 2, j) + ai3 * at(b, 3, j);
  }
}

}  // namespace

const GLfloat Context::kIdentityMatrix[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

std::array<GLfloat, 16> Context::to_float_matrix(const GLdouble* m) {
  Matrix f;
  for (int i = 0; i < 16; ++i) f[i] = GLfloat(m[i]);
  return f;
}

std::array<GLfloat, 16> Context::transposed(const GLfloat* m) {
  Matrix t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t[c * 4 + r] = m[r * 4 + c];
  return t;
}

bool Context::current_matrix_stack(MatrixStack* s) const {
  Context* self = const_cast<Context*>(this);
  Values& w = self->v;
  switch (v.matrix_mode[0]) {
    case GL_MODELVIEW:
      *s = {w.modelview_top, w.modelview_depth, w.modelview_saved, int(std::size(w.modelview_saved) / 16 + 1),
            kItem_modelview_matrix_stack, 0};
      return true;
    case GL_PROJECTION:
      *s = {w.projection_top, w.projection_depth, w.projection_saved, int(std::size(w.projection_saved) / 16 + 1),
            kItem_projection_matrix_stack, 0};
      return true;
    case GL_TEXTURE: {
      // The spec's rule (Mesa 22 does not check, and has fewer stacks than units).
      const unsigned u = active_unit();
      if (u >= unit_limit(kUnits_texture_coord)) return false;
      *s = {w.texture_top[u], w.texture_depth[u], w.texture_saved[u], int(std::size(w.texture_saved[u]) / 16 + 1),
            kItem_texture_matrix_stack, u};
      return true;
    }
    default: {
      const unsigned i = v.matrix_mode[0] - GL_MATRIX0_ARB;
      if (i >= unit_limit(kUnits_program_matrix)) return false;
      *s = {w.program_top[i], w.program_depth[i], w.program_saved[i], int(std::size(w.program_saved[i]) / 16 + 1),
            kItem_program_matrix_stack, i};
      return true;
    }
  }
}

bool Context::matrix_for_change(MatrixStack* s) {
  if (current_matrix_stack(s)) return true;
  error(GL_INVALID_OPERATION);
  return false;
}

void Context::matrix_changed(const MatrixStack& s) {
  switch (s.item) {
    case kItem_modelview_matrix_stack: mark_modelview_matrix_stack(); break;
    case kItem_projection_matrix_stack: mark_projection_matrix_stack(); break;
    case kItem_texture_matrix_stack: mark_texture_matrix_stack(s.unit); break;
    default: mark_program_matrix_stack(s.unit); break;
  }
}

void Context::matrix_load(const GLfloat* m) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  if (std::memcmp(s.top, m, 16 * sizeof(GLfloat)) == 0) return;
  std::memcpy(s.top, m, 16 * sizeof(GLfloat));
  matrix_changed(s);
}

void Context::matrix_multiply(const GLfloat* m) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  multiply(s.top, m);
  matrix_changed(s);
}

void Context::matrix_translate(GLfloat x, GLfloat y, GLfloat z) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  GLfloat* m = s.top;
  for (int r = 0; r < 4; ++r) m[12 + r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
  matrix_changed(s);
}

void Context::matrix_scale(GLfloat x, GLfloat y, GLfloat z) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  GLfloat* m = s.top;
  for (int r = 0; r < 4; ++r) m[r] *= x, m[4 + r] *= y, m[8 + r] *= z;
  matrix_changed(s);
}

// The rotation of GL's specification. Like Mesa: a zero angle changes nothing, rotations
// about one axis are built exactly, and an axis shorter than 1e-4 changes nothing.
void Context::matrix_rotate(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  if (angle == 0.0f) return;
  // Mesa's sinf/cosf of the angle in radians as a float (its double product cast): 60
  // degrees give a cosine of 0.49999997, 90 degrees -4.37e-08 (tested against OSMesa;
  // net.send_answers_list_queries_locally prints such matrices).
  const GLfloat radians = GLfloat(double(angle) * std::numbers::pi / 180.0);
  const GLfloat sine = std::sin(radians);
  const GLfloat cosine = std::cos(radians);
  GLfloat r[16];
  std::memcpy(r, kIdentityMatrix, sizeof r);
  const int zeros = (x == 0.0f) + (y == 0.0f) + (z == 0.0f);
  if (zeros == 2) {
    // About one axis: rows/columns a and b of that axis' plane.
    const int a = x != 0.0f ? 1 : y != 0.0f ? 2 : 0, b = x != 0.0f ? 2 : y != 0.0f ? 0 : 1;
    const bool negative = (x != 0.0f ? x : y != 0.0f ? y : z) < 0.0f;
    at(r, a, a) = cosine;
    at(r, b, b) = cosine;
    at(r, a, b) = negative ? sine : -sine;
    at(r, b, a) = negative ? -sine : sine;
  } else {
    const GLfloat length = std::sqrt(x * x + y * y + z * z);
    if (length <= 1.0e-4f) return;
    x /= length, y /= length, z /= length;
    // Mesa's operand order (the products of the axis first), bit-exact against OSMesa
    // (the raster position, raster_position.cpp, is computed from these matrices).
    const GLfloat one_c = 1.0f - cosine;
    const GLfloat xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const GLfloat xs = x * sine, ys = y * sine, zs = z * sine;
    at(r, 0, 0) = one_c * xx + cosine;
    at(r, 0, 1) = one_c * xy - zs;
    at(r, 0, 2) = one_c * zx + ys;
    at(r, 1, 0) = one_c * xy + zs;
    at(r, 1, 1) = one_c * yy + cosine;
    at(r, 1, 2) = one_c * yz - xs;
    at(r, 2, 0) = one_c * zx - ys;
    at(r, 2, 1) = one_c * yz + xs;
    at(r, 2, 2) = one_c * zz + cosine;
  }
  multiply(s.top, r);
  matrix_changed(s);
}

void Context::matrix_frustum(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  GLfloat m[16] = {};
  at(m, 0, 0) = (2.0f * n) / (r - l);
  at(m, 1, 1) = (2.0f * n) / (t - b);
  at(m, 0, 2) = (r + l) / (r - l);
  at(m, 1, 2) = (t + b) / (t - b);
  at(m, 2, 2) = -(f + n) / (f - n);
  at(m, 2, 3) = -(2.0f * f * n) / (f - n);
  at(m, 3, 2) = -1.0f;
  multiply(s.top, m);
  matrix_changed(s);
}

void Context::matrix_ortho(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  GLfloat m[16];
  std::memcpy(m, kIdentityMatrix, sizeof m);
  at(m, 0, 0) = 2.0f / (r - l);
  at(m, 0, 3) = -(r + l) / (r - l);
  at(m, 1, 1) = 2.0f / (t - b);
  at(m, 1, 3) = -(t + b) / (t - b);
  at(m, 2, 2) = -2.0f / (f - n);
  at(m, 2, 3) = -(f + n) / (f - n);
  multiply(s.top, m);
  matrix_changed(s);
}

void Context::matrix_push() {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  if (*s.depth >= s.max_depth) return error(GL_STACK_OVERFLOW);
  std::memcpy(s.saved + 16 * (*s.depth - 1), s.top, 16 * sizeof(GLfloat));
  ++*s.depth;
  matrix_changed(s);
}

void Context::matrix_pop() {
  MatrixStack s;
  if (!matrix_for_change(&s)) return;
  if (*s.depth <= 1) return error(GL_STACK_UNDERFLOW);
  --*s.depth;
  GLfloat* level = s.saved + 16 * (*s.depth - 1);
  std::memcpy(s.top, level, 16 * sizeof(GLfloat));
  std::memset(level, 0, 16 * sizeof(GLfloat));  // levels at or above the depth stay zero
  matrix_changed(s);
}

const DerivedPname Context::kDerivedPnames[] = {
    {GL_CURRENT_MATRIX_ARB, "GL_CURRENT_MATRIX_ARB", 16, true},
    {GL_TRANSPOSE_CURRENT_MATRIX_ARB, "GL_TRANSPOSE_CURRENT_MATRIX_ARB", 16, true},
    {GL_CURRENT_MATRIX_STACK_DEPTH_ARB, "GL_CURRENT_MATRIX_STACK_DEPTH_ARB", 1, false},
    {GL_TRANSPOSE_MODELVIEW_MATRIX, "GL_TRANSPOSE_MODELVIEW_MATRIX", 16, true},
    {GL_TRANSPOSE_PROJECTION_MATRIX, "GL_TRANSPOSE_PROJECTION_MATRIX", 16, true},
    {GL_TRANSPOSE_TEXTURE_MATRIX, "GL_TRANSPOSE_TEXTURE_MATRIX", 16, true},
    {GL_NUM_EXTENSIONS, "GL_NUM_EXTENSIONS", 1, false},
};
const size_t Context::kDerivedPnameCount = std::size(Context::kDerivedPnames);

// Returns true when `pname` is a derived query the tracker answers now; `*count` 0 means
// refused (the error recorded).
bool Context::derived_query(GLenum pname, double* values, int* count, bool* normalized) const {
  *normalized = false;
  const GLfloat* m = nullptr;
  bool transpose = false;
  MatrixStack s;
  // The bound framebuffers' draw and read buffers (framebuffer_buffers.cpp): object state
  // too, not listed.
  if (pname == GL_DRAW_BUFFER || pname == GL_READ_BUFFER || (pname >= GL_DRAW_BUFFER0 && pname <= GL_DRAW_BUFFER15)) {
    *count = 1;
    return framebuffer_buffer_query(pname, values);
  }
  switch (pname) {
    case GL_NUM_EXTENSIONS:
      if (!strings_) return false;
      values[0] = double(strings_->extensions.size());
      *count = 1;
      return true;
    // Object state (vertex_arrays.cpp), answered here but not listed in kDerivedPnames:
    // Diff/Switch leave it to the stream (their oracles compare the listed ones).
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
      if (bound_vertex_array().opaque) return false;  // (vertex_array_multi_binds.cpp)
      values[0] = double(bound_vertex_array().element_array_buffer);
      *count = 1;
      return true;
    case GL_CURRENT_MATRIX_STACK_DEPTH_ARB:
    case GL_TRANSPOSE_CURRENT_MATRIX_ARB:
    case GL_CURRENT_MATRIX_ARB:
      if (!current_matrix_stack(&s)) {
        // A texture unit past GL_MAX_TEXTURE_COORDS: Mesa 22 answers from a stack no
        // operation reaches here (the tracker refuses them), so the identity, depth 1.
        static GLint one = 1;
        s.top = const_cast<GLfloat*>(kIdentityMatrix);
        s.depth = &one;
      }
      if (pname == GL_CURRENT_MATRIX_STACK_DEPTH_ARB) {
        values[0] = *s.depth;
        *count = 1;
        return true;
      }
      m = s.top;
      transpose = pname == GL_TRANSPOSE_CURRENT_MATRIX_ARB;
      break;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: m = v.modelview_top, transpose = true; break;
    case GL_TRANSPOSE_PROJECTION_MATRIX: m = v.projection_top, transpose = true; break;
    case GL_TRANSPOSE_TEXTURE_MATRIX:
      // Mesa 22 answers it from unit 0's texture matrix whatever unit is active (and
      // raises nothing past GL_MAX_TEXTURE_COORDS); mirrored.
      m = v.texture_top[0], transpose = true;
      break;
    default:
      // The attribute stack depths (attrib_stacks.cpp), the render mode, name stack and
      // pixel map sizes (kLegacyPnames), not listed either: Diff/Switch leave them to the
      // stream.
      // GL_LIST_INDEX and GL_LIST_MODE (display_lists.cpp): the compilation's, not state.
      if (!legacy_query(pname, values) && !list_query(pname, values)) return false;
      *count = 1;
      return true;
  }
  for (int i = 0; i < 16; ++i) values[i] = transpose ? m[(i % 4) * 4 + i / 4] : m[i];
  *count = 16;
  *normalized = true;  // matrices: FLOAT_TO_INT for glGetIntegerv, as Mesa's TYPE_MATRIX
  return true;
}

}  // namespace gls::state
