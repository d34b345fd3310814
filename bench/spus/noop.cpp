// Benchmark SPU: ends a chain and does nothing, so a benchmark measures only the cost of
// reaching it. Exports its glVertex3f so the baseline can call it directly.
#include "glstream/spu.h"

extern "C" __attribute__((visibility("default"), noinline)) void GLAPIENTRY bench_noop_glVertex3f(GLfloat, GLfloat, GLfloat) {
  __asm__ volatile("" ::: "memory");
}

namespace {

void GLAPIENTRY noop_void() {}

int create(const GlsSpuCreateArgs* args, char*, size_t) {
  // Every slot a no-op (calls with arguments are fine: the callee ignores them).
  void** slots = reinterpret_cast<void**>(args->self);
  for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) slots[i] = reinterpret_cast<void*>(noop_void);
  args->self->glVertex3f = bench_noop_glVertex3f;
  return 0;
}

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "bench_noop",
    .super_name = nullptr,
    .summary = "benchmark SPU: every call does nothing",
    .create = create,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
