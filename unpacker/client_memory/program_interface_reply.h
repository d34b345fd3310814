// glsGetProgramInterface on the server (glapi/glstream.xml): a program's interface read
// from the server's GL and serialized (glstream/program_interface.h) for the send SPU's
// program cache.
#pragma once
#include "glstream/gl_api.h"
#include "glstream/program_interface.h"

namespace gls::client_memory {

// What `program`'s queries answer, read with GL calls that raise no error (so the
// application's pending error stays GL's): nothing but its status pnames and info log
// unless it is linked; uniform blocks only where the GL has them (3.1, ES 3.0),
// GL_PROGRAM_SEPARABLE only with separate shader objects (4.1, ES 3.1). For a shader
// (the same namespace), its glGetShaderiv answers, info log and source.
// `stages`: the GL_*_SHADER_BIT stages the client says the last link linked (0: not
// known): their glGetProgramiv pnames are read where the GL has them.
wire::ProgramInterface read_program_interface(const GlsDispatch& gl, GLuint program, GLbitfield stages);
// The resource tables of every program interface (program_resources_reply.cpp; a linked
// program, desktop 4.3).
void read_program_resources(const GlsDispatch& gl, GLuint program, wire::ProgramInterface& p);

// The record's entry: `data` gets the serialization if it fits in `buf_size` bytes;
// `*written` is its size either way (the client asks again when it did not fit).
void answer_program_interface(const GlsDispatch& gl, GLuint program, GLbitfield stages, GLsizei buf_size,
                              GLsizei* written, void* data);

}  // namespace gls::client_memory
