// Pixel-store arithmetic shared by the client (which normalises every pixel transfer)
// and the server's client-memory layer (which checks the byte counts it receives).
//
// The wire carries pixel data in the NORMAL layout: what GL reads or writes under the
// default pixel store (alignment 4, no row length, no skips, no image height, no byte
// swapping, most significant bit first). The client converts between the application's
// pixel store and the normal layout (normalise_upload, apply_pack), so the server never
// depends on the client's pixel-store state (docs/decisions.md, "Client-side memory").
//
// All arithmetic is overflow-checked: a layout that does not fit in 63 bits is refused.
#pragma once
#include <cstdint>
#include <optional>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// The state glPixelStore sets, for one direction (pack or unpack).
struct PixelStore {
  bool swap_bytes = false;
  bool lsb_first = false;
  int32_t row_length = 0;
  int32_t image_height = 0;
  int32_t skip_rows = 0;
  int32_t skip_pixels = 0;
  int32_t skip_images = 0;
  int32_t alignment = 4;
  bool operator==(const PixelStore&) const = default;
};

// The default state: the layout of data on the wire.
inline constexpr PixelStore kNormalStore{};

// Where the pixels of a width x height x depth transfer lie in memory.
struct PixelLayout {
  bool bitmap = false;          // GL_BITMAP: 1 bit per pixel, rows of bits
  uint32_t element_bytes = 1;   // unit of byte swapping (1: none)
  uint64_t group_bytes = 0;     // bytes per pixel (0 for bitmaps)
  uint64_t row_bytes = 0;       // bytes of one row's pixels (bitmaps: bits rounded up)
  uint64_t row_stride = 0;      // bytes from one row to the next
  uint64_t image_stride = 0;    // bytes from one image to the next
  uint64_t first_byte = 0;      // offset of the first pixel (skips applied)
  uint32_t first_bit = 0;       // bitmaps: bit of the first pixel in its byte (skip pixels)
  uint64_t extent = 0;          // bytes from the pointer to the end of the last pixel
  int64_t width = 0, height = 0, depth = 0;
};

// Bytes per element and elements per pixel of (format, type); nullopt for a pair this
// code does not know (the caller refuses the call rather than guess).
std::optional<uint32_t> format_components(GLenum format);
// Bytes per element for a plain type, or per pixel for a packed type (is_packed true).
std::optional<uint32_t> type_bytes(GLenum type, bool* is_packed);

// The layout of a transfer under `store`; nullopt for unknown format/type, a negative
// size or overflow. A zero-sized transfer has extent 0.
std::optional<PixelLayout> pixel_layout(const PixelStore& store, int64_t width, int64_t height,
                                        int64_t depth, GLenum format, GLenum type);

// Bytes of a transfer in the normal layout (what the wire carries), or -1.
int64_t normal_size(int64_t width, int64_t height, int64_t depth, GLenum format, GLenum type);

// Copies the pixels of `src` (laid out by `from`) into `dst` (laid out by `to`); both
// describe the same width/height/depth/format/type. Byte order is swapped when exactly
// one side has swap_bytes, bit order reversed when exactly one side has lsb_first.
// Bytes of `dst` outside the pixels (padding, skipped areas) are left untouched.
void convert_pixels(const uint8_t* src, const PixelLayout& from, const PixelStore& from_store,
                    uint8_t* dst, const PixelLayout& to, const PixelStore& to_store);

}  // namespace gls::client_memory
