// Query entries for a tracking dispatch: covered pnames are answered from the calling
// thread's tracked context, without calling the child (no round trip); others go on.
#include <type_traits>
#include <utility>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

// The entry of a query whose answer lands in its last argument: the tracker's `Local`
// answers it (and returns true), or the call goes on to the child's `Slot`.
template <auto Local, auto Slot, typename Entry = std::remove_reference_t<decltype(std::declval<GlsDispatch&>().*Slot)>>
struct AnswerOrForward;
template <auto Local, auto Slot, typename... Args>
struct AnswerOrForward<Local, Slot, void(GLAPIENTRY*)(Args...)> {
  static void GLAPIENTRY entry(Args... args) {
    Tracking& t = current_tracking();
    if (t.context && (t.context->*Local)(args...)) return;
    if (t.child) (t.child->*Slot)(args...);
  }
};
// A glIs* query: the tracker's `Local` writes the answer to its last argument (and
// returns true), or the child's `Slot` answers.
template <auto Local, auto Slot, typename... Args>
struct AnswerOrForward<Local, Slot, GLboolean(GLAPIENTRY*)(Args...)> {
  static GLboolean GLAPIENTRY entry(Args... args) {
    Tracking& t = current_tracking();
    GLboolean v = GL_FALSE;
    if (t.context && (t.context->*Local)(args..., &v)) return v;
    return t.child ? (t.child->*Slot)(args...) : GL_FALSE;
  }
};
template <auto Local, auto Slot>
void answer_locally(GlsDispatch* table) {
  table->*Slot = AnswerOrForward<Local, Slot>::entry;
}

const GLubyte* GLAPIENTRY get_string(GLenum name) {
  Tracking& t = current_tracking();
  bool answered = false;
  const GLubyte* s = t.context ? t.context->get_string(name, &answered) : nullptr;
  if (answered) return s;
  return t.child ? t.child->glGetString(name) : nullptr;
}
const GLubyte* GLAPIENTRY get_stringi(GLenum name, GLuint index) {
  Tracking& t = current_tracking();
  bool answered = false;
  const GLubyte* s = t.context ? t.context->get_stringi(name, index, &answered) : nullptr;
  if (answered) return s;
  return t.child ? t.child->glGetStringi(name, index) : nullptr;
}

GLenum GLAPIENTRY get_error_with_child() {
  Tracking& t = current_tracking();
  const GLenum mine = t.context ? t.context->get_error() : GL_NO_ERROR;
  const GLenum child = t.child && t.child->glGetError ? t.child->glGetError() : GL_NO_ERROR;
  return child != GL_NO_ERROR ? child : mine;
}
GLenum GLAPIENTRY get_error_tracker_only() {
  Tracking& t = current_tracking();
  return t.context ? t.context->get_error() : GL_NO_ERROR;
}

}  // namespace

void install_local_error_query(GlsDispatch* table, ErrorSource source) {
  table->glGetError = source == ErrorSource::tracker_only ? get_error_tracker_only : get_error_with_child;
}

