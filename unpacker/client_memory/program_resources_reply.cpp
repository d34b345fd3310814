// The resource tables of record version 4 (glstream/program_interface.h): every program
// interface of ARB_program_interface_query with every property Mesa 22.3 accepts for it
// (shader_query.cpp, _mesa_program_resource_prop: any other raises an error, which the
// server must never raise in the application's context), read with calls that raise none.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "program_interface_reply.h"

namespace gls::client_memory {
namespace {

constexpr GLenum kReferencedBy[] = {GL_REFERENCED_BY_VERTEX_SHADER,          GL_REFERENCED_BY_TESS_CONTROL_SHADER,
                                    GL_REFERENCED_BY_TESS_EVALUATION_SHADER, GL_REFERENCED_BY_GEOMETRY_SHADER,
                                    GL_REFERENCED_BY_FRAGMENT_SHADER,        GL_REFERENCED_BY_COMPUTE_SHADER};

struct InterfaceTable {
  GLenum interface;
  bool named;                   // glGetProgramResourceName and GL_MAX_NAME_LENGTH apply
  bool variables;               // GL_MAX_NUM_ACTIVE_VARIABLES applies
  bool subroutine_uniform;      // GL_MAX_NUM_COMPATIBLE_SUBROUTINES applies
  bool referenced_by;           // the six GL_REFERENCED_BY_* properties apply
  std::vector<GLenum> properties;  // the others
};

const std::vector<InterfaceTable>& interface_tables() {
  static const std::vector<InterfaceTable> tables = [] {
    std::vector<InterfaceTable> t = {
        {GL_UNIFORM, true, false, false, true,
         {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_BLOCK_INDEX, GL_ARRAY_STRIDE, GL_MATRIX_STRIDE,
          GL_IS_ROW_MAJOR, GL_ATOMIC_COUNTER_BUFFER_INDEX, GL_LOCATION}},
        {GL_UNIFORM_BLOCK, true, true, false, true,
         {GL_NAME_LENGTH, GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES}},
        {GL_PROGRAM_INPUT, true, false, false, true,
         {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_LOCATION_COMPONENT, GL_IS_PER_PATCH}},
        {GL_PROGRAM_OUTPUT, true, false, false, true,
         {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_LOCATION_COMPONENT, GL_IS_PER_PATCH,
          GL_LOCATION_INDEX}},
        {GL_TRANSFORM_FEEDBACK_VARYING, true, false, false, false,
         {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_TRANSFORM_FEEDBACK_BUFFER_INDEX}},
        {GL_TRANSFORM_FEEDBACK_BUFFER, false, true, false, false,
         {GL_BUFFER_BINDING, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES, GL_TRANSFORM_FEEDBACK_BUFFER_STRIDE}},
        {GL_BUFFER_VARIABLE, true, false, false, true,
         {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_BLOCK_INDEX, GL_ARRAY_STRIDE, GL_MATRIX_STRIDE,
          GL_IS_ROW_MAJOR, GL_TOP_LEVEL_ARRAY_SIZE, GL_TOP_LEVEL_ARRAY_STRIDE}},
        {GL_SHADER_STORAGE_BLOCK, true, true, false, true,
         {GL_NAME_LENGTH, GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES}},
        {GL_ATOMIC_COUNTER_BUFFER, false, true, false, true,
         {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES}},
    };
    for (GLenum stage : {GL_VERTEX_SUBROUTINE, GL_TESS_CONTROL_SUBROUTINE, GL_TESS_EVALUATION_SUBROUTINE,
                         GL_GEOMETRY_SUBROUTINE, GL_FRAGMENT_SUBROUTINE, GL_COMPUTE_SUBROUTINE})
      t.push_back({stage, true, false, false, false, {GL_NAME_LENGTH}});
    for (GLenum stage : {GL_VERTEX_SUBROUTINE_UNIFORM, GL_TESS_CONTROL_SUBROUTINE_UNIFORM,
                         GL_TESS_EVALUATION_SUBROUTINE_UNIFORM, GL_GEOMETRY_SUBROUTINE_UNIFORM,
                         GL_FRAGMENT_SUBROUTINE_UNIFORM, GL_COMPUTE_SUBROUTINE_UNIFORM})
      t.push_back({stage, true, false, true, false,
                   {GL_NAME_LENGTH, GL_ARRAY_SIZE, GL_LOCATION, GL_NUM_COMPATIBLE_SUBROUTINES,
                    GL_COMPATIBLE_SUBROUTINES}});
    for (InterfaceTable& table : t)
      if (table.referenced_by) table.properties.insert(table.properties.end(), std::begin(kReferencedBy), std::end(kReferencedBy));
    return t;
  }();
  return tables;
}

// The property whose value count another property of the same resource gives.
GLenum count_of(GLenum property) {
  switch (property) {
    case GL_ACTIVE_VARIABLES: return GL_NUM_ACTIVE_VARIABLES;
    case GL_COMPATIBLE_SUBROUTINES: return GL_NUM_COMPATIBLE_SUBROUTINES;
    default: return 0;
  }
}

wire::ProgramInterface::Interface read_interface(const GlsDispatch& gl, GLuint program, const InterfaceTable& table) {
  wire::ProgramInterface::Interface in;
  in.interface = table.interface;
  auto parameter = [&](GLenum pname) {
    GLint v = 0;
    gl.glGetProgramInterfaceiv(program, table.interface, pname, &v);
    in.parameters.emplace_back(pname, v);
    return v;
  };
  const GLint count = parameter(GL_ACTIVE_RESOURCES);
  const GLint max_name = table.named ? parameter(GL_MAX_NAME_LENGTH) : 0;
  GLint most_values = 1;
  if (table.variables) most_values = std::max(most_values, parameter(GL_MAX_NUM_ACTIVE_VARIABLES));
  if (table.subroutine_uniform) most_values = std::max(most_values, parameter(GL_MAX_NUM_COMPATIBLE_SUBROUTINES));
  in.properties.assign(table.properties.begin(), table.properties.end());
  std::string name(size_t(std::max(max_name, 1)) + 1, '\0');
  // Mesa writes an array property's values whatever bufSize says: room for the most.
  std::vector<GLint> values(size_t(most_values) + 1);
  for (GLint i = 0; i < count; ++i) {
    wire::ProgramInterface::Resource res;
    if (table.named) {
      GLsizei length = 0;
      gl.glGetProgramResourceName(program, table.interface, GLuint(i), GLsizei(name.size()), &length, name.data());
      res.name.assign(name.data(), size_t(std::clamp<GLsizei>(length, 0, GLsizei(name.size()))));
    }
    for (GLenum property : in.properties) {
      // An array property's count is its companion's value, fetched before it.
      GLsizei most = GLsizei(values.size());
      if (const GLenum counted = count_of(property))
        for (size_t k = 0; k < res.values.size(); ++k)
          if (in.properties[k] == counted && res.values[k].size() == 1) most = std::max(res.values[k][0], 0);
      if (size_t(most) >= values.size()) values.resize(size_t(most) + 1);
      GLsizei written = 0;
      gl.glGetProgramResourceiv(program, table.interface, GLuint(i), 1, &property, GLsizei(values.size()), &written,
                                values.data());
      written = std::clamp<GLsizei>(written, 0, std::min(most, GLsizei(values.size())));
      res.values.emplace_back(values.begin(), values.begin() + written);
    }
    in.resources.push_back(std::move(res));
  }
  return in;
}

}  // namespace

void read_program_resources(const GlsDispatch& gl, GLuint program, wire::ProgramInterface& p) {
  for (const InterfaceTable& table : interface_tables()) p.interfaces.push_back(read_interface(gl, program, table));
}

}  // namespace gls::client_memory
