// Real Mesa for the state oracles: libOSMesa.so.8 opened with dlopen, every GL entry
// point through OSMesaGetProcAddress (never linked against libGL), compatibility
// contexts with a client-memory RGBA buffer.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "glstream/gl_api.h"

namespace gls::state::test {

class OsMesa {
 public:
  // Loads the library and fills table(); empty error on success.
  static std::unique_ptr<OsMesa> open(std::string& error);
  ~OsMesa();
  // A 4.5 compatibility context (24-bit depth, 8-bit stencil); returns an index.
  int create_context(std::string& error);
  bool make_current(int context);
  // Destroys a context that is not current (its index stays taken).
  void destroy_context(int context);
  const GlsDispatch& gl() const { return table_; }
  static constexpr int kWidth = 64, kHeight = 48;

 private:
  void* lib_ = nullptr;
  void* (*create_)(const int*, void*) = nullptr;
  unsigned char (*make_current_)(void*, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void* (*get_proc_)(const char*) = nullptr;
  void (*destroy_)(void*) = nullptr;
  std::vector<void*> contexts_;
  std::vector<std::vector<unsigned char>> buffers_;
  GlsDispatch table_{};
};

}  // namespace gls::state::test
