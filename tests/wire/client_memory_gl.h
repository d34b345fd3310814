// Real Mesa (OSMesa, shared with tests/state) behind the client-memory tests: the table
// native calls go to, and the client-memory layer over it that the loop decodes into.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../state/osmesa_gl.h"
#include "glstream/client_memory_layer.h"

namespace gls::client_memory::test {

struct MesaTarget {
  std::unique_ptr<state::test::OsMesa> mesa;
  GlsDispatch gl{};  // OSMesa's entries, glstream's own commands as no-ops
  std::unique_ptr<ClientMemoryLayer> layer;
  std::string error;

  // One per process (one layer per process, one OSMesa context reused by every test).
  static MesaTarget& get() {
    static MesaTarget* t = [] {
      auto* m = new MesaTarget;
      m->mesa = state::test::OsMesa::open(m->error);
      if (!m->mesa) return m;
      int c = m->mesa->create_context(m->error);
      if (c < 0 || !m->mesa->make_current(c)) {
        m->error = "OSMesa context: " + m->error;
        m->mesa.reset();
        return m;
      }
      m->gl = m->mesa->gl();
      m->gl.glsContextCreate = [](GLuint, GLuint, const GLint*) {};
      m->gl.glsMakeCurrent = [](GLuint, GLuint, GLuint) {};
      m->gl.glsContextDestroy = [](GLuint) {};
      auto layer = make_client_memory_layer(m->gl);
      if (!layer) m->error = layer.error().message;
      else m->layer = std::move(*layer);
      return m;
    }();
    return *t;
  }
};

}  // namespace gls::client_memory::test
