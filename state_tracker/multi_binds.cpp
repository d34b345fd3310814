// The multi-bind calls of ARB_multi_bind (glBindTextures, glBindSamplers,
// glBindImageTextures, glBindBuffersBase, glBindBuffersRange), the unit-bind calls
// (glBindTextureUnit, EXT_direct_state_access's glBindMultiTextureEXT) and the deletes of
// objects whose bindings the tracker keeps (samplers, program pipelines, transform
// feedback objects), as Mesa 22.3's texobj.c, samplerobj.c, shaderimage.c, bufferobj.c,
// pipelineobj.c and transformfeedback.c do them.
//
// The multi-binds check `first + count` once (GL_INVALID_OPERATION, GLuint + GLsizei
// added as Mesa adds them: unsigned), then each binding on its own: an invalid one raises
// its error and is skipped, the others are bound (the ARB_multi_bind issue 11). Where the
// tracker cannot tell what GL did (objects left to GL in a share group, a texture whose
// level 0 it does not know) the binding group's queries go to GL from then on
// (leave_group_to_gl), never guessed.
#include <algorithm>

#include "glstream/state/context.h"

namespace gls::state {

bool Context::group_left_to_gl(unsigned group) const {
  return std::find(groups_left_to_gl_.begin(), groups_left_to_gl_.end(), group) != groups_left_to_gl_.end();
}

void Context::leave_group_to_gl(unsigned group) {
  if (!group_left_to_gl(group)) groups_left_to_gl_.push_back(group);
}

// --- texture units ---

// Mesa's unbind_textures_from_unit: every target of the unit back to its default texture.
void Context::unbind_texture_unit(unsigned unit) {
  for (int index = 0; index < TextureObjects::kTargetCount; ++index) set_bound_texture(unit, index, 0);
}

// The object a multi-bind or unit-bind binds by name: it must exist and have a target
// (a glGenTextures name never bound has none); nullptr with GL_INVALID_OPERATION
// recorded. With objects left to GL the target is unknown: nullptr, the unit bindings'
// queries left to GL.
const TextureObject* Context::texture_to_bind(GLuint texture) {
  if (objects_left_to_gl_) {
    leave_group_to_gl(kGroup_texture_binding);
    return nullptr;
  }
  const TextureObject* o = objects_.textures().find(texture);
  if (!o || !o->target) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return o;
}

// Mesa's bind_textures (its shortcut for the unit's current object changes nothing here:
// a deleted texture leaves every unit).
void Context::bind_textures(GLuint first, GLsizei count, const GLuint* textures) {
  if (first + GLuint(count) > GLuint(limits_.max_combined_texture_image_units)) return error(GL_INVALID_OPERATION);
  for (GLsizei i = 0; i < count; ++i) {
    const unsigned unit = first + GLuint(i);
    if (!textures || !textures[i]) {
      unbind_texture_unit(unit);
      continue;
    }
    if (const TextureObject* o = texture_to_bind(textures[i]))
      set_bound_texture(unit, texture_target_index(o->target), textures[i]);
  }
}

// Mesa's _mesa_BindTextureUnit: the unit against _mesa_max_tex_unit (GL_INVALID_VALUE),
// 0 unbinds every target of the unit.
void Context::bind_texture_unit(GLuint unit, GLuint texture) {
  const GLuint units = GLuint(std::max(limits_.max_combined_texture_image_units, limits_.max_texture_coords));
  if (unit >= units) return error(GL_INVALID_VALUE);
  if (!texture) return unbind_texture_unit(unit);
  if (const TextureObject* o = texture_to_bind(texture)) set_bound_texture(unit, texture_target_index(o->target), texture);
}

// Mesa's _mesa_BindMultiTextureEXT: the unit (GL_INVALID_ENUM), then glBindTexture's
// checks on that unit; the active unit stays.
void Context::bind_multi_texture(GLenum texunit, GLenum target, GLuint texture) {
  const GLuint units = GLuint(std::max(limits_.max_combined_texture_image_units, limits_.max_texture_coords));
  if (texunit < GL_TEXTURE0 || texunit - GL_TEXTURE0 >= units) return error(GL_INVALID_ENUM);
  const int index = texture_target_index(target);
  if (index < 0) return error(GL_INVALID_ENUM);
  if (!bind_texture_object(target, texture)) return;
  set_bound_texture(texunit - GL_TEXTURE0, index, texture);
}

// --- samplers ---

// Mesa's _mesa_BindSamplers. Sampler names are not tracked (as glBindSampler: a name
// that is no sampler object is GL's error).
void Context::bind_samplers(GLuint first, GLsizei count, const GLuint* samplers) {
  if (first + GLuint(count) > GLuint(limits_.max_combined_texture_image_units)) return error(GL_INVALID_OPERATION);
  for (GLsizei i = 0; i < count; ++i) set_sampler_binding(first + GLuint(i), samplers ? samplers[i] : 0);
}

// Mesa's _mesa_DeleteSamplers: every unit of this context bound to a deleted sampler
// returns to none.
void Context::delete_samplers(GLsizei count, const GLuint* samplers) {
  if (count < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < count; ++i) {
    if (!samplers[i]) continue;
    for (unsigned unit = 0; unit < unit_limit(kUnits_texture); ++unit)
      if (v.sampler_binding[unit][0] == samplers[i]) set_sampler_binding(unit, 0);
  }
}

// --- image units ---

// Mesa's bind_image_textures: level 0, layered for layered targets, layer 0,
// GL_READ_WRITE, the format of the texture's level 0 image (face 0), which must exist,
// have no zero size and be an image format (GL_INVALID_OPERATION, per binding). A level
// 0 the tracker does not know (and a buffer texture's format) leaves the image units to GL.
void Context::bind_image_textures(GLuint first, GLsizei count, const GLuint* textures) {
  if (first + GLuint(count) > GLuint(limits_.max_image_units)) return error(GL_INVALID_OPERATION);
  for (GLsizei i = 0; i < count; ++i) {
    const unsigned unit = first + GLuint(i);
    const GLuint texture = textures ? textures[i] : 0;
    if (!texture) {
      set_image_unit(unit, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8);
      continue;
    }
    if (objects_left_to_gl_) {  // the queries of image units go to GL already
      set_image_unit(unit, texture, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R8);
      continue;
    }
    const TextureObject* o = objects_.textures().find(texture);
    if (!o) {
      error(GL_INVALID_OPERATION);
      continue;
    }
    if (o->target == GL_TEXTURE_BUFFER || o->opaque || o->levels_unknown) {
      leave_group_to_gl(kGroup_image_units);
      continue;
    }
    const auto level = o->levels.find(texture_level_key(0, 0));
    if (level != o->levels.end() && !level->second.known) {
      leave_group_to_gl(kGroup_image_units);
      continue;
    }
    if (level == o->levels.end() || !level->second.width || !level->second.height || !level->second.depth ||
        !is_image_format(level->second.internal_format)) {
      error(GL_INVALID_OPERATION);
      continue;
    }
    bind_image_texture(unit, texture, 0, GL_TRUE, 0, GL_READ_WRITE, level->second.internal_format);
  }
}

// --- indexed buffer bindings ---

// Mesa's bind_{uniform,shader_storage,atomic,xfb}_buffers: the target (GL_INVALID_ENUM),
// `first + count` against its binding count; null `buffers` unbinds the range; per
// binding (the range form) offset >= 0 and size > 0, the offset's alignment (and a
// transform feedback size's), then the name, which must be a buffer object (none is
// made). The generic binding does not change, unlike glBindBufferBase. A zero buffer
// reads back 0, 0, as glBindBufferRange's; transform feedback keeps the range as given.
void Context::bind_buffers(GLenum target, GLuint first, GLsizei count, const GLuint* buffers,
                           const GLintptr* offsets, const GLsizeiptr* sizes, bool range) {
  using Setter = void (Context::*)(unsigned, GLuint, GLint64, GLint64);
  Setter set;
  GLint limit, offset_alignment, size_alignment = 1;
  unsigned group;
  const GLuint* held;  // the names the bindings hold (Mesa's shortcut for the same name)
  switch (target) {
    case GL_UNIFORM_BUFFER:
      set = &Context::set_uniform_buffer_slot, limit = limits_.max_uniform_buffer_bindings;
      offset_alignment = limits_.uniform_buffer_offset_alignment, held = &v.uniform_buffer_slot_binding[0][0];
      group = kGroup_uniform_buffer_slots;
      break;
    case GL_SHADER_STORAGE_BUFFER:
      set = &Context::set_shader_storage_buffer_slot, limit = limits_.max_shader_storage_buffer_bindings;
      offset_alignment = limits_.shader_storage_buffer_offset_alignment;
      held = &v.shader_storage_buffer_slot_binding[0][0], group = kGroup_shader_storage_buffer_slots;
      break;
    case GL_ATOMIC_COUNTER_BUFFER:
      set = &Context::set_atomic_counter_buffer_slot, limit = limits_.max_atomic_counter_buffer_bindings;
      offset_alignment = 4, held = &v.atomic_counter_buffer_slot_binding[0][0];
      group = kGroup_atomic_counter_buffer_slots;
      break;
    case GL_TRANSFORM_FEEDBACK_BUFFER:
      set = &Context::set_transform_feedback_buffer_slot, limit = limits_.max_transform_feedback_buffers;
      offset_alignment = size_alignment = 4, held = &v.transform_feedback_buffer_slot_binding[0][0];
      group = kGroup_transform_feedback_buffer_slots;
      break;
    default:
      return error(GL_INVALID_ENUM);
  }
  const bool feedback = target == GL_TRANSFORM_FEEDBACK_BUFFER;
  if (first + GLuint(count) > GLuint(limit)) return error(GL_INVALID_OPERATION);
  if (!buffers) {
    for (GLsizei i = 0; i < count; ++i) (this->*set)(first + GLuint(i), 0, 0, 0);
    return;
  }
  if (range && (!offsets || !sizes)) return;  // (GL would read through a null pointer)
  for (GLsizei i = 0; i < count; ++i) {
    const unsigned index = first + GLuint(i);
    GLint64 offset = 0, size = 0;
    if (range) {
      if (offsets[i] < 0 || sizes[i] <= 0 || offsets[i] % offset_alignment || sizes[i] % size_alignment) {
        error(GL_INVALID_VALUE);
        continue;
      }
      offset = offsets[i], size = sizes[i];
    }
    const GLuint buffer = buffers[i];
    if (buffer && buffer != held[index] && !objects_left_to_gl_ && !objects_.buffers().find(buffer)) {
      error(GL_INVALID_OPERATION);
      continue;
    }
    // In a share group the name may be no object: the bindings' queries go to GL.
    if (buffer && objects_left_to_gl_ && buffer != held[index]) leave_group_to_gl(group);
    (this->*set)(index, buffer, buffer || feedback ? offset : 0, buffer || feedback ? size : 0);
    if (feedback) feedback_slot_bound(index);
  }
}

// --- program pipelines and transform feedback objects ---

// Mesa 22's _mesa_BindProgramPipeline skips the bind when `pipeline` names the pipeline
// in effect, which is none (0) while glUseProgram has a program installed:
// glBindProgramPipeline(0) then leaves GL_PROGRAM_PIPELINE_BINDING as it was.
void Context::bind_program_pipeline(GLuint pipeline) {
  const GLuint in_effect = v.current_program[0] ? 0 : v.program_pipeline_binding[0];
  if (in_effect == pipeline) return;
  set_program_binding(v.current_program[0], pipeline);
  deleted_pipeline_bound_ = 0;
}

// Mesa's _mesa_UseProgram(0) binds the bound pipeline again by name: one deleted while a
// program was in use (still bound, below) is no object then: GL_INVALID_OPERATION, and
// the binding stays.
void Context::use_program(GLuint program) {
  if (!program && deleted_pipeline_bound_ && deleted_pipeline_bound_ == v.program_pipeline_binding[0])
    error(GL_INVALID_OPERATION);
  set_program_binding(program, v.program_pipeline_binding[0]);
}

// Mesa's _mesa_DeleteProgramPipelines: a bound pipeline is unbound through
// glBindProgramPipeline(0) (so it stays bound while a program is in use).
void Context::delete_program_pipelines(GLsizei n, const GLuint* pipelines) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i)
    if (pipelines[i] && pipelines[i] == v.program_pipeline_binding[0]) {
      bind_program_pipeline(0);
      if (v.program_pipeline_binding[0]) deleted_pipeline_bound_ = pipelines[i];
    }
}

// Mesa's _mesa_DeleteTransformFeedbacks: a bound object reverts to the default one (whose
// indexed bindings come back); a deleted object's bindings are forgotten. Whether an
// object is active is GL's (glBeginTransformFeedback is not followed), as for
// glBindTransformFeedback.
void Context::delete_transform_feedbacks(GLsizei n, const GLuint* ids) {
  if (n < 0) return error(GL_INVALID_VALUE);
  if (!ids) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (!ids[i]) continue;
    if (ids[i] == v.transform_feedback_binding[0]) switch_transform_feedback_object(0);
    transform_feedback_objects_.erase(ids[i]);
    stale_feedback_slots_.erase(ids[i]);
  }
}

}  // namespace gls::state
