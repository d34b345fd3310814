// A test SPU declaring one option of every type, for the option-validation tests.
#include <cstdint>

#include "glstream/spu.h"

namespace {

const GlsOptionDecl options[] = {
    {.name = "flag", .type = GLS_OPTION_BOOL, .default_value = "true", .help = "a boolean"},
    {.name = "level", .type = GLS_OPTION_INT, .default_value = "3", .help = "an integer in [0, 10]",
     .min_value = 0, .max_value = 10},
    {.name = "scale", .type = GLS_OPTION_FLOAT, .default_value = "0.5", .help = "a float"},
    {.name = "path", .type = GLS_OPTION_STRING, .default_value = "\"out.png\"", .help = "a string"},
    {.name = "mode", .type = GLS_OPTION_ENUM, .default_value = "\"fast\"", .help = "an enum",
     .choices = "fast|exact"},
    {.name = "geometry", .type = GLS_OPTION_INT_VECTOR, .default_value = "[1, 2, 3, 4]", .help = "4 ints",
     .count = 4},
    {.name = "weights", .type = GLS_OPTION_FLOAT_VECTOR, .default_value = "[]", .help = "any floats"},
};

int create(const GlsSpuCreateArgs*, char*, size_t) { return 0; }

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "test_options",
    .super_name = "passthrough",
    .summary = "test SPU with one option of each type",
    .options = options,
    .option_count = sizeof options / sizeof options[0],
    .create = create,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
