# The state tracker (DESIGN.md §6): state_items.py describes the state; gen_state.py
# turns it into C++ in the build tree at build time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(state_gen_dir ${PROJECT_BINARY_DIR}/generated/state_tracker)
set(state_gen_outputs
  ${state_gen_dir}/glstream/state/values.h
  ${state_gen_dir}/glstream/state/context_methods.inc
  ${state_gen_dir}/glstream/state/generated.cpp
  ${state_gen_dir}/glstream/state/random_calls.inc)
add_custom_command(
  OUTPUT ${state_gen_outputs}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_state.py
          --items ${CMAKE_CURRENT_SOURCE_DIR}/state_items.py --out-dir ${state_gen_dir} --gl-xml ${GLS_GL_XML}
          --pack-records ${PROJECT_BINARY_DIR}/generated/wire/glstream/wire_pack_records.h
  DEPENDS gen_state.py state_items.py display_lists.py current_attrib_variants.py ${PROJECT_SOURCE_DIR}/glapi/gen_glapi.py
          ${PROJECT_BINARY_DIR}/generated/wire/glstream/wire_pack_records.h
  COMMENT "Generating the state tracker from state_items.py")
add_custom_target(glstream_state_generated DEPENDS ${state_gen_outputs})
# Display lists record tracked calls as wire records (the packer's list of them).
add_dependencies(glstream_state_generated glstream_wire_generated)

add_library(glstream_state STATIC
  bits.cpp
  buffer_objects.cpp
  context.cpp
  materials.cpp
  planes.cpp
  texture_env.cpp
  image_units.cpp
  texture_objects.cpp
  texture_levels.cpp
  framebuffer_objects.cpp
  framebuffer_attachments.cpp
  framebuffer_buffers.cpp
  renderbuffer_storage.cpp
  attrib_stacks.cpp
  display_lists.cpp
  render_modes.cpp
  pixel_maps.cpp
  evaluator_maps.cpp
  raster_position.cpp
  client_arrays.cpp
  legacy_arrays.cpp
  vertex_arrays.cpp
  vertex_array_multi_binds.cpp
  multi_binds.cpp
  vertex_attribs.cpp
  matrix_stacks.cpp
  server_strings.cpp
  tracking_queries.cpp
  ${state_gen_dir}/glstream/state/generated.cpp)
add_dependencies(glstream_state glstream_state_generated)
target_include_directories(glstream_state PUBLIC include ${state_gen_dir})
target_link_libraries(glstream_state PUBLIC glstream_glapi_headers)
# Display lists: recorded with the packer, replayed with the unpacker (display_lists.cpp).
target_link_libraries(glstream_state PRIVATE glstream_packer glstream_unpacker)
