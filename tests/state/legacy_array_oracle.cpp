// The legacy client arrays' pointers in the state oracles: glGetPointerv of every pname
// the tracker answers (the bound VAO's arrays, the texture coordinates of the client
// active texture, the selection and feedback buffers) from Mesa and the tracker: values
// (as integers: offsets into buffers or addresses), whether each side wrote, errors. The
// arrays' enables, sizes, types, strides and buffers are kLegacyPnames
// (compare_legacy_state, which calls this).
#include <string>

#include "state_oracle.h"

namespace gls::state::test {

std::string compare_legacy_pointers(const GlsDispatch& gl, const Context& t) {
  std::string out;
  for (size_t k = 0; k < kLegacyPointerPnameCount; ++k) {
    const GLenum pname = kLegacyPointerPnames[k].pname;
    compare_answer<uintptr_t>(
        gl, t, std::string("glGetPointerv(") + kLegacyPointerPnames[k].name + ")", uintptr_t(0x5a5a5a5a),
        [&](uintptr_t* v) {
          void* p = reinterpret_cast<void*>(*v);
          gl.glGetPointerv(pname, &p);
          *v = reinterpret_cast<uintptr_t>(p);
        },
        [&](uintptr_t* v) {
          void* p = reinterpret_cast<void*>(*v);
          const bool answered = t.get_pointerv(pname, &p);
          *v = reinterpret_cast<uintptr_t>(p);
          return answered;
        },
        out);
  }
  return out;
}

}  // namespace gls::state::test
