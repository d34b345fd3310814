// glsGetFormatFacts on the server (glapi/glstream.xml): the answers of the format pnames
// (glstream/format_facts.h) of one texture level image, renderbuffer or the default
// framebuffer, or one attachment of the framebuffer object bound to a target, read from
// the server's GL for the send SPU's format cache.
#pragma once
#include "glstream/format_facts.h"
#include "glstream/gl_api.h"

namespace gls::client_memory {

// The facts of what `kind` names (glstream.xml), read with queries the client's tracker
// found valid (so they raise no error and the application's pending error stays GL's);
// none (count 0) where the server's GL is not a desktop 3.0 compatibility context, whose
// pnames all exist.
wire::FormatFacts read_format_facts(const GlsDispatch& gl, GLenum kind, GLenum target, GLuint texture,
                                    GLuint renderbuffer, GLint level);

// The record's entry: `data` gets the serialization if it fits in `buf_size` bytes;
// `*written` is its size either way.
void answer_format_facts(const GlsDispatch& gl, GLenum kind, GLenum target, GLuint texture, GLuint renderbuffer,
                         GLint level, GLsizei buf_size, GLsizei* written, void* data);

}  // namespace gls::client_memory
