// wireframe: the app draws in wireframe. The example SPU of the Chromium paper, and the
// template docs/writing-a-spu.md walks through.
//
// It forces glPolygonMode(GL_FRONT_AND_BACK, GL_LINE) whenever a context becomes current
// and discards the app's own glPolygonMode calls. Everything else is inherited from the
// super SPU (passthrough), so it costs nothing.
#include "glstream/spu.h"

namespace {

const GlsDispatch* child;  // the next SPU's table: where our calls go

void GLAPIENTRY wireframe_glsMakeCurrent(GLuint draw_window, GLuint read_window, GLuint context) {
  child->glsMakeCurrent(draw_window, read_window, context);
  if (context != 0) child->glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
}

// The app's polygon mode is discarded: the point of this SPU.
void GLAPIENTRY wireframe_glPolygonMode(GLenum, GLenum) {}

int create(const GlsSpuCreateArgs* args, char*, size_t) {
  child = args->child;
  args->self->glsMakeCurrent = wireframe_glsMakeCurrent;
  args->self->glPolygonMode = wireframe_glPolygonMode;
  return 0;
}

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "wireframe",
    .super_name = "passthrough",
    .summary = "draws everything as lines: forces glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)",
    .options = nullptr,
    .option_count = 0,
    .create = create,
    .destroy = nullptr,
    .flags = 0,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
