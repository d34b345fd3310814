// The reply of glsGetProgramInterface (glapi/glstream.xml): what a program's queries
// answer, serialized by the server (unpacker/client_memory/program_interface_reply.cpp)
// and cached by the send SPU until the program is linked again or deleted
// (spu/send/program_cache.cpp; docs/wire-protocol.md §5c).
//
// Layout, little-endian, no padding: u32 version (4); u32 flags (bit 0: a program,
// bit 1: linked, bit 2: a shader, bit 3: resources below); u32 pname count, then (u32 pname, i32 value) pairs
// (glGetProgramiv's answers, a shader's glGetShaderiv's); string info log; u32 attribute
// count, then variables; u32 uniform count, then variables; u32 uniform block count, then
// strings; string source (a shader's glGetShaderSource; empty for a program); u32
// uniform pname count, then the pnames, then for each uniform one i32 per pname (its
// glGetActiveUniformsiv answers; no pnames where the server's GL has no uniform blocks,
// nor for an unlinked program or a shader). A variable
// is i32 size, u32 type, i32 location, string name; a string is u32 length, then its
// bytes (no NUL). A shader has no variables, blocks or link status.
//
// Version 3 appends: u32 attached shader count, then the names (glGetAttachedShaders, as
// the server's GL names them: what the forwarded call answers); u32 uniform block pname
// count, then the pnames, and where there are any: u32 GL_MAX_UNIFORM_BUFFER_BINDINGS,
// then per uniform block one i32 per pname and u32 count + u32 active uniform indices
// (glGetActiveUniformBlockiv); where flags bit 3 (the server's GL has program interface
// queries and glGetFragDataIndex: desktop 4.3): the program outputs as variables
// (location: glGetFragDataLocation), one i32 glGetFragDataIndex each, then the transform
// feedback varyings as variables (glGetTransformFeedbackVarying; location -1).
//
// Version 4 appends: u32 linked stages (GL_*_SHADER_BIT: what the client's glsGetProgramInterface
// said the last link linked, 0 where it does not know; the server fetches the stages' pnames
// only for those); u32 count of multi-valued parameters, each u32 pname, u32 value count,
// then the i32 values (the geometry, tessellation and compute pnames of glGetProgramiv);
// where flags bit 3: u32 interface count, then per interface (ARB_program_interface_query)
// u32 interface, u32 pname count + (u32 pname, i32 value) pairs (glGetProgramInterfaceiv),
// u32 property count + the properties, u32 resource count, then per resource a string name
// (empty for the unnamed interfaces) and per property u32 value count + i32 values
// (glGetProgramResourceiv).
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

// A program's interface, or a shader's (the two share GL's namespace: one record).
struct ProgramInterface {
  bool is_program = false;
  bool is_shader = false;
  bool linked = false;
  std::vector<std::pair<uint32_t, int32_t>> parameters;  // glGetProgramiv (pname, value)
  std::string info_log;
  std::vector<ProgramVariable> attributes;
  std::vector<ProgramVariable> uniforms;
  std::vector<std::string> uniform_blocks;  // glGetActiveUniformBlockName, by index
  std::string source;                       // a shader's glGetShaderSource
  // glGetActiveUniformsiv: the pnames fetched, and per uniform one value per pname.
  std::vector<uint32_t> uniform_pnames;
  std::vector<std::vector<int32_t>> uniform_values;
  // Version 3.
  std::vector<uint32_t> attached_shaders;  // glGetAttachedShaders (every program)
  // glGetActiveUniformBlockiv: the scalar pnames fetched and per block one value each,
  // and each block's GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES (linked, with uniform blocks).
  std::vector<uint32_t> block_pnames;
  std::vector<std::vector<int32_t>> block_values;
  std::vector<std::vector<uint32_t>> block_uniform_indices;
  uint32_t max_uniform_buffer_bindings = 0;  // glUniformBlockBinding's bound (with blocks)
  bool has_resources = false;                // outputs and varyings fetched (desktop 4.3)
  std::vector<ProgramVariable> outputs;      // location: glGetFragDataLocation of the name
  std::vector<int32_t> output_indices;       // glGetFragDataIndex, one per output
  std::vector<ProgramVariable> feedback_varyings;  // glGetTransformFeedbackVarying, by index
  // Version 4.
  uint32_t linked_stages = 0;  // GL_*_SHADER_BIT of the last link; 0: not known
  // glGetProgramiv's pnames of several values or of one stage: (pname, values).
  std::vector<std::pair<uint32_t, std::vector<int32_t>>> stage_parameters;
  struct Resource {
    std::string name;                         // glGetProgramResourceName (named interfaces)
    std::vector<std::vector<int32_t>> values;  // per property, glGetProgramResourceiv's values
  };
  struct Interface {
    uint32_t interface = 0;  // GL_UNIFORM, GL_PROGRAM_INPUT, ...
    std::vector<std::pair<uint32_t, int32_t>> parameters;  // glGetProgramInterfaceiv
    std::vector<uint32_t> properties;                      // the properties fetched, each valid here
    std::vector<Resource> resources;                       // by index
  };
  std::vector<Interface> interfaces;  // with flags bit 3 (the server's GL: desktop 4.3)

