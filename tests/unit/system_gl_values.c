/* Enum values as the system's own GL headers define them, kept in a translation unit of
 * its own because <GL/gl.h> and glstream's gl_api.h cannot meet. A small sample across
 * versions and extensions; the test compares every one of them with the generated table. */
#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

#define V(x) {#x, x}
static const struct { const char* name; unsigned value; } values[] = {
    V(GL_POINTS), V(GL_LINES), V(GL_TRIANGLES), V(GL_QUADS), V(GL_POLYGON), V(GL_LINE), V(GL_FILL),
    V(GL_FRONT_AND_BACK), V(GL_COLOR_BUFFER_BIT), V(GL_DEPTH_BUFFER_BIT), V(GL_STENCIL_BUFFER_BIT),
    V(GL_TEXTURE_2D), V(GL_TEXTURE_3D), V(GL_TEXTURE_CUBE_MAP), V(GL_RGBA), V(GL_BGRA), V(GL_UNSIGNED_BYTE),
    V(GL_FLOAT), V(GL_LIGHT0), V(GL_LIGHTING), V(GL_POSITION), V(GL_DIFFUSE), V(GL_MODELVIEW), V(GL_PROJECTION),
    V(GL_ARRAY_BUFFER), V(GL_ELEMENT_ARRAY_BUFFER), V(GL_STATIC_DRAW), V(GL_VERTEX_SHADER), V(GL_FRAGMENT_SHADER),
    V(GL_COMPILE_STATUS), V(GL_LINK_STATUS), V(GL_FRAMEBUFFER), V(GL_COLOR_ATTACHMENT0), V(GL_DEPTH_ATTACHMENT),
    V(GL_RENDERBUFFER), V(GL_UNIFORM_BUFFER), V(GL_MAX_TEXTURE_SIZE), V(GL_VIEWPORT), V(GL_SCISSOR_BOX),
    V(GL_UNPACK_ALIGNMENT), V(GL_UNPACK_ROW_LENGTH), V(GL_PACK_ALIGNMENT), V(GL_SHADER_STORAGE_BUFFER),
    V(GL_COMPUTE_SHADER), V(GL_DRAW_INDIRECT_BUFFER), V(GL_TEXTURE_SWIZZLE_RGBA), V(GL_DEBUG_OUTPUT),
    V(GL_CLIP_ORIGIN), V(GL_PATCHES), V(GL_PATCH_VERTICES), V(GL_TIMESTAMP), V(GL_SYNC_GPU_COMMANDS_COMPLETE),
    V(GL_MAP_WRITE_BIT), V(GL_MAP_PERSISTENT_BIT), V(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT), V(GL_TEXTURE_MAX_ANISOTROPY_EXT),
    V(GL_RGBA32F), V(GL_R8), V(GL_RG16F), V(GL_DEPTH24_STENCIL8), V(GL_PRIMITIVE_RESTART_FIXED_INDEX),
};

unsigned system_gl_value(const char* name, int* found) {
  for (size_t i = 0; i < sizeof values / sizeof values[0]; ++i)
    if (strcmp(values[i].name, name) == 0) {
      *found = 1;
      return values[i].value;
    }
  *found = 0;
  return 0;
}
