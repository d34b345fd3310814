// Query entries for a tracking dispatch: covered pnames are answered from the calling
// thread's tracked context, without calling the child (no round trip); others go on.
#include "glstream/state/context.h"

namespace gls::state {
namespace {

template <typename T, typename Local, typename Child>
void answer(GLenum pname, T* out, Local local, Child child) {
  Tracking& t = current_tracking();
  if (t.context && (t.context->*local)(pname, out)) return;
  if (t.child) (t.child->*child)(pname, out);
}

void GLAPIENTRY get_booleanv(GLenum p, GLboolean* o) { answer(p, o, &Context::get_booleanv, &GlsDispatch::glGetBooleanv); }
void GLAPIENTRY get_integerv(GLenum p, GLint* o) { answer(p, o, &Context::get_integerv, &GlsDispatch::glGetIntegerv); }
void GLAPIENTRY get_integer64v(GLenum p, GLint64* o) {
  answer(p, o, &Context::get_integer64v, &GlsDispatch::glGetInteger64v);
}
void GLAPIENTRY get_floatv(GLenum p, GLfloat* o) { answer(p, o, &Context::get_floatv, &GlsDispatch::glGetFloatv); }
void GLAPIENTRY get_doublev(GLenum p, GLdouble* o) { answer(p, o, &Context::get_doublev, &GlsDispatch::glGetDoublev); }
template <typename T, typename Local, typename Child>
void answer_indexed(GLenum pname, GLuint index, T* out, Local local, Child child) {
  Tracking& t = current_tracking();
  if (t.context && (t.context->*local)(pname, index, out)) return;
  if (t.child) (t.child->*child)(pname, index, out);
}

void GLAPIENTRY get_booleani_v(GLenum p, GLuint i, GLboolean* o) {
  answer_indexed(p, i, o, &Context::get_booleani_v, &GlsDispatch::glGetBooleani_v);
}
void GLAPIENTRY get_integeri_v(GLenum p, GLuint i, GLint* o) {
  answer_indexed(p, i, o, &Context::get_integeri_v, &GlsDispatch::glGetIntegeri_v);
}
void GLAPIENTRY get_integer64i_v(GLenum p, GLuint i, GLint64* o) {
  answer_indexed(p, i, o, &Context::get_integer64i_v, &GlsDispatch::glGetInteger64i_v);
}
void GLAPIENTRY get_floati_v(GLenum p, GLuint i, GLfloat* o) {
  answer_indexed(p, i, o, &Context::get_floati_v, &GlsDispatch::glGetFloati_v);
}
void GLAPIENTRY get_doublei_v(GLenum p, GLuint i, GLdouble* o) {
  answer_indexed(p, i, o, &Context::get_doublei_v, &GlsDispatch::glGetDoublei_v);
}
GLboolean GLAPIENTRY is_enabledi(GLenum cap, GLuint index) {
  Tracking& t = current_tracking();
  GLboolean v = GL_FALSE;
  if (t.context && t.context->is_enabledi(cap, index, &v)) return v;
  return t.child ? t.child->glIsEnabledi(cap, index) : GL_FALSE;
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

void GLAPIENTRY get_lightfv(GLenum light, GLenum pname, GLfloat* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_lightfv(light, pname, o)) return;
  if (t.child) t.child->glGetLightfv(light, pname, o);
}
void GLAPIENTRY get_lightiv(GLenum light, GLenum pname, GLint* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_lightiv(light, pname, o)) return;
  if (t.child) t.child->glGetLightiv(light, pname, o);
}

void GLAPIENTRY get_materialfv(GLenum face, GLenum pname, GLfloat* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_materialfv(face, pname, o)) return;
  if (t.child) t.child->glGetMaterialfv(face, pname, o);
}
void GLAPIENTRY get_materialiv(GLenum face, GLenum pname, GLint* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_materialiv(face, pname, o)) return;
  if (t.child) t.child->glGetMaterialiv(face, pname, o);
}

