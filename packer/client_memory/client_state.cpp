#include "client_state.h"

#include "glstream/array_layout.h"

namespace gls::client_memory {

namespace {

std::mutex registry_mutex;
// Every client context seen in a glsContextCreate or glsMakeCurrent record.
std::unordered_map<uint32_t, std::unique_ptr<ContextState>>& registry() {
  static auto* contexts = new std::unordered_map<uint32_t, std::unique_ptr<ContextState>>();
  return *contexts;  // never destroyed: app threads may still run at exit
}
thread_local ContextState* current = nullptr;

ContextState& find_or_create(uint32_t context) {
  auto& slot = registry()[context];
  if (!slot) {
    slot = std::make_unique<ContextState>();
    slot->id = context;
  }
  return *slot;
}

}  // namespace

uint64_t element_bytes(const ArrayPointer& a) { return array_element_bytes(a.size, a.type); }

uint64_t element_stride(const ArrayPointer& a) { return a.stride > 0 ? uint64_t(a.stride) : element_bytes(a); }

VertexArrayState::VertexArrayState() {
  const GLenum fixed[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                          GL_FOG_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY};
  for (int i = 0; i < kTexCoord0; ++i) arrays[i].array = fixed[i];
  for (int i = 0; i < kTextureUnits; ++i) arrays[kTexCoord0 + i].array = GL_TEXTURE_COORD_ARRAY;
  for (int i = 0; i < kGenericAttribs; ++i) arrays[kGeneric0 + i].array = GLS_GENERIC_ARRAY;
  arrays[kNormal].size = 3;
  arrays[kSecondaryColor].size = 3;
  arrays[kFogCoord].size = 1;
  arrays[kIndex].size = 1;
  arrays[kEdgeFlag].size = 1;
  arrays[kEdgeFlag].type = GL_BOOL;
}

ContextState::ContextState() : share(std::make_shared<ShareGroup>()) { current_vao = &vaos[0]; }

GLuint ContextState::binding(GLenum target) const {
  auto it = buffer_bindings.find(target);
  return it == buffer_bindings.end() ? 0 : it->second;
}

void ContextState::bind_vertex_array(GLuint name) {
  vao = name;
  current_vao = &vaos[name];  // unordered_map keeps element addresses stable
}

ContextState& current_state() {
  if (current) return *current;
  thread_local ContextState none;  // calls without a current context: GL ignores them
  return none;
}

void context_created(uint32_t context, uint32_t share_context) {
  std::lock_guard lock(registry_mutex);
  ContextState& c = find_or_create(context);
  if (share_context != 0) c.share = find_or_create(share_context).share;
}

void make_current(uint32_t context) {
  if (context == 0) {
    current = nullptr;
    return;
  }
  std::lock_guard lock(registry_mutex);
  current = &find_or_create(context);
}

void context_destroyed(uint32_t context) {
  std::lock_guard lock(registry_mutex);
  auto it = registry().find(context);
  if (it == registry().end()) return;
  if (current == it->second.get()) current = nullptr;
  registry().erase(it);
}

}  // namespace gls::client_memory
