// The ARB_program_interface_query family answered from record version 4's resource
// tables (glstream/program_interface.h: per interface its glGetProgramInterfaceiv values
// and per resource its name and the values of every property Mesa accepts there), as
// program_cache.cpp answers the other program queries: only a linked program's, only
// what is exact. GL's errors (an interface, property or pname GL refuses, an index out
// of range, a negative bufSize, propCount 0) and names the tables cannot decide (an
// array's base or element, "gl_" names) go to GL, and so does a property list whose
// values would not fit bufSize (Mesa writes an array property whole past it), or with
// an array property of no values (Mesa takes 0 values written for an error and stops).
#include <algorithm>
#include <optional>
#include <string_view>
#include <vector>

#include "program_cache_detail.h"

namespace gls::send::program_cache_detail {
namespace {

using Interface = wire::ProgramInterface::Interface;

const Interface* table_of(GLuint program, GLenum interface) { return resource_table(program, interface); }
// The interfaces whose resources have names (glGetProgramResourceName refuses the others).
bool named(const Interface& t) {
  return t.interface != GL_ATOMIC_COUNTER_BUFFER && t.interface != GL_TRANSFORM_FEEDBACK_BUFFER;
}
// `property`'s values of resource `index`, or nullptr where the table lacks either.
const std::vector<int32_t>* values_of(const Interface& t, GLuint index, GLenum property) {
  const auto column = std::find(t.properties.begin(), t.properties.end(), property);
  if (index >= t.resources.size() || column == t.properties.end()) return nullptr;
  const wire::ProgramInterface::Resource& r = t.resources[index];
  const size_t k = size_t(column - t.properties.begin());
  return k < r.values.size() ? &r.values[k] : nullptr;
}

void GLAPIENTRY GetProgramInterfaceiv(GLuint program, GLenum interface, GLenum pname, GLint* params) {
  if (const Interface* t = params ? table_of(program, interface) : nullptr)
    for (const auto& [p, v] : t->parameters)
      if (p == pname) {
        *params = v;
        local_answers++;
        return;
      }
  server.glGetProgramInterfaceiv(program, interface, pname, params);
}

// As Mesa's _mesa_get_program_resource_name: the name with an array's "[0]", copied as
// _mesa_copy_string does (bufSize 0 is GL's: Mesa may write the NUL of "[0]" there).
void GLAPIENTRY GetProgramResourceName(GLuint program, GLenum interface, GLuint index, GLsizei buf_size,
                                       GLsizei* length, GLchar* name) {
  if (!resource_name(name && buf_size > 0 ? table_of(program, interface) : nullptr, index, buf_size, length, name))
    server.glGetProgramResourceName(program, interface, index, buf_size, length, name);
}

// Mesa's _mesa_get_program_resourceiv writes property i's values from params[i] on (an
// array property's values run on, and the next property overwrites them from i + 1) and
// says in `length` the values written in all: followed here, where every value lands
// within bufSize.
void GLAPIENTRY GetProgramResourceiv(GLuint program, GLenum interface, GLuint index, GLsizei prop_count,
                                     const GLenum* props, GLsizei buf_size, GLsizei* length, GLint* params) {
  const Interface* t = params && props && prop_count > 0 && buf_size >= 0 ? table_of(program, interface) : nullptr;
  std::vector<const std::vector<int32_t>*> values;
  size_t end = 0, written = 0;
  bool exact = t && index < t->resources.size();
  for (GLsizei i = 0; exact && i < prop_count && i < buf_size; ++i) {
    const std::vector<int32_t>* v = values_of(*t, index, props[i]);
    exact = v != nullptr && !v->empty();
    if (!exact) break;
    values.push_back(v);
    end = std::max(end, size_t(i) + v->size());
    written += v->size();
  }
  if (!exact || end > size_t(buf_size))
    return server.glGetProgramResourceiv(program, interface, index, prop_count, props, buf_size, length, params);
  for (size_t i = 0; i < values.size(); ++i) std::copy(values[i]->begin(), values[i]->end(), params + i);
  if (length) *length = GLsizei(written);
  local_answers++;
}

// The resource of `name` by its exact listed name; GL_INVALID_INDEX's nullopt-free
// answer for a plain identifier no resource is or begins; nullopt where GL must say.
std::optional<GLuint> resource_index(const Interface& t, std::string_view name) {
  if (name.rfind("gl_", 0) == 0) return std::nullopt;
  std::vector<std::string_view> names;
  for (GLuint i = 0; i < t.resources.size(); ++i) {
    if (t.resources[i].name == name) return i;
    names.push_back(t.resources[i].name);
  }
  if (absent_identifier(names, name)) return GL_INVALID_INDEX;
  return std::nullopt;
}

GLuint GLAPIENTRY GetProgramResourceIndex(GLuint program, GLenum interface, const GLchar* name) {
  const std::optional<GLuint> index = resource_index_of(name ? table_of(program, interface) : nullptr, name);
  if (!index) return server.glGetProgramResourceIndex(program, interface, name);
  local_answers++;
  return *index;
}

// glGetProgramResourceLocation(Index) (resource_location_of).
std::optional<GLint> located(GLuint program, GLenum interface, const GLchar* name, GLenum property) {
  return resource_location_of(name ? table_of(program, interface) : nullptr, name, property);
}
GLint GLAPIENTRY GetProgramResourceLocation(GLuint program, GLenum interface, const GLchar* name) {
  const std::optional<GLint> l = located(program, interface, name, GL_LOCATION);
  if (!l) return server.glGetProgramResourceLocation(program, interface, name);
  local_answers++;
  return *l;
}
GLint GLAPIENTRY GetProgramResourceLocationIndex(GLuint program, GLenum interface, const GLchar* name) {
  const std::optional<GLint> l = located(program, interface, name, GL_LOCATION_INDEX);
  if (!l) return server.glGetProgramResourceLocationIndex(program, interface, name);
  local_answers++;
  return *l;
}

}  // namespace

const Interface* resource_table(GLuint program, GLenum interface) {
  const wire::ProgramInterface* p = linked_interface_of(program);
  return p && p->has_resources ? p->resource_interface(interface) : nullptr;
}
// (bufSize 0 and a NULL name are GL's: the callers pass no table then.)
bool resource_name(const Interface* t, GLuint index, GLsizei buf_size, GLsizei* length, GLchar* name) {
  if (!t || !named(*t) || index >= t->resources.size()) return false;
  copy_string(t->resources[index].name, buf_size, length, name);
  local_answers++;
  return true;
}
std::optional<GLuint> resource_index_of(const Interface* t, const GLchar* name) {
  return t && name && named(*t) ? resource_index(*t, name) : std::nullopt;
}
// A listed name's GL_LOCATION (GL_LOCATION_INDEX), or -1 where GL finds no resource; the
// interfaces GL refuses have no such property here.
std::optional<GLint> resource_location_of(const Interface* t, const GLchar* name, GLenum property) {
  const std::optional<GLuint> index = resource_index_of(t, name);
  if (!index || std::find(t->properties.begin(), t->properties.end(), property) == t->properties.end())
    return std::nullopt;
  if (*index == GL_INVALID_INDEX) return -1;
  const std::vector<int32_t>* v = values_of(*t, *index, property);
  if (!v || v->size() != 1) return std::nullopt;
  return (*v)[0];
}

void install_interface_queries(GlsDispatch* self) {
  self->glGetProgramInterfaceiv = GetProgramInterfaceiv;
  self->glGetProgramResourceName = GetProgramResourceName;
  self->glGetProgramResourceiv = GetProgramResourceiv;
  self->glGetProgramResourceIndex = GetProgramResourceIndex;
  self->glGetProgramResourceLocation = GetProgramResourceLocation;
  self->glGetProgramResourceLocationIndex = GetProgramResourceLocationIndex;
}

}  // namespace gls::send::program_cache_detail
