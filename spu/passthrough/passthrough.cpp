// passthrough: every slot is the child's. It is the default super SPU: a SPU that
// implements a few functions inherits the rest from here, and those calls go straight to
// the child with no extra indirection.
#include <cstdio>
#include <cstring>

#include "glstream/spu.h"

namespace {

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  if (!args->child) {
    std::snprintf(error, error_size,
                  "it passes calls on, but nothing follows it in the chain; end the chain with a SPU that "
                  "renders or sends (e.g. render)");
    return 1;
  }
  std::memcpy(args->self, args->child, sizeof(GlsDispatch));
  return 0;
}

const GlsSpuDescriptor descriptor = {
    GLS_SPU_ABI_VERSION,
    GLS_API_HASH,
    "passthrough",
    nullptr,
    "passes every call to the next SPU unchanged (the default super SPU)",
    nullptr,
    0,
    create,
    nullptr,
    GLS_SPU_MULTI_INSTANCE,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
