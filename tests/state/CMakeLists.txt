# State tracker oracles (label quick): differential against real Mesa through OSMesa
# (dlopen, never linked), Diff and Switch applied to real contexts, and dirty bits.
# Real Mesa through OSMesa, for these oracles and tests/wire's client-memory tests.
add_library(glstream_osmesa_gl STATIC osmesa_gl.cpp)
target_link_libraries(glstream_osmesa_gl PUBLIC glstream_glapi ${CMAKE_DL_LIBS})
target_include_directories(glstream_osmesa_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(glstream_state_tests
  state_oracle.cpp
  attrib_stack_oracle.cpp
  display_list_oracle.cpp
  display_lists_test.cpp
  legacy_oracle.cpp
  evaluator_map_oracle.cpp
  evaluator_maps_test.cpp
  legacy_array_oracle.cpp
  legacy_arrays_test.cpp
  values_by_pname_test.cpp
  render_modes_test.cpp
  raster_position_test.cpp
  attrib_stacks_test.cpp
  vertex_array_oracle.cpp
  framebuffer_oracle.cpp
  framebuffer_objects_test.cpp
  attachment_oracle.cpp
  framebuffer_attachments_test.cpp
  vertex_arrays_test.cpp
  buffer_oracle.cpp
  buffer_objects_test.cpp
  differential_test.cpp
  diff_test.cpp
  dirty_bits_test.cpp
  indexed_state_test.cpp
  material_test.cpp
  server_strings_test.cpp
  image_units_test.cpp
  multi_binds_test.cpp
  texture_objects_test.cpp
  texture_levels_test.cpp
  current_attrib_variants_test.cpp)
target_link_libraries(glstream_state_tests PRIVATE glstream_state glstream_osmesa_gl glstream_spu_loader GTest::gtest_main)
# current_attrib_variants_test.cpp calls commands generically (forward_call, loader_internal.h).
target_include_directories(glstream_state_tests PRIVATE ${PROJECT_SOURCE_DIR}/spu/loader)
gtest_discover_tests(glstream_state_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS quick ${GLS_MESA_GTEST_PROPERTIES})
# The long randomized variant: 150,000 sequences, each from state shown equal (a fresh Mesa
# context after an uncompared one), about 160 s of CPU on the 2-core VM (1.05 ms a
# sequence). Not in sanitizer builds, where it takes over 5 minutes and exercises no code the
# quick variant misses.
if(NOT GLS_SANITIZE)
  add_test(NAME state_differential_long COMMAND glstream_state_tests --gtest_filter=StateDifferential.*)
  # The suite's longest test: started first, so the others fill the other core meanwhile.
  set_tests_properties(state_differential_long PROPERTIES COST 10000)
  set_tests_properties(state_differential_long PROPERTIES LABELS integration ENVIRONMENT GLS_STATE_SEQUENCES=150000
    TIMEOUT 900)
endif()
glstream_sanitizer_test_environment(LOADS_MESA)
