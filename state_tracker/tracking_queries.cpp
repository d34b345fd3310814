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
}

}  // namespace gls::state