  // The multi-valued or stage parameter `pname`'s values, or nullptr.
  const std::vector<int32_t>* stage_parameter(uint32_t pname) const;
  // The fetched interface `interface`, or nullptr.
  const Interface* resource_interface(uint32_t interface) const;

  // glGetProgramiv's cached answer for `pname`, or nullptr.
  const int32_t* parameter(uint32_t pname) const;
  // glGetActiveUniformBlockiv's cached value of `pname` for `block`, or nullptr.
  int32_t* block_value(uint32_t block, uint32_t pname);
  const int32_t* block_value(uint32_t block, uint32_t pname) const;
};

// The glGetProgramiv pnames a reply carries (the server asks GL each; the client answers
// these and forwards the others): of every program; of a linked one; of a linked one
// where the server's GL has uniform blocks.
inline constexpr uint32_t kProgramStatusPnames[] = {GL_LINK_STATUS, GL_INFO_LOG_LENGTH, GL_DELETE_STATUS,
                                                    GL_VALIDATE_STATUS, GL_ATTACHED_SHADERS};
// Of every program where the server's GL has separate shader objects (4.1, ES 3.1).
inline constexpr uint32_t kSeparablePnames[] = {GL_PROGRAM_SEPARABLE};
// glGetActiveUniformsiv's pnames, of a linked program where the server's GL has uniform
// blocks (3.1, ES 3.0); the atomic counter's buffer index with atomic counters (4.2, ES 3.1).
inline constexpr uint32_t kUniformPnames[] = {GL_UNIFORM_TYPE,         GL_UNIFORM_SIZE,         GL_UNIFORM_NAME_LENGTH,
                                              GL_UNIFORM_BLOCK_INDEX,  GL_UNIFORM_OFFSET,       GL_UNIFORM_ARRAY_STRIDE,
                                              GL_UNIFORM_MATRIX_STRIDE, GL_UNIFORM_IS_ROW_MAJOR};
inline constexpr uint32_t kAtomicUniformPnames[] = {GL_UNIFORM_ATOMIC_COUNTER_BUFFER_INDEX};
// Of every shader (glGetShaderiv).
inline constexpr uint32_t kShaderPnames[] = {GL_SHADER_TYPE, GL_DELETE_STATUS, GL_COMPILE_STATUS, GL_INFO_LOG_LENGTH,
                                             GL_SHADER_SOURCE_LENGTH};
inline constexpr uint32_t kLinkedProgramPnames[] = {GL_ACTIVE_ATTRIBUTES, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH,
                                                    GL_ACTIVE_UNIFORMS, GL_ACTIVE_UNIFORM_MAX_LENGTH};
inline constexpr uint32_t kUniformBlockPnames[] = {GL_ACTIVE_UNIFORM_BLOCKS, GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH};

