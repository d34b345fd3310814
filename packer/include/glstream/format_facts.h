// The reply of glsGetFormatFacts (glapi/glstream.xml): the answers of every query whose
// value the driver's choice of a format decides, for one texture level image, one
// renderbuffer or the default framebuffer; serialized by the server
// (unpacker/client_memory/format_facts_reply.cpp) and cached by the send SPU per format
// key (spu/send/format_cache.cpp; docs/wire-protocol.md §5d).
//
// Layout, little-endian, no padding: u32 version (1); u32 kind (GL_TEXTURE,
// GL_RENDERBUFFER, GL_FRAMEBUFFER, kAttachmentFactsKind: as asked); u32 count, then count (u32 pname, i32
// value) pairs: exactly the kind's pnames below, each once, in any order. Count 0: the
// server's GL cannot answer them all without an error (too old a version): the client
// leaves the queries to it.
//
// The decoder takes the reply as untrusted: the count is checked against the bytes left
// and the kind's pname list, every pname against the list, and a bad reply is an error
// with its reason (the query is then forwarded).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/result.h"

namespace gls::wire {

inline constexpr uint32_t kFormatFactsVersion = 1;
inline constexpr uint32_t kMaxFormatFactsBytes = 4096;

// glGetTexLevelParameter*/glGetTextureLevelParameter* of a level image (GL 3.0 has them
// all in the compatibility profile).
inline constexpr uint32_t kTextureFormatPnames[] = {
    GL_TEXTURE_RED_SIZE,       GL_TEXTURE_GREEN_SIZE,     GL_TEXTURE_BLUE_SIZE,      GL_TEXTURE_ALPHA_SIZE,
    GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE,     GL_TEXTURE_STENCIL_SIZE,
    GL_TEXTURE_SHARED_SIZE,    GL_TEXTURE_RED_TYPE,       GL_TEXTURE_GREEN_TYPE,     GL_TEXTURE_BLUE_TYPE,
    GL_TEXTURE_ALPHA_TYPE,     GL_TEXTURE_LUMINANCE_TYPE, GL_TEXTURE_INTENSITY_TYPE, GL_TEXTURE_DEPTH_TYPE,
};
// glGet{,Named}RenderbufferParameteriv.
inline constexpr uint32_t kRenderbufferFormatPnames[] = {
    GL_RENDERBUFFER_RED_SIZE,  GL_RENDERBUFFER_GREEN_SIZE, GL_RENDERBUFFER_BLUE_SIZE,
    GL_RENDERBUFFER_ALPHA_SIZE, GL_RENDERBUFFER_DEPTH_SIZE, GL_RENDERBUFFER_STENCIL_SIZE,
};
// glGet* of the draw framebuffer while it is the default one: its drawable's visual.
// (GL_IMPLEMENTATION_COLOR_READ_FORMAT/TYPE are left to GL: Mesa refuses them for some
// read buffers.)
inline constexpr uint32_t kDefaultFramebufferPnames[] = {
    GL_RED_BITS,       GL_GREEN_BITS,       GL_BLUE_BITS,       GL_ALPHA_BITS,        GL_DEPTH_BITS,
    GL_STENCIL_BITS,   GL_ACCUM_RED_BITS,   GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS,  GL_ACCUM_ALPHA_BITS,
    GL_INDEX_BITS,     GL_SAMPLES,          GL_SAMPLE_BUFFERS,  GL_DOUBLEBUFFER,      GL_STEREO,
    GL_AUX_BUFFERS,    GL_RGBA_MODE,        GL_INDEX_MODE,
};

// glGet{,Named}FramebufferAttachmentParameteriv of a framebuffer object's attachment that
// is not GL_NONE (kind kAttachmentFactsKind: the attachment point `level` of the
// framebuffer bound to `target`, GL_DRAW_FRAMEBUFFER or GL_READ_FRAMEBUFFER). Mesa derives
// each from the attached image's format (and the attachment point, for COMPONENT_TYPE of
// a depth-stencil format). A server older than this kind answers it with count 0 (an
// unknown kind): the client leaves the queries to it.
inline constexpr uint32_t kAttachmentFactsKind = GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE;
inline constexpr uint32_t kAttachmentFormatPnames[] = {
    GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,       GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE,      GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,     GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
    GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
};

// The pnames of a kind (GL_TEXTURE, GL_RENDERBUFFER, GL_FRAMEBUFFER, kAttachmentFactsKind;
// empty for others).
std::span<const uint32_t> format_fact_pnames(uint32_t kind);

struct FormatFacts {
  uint32_t kind = 0;
  std::vector<std::pair<uint32_t, int32_t>> values;  // (pname, value); empty: GL answers
  const int32_t* value(uint32_t pname) const;
};

std::vector<uint8_t> encode_format_facts(const FormatFacts& facts);
// `kind`: the kind asked for (a reply of another kind is refused).
Result<FormatFacts> decode_format_facts(std::span<const uint8_t> bytes, uint32_t kind);

}  // namespace gls::wire
