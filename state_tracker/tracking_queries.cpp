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

GLboolean GLAPIENTRY is_enabled(GLenum cap) {
  Tracking& t = current_tracking();
  GLboolean v = GL_FALSE;
  if (t.context && t.context->is_enabled(cap, &v)) return v;
  return t.child ? t.child->glIsEnabled(cap) : GL_FALSE;
}

}  // namespace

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
  table->glGetString = get_string;
  table->glGetStringi = get_stringi;
}

}  // namespace gls::state
