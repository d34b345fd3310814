// A test SPU built for another ABI version: the loader must refuse it by name.
#include "glstream/spu.h"

namespace {
const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION + 41,
    .api_hash = GLS_API_HASH,
    .name = "test_bad_abi",
    .super_name = nullptr,
    .summary = "test SPU with a wrong ABI version",
};
}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
