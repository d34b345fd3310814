// Texture objects as the tracker keeps them: the per-object parameters glTexParameter*
// sets and glGetTexParameter* answers, by name, for one share group. Hand-written (the
// objects are created and deleted at run time, unlike the fixed state of values.h);
// validation and conversions are Mesa 22's texparam.c/texobj.c (texture_objects.cpp).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>

#include "glstream/gl_api.h"
#include "glstream/state/buffer_objects.h"
#include "glstream/state/display_lists.h"
#include "glstream/state/texture_levels.h"

namespace gls::state {

struct TextureObject {
  GLenum target = 0;  // 0: never bound (Mesa's Target 0); set by the first glBindTexture
  // Changed by a call the tracker does not follow (glTexStorage* it cannot validate,
  // glTextureView): its parameter and level queries go to the real GL.
  bool opaque = false;
  // Level images (texture_levels.cpp), by texture_level_key; a level absent has none.
  std::map<uint16_t, TextureLevel> levels;
  // Every level changed by a call the tracker does not follow (glGenerateMipmap, a
  // compressed, copied or multisample image, GL_GENERATE_MIPMAP): level queries go to GL.
  bool levels_unknown = false;
  // Immutable storage the tracker applied (glTexStorage*): its level count and the view
  // state Mesa's _mesa_set_texture_view_state gives it.
  bool immutable = false;
  GLint immutable_levels = 0, view_num_levels = 0, view_num_layers = 0;
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  GLfloat min_lod = -1000.0f, max_lod = 1000.0f, lod_bias = 0.0f;
  GLint base_level = 0, max_level = 1000;
  GLfloat max_anisotropy = 1.0f, priority = 1.0f;
  GLboolean generate_mipmap = GL_FALSE;
  GLenum compare_mode = GL_NONE, compare_func = GL_LEQUAL;
  GLenum depth_mode = GL_LUMINANCE;
  bool stencil_sampling = false;  // GL_DEPTH_STENCIL_TEXTURE_MODE is GL_STENCIL_INDEX
  std::array<GLenum, 4> swizzle = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
  // Mesa keeps one union for the float, integer and unsigned border colors: the bits.
  std::array<uint32_t, 4> border_color{};
  GLenum srgb_decode = GL_DECODE_EXT;
  GLenum reduction_mode = GL_WEIGHTED_AVERAGE_ARB;
  GLboolean cube_map_seamless = GL_FALSE;
  GLenum tiling = 0;  // GL_TEXTURE_TILING_EXT (EXT_memory_object), unvalidated by Mesa

  // What Mesa gives an object at its first binding, or a default texture: rectangle
  // textures, and multisample ones of a `generated` name (glGenTextures), start clamped
  // to edge and unfiltered by mipmaps.
  void initialize(GLenum bound_target, bool generated = false);
  bool operator==(const TextureObject&) const = default;
};

// The texture objects of a share group: named ones, and the default object (name 0) of
// each target. A copy of a Context copies them (a snapshot); contexts of one share group
// share them explicitly (Context::share_objects_with).
class TextureObjects {
 public:
  TextureObject* find(GLuint name) {
    auto it = named_.find(name);
    return it == named_.end() ? nullptr : &it->second;
  }
  const TextureObject* find(GLuint name) const {
    auto it = named_.find(name);
    return it == named_.end() ? nullptr : &it->second;
  }
  TextureObject& create(GLuint name) { return named_[name]; }
  void erase(GLuint name) { named_.erase(name); }
  // The default object of a target (by its index in kTextureTargets).
  TextureObject& default_object(int target_index) { return defaults_[target_index]; }
  const TextureObject& default_object(int target_index) const { return defaults_[target_index]; }
  static constexpr int kTargetCount = 11;
  TextureObjects();

 private:
  std::map<GLuint, TextureObject> named_;
  std::array<TextureObject, kTargetCount> defaults_{};
};

// The texture targets glBindTexture takes (Mesa's texture target indices, compatibility
// profile, llvmpipe's extensions), in the order of their TextureObjects default slots.
extern const GLenum kTextureTargets[TextureObjects::kTargetCount];
// The index of a bindable target in kTextureTargets, or -1.
int texture_target_index(GLenum target);

// The parameter pnames glGetTexParameter*/glGetTextureParameter* are answered for (the
// oracles and `glstream api coverage --state` list them).
struct TexParameterPname {
  GLenum pname;
  const char* name;
  int count;
};
extern const TexParameterPname kTexParameterPnames[];
extern const size_t kTexParameterPnameCount;

// Emits the glTexParameter* calls that give the texture bound to `target` on the
// destination's active unit, whose parameters are `from`'s, those of `to`.
void emit_texture_parameters(const TextureObject& from, const TextureObject& to, GLenum target, const GlsDispatch* d);

// Owns a share group's objects (textures, buffers); copying it copies them (see
// TextureObjects).
class SharedObjects {
 public:
  SharedObjects()
      : textures_(std::make_shared<TextureObjects>()),
        buffers_(std::make_shared<BufferObjects>()),
        lists_(std::make_shared<DisplayLists>()) {}
  SharedObjects(const SharedObjects& o)
      : textures_(std::make_shared<TextureObjects>(*o.textures_)),
        buffers_(std::make_shared<BufferObjects>(*o.buffers_)),
        lists_(std::make_shared<DisplayLists>(*o.lists_)) {}
  SharedObjects& operator=(const SharedObjects& o) {
    if (this != &o) {
      textures_ = std::make_shared<TextureObjects>(*o.textures_);
      buffers_ = std::make_shared<BufferObjects>(*o.buffers_);
      lists_ = std::make_shared<DisplayLists>(*o.lists_);
    }
    return *this;
  }
  SharedObjects(SharedObjects&&) noexcept = default;
  SharedObjects& operator=(SharedObjects&&) noexcept = default;
  void share_with(const SharedObjects& o) {
    textures_ = o.textures_;
    buffers_ = o.buffers_;
    lists_ = o.lists_;
  }
  TextureObjects& textures() { return *textures_; }
  const TextureObjects& textures() const { return *textures_; }
  BufferObjects& buffers() { return *buffers_; }
  const BufferObjects& buffers() const { return *buffers_; }
  DisplayLists& lists() { return *lists_; }  // display_lists.h (their calls are immutable, shared)
  const DisplayLists& lists() const { return *lists_; }

 private:
  std::shared_ptr<TextureObjects> textures_;
  std::shared_ptr<BufferObjects> buffers_;
  std::shared_ptr<DisplayLists> lists_;
};

}  // namespace gls::state
