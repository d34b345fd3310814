// The reply of glsGetProgramInterface (glapi/glstream.xml): what a program's queries
// answer, serialized by the server (unpacker/client_memory/program_interface_reply.cpp)
// and cached by the send SPU until the program is linked again or deleted
// (spu/send/program_cache.cpp; docs/wire-protocol.md §5c).
//
// Layout, little-endian, no padding: u32 version (1); u32 flags (bit 0: a program,
// bit 1: linked); u32 pname count, then (u32 pname, i32 value) pairs (glGetProgramiv's
// answers); string info log; u32 attribute count, then variables; u32 uniform count, then
// variables; u32 uniform block count, then strings. A variable is i32 size, u32 type,
// i32 location, string name; a string is u32 length, then its bytes (no NUL).
//
// The decoder takes the reply as untrusted: every count and length is checked against
// the bytes left (overflow-checked), and a bad reply is an error with its reason.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/result.h"

namespace gls::wire {

struct ProgramVariable {
  int32_t size = 0;
  uint32_t type = 0;
  int32_t location = -1;  // glGetUniformLocation / glGetAttribLocation of `name`
  std::string name;       // as glGetActiveUniform / glGetActiveAttrib write it
};

struct ProgramInterface {
  bool is_program = false;
  bool linked = false;
  std::vector<std::pair<uint32_t, int32_t>> parameters;  // glGetProgramiv (pname, value)
  std::string info_log;
  std::vector<ProgramVariable> attributes;
  std::vector<ProgramVariable> uniforms;
  std::vector<std::string> uniform_blocks;  // glGetActiveUniformBlockName, by index

  // glGetProgramiv's cached answer for `pname`, or nullptr.
  const int32_t* parameter(uint32_t pname) const;
};

// The glGetProgramiv pnames a reply carries (the server asks GL each; the client answers
// these and forwards the others): of every program; of a linked one; of a linked one
// where the server's GL has uniform blocks.
inline constexpr uint32_t kProgramStatusPnames[] = {GL_LINK_STATUS, GL_INFO_LOG_LENGTH};
inline constexpr uint32_t kLinkedProgramPnames[] = {GL_ACTIVE_ATTRIBUTES, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH,
                                                    GL_ACTIVE_UNIFORMS, GL_ACTIVE_UNIFORM_MAX_LENGTH};
inline constexpr uint32_t kUniformBlockPnames[] = {GL_ACTIVE_UNIFORM_BLOCKS, GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH};

constexpr uint32_t kProgramInterfaceVersion = 1;
// The most a reply may hold (the client's second ask uses the size the server wrote).
constexpr uint32_t kMaxProgramInterfaceBytes = 16u << 20;

std::vector<uint8_t> encode_program_interface(const ProgramInterface& p);
Result<ProgramInterface> decode_program_interface(std::span<const uint8_t> bytes);

}  // namespace gls::wire
