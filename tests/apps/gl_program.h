// What the GL 2.0+ test programs share: the table macro they declare their GL entry
// points with (looked up by name: <GL/gl.h> declares only GL 1.x), and building a
// vertex + fragment program.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app_common.h"

// `APPS_GL_TABLE(LIST);` declares `struct Gl` with one pointer per X(type, name) of the
// X-macro LIST, all looked up by load().
#define APPS_GL_TABLE(LIST)        \
  struct Gl {                      \
    LIST(APPS_GL_TABLE_DECLARE_)   \
    void load() { LIST(APPS_GL_TABLE_LOAD_) } \
  }
#define APPS_GL_TABLE_DECLARE_(type, name) type name = nullptr;
#define APPS_GL_TABLE_LOAD_(type, name) name = apps::proc<type>(#name);

namespace apps {

// Compiles both shaders and links them, binding `attributes` (location, name) first for
// shaders without layout qualifiers. On failure returns 0 and says in `error` which
// shader or link of the `what` program failed, with GL's log.
GLuint link_program(const char* vertex, const char* fragment, const char* what,
                    const std::vector<std::pair<GLuint, const char*>>& attributes, std::string& error);

}  // namespace apps