// Of a linked program where the server's GL has transform feedback (3.0, ES 3.0), a
// program binary hint (4.1, ES 3.0) and atomic counters (4.2, ES 3.1). (The stage pnames
// are version 4's, below: GL raises GL_INVALID_OPERATION for a program without that
// stage, and no error-free query tells a program's linked stages, so the client names them.)
inline constexpr uint32_t kFeedbackPnames[] = {GL_TRANSFORM_FEEDBACK_BUFFER_MODE, GL_TRANSFORM_FEEDBACK_VARYINGS,
                                               GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH};
inline constexpr uint32_t kBinaryHintPnames[] = {GL_PROGRAM_BINARY_RETRIEVABLE_HINT};
inline constexpr uint32_t kAtomicProgramPnames[] = {GL_ACTIVE_ATOMIC_COUNTER_BUFFERS};
// glGetActiveUniformBlockiv's scalar pnames (GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES is
// the record's index lists), with uniform blocks (3.1, ES 3.0); the stages of later
// versions where the server's GL has them: geometry (3.2, ES 3.2), tessellation (4.0,
// ES 3.2), compute (4.3, ES 3.1).
inline constexpr uint32_t kBlockPnames[] = {GL_UNIFORM_BLOCK_BINDING, GL_UNIFORM_BLOCK_DATA_SIZE,
                                            GL_UNIFORM_BLOCK_NAME_LENGTH, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS,
                                            GL_UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER,
                                            GL_UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER};
inline constexpr uint32_t kGeometryBlockPnames[] = {GL_UNIFORM_BLOCK_REFERENCED_BY_GEOMETRY_SHADER};
inline constexpr uint32_t kTessellationBlockPnames[] = {GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_CONTROL_SHADER,
                                                        GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_EVALUATION_SHADER};
inline constexpr uint32_t kComputeBlockPnames[] = {GL_UNIFORM_BLOCK_REFERENCED_BY_COMPUTE_SHADER};

// Version 4: the pnames of each linked stage (the client names the stages), fetched
// where the server's GL has them: geometry (3.2; invocations 4.0), tessellation (4.0),
// compute (4.3). GL_PROGRAM_BINARY_LENGTH of a linked program with the binary hint.
inline constexpr uint32_t kGeometryPnames[] = {GL_GEOMETRY_VERTICES_OUT, GL_GEOMETRY_INPUT_TYPE,
                                               GL_GEOMETRY_OUTPUT_TYPE};
inline constexpr uint32_t kGeometryInvocationsPnames[] = {GL_GEOMETRY_SHADER_INVOCATIONS};
inline constexpr uint32_t kTessControlPnames[] = {GL_TESS_CONTROL_OUTPUT_VERTICES};
inline constexpr uint32_t kTessEvaluationPnames[] = {GL_TESS_GEN_MODE, GL_TESS_GEN_SPACING, GL_TESS_GEN_VERTEX_ORDER,
                                                     GL_TESS_GEN_POINT_MODE};
inline constexpr uint32_t kComputePnames[] = {GL_COMPUTE_WORK_GROUP_SIZE};  // three values
inline constexpr uint32_t kBinaryLengthPnames[] = {GL_PROGRAM_BINARY_LENGTH};
inline constexpr uint32_t kShaderStageBits = GL_VERTEX_SHADER_BIT | GL_TESS_CONTROL_SHADER_BIT |
                                             GL_TESS_EVALUATION_SHADER_BIT | GL_GEOMETRY_SHADER_BIT |
                                             GL_FRAGMENT_SHADER_BIT | GL_COMPUTE_SHADER_BIT;
// The stages a glGetProgramiv pname needs (GL raises GL_INVALID_OPERATION without), or 0.
uint32_t stage_of_program_pname(uint32_t pname);

constexpr uint32_t kProgramInterfaceVersion = 4;
// The most a reply may hold (the client's second ask uses the size the server wrote).
constexpr uint32_t kMaxProgramInterfaceBytes = 16u << 20;

std::vector<uint8_t> encode_program_interface(const ProgramInterface& p);
Result<ProgramInterface> decode_program_interface(std::span<const uint8_t> bytes);

}  // namespace gls::wire