void GLAPIENTRY get_clip_plane(GLenum plane, GLdouble* equation) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_clip_plane(plane, equation)) return;
  if (t.child) t.child->glGetClipPlane(plane, equation);
}

void GLAPIENTRY get_tex_envfv(GLenum target, GLenum pname, GLfloat* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_tex_envfv(target, pname, o)) return;
  if (t.child) t.child->glGetTexEnvfv(target, pname, o);
}
void GLAPIENTRY get_tex_enviv(GLenum target, GLenum pname, GLint* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_tex_enviv(target, pname, o)) return;
  if (t.child) t.child->glGetTexEnviv(target, pname, o);
}

void GLAPIENTRY get_tex_genfv(GLenum coord, GLenum pname, GLfloat* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_tex_genfv(coord, pname, o)) return;
  if (t.child) t.child->glGetTexGenfv(coord, pname, o);
}
void GLAPIENTRY get_tex_geniv(GLenum coord, GLenum pname, GLint* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_tex_geniv(coord, pname, o)) return;
  if (t.child) t.child->glGetTexGeniv(coord, pname, o);
}
void GLAPIENTRY get_tex_gendv(GLenum coord, GLenum pname, GLdouble* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_tex_gendv(coord, pname, o)) return;
  if (t.child) t.child->glGetTexGendv(coord, pname, o);
}

void GLAPIENTRY get_vertex_attribfv(GLuint index, GLenum pname, GLfloat* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_vertex_attribfv(index, pname, o)) return;
  if (t.child) t.child->glGetVertexAttribfv(index, pname, o);
}
void GLAPIENTRY get_vertex_attribiv(GLuint index, GLenum pname, GLint* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_vertex_attribiv(index, pname, o)) return;
  if (t.child) t.child->glGetVertexAttribiv(index, pname, o);
}
void GLAPIENTRY get_vertex_attribdv(GLuint index, GLenum pname, GLdouble* o) {
  Tracking& t = current_tracking();
  if (t.context && t.context->get_vertex_attribdv(index, pname, o)) return;
  if (t.child) t.child->glGetVertexAttribdv(index, pname, o);
}

GLboolean GLAPIENTRY is_enabled(GLenum cap) {
  Tracking& t = current_tracking();
  GLboolean v = GL_FALSE;
  if (t.context && t.context->is_enabled(cap, &v)) return v;
  return t.child ? t.child->glIsEnabled(cap) : GL_FALSE;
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
  table->glGetBooleanv = get_booleanv;
  table->glGetIntegerv = get_integerv;
  table->glGetInteger64v = get_integer64v;
  table->glGetFloatv = get_floatv;
  table->glGetDoublev = get_doublev;
  table->glIsEnabled = is_enabled;
  table->glGetBooleani_v = get_booleani_v;
  table->glGetIntegeri_v = get_integeri_v;
  table->glGetInteger64i_v = get_integer64i_v;
  table->glGetFloati_v = get_floati_v;
  table->glGetDoublei_v = get_doublei_v;
  table->glIsEnabledi = is_enabledi;
  table->glGetLightfv = get_lightfv;
  table->glGetLightiv = get_lightiv;
  table->glGetMaterialfv = get_materialfv;
  table->glGetMaterialiv = get_materialiv;
  table->glGetClipPlane = get_clip_plane;
  table->glGetTexEnvfv = get_tex_envfv;
  table->glGetTexEnviv = get_tex_enviv;
  table->glGetTexGenfv = get_tex_genfv;
  table->glGetTexGeniv = get_tex_geniv;
  table->glGetTexGendv = get_tex_gendv;
  table->glGetVertexAttribfv = get_vertex_attribfv;
  table->glGetVertexAttribiv = get_vertex_attribiv;
  table->glGetVertexAttribdv = get_vertex_attribdv;
  table->glGetString = get_string;
  table->glGetStringi = get_stringi;
}

}  // namespace gls::state