void install_local_queries(GlsDispatch* table) {
  answer_locally<&Context::get_booleanv, &GlsDispatch::glGetBooleanv>(table);
  answer_locally<&Context::get_integerv, &GlsDispatch::glGetIntegerv>(table);
  answer_locally<&Context::get_integer64v, &GlsDispatch::glGetInteger64v>(table);
  answer_locally<&Context::get_floatv, &GlsDispatch::glGetFloatv>(table);
  answer_locally<&Context::get_doublev, &GlsDispatch::glGetDoublev>(table);
  answer_locally<&Context::get_booleani_v, &GlsDispatch::glGetBooleani_v>(table);
  answer_locally<&Context::get_integeri_v, &GlsDispatch::glGetIntegeri_v>(table);
  answer_locally<&Context::get_integer64i_v, &GlsDispatch::glGetInteger64i_v>(table);
  answer_locally<&Context::get_floati_v, &GlsDispatch::glGetFloati_v>(table);
  answer_locally<&Context::get_doublei_v, &GlsDispatch::glGetDoublei_v>(table);
  answer_locally<&Context::get_lightfv, &GlsDispatch::glGetLightfv>(table);
  answer_locally<&Context::get_lightiv, &GlsDispatch::glGetLightiv>(table);
  answer_locally<&Context::get_materialfv, &GlsDispatch::glGetMaterialfv>(table);
  answer_locally<&Context::get_materialiv, &GlsDispatch::glGetMaterialiv>(table);
  answer_locally<&Context::get_clip_plane, &GlsDispatch::glGetClipPlane>(table);
  answer_locally<&Context::get_tex_envfv, &GlsDispatch::glGetTexEnvfv>(table);
  answer_locally<&Context::get_tex_enviv, &GlsDispatch::glGetTexEnviv>(table);
  answer_locally<&Context::get_tex_genfv, &GlsDispatch::glGetTexGenfv>(table);
  answer_locally<&Context::get_tex_geniv, &GlsDispatch::glGetTexGeniv>(table);
  answer_locally<&Context::get_tex_gendv, &GlsDispatch::glGetTexGendv>(table);
  answer_locally<&Context::get_vertex_attribfv, &GlsDispatch::glGetVertexAttribfv>(table);
  answer_locally<&Context::get_vertex_attribiv, &GlsDispatch::glGetVertexAttribiv>(table);
  answer_locally<&Context::get_vertex_attribdv, &GlsDispatch::glGetVertexAttribdv>(table);
  answer_locally<&Context::get_tex_parameterfv, &GlsDispatch::glGetTexParameterfv>(table);
  answer_locally<&Context::get_tex_parameteriv, &GlsDispatch::glGetTexParameteriv>(table);
  answer_locally<&Context::get_tex_parameter_iiv, &GlsDispatch::glGetTexParameterIiv>(table);
  answer_locally<&Context::get_tex_parameter_iuiv, &GlsDispatch::glGetTexParameterIuiv>(table);
  answer_locally<&Context::get_texture_parameterfv, &GlsDispatch::glGetTextureParameterfv>(table);
  answer_locally<&Context::get_texture_parameteriv, &GlsDispatch::glGetTextureParameteriv>(table);
  answer_locally<&Context::get_texture_parameter_iiv, &GlsDispatch::glGetTextureParameterIiv>(table);
  answer_locally<&Context::get_texture_parameter_iuiv, &GlsDispatch::glGetTextureParameterIuiv>(table);
  answer_locally<&Context::get_tex_level_parameteriv, &GlsDispatch::glGetTexLevelParameteriv>(table);
  answer_locally<&Context::get_tex_level_parameterfv, &GlsDispatch::glGetTexLevelParameterfv>(table);
  answer_locally<&Context::get_texture_level_parameteriv, &GlsDispatch::glGetTextureLevelParameteriv>(table);
  answer_locally<&Context::get_texture_level_parameterfv, &GlsDispatch::glGetTextureLevelParameterfv>(table);
  answer_locally<&Context::get_buffer_parameteriv, &GlsDispatch::glGetBufferParameteriv>(table);
  answer_locally<&Context::get_buffer_parameteri64v, &GlsDispatch::glGetBufferParameteri64v>(table);
  answer_locally<&Context::get_named_buffer_parameteriv, &GlsDispatch::glGetNamedBufferParameteriv>(table);
  answer_locally<&Context::get_named_buffer_parameteri64v, &GlsDispatch::glGetNamedBufferParameteri64v>(table);
  answer_locally<&Context::is_buffer, &GlsDispatch::glIsBuffer>(table);
  answer_locally<&Context::get_vertex_attrib_iiv, &GlsDispatch::glGetVertexAttribIiv>(table);
  answer_locally<&Context::get_vertex_attrib_iuiv, &GlsDispatch::glGetVertexAttribIuiv>(table);
  answer_locally<&Context::get_vertex_attrib_ldv, &GlsDispatch::glGetVertexAttribLdv>(table);
  answer_locally<&Context::get_vertex_attrib_pointerv, &GlsDispatch::glGetVertexAttribPointerv>(table);
  answer_locally<&Context::get_pointerv, &GlsDispatch::glGetPointerv>(table);
  answer_locally<&Context::get_vertex_arrayiv, &GlsDispatch::glGetVertexArrayiv>(table);
  answer_locally<&Context::get_vertex_array_indexediv, &GlsDispatch::glGetVertexArrayIndexediv>(table);
  answer_locally<&Context::get_vertex_array_indexed64iv, &GlsDispatch::glGetVertexArrayIndexed64iv>(table);
  answer_locally<&Context::is_vertex_array, &GlsDispatch::glIsVertexArray>(table);
  answer_locally<&Context::get_framebuffer_parameteriv, &GlsDispatch::glGetFramebufferParameteriv>(table);
  answer_locally<&Context::get_named_framebuffer_parameteriv, &GlsDispatch::glGetNamedFramebufferParameteriv>(table);
  answer_locally<&Context::is_framebuffer, &GlsDispatch::glIsFramebuffer>(table);
  answer_locally<&Context::get_framebuffer_attachment_parameteriv,
                 &GlsDispatch::glGetFramebufferAttachmentParameteriv>(table);
  answer_locally<&Context::get_named_framebuffer_attachment_parameteriv,
                 &GlsDispatch::glGetNamedFramebufferAttachmentParameteriv>(table);
  answer_locally<&Context::is_renderbuffer, &GlsDispatch::glIsRenderbuffer>(table);
  answer_locally<&Context::get_renderbuffer_parameteriv, &GlsDispatch::glGetRenderbufferParameteriv>(table);
  answer_locally<&Context::get_named_renderbuffer_parameteriv, &GlsDispatch::glGetNamedRenderbufferParameteriv>(table);
  answer_locally<&Context::is_texture, &GlsDispatch::glIsTexture>(table);
  answer_locally<&Context::is_list, &GlsDispatch::glIsList>(table);
  answer_locally<&Context::is_enabled, &GlsDispatch::glIsEnabled>(table);
  answer_locally<&Context::is_enabledi, &GlsDispatch::glIsEnabledi>(table);
  answer_locally<&Context::get_pixel_mapfv, &GlsDispatch::glGetPixelMapfv>(table);
  answer_locally<&Context::get_pixel_mapuiv, &GlsDispatch::glGetPixelMapuiv>(table);
  answer_locally<&Context::get_pixel_mapusv, &GlsDispatch::glGetPixelMapusv>(table);
  answer_locally<&Context::get_mapfv, &GlsDispatch::glGetMapfv>(table);
  answer_locally<&Context::get_mapiv, &GlsDispatch::glGetMapiv>(table);
  answer_locally<&Context::get_mapdv, &GlsDispatch::glGetMapdv>(table);
  // (glGetnMap*v: forwarded. OSMesa's compatibility context raises GL_INVALID_OPERATION
  // for them whatever the bufSize: whether a context has them is the server's.)
  table->glGetString = get_string;
  table->glGetStringi = get_stringi;
}

}  // namespace gls::state
