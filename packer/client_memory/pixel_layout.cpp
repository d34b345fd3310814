#include "glstream/pixel_layout.h"

#include <cstring>

namespace gls::client_memory {

namespace {

bool mul(uint64_t a, uint64_t b, uint64_t* out) { return !__builtin_mul_overflow(a, b, out) && *out < (1ull << 62); }
bool add(uint64_t a, uint64_t b, uint64_t* out) { return !__builtin_add_overflow(a, b, out) && *out < (1ull << 62); }
uint64_t round_up(uint64_t n, uint64_t a) { return (n + a - 1) / a * a; }  // n < 2^62, a <= 8

bool msb_bit(const uint8_t* row, uint64_t i, bool lsb_first) {
  uint8_t byte = row[i / 8];
  return lsb_first ? (byte >> (i % 8)) & 1 : (byte >> (7 - i % 8)) & 1;
}

void set_bit(uint8_t* row, uint64_t i, bool lsb_first, bool value) {
  uint8_t mask = lsb_first ? uint8_t(1u << (i % 8)) : uint8_t(0x80u >> (i % 8));
  if (value) row[i / 8] |= mask;
  else row[i / 8] &= uint8_t(~mask);
}

void swap_elements(uint8_t* p, uint64_t bytes, uint32_t unit) {
  for (uint64_t i = 0; i + unit <= bytes; i += unit)
    for (uint32_t a = 0, b = unit - 1; a < b; ++a, --b) std::swap(p[i + a], p[i + b]);
}

}  // namespace

std::optional<uint32_t> format_components(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT:
    case GL_RED_INTEGER: case GL_GREEN_INTEGER: case GL_BLUE_INTEGER: case GL_ALPHA_INTEGER:
    case GL_LUMINANCE_INTEGER_EXT:
      return 1;
    case GL_RG: case GL_RG_INTEGER: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE_ALPHA_INTEGER_EXT:
    case GL_DEPTH_STENCIL:
      return 2;
    case GL_RGB: case GL_BGR: case GL_RGB_INTEGER: case GL_BGR_INTEGER:
      return 3;
    case GL_RGBA: case GL_BGRA: case GL_RGBA_INTEGER: case GL_BGRA_INTEGER: case GL_ABGR_EXT:
      return 4;
    default:
      return std::nullopt;
  }
}

std::optional<uint32_t> type_bytes(GLenum type, bool* is_packed) {
  *is_packed = false;
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: case GL_HALF_FLOAT_OES: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: break;
  }
  *is_packed = true;
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
      return 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_24_8: case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_5_9_9_9_REV:
      return 4;
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV:
      return 8;
    default:
      return std::nullopt;
  }
}

std::optional<PixelLayout> pixel_layout(const PixelStore& s, int64_t width, int64_t height, int64_t depth,
                                        GLenum format, GLenum type) {
  if (width < 0 || height < 0 || depth < 0 || s.row_length < 0 || s.image_height < 0 || s.skip_rows < 0 ||
      s.skip_pixels < 0 || s.skip_images < 0)
    return std::nullopt;
  if (s.alignment != 1 && s.alignment != 2 && s.alignment != 4 && s.alignment != 8) return std::nullopt;
  PixelLayout l;
  l.width = width, l.height = height, l.depth = depth;
  const uint64_t row_pixels = uint64_t(s.row_length > 0 ? s.row_length : width);
  const uint64_t image_rows = uint64_t(s.image_height > 0 ? s.image_height : height);
  uint64_t full_row = 0, skip_in_row = 0;
  if (type == GL_BITMAP) {
    l.bitmap = true;
    full_row = (row_pixels + 7) / 8;
    l.row_bytes = (uint64_t(width) + 7) / 8;
    skip_in_row = uint64_t(s.skip_pixels) / 8;
    l.first_bit = uint32_t(s.skip_pixels % 8);
  } else {
    auto n = format_components(format);
    bool packed = false;
    auto bytes = type_bytes(type, &packed);
    if (!n || !bytes) return std::nullopt;
    l.element_bytes = type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV ? 4 : *bytes;
    l.group_bytes = packed ? *bytes : uint64_t(*n) * *bytes;
    if (!mul(l.group_bytes, row_pixels, &full_row) || !mul(l.group_bytes, uint64_t(width), &l.row_bytes) ||
        !mul(l.group_bytes, uint64_t(s.skip_pixels), &skip_in_row))
      return std::nullopt;
  }
  l.row_stride = round_up(full_row, uint64_t(s.alignment));
  uint64_t a, b, c;
  if (!mul(l.row_stride, image_rows, &l.image_stride) || !mul(l.image_stride, uint64_t(s.skip_images), &a) ||
      !mul(l.row_stride, uint64_t(s.skip_rows), &b) || !add(a, b, &c) || !add(c, skip_in_row, &l.first_byte))
    return std::nullopt;
  if (width == 0 || height == 0 || depth == 0) return l;  // extent 0: nothing is read
  uint64_t last_row_bytes = l.bitmap ? (l.first_bit + uint64_t(width) + 7) / 8 : l.row_bytes;
  if (!mul(l.image_stride, uint64_t(depth - 1), &a) || !mul(l.row_stride, uint64_t(height - 1), &b) ||
      !add(a, b, &c) || !add(c, l.first_byte, &c) || !add(c, last_row_bytes, &l.extent))
    return std::nullopt;
  return l;
}

int64_t normal_size(int64_t width, int64_t height, int64_t depth, GLenum format, GLenum type) {
  auto l = pixel_layout(kNormalStore, width, height, depth, format, type);
  return l ? int64_t(l->extent) : -1;
}

void convert_pixels(const uint8_t* src, const PixelLayout& from, const PixelStore& from_store, uint8_t* dst,
                    const PixelLayout& to, const PixelStore& to_store) {
  if (from.extent == 0) return;
  const bool swap = from_store.swap_bytes != to_store.swap_bytes && from.element_bytes > 1;
  for (int64_t z = 0; z < from.depth; ++z) {
    for (int64_t y = 0; y < from.height; ++y) {
      const uint8_t* s = src + from.first_byte + uint64_t(z) * from.image_stride + uint64_t(y) * from.row_stride;
      uint8_t* d = dst + to.first_byte + uint64_t(z) * to.image_stride + uint64_t(y) * to.row_stride;
      if (from.bitmap) {
        // Whole bytes, as Mesa packs bitmaps: the bits of the row's bytes that no pixel
        // covers (skipped pixels, the last byte's tail) are 0.
        std::memset(d, 0, size_t((to.first_bit + uint64_t(from.width) + 7) / 8));
        for (int64_t x = 0; x < from.width; ++x)
          set_bit(d, to.first_bit + uint64_t(x), to_store.lsb_first,
                  msb_bit(s, from.first_bit + uint64_t(x), from_store.lsb_first));
        continue;
      }
      std::memcpy(d, s, from.row_bytes);
      if (swap) swap_elements(d, from.row_bytes, from.element_bytes);
    }
  }
}

}  // namespace gls::client_memory
