// The multi-binds (glBindTextures, glBindSamplers, glBindImageTextures, glBindBuffersBase,
// glBindBuffersRange), the unit-binds (glBindTextureUnit, glBindMultiTextureEXT) and the
// deletes of bound samplers, program pipelines and transform feedback objects
// (state_tracker/multi_binds.cpp), valid and invalid, each step compared with a real Mesa
// context driven through the tracking dispatch: the error and every covered pname
// (GL_TEXTURE_BINDING_* and GL_SAMPLER_BINDING per unit, GL_IMAGE_BINDING_* and the
// indexed buffer bindings per index, the generic bindings, the pipeline and transform
// feedback bindings).
#include <gtest/gtest.h>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateMultiBinds : public TrackedMesaTest {};

TEST_F(StateMultiBinds, LimitsAreMesas) {
  expect_limits_as_mesa({{GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, Limits{}.max_combined_texture_image_units},
                         {GL_MAX_TEXTURE_COORDS, Limits{}.max_texture_coords},
                         {GL_MAX_IMAGE_UNITS, Limits{}.max_image_units},
                         {GL_MAX_UNIFORM_BUFFER_BINDINGS, Limits{}.max_uniform_buffer_bindings},
                         {GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, Limits{}.max_shader_storage_buffer_bindings},
                         {GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, Limits{}.max_atomic_counter_buffer_bindings},
                         {GL_MAX_TRANSFORM_FEEDBACK_BUFFERS, Limits{}.max_transform_feedback_buffers},
                         {GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, Limits{}.uniform_buffer_offset_alignment},
                         {GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, Limits{}.shader_storage_buffer_offset_alignment}});
}

TEST_F(StateMultiBinds, TexturesAndUnitsAsMesa) {
  GLuint generated[2] = {};
  track->glGenTextures(2, generated);  // generated[1]: never bound, no target
  const GLuint two_d = 50, cube = 51, array = 52, never = 900;
  track->glBindTexture(GL_TEXTURE_2D, two_d);
  track->glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, array);
  track->glBindTexture(GL_TEXTURE_3D, generated[0]);
  track->glBindTexture(GL_TEXTURE_2D, 0);
  track->glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  expect_same_error_and_state("textures made");

  const GLuint ok[4] = {two_d, cube, array, generated[0]};
  track->glBindTextures(2, 4, ok);
  expect_same_error_and_state("glBindTextures: each texture to its own target");
  const GLuint mixed[4] = {cube, never, generated[1], two_d};
  track->glBindTextures(3, 4, mixed);
  expect_same_error_and_state("glBindTextures: names that are none skipped, the others bound");
  const GLuint zeros[2] = {0, array};
  track->glBindTextures(2, 2, zeros);
  expect_same_error_and_state("glBindTextures: zero unbinds every target of the unit");
  track->glBindTextures(4, 3, nullptr);
  expect_same_error_and_state("glBindTextures(null): the range unbound");
  const GLsizei units = Limits{}.max_combined_texture_image_units;
  track->glBindTextures(GLuint(units - 1), 2, ok);
  expect_same_error_and_state("glBindTextures past the units");
  track->glBindTextures(1, -1, ok);
  expect_same_error_and_state("glBindTextures count -1 from 1 (Mesa adds unsigned: no error)");
  track->glBindTextures(0, -1, ok);
  expect_same_error_and_state("glBindTextures count -1 from 0");

  track->glBindTextureUnit(7, cube);
  track->glBindTextureUnit(7, two_d);
  expect_same_error_and_state("glBindTextureUnit");
  track->glBindTextureUnit(7, never);
  expect_same_error_and_state("glBindTextureUnit: a name never generated");
  track->glBindTextureUnit(7, generated[1]);
  expect_same_error_and_state("glBindTextureUnit: a name without a target");
  track->glBindTextureUnit(GLuint(units), two_d);
  expect_same_error_and_state("glBindTextureUnit past the units");
  track->glBindTextureUnit(7, 0);
  expect_same_error_and_state("glBindTextureUnit(0): every target of the unit unbound");

  track->glActiveTexture(GL_TEXTURE2);
  track->glBindMultiTextureEXT(GL_TEXTURE9, GL_TEXTURE_2D, two_d);
  track->glBindMultiTextureEXT(GL_TEXTURE9, GL_TEXTURE_1D, 901);  // made, as glBindTexture
  expect_same_error_and_state("glBindMultiTextureEXT: the active unit stays");
  track->glBindMultiTextureEXT(GL_TEXTURE9, GL_TEXTURE_3D, two_d);
  expect_same_error_and_state("glBindMultiTextureEXT: another target");
  track->glBindMultiTextureEXT(GL_TEXTURE9, GL_RGBA, two_d);
  expect_same_error_and_state("glBindMultiTextureEXT: not a target");
  track->glBindMultiTextureEXT(GL_TEXTURE0 + GLenum(units), GL_TEXTURE_2D, two_d);
  expect_same_error_and_state("glBindMultiTextureEXT past the units");
  track->glBindMultiTextureEXT(GL_TEXTURE9, GL_TEXTURE_2D, 0);
  expect_same_error_and_state("glBindMultiTextureEXT(0)");

  track->glBindTextures(10, 4, ok);
  track->glDeleteTextures(1, &cube);
  expect_same_error_and_state("a multi-bound texture deleted");
}

