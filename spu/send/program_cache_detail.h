// What program_cache.cpp's query wrappers share with program_resource_queries.cpp: the
// table the program calls go to, the calling thread's cache, and the rules both apply
// to names and strings (one definition each, in program_cache.cpp).
#pragma once
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/program_interface.h"
#include "program_cache.h"

namespace gls::send::program_cache_detail {

extern GlsDispatch server;                   // the SPU's table before the cache's layer
extern std::atomic<uint64_t> local_answers;  // queries answered from the cache

ProgramCache* cache();  // the calling thread's current context's, or nullptr
// `program`'s fetched interface (any program; linked ones; linked ones whose server has
// uniform blocks), or nullptr where GL must answer.
const wire::ProgramInterface* interface_of(GLuint program);
const wire::ProgramInterface* linked_interface_of(GLuint program);
const wire::ProgramInterface* blocks_of(GLuint program);

// Mesa's _mesa_copy_string.
void copy_string(const std::string& s, GLsizei buf_size, GLsizei* length, GLchar* out);
// Identifiers with member selections and array indices, as program_cache.cpp says.
bool plain_name(std::string_view name);
// Whether GL finds no variable of `variables` for `name`, decided from the names alone.
bool absent_identifier(const std::vector<wire::ProgramVariable>& variables, std::string_view name);
bool absent_identifier(const std::vector<std::string_view>& names, std::string_view name);
// A listed variable's name (and size, type) by index as glGetActiveUniform writes it;
// false where GL must answer (an error, a NULL name, bufSize 0).
bool active_variable(const std::vector<wire::ProgramVariable>* variables, GLuint index, GLsizei buf_size,
                     GLsizei* length, GLint* size, GLenum* type, GLchar* name);

// program_interface_queries.cpp's answers that the subroutine queries share: a linked
// program's fetched table of `interface` (nullptr: GL's), glGetProgramResourceName's copy
// (false where GL must answer), glGetProgramResourceIndex's and
// glGetProgramResourceLocation's answer of a name (nullopt: GL's).
const wire::ProgramInterface::Interface* resource_table(GLuint program, GLenum interface);
bool resource_name(const wire::ProgramInterface::Interface* t, GLuint index, GLsizei buf_size, GLsizei* length,
                   GLchar* name);
std::optional<GLuint> resource_index_of(const wire::ProgramInterface::Interface* t, const GLchar* name);
std::optional<GLint> resource_location_of(const wire::ProgramInterface::Interface* t, const GLchar* name,
                                          GLenum property);

// Installs program_resource_queries.cpp's wrappers, program_interface_queries.cpp's and
// subroutine_queries.cpp's (a layer above the others: it follows some of their setters).
void install_resource_queries(GlsDispatch* self);
void install_interface_queries(GlsDispatch* self);
void install_subroutine_queries(GlsDispatch* self);

}  // namespace gls::send::program_cache_detail
