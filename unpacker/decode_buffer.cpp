// decode_buffer (a lone record buffer, no blobs, replies dropped) and the reasons shared
// by the generated cases.
#include <fmt/format.h>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_model.h"
#include "glstream/wire_unpack.h"
#include "unpack_helpers.h"

namespace gls::wire {

DecodeStatus not_decodable(uint32_t opcode) {
  if (opcode == 0 || opcode >= GLS_WIRE_OPCODE_COUNT) return {fmt::format("unknown opcode {}", opcode)};
  int32_t fn = gls_wire_opcode_function[opcode];
  if (fn < 0) return {fmt::format("opcode {} is a transport record, not valid inside a record buffer", opcode)};
  return {fmt::format("opcode {} ({}) is not decodable by this build ({})", opcode, gls_function_table[fn].name,
                      gls_wire_function_info[fn].reason)};
}

Result<size_t> decode_buffer(const uint8_t* data, size_t size, const GlsDispatch& d, const DecodeLimits& limits) {
  Decoder decoder(d, nullptr, limits);
  const std::span<const uint8_t> parts[1] = {{data, size}};
  auto r = decoder.decode(InMessage{parts}, 0, nullptr, nullptr);
  if (!r) return r.error();
  return static_cast<size_t>(decoder.records_decoded());
}

}  // namespace gls::wire