TEST_F(StateMultiBinds, SamplersAsMesa) {
  GLuint samplers[3] = {};
  gl->glGenSamplers(3, samplers);  // sampler names are not tracked
  track->glBindSamplers(1, 3, samplers);
  expect_same_error_and_state("glBindSamplers");
  const GLuint some[2] = {0, samplers[0]};
  track->glBindSamplers(2, 2, some);
  expect_same_error_and_state("glBindSamplers: zero unbinds");
  track->glBindSamplers(5, 2, nullptr);
  track->glBindSamplers(6, 1, samplers);
  expect_same_error_and_state("glBindSamplers(null)");
  track->glBindSamplers(GLuint(Limits{}.max_combined_texture_image_units) - 1, 2, samplers);
  expect_same_error_and_state("glBindSamplers past the units");
  track->glBindSampler(9, samplers[0]);
  track->glDeleteSamplers(1, &samplers[0]);
  expect_same_error_and_state("glDeleteSamplers: every unit bound to it reverts to 0");
  track->glDeleteSamplers(-1, samplers);
  expect_same_error_and_state("glDeleteSamplers(-1)");
  const GLuint zero_and_one[2] = {0, samplers[1]};
  track->glDeleteSamplers(2, zero_and_one);
  expect_same_error_and_state("glDeleteSamplers of 0 and a bound one");
}

TEST_F(StateMultiBinds, ImageTexturesAsMesa) {
  GLuint generated[1] = {};
  track->glGenTextures(1, generated);  // no target, no image
  const GLuint two_d = 60, array = 61, unsized = 62, empty = 63;
  track->glBindTexture(GL_TEXTURE_2D, two_d);
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, array);
  track->glTexStorage3D(GL_TEXTURE_2D_ARRAY, 2, GL_R32F, 4, 4, 3);
  track->glBindTexture(GL_TEXTURE_2D, unsized);
  track->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  track->glBindTexture(GL_TEXTURE_2D, empty);  // no level 0 image
  track->glBindTexture(GL_TEXTURE_2D, 0);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  expect_same_error_and_state("textures made");

  const GLuint ok[2] = {two_d, array};
  track->glBindImageTextures(1, 2, ok);
  expect_same_error_and_state("glBindImageTextures: level 0's format, layered for the array");
  const GLuint refused[5] = {unsized, empty, generated[0], 901, two_d};
  track->glBindImageTextures(3, 5, refused);
  expect_same_error_and_state("glBindImageTextures: no image format, no image, no target, no object");
  const GLuint zero[1] = {0};
  track->glBindImageTextures(1, 1, zero);
  track->glBindImageTextures(2, 1, nullptr);
  expect_same_error_and_state("glBindImageTextures: unbound");
  track->glBindImageTextures(GLuint(Limits{}.max_image_units) - 1, 2, ok);
  expect_same_error_and_state("glBindImageTextures past the units");
}

