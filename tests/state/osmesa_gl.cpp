#include "osmesa_gl.h"

#include <dlfcn.h>

#include "glstream/gl_api_info.h"

namespace gls::state::test {

std::unique_ptr<OsMesa> OsMesa::open(std::string& error) {
  auto m = std::make_unique<OsMesa>();
  m->lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (!m->lib_) {
    error = std::string("dlopen(libOSMesa.so.8): ") + dlerror();
    return nullptr;
  }
  m->create_ = reinterpret_cast<void* (*)(const int*, void*)>(dlsym(m->lib_, "OSMesaCreateContextAttribs"));
  m->make_current_ = reinterpret_cast<unsigned char (*)(void*, void*, GLenum, GLsizei, GLsizei)>(
      dlsym(m->lib_, "OSMesaMakeCurrent"));
  m->get_proc_ = reinterpret_cast<void* (*)(const char*)>(dlsym(m->lib_, "OSMesaGetProcAddress"));
  m->destroy_ = reinterpret_cast<void (*)(void*)>(dlsym(m->lib_, "OSMesaDestroyContext"));
  if (!m->create_ || !m->make_current_ || !m->get_proc_ || !m->destroy_) {
    error = "libOSMesa.so.8 lacks OSMesaCreateContextAttribs/OSMesaMakeCurrent/OSMesaGetProcAddress/"
            "OSMesaDestroyContext";
    return nullptr;
  }
  // A loop over the dispatch table's slots (in function-id order) rather than one
  // statement per function: ~3000 statements made this file a minute's compile under ASan.
  void** slots = reinterpret_cast<void**>(&m->table_);
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) slots[fn] = m->get_proc_(gls_function_table[fn].name);
  return m;
}

OsMesa::~OsMesa() {
  if (!make_current_) return;
  make_current_(nullptr, nullptr, 0, 0, 0);
  for (void* c : contexts_)
    if (c) destroy_(c);
  // The library stays loaded: Mesa's atexit handlers may still run.
}

int OsMesa::create_context(std::string& error) {
  // OSMESA_FORMAT=RGBA, depth 24, stencil 8, compatibility profile.
  const int attribs[] = {0x22, int(GL_RGBA), 0x30, 24, 0x31, 8, 0x33, 0x35, 0};
  void* ctx = create_(attribs, nullptr);
  if (!ctx) {
    error = "OSMesaCreateContextAttribs failed (compatibility profile)";
    return -1;
  }
  contexts_.push_back(ctx);
  buffers_.emplace_back(size_t(kWidth) * kHeight * 4);
  return int(contexts_.size()) - 1;
}

bool OsMesa::make_current(int context) {
  return make_current_(contexts_[context], buffers_[context].data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
}

void OsMesa::destroy_context(int context) {
  destroy_(contexts_[context]);
  contexts_[context] = nullptr;
  buffers_[context] = {};
}

}  // namespace gls::state::test
