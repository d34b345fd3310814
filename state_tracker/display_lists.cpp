// Display lists, as Mesa 22.3's dlist.c: glNewList/glEndList, glCallList, glCallLists,
// glDeleteLists, glGenLists, glIsList and GL_LIST_INDEX/GL_LIST_MODE (glListBase is a
// generated setter).
//
// Recording is generic: the generated tracking entry of every command Mesa compiles
// (display_lists.py lists those it executes at once) packs its call with the wire
// packer into the list being compiled, and glCallList decodes the records with the
// unpacker into the tracking dispatch. Both already know every command's argument sizes,
// so pointer arguments are copied as GL copies them at compile time, and a command
// added to state_items.py is recorded with no code here (state_tracker/README.md).
#include <cmath>
#include <cstring>
#include <limits>

#include "glstream/state/context.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_unpack.h"

namespace gls::state {

namespace {

// The tracking dispatch the recorded calls are decoded into (current_tracking() is this
// context with no child while a list executes: the real GL executes its own copy).
const GlsDispatch& replay_table() {
  static const GlsDispatch table = [] {
    GlsDispatch d{};
    install_tracking(&d);
    return d;
  }();
  return table;
}

// Mesa's translate_id: the n-th list name of glCallLists's array, by type; false for a
// type Mesa refuses.
bool list_offset(GLsizei n, GLenum type, const void* lists, GLint* out) {
  const auto* b = static_cast<const GLubyte*>(lists);
  switch (type) {
    case GL_BYTE: *out = static_cast<const GLbyte*>(lists)[n]; return true;
    case GL_UNSIGNED_BYTE: *out = b[n]; return true;
    case GL_SHORT: *out = static_cast<const GLshort*>(lists)[n]; return true;
    case GL_UNSIGNED_SHORT: *out = static_cast<const GLushort*>(lists)[n]; return true;
    case GL_INT: *out = static_cast<const GLint*>(lists)[n]; return true;
    case GL_UNSIGNED_INT: *out = GLint(static_cast<const GLuint*>(lists)[n]); return true;
    case GL_FLOAT: {
      // (GLint) floorf(f); x86's conversion gives INT_MIN for NaN and out-of-range values.
      const double f = std::floor(double(static_cast<const GLfloat*>(lists)[n]));
      *out = f >= -2147483648.0 && f < 2147483648.0 ? GLint(f) : std::numeric_limits<GLint>::min();
      return true;
    }
    case GL_2_BYTES: *out = GLint(b[2 * n] * 256 + b[2 * n + 1]); return true;
    case GL_3_BYTES: *out = GLint(b[3 * n] * 65536 + b[3 * n + 1] * 256 + b[3 * n + 2]); return true;
    case GL_4_BYTES:
      *out = GLint(uint32_t(b[4 * n]) << 24 | uint32_t(b[4 * n + 1]) << 16 | uint32_t(b[4 * n + 2]) << 8 | b[4 * n + 3]);
      return true;
    default: return false;
  }
}

bool is_list_type(GLenum type) { return type >= GL_BYTE && type <= GL_4_BYTES; }

}  // namespace

void Context::new_list(GLuint name, GLenum mode) {
  // While compiling, glNewList is save_NewList: GL_INVALID_OPERATION whatever its
  // arguments, raised at once (nothing recorded).
  if (list_.name) return error(GL_INVALID_OPERATION);
  if (name == 0) return error(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return error(GL_INVALID_ENUM);
  list_.name = name;
  list_.mode = mode;
  list_.followed = true;
  list_.writer = std::make_shared<wire::Writer>();
  // One record buffer, no blobs: decode_buffer takes a lone buffer.
  list_.writer->blob_threshold = std::numeric_limits<uint64_t>::max();
}

void Context::end_list() {
  if (!list_.name) return error(GL_INVALID_OPERATION);
  auto list = std::make_shared<DisplayList>();
  const wire::Writer& w = *list_.writer;
  list->bytes = w.size();
  list->words.resize((list->bytes + 7) / 8);
  if (list->bytes) std::memcpy(list->words.data(), w.data(), list->bytes);
  list->followed = list_.followed;
  // Mesa replaces the name's list at glEndList (glCallList inside the compilation still
  // executed the old one).
  objects_.lists().set(list_.name, std::move(list));
  list_.name = 0;
  list_.mode = 0;
  list_.writer.reset();
}

void Context::call_list(GLuint name) {
  // glCallList(0) is an error; a list calling list 0 (or glCallLists's 0) is not.
  if (name == 0 && list_.call_depth == 0) return error(GL_INVALID_VALUE);
  // In a share group another context's lists are unknown here.
  if (objects_left_to_gl_) {
    lost_list_ = true;
    return;
  }
  const std::shared_ptr<const DisplayList>* found = name ? objects_.lists().find(name) : nullptr;
  if (!found) return;  // no list (or glGenLists's empty one): nothing, no error
  if (list_.call_depth >= kMaxListNesting) return;  // Mesa ignores the call, raising nothing
  const std::shared_ptr<const DisplayList> list = *found;  // kept while it runs
  if (!list->followed) lost_list_ = true;  // its unrecorded calls are GL's alone
  Tracking& tracking = current_tracking();
  const Tracking saved = tracking;
  tracking = {this, nullptr};
  ++list_.call_depth;
  auto decoded = wire::decode_buffer(reinterpret_cast<const uint8_t*>(list->words.data()), list->bytes, replay_table());
  --list_.call_depth;
  tracking = saved;
  if (!decoded) lost_list_ = true;  // never expected: the packer wrote these records
}

void Context::call_lists(GLsizei n, GLenum type, const void* lists) {
  if (!is_list_type(type)) return error(GL_INVALID_ENUM);
  if (n < 0) return error(GL_INVALID_VALUE);
  if (n == 0 || !lists) return;
  if (objects_left_to_gl_) {
    lost_list_ = true;
    return;
  }
  const GLuint base = GLuint(v.list_base[0]);  // read once, as Mesa (a list may change it)
  for (GLsizei i = 0; i < n; ++i) {
    GLint offset = 0;
    list_offset(i, type, lists, &offset);
    if (base + GLuint(offset) != 0) call_list(base + GLuint(offset));
  }
}

void Context::delete_lists(GLuint first, GLsizei range) {
  if (range < 0) return error(GL_INVALID_VALUE);
  // Mesa loops i from first while i < first + range in GLuint (a wrapped end deletes
  // nothing); walking the lists that exist gives the same result for any range.
  const GLuint end = first + GLuint(range);
  if (GLuint(range) <= objects_.lists().size()) {
    for (GLuint name = first; name < end; ++name) objects_.lists().erase(name);
    return;
  }
  std::vector<GLuint> doomed;
  objects_.lists().for_each([&](GLuint name) {
    if (name >= first && name < end) doomed.push_back(name);
  });
  for (GLuint name : doomed) objects_.lists().erase(name);
}

// Mesa's glGenLists: GL_INVALID_VALUE for a negative range; `first` (0 for none) and the
// names after it become empty lists (free names: nothing is replaced).
void Context::gen_lists(GLsizei range, GLuint first) {
  if (range < 0) return error(GL_INVALID_VALUE);
  if (first == 0) return;
  static const std::shared_ptr<const DisplayList> empty = std::make_shared<DisplayList>();
  for (GLsizei i = 0; i < range; ++i) objects_.lists().set(first + GLuint(i), empty);
}

bool Context::is_list(GLuint list, GLboolean* out) const {
  if (objects_left_to_gl_) return false;  // other contexts' lists
  *out = list && objects_.lists().find(list) ? GL_TRUE : GL_FALSE;
  return true;
}

bool Context::list_query(GLenum pname, double* value) const {
  switch (pname) {
    case GL_LIST_INDEX: *value = double(list_.name); return true;
    case GL_LIST_MODE: *value = double(list_.mode); return true;
    default: return false;
  }
}

}  // namespace gls::state
