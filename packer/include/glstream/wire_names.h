// Object names on the wire (docs/wire-protocol.md §5a, docs/decisions.md "Object names").
//
// The CLIENT allocates every name an application gets from glGen*/glCreate*/glCreateShader/
// glCreateProgram/glGenLists/glFenceSync (no round trip) and sends it in the create record.
// The server creates the object with its own GL and, where GL's answer differs from the
// client's name, remembers client -> server; every later use of a name is translated.
// Names are per share group, except the container objects (framebuffers, vertex arrays,
// queries, transform feedbacks, program pipelines), which GL does not share: per context.
#pragma once
#include <cstdint>
#include <map>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace gls::wire {

enum class NameType : uint8_t {
  // Shared by the contexts of a share group.
  kTexture,
  kBuffer,
  kRenderbuffer,
  kSampler,
  kShaderProgram,  // shaders and programs share one namespace in GL
  kSync,           // GLsync: a 64-bit id on the wire
  kDisplayList,    // used verbatim on the server (see decisions.md)
  // Per context (container objects).
  kFramebuffer,
  kVertexArray,
  kQuery,
  kTransformFeedback,
  kProgramPipeline,
  kCount
};
constexpr bool is_per_context(NameType t) { return t >= NameType::kFramebuffer; }
const char* name_type_label(NameType t);

// Which scope a context's names live in: its share group (the root context's id) for
// shared types, the context itself for containers. Kept by both sides from the
// glsContextCreate(context, shareContext, ...) records; thread-safe.
class ContextGroups {
 public:
  void context_created(uint32_t context, uint32_t share_context);
  void context_destroyed(uint32_t context);
  // The scope key of `type` names for `context` (0 before any context exists).
  uint64_t scope(uint32_t context, NameType type) const;

 private:
  mutable std::mutex mutex_;
  std::unordered_map<uint32_t, uint32_t> group_of_;  // context -> root context
};

// The client's allocator (one per process): fresh names per scope, never reused (so a
// name never means two objects while records are in flight).
class ClientNames {
 public:
  static ClientNames& process();
  ContextGroups& groups() { return groups_; }
  // The first of `count` consecutive fresh names for `type` in `context`'s scope; 0 when
  // count <= 0 (GL then raises its error or returns 0 on the server).
  uint32_t allocate(uint32_t context, NameType type, int64_t count);
  // GLsync ids: process-wide, from 1; travel as u64 (docs §1: never as addresses).
  uint64_t allocate_sync();

 private:
  ContextGroups groups_;
  std::mutex mutex_;
  std::map<std::pair<uint64_t, NameType>, uint64_t> next_;  // (scope, type) -> next free name
  uint64_t next_sync_ = 1;
};

}  // namespace gls::wire
