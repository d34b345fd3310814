// A test SPU that ends a chain and records what reaches it, so tests can check what the
// SPUs before it did. Tests read the record through the exported recorder_log().
#include <cstdio>
#include <string>
#include <vector>

#include "glstream/spu.h"

namespace {

std::vector<std::string> log_lines;
GLboolean is_enabled_answer = GL_TRUE;

void record(const std::string& line) { log_lines.push_back(line); }

void GLAPIENTRY rec_glClear(GLbitfield mask) { record("glClear " + std::to_string(mask)); }
void GLAPIENTRY rec_glPolygonMode(GLenum face, GLenum mode) {
  record("glPolygonMode " + std::to_string(face) + " " + std::to_string(mode));
}
void GLAPIENTRY rec_glsMakeCurrent(GLuint draw, GLuint read, GLuint ctx) {
  record("glsMakeCurrent " + std::to_string(draw) + " " + std::to_string(read) + " " + std::to_string(ctx));
}
void GLAPIENTRY rec_glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "glClearColor %.9g %.9g %.9g %.9g", r, g, b, a);
  record(buf);
}
void GLAPIENTRY rec_glClearDepth(GLdouble d) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "glClearDepth %.17g", d);
  record(buf);
}
const GLubyte* GLAPIENTRY rec_glGetString(GLenum name) {
  record("glGetString " + std::to_string(name));
  return reinterpret_cast<const GLubyte*>("recorder 1.0");
}
GLboolean GLAPIENTRY rec_glIsEnabled(GLenum cap) {
  record("glIsEnabled " + std::to_string(cap));
  return is_enabled_answer;
}
GLint GLAPIENTRY rec_glGetUniformLocation(GLuint program, const GLchar* name) {
  record("glGetUniformLocation " + std::to_string(program) + " " + name);
  return -5;  // negative: checks sign-correct return widening through libffi
}
void GLAPIENTRY rec_glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  record("glLightfv " + std::to_string(light) + " " + std::to_string(pname) + " " + std::to_string(params[0]));
}

int create(const GlsSpuCreateArgs* args, char*, size_t) {
  GlsDispatch* t = args->self;
  t->glClear = rec_glClear;
  t->glPolygonMode = rec_glPolygonMode;
  t->glsMakeCurrent = rec_glsMakeCurrent;
  t->glClearColor = rec_glClearColor;
  t->glClearDepth = rec_glClearDepth;
  t->glGetString = rec_glGetString;
  t->glIsEnabled = rec_glIsEnabled;
  t->glGetUniformLocation = rec_glGetUniformLocation;
  t->glLightfv = rec_glLightfv;
  return 0;
}

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "test_recorder",
    .super_name = nullptr,
    .summary = "test SPU: records the calls that reach it",
    .options = nullptr,
    .option_count = 0,
    .create = create,
    .destroy = nullptr,
    .flags = 0,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
GLS_SPU_EXPORT std::vector<std::string>* recorder_log(void) { return &log_lines; }
GLS_SPU_EXPORT void recorder_set_is_enabled(GLboolean v) { is_enabled_answer = v; }