TEST_F(StateMultiBinds, IndexedBuffersAsMesa) {
  const GLuint a = 70, b = 71, never = 902;
  GLuint generated = 0;
  track->glBindBuffer(GL_ARRAY_BUFFER, a);
  track->glBufferData(GL_ARRAY_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
  track->glBindBuffer(GL_ARRAY_BUFFER, b);
  track->glBufferData(GL_ARRAY_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
  track->glBindBuffer(GL_ARRAY_BUFFER, 0);
  track->glGenBuffers(1, &generated);  // none until bound
  track->glBindBuffer(GL_UNIFORM_BUFFER, b);  // the generic binding: multi-binds leave it
  expect_same_error_and_state("buffers made");

  const GLenum targets[] = {GL_UNIFORM_BUFFER, GL_SHADER_STORAGE_BUFFER, GL_ATOMIC_COUNTER_BUFFER,
                            GL_TRANSFORM_FEEDBACK_BUFFER};
  for (GLenum target : targets) {
    const std::string name = gls_enum_name(target, nullptr);
    const GLuint buffers[4] = {a, never, b, generated};
    track->glBindBuffersBase(target, 0, 4, buffers);
    expect_same_error_and_state(("glBindBuffersBase " + name).c_str());
    const GLuint ranged[6] = {a, b, 0, a, b, never};
    const GLintptr offsets[6] = {256, 0, 12, -256, 3, 0};
    const GLsizeiptr sizes[6] = {64, 0, 16, 64, 64, 16};
    track->glBindBuffersRange(target, 0, 4, ranged, offsets, sizes);
    expect_same_error_and_state(("glBindBuffersRange " + name + " (size 0, a negative offset: skipped)").c_str());
    track->glBindBuffersRange(target, 0, 2, ranged + 4, offsets + 4, sizes + 4);
    expect_same_error_and_state(("glBindBuffersRange " + name + " (misaligned, no object)").c_str());
    const GLintptr aligned[2] = {0, 256};
    const GLsizeiptr odd[2] = {6, 8};
    track->glBindBuffersRange(target, 1, 2, ranged, aligned, odd);
    expect_same_error_and_state(("glBindBuffersRange " + name + " (a size not a multiple of 4)").c_str());
    track->glBindBuffersBase(target, 1, 1, nullptr);
    track->glBindBuffersRange(target, 2, 1, nullptr, nullptr, nullptr);
    expect_same_error_and_state(("glBindBuffers* " + name + " (null: unbound)").c_str());
    track->glBindBuffersBase(target, 2, 100, buffers);
    expect_same_error_and_state(("glBindBuffersBase " + name + " past the bindings").c_str());
  }
  const GLuint one[1] = {a};
  track->glBindBuffersBase(GL_ARRAY_BUFFER, 0, 1, one);
  expect_same_error_and_state("glBindBuffersBase(GL_ARRAY_BUFFER)");
  track->glBindBuffersBase(GL_UNIFORM_BUFFER, 3, 1, one);
  track->glDeleteBuffers(1, &a);
  expect_same_error_and_state("a multi-bound buffer deleted");
}

TEST_F(StateMultiBinds, DeletedPipelinesAndTransformFeedbacksAsMesa) {
  GLuint pipelines[2] = {}, feedbacks[2] = {};
  gl->glGenProgramPipelines(2, pipelines);  // pipeline and feedback names are not tracked
  gl->glGenTransformFeedbacks(2, feedbacks);
  track->glBindProgramPipeline(pipelines[0]);
  track->glDeleteProgramPipelines(1, &pipelines[1]);
  expect_same_error_and_state("glDeleteProgramPipelines of one not bound");
  track->glDeleteProgramPipelines(1, &pipelines[0]);
  expect_same_error_and_state("glDeleteProgramPipelines of the bound one");
  track->glDeleteProgramPipelines(-1, pipelines);
  expect_same_error_and_state("glDeleteProgramPipelines(-1)");

  const GLuint buffer = 80;
  track->glBindBuffer(GL_ARRAY_BUFFER, buffer);
  track->glBufferData(GL_ARRAY_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
  track->glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 2, buffer);  // the default object's
  track->glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, feedbacks[0]);
  track->glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, buffer, 64, 128);
  expect_same_error_and_state("a transform feedback object with a binding");
  track->glDeleteTransformFeedbacks(1, &feedbacks[1]);
  expect_same_error_and_state("glDeleteTransformFeedbacks of one not bound");
  track->glDeleteTransformFeedbacks(1, &feedbacks[0]);
  expect_same_error_and_state("glDeleteTransformFeedbacks of the bound one: the default's bindings back");
  track->glDeleteTransformFeedbacks(-1, feedbacks);
  expect_same_error_and_state("glDeleteTransformFeedbacks(-1)");
  GLuint again = 0;
  gl->glGenTransformFeedbacks(1, &again);
  track->glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, again);
  expect_same_error_and_state("a new object (maybe of a deleted name) has no bindings");
}

// With a program in use Mesa's glDeleteProgramPipelines unbinds through
// glBindProgramPipeline(0), which then changes nothing.
TEST_F(StateMultiBinds, PipelineDeletedWhileAProgramIsInUse) {
  GLuint pipeline = 0;
  gl->glGenProgramPipelines(1, &pipeline);
  track->glBindProgramPipeline(pipeline);
  // A linked program (glUseProgram refuses others).
  const GLuint program = gl->glCreateProgram(), shader = gl->glCreateShader(GL_VERTEX_SHADER);
  const char* source = "void main() { gl_Position = vec4(0.0); }";
  gl->glShaderSource(shader, 1, &source, nullptr);
  gl->glCompileShader(shader);
  gl->glAttachShader(program, shader);
  gl->glLinkProgram(program);
  GLint linked = GL_FALSE;
  gl->glGetProgramiv(program, GL_LINK_STATUS, &linked);
  ASSERT_EQ(linked, GL_TRUE);
  track->glUseProgram(program);
  expect_same_error_and_state("a pipeline bound, a program in use");
  track->glDeleteProgramPipelines(1, &pipeline);
  expect_same_error_and_state("the bound pipeline deleted");
  track->glUseProgram(0);
  expect_same_error_and_state("no program");
}

}  // namespace
}  // namespace gls::state::test
