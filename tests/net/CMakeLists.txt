# Network tests (docs/network.md): unit tests of net/ and the server's serializer over
# inproc/ipc, and integration tests with real processes, sockets and a private Xvfb.
set(harness ${PROJECT_SOURCE_DIR}/tests/harness)
if(TARGET gls_test_app_common)
  add_executable(parallel_parts ${PROJECT_SOURCE_DIR}/tests/apps/parallel_parts.cpp)
  target_link_libraries(parallel_parts PRIVATE gls_test_app_common)
  set_target_properties(parallel_parts PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
  # The oracles' apps (net-scenario runs them natively and through send).
  foreach(app state_queries program_queries program_resources buffer_errors refused_queries list_queries sync_waits large_uploads setter_forms
              format_queries name_queries subroutine_queries)
    add_executable(${app} ${app}.cpp)
    target_link_libraries(${app} PRIVATE gls_test_app_common)
    set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
  endforeach()
endif()

add_executable(net_probe net_probe.cpp)
target_link_libraries(net_probe PRIVATE glstream_net)
set_target_properties(net_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)

# Integration scenarios (net-scenario documents each). They need the launcher, the
# interposer, the send and render SPUs and pngdiff.
if(TARGET glstream AND TARGET glstream_spu_send AND TARGET glstream_spu_render AND TARGET pngdiff AND TARGET parallel_parts
   AND TARGET state_queries AND TARGET buffer_errors AND TARGET program_queries AND TARGET program_resources AND TARGET refused_queries
   AND TARGET list_queries AND TARGET sync_waits AND TARGET format_queries)
  set(scenario ${CMAKE_CURRENT_SOURCE_DIR}/net-scenario --bin $<TARGET_FILE_DIR:glstream>
               --tests-bin ${PROJECT_BINARY_DIR}/tests/bin --configs ${PROJECT_SOURCE_DIR}/configs)
  add_test(NAME net.send_equals_native
    COMMAND ${harness}/with-xvfb ${scenario} frames send.toml --app-args "--all-ranks --ranks 4 --frames 5")
  add_test(NAME net.parallel_2_semaphores_equal_reference
    COMMAND ${harness}/with-xvfb ${scenario} frames parallel-2.toml --app-args "--frames 5"
            --reference-args "--all-ranks --ranks 2 --frames 5")
  add_test(NAME net.parallel_4_semaphores_equal_reference
    COMMAND ${harness}/with-xvfb ${scenario} frames parallel-4.toml --app-args "--frames 5"
            --reference-args "--all-ranks --ranks 4 --frames 5")
  add_test(NAME net.parallel_4_barriers_equal_reference
    COMMAND ${harness}/with-xvfb ${scenario} frames parallel-4.toml --app-args "--sync barriers --frames 5"
            --reference-args "--all-ranks --ranks 4 --sync barriers --frames 5")
  add_test(NAME net.send_answers_queries_locally COMMAND ${harness}/with-xvfb ${scenario} local-queries)
  add_test(NAME net.send_answers_program_queries_locally COMMAND ${harness}/with-xvfb ${scenario} program-queries)
  add_test(NAME net.send_answers_program_resource_queries_locally
           COMMAND ${harness}/with-xvfb ${scenario} program-resources)
  add_test(NAME net.send_answers_subroutine_queries_locally
           COMMAND ${harness}/with-xvfb ${scenario} subroutine-queries)
  add_test(NAME net.send_answers_list_queries_locally COMMAND ${harness}/with-xvfb ${scenario} list-queries)
  add_test(NAME net.send_answers_setter_forms_locally COMMAND ${harness}/with-xvfb ${scenario} setter-forms)
  add_test(NAME net.send_answers_format_queries_locally COMMAND ${harness}/with-xvfb ${scenario} format-queries)
  add_test(NAME net.send_buffer_errors_as_native COMMAND ${harness}/with-xvfb ${scenario} buffer-errors)
  add_test(NAME net.send_waits_for_syncs_as_native COMMAND ${harness}/with-xvfb ${scenario} sync-waits)
  add_test(NAME net.send_leaves_refused_outputs_alone COMMAND ${harness}/with-xvfb ${scenario} refused-queries)
  add_test(NAME net.send_translates_returned_names COMMAND ${harness}/with-xvfb ${scenario} returned-names)
  add_test(NAME net.parallel_picture_depends_on_order COMMAND ${harness}/with-xvfb ${scenario} order-matters)
  add_test(NAME net.parallel_4_ranks_started_by_mpirun
    COMMAND ${harness}/with-xvfb ${scenario} mpirun --app-args "--sync barriers --frames 5"
            --reference-args "--all-ranks --ranks 4 --sync barriers --frames 5")
  add_test(NAME net.remote_server_through_ssh
    COMMAND ${harness}/with-xvfb ${scenario} remote-ssh
            ${CMAKE_CURRENT_SOURCE_DIR}/configs/remote-send.toml --app-args "--all-ranks --ranks 3 --frames 3")
  # Two simulated hosts: the server in a network namespace over a veth pair. Needs root and
  # `ip netns`, so opt-in: cmake -DGLS_NETNS_TESTS=ON (net-scenario netns).
  option(GLS_NETNS_TESTS "Add net.server_in_network_namespace (needs root and ip netns)" OFF)
  if(GLS_NETNS_TESTS)
    add_test(NAME net.server_in_network_namespace
      COMMAND ${harness}/with-xvfb ${scenario} netns --app-args "--all-ranks --ranks 3 --frames 3")
  endif()
  add_test(NAME net.kill_clients_barriers COMMAND ${harness}/with-xvfb ${scenario} kill-clients --app-args "--sync barriers")
  add_test(NAME net.kill_clients_semaphores COMMAND ${harness}/with-xvfb ${scenario} kill-clients --app-args "--sync semaphores")
  foreach(s kill-server stop-server default-loopback statistics-on-signal kill-client rank-never-connects two-jobs garbage mismatch curve)
    add_test(NAME net.${s} COMMAND ${harness}/with-xvfb ${scenario} ${s})
  endforeach()
  get_property(net_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${net_tests} PROPERTIES LABELS "integration;net" TIMEOUT 180)
endif()

add_executable(glstream_net_tests net_unit_test.cpp shared_memory_test.cpp remote_command_test.cpp ${PROJECT_SOURCE_DIR}/launcher/remote_command.cpp)
target_include_directories(glstream_net_tests PRIVATE ${PROJECT_SOURCE_DIR}/launcher ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(glstream_net_tests PRIVATE glstream_server glstream_packer fmt::fmt GTest::gtest_main)
if(GLS_SANITIZE)
  target_sources(glstream_net_tests PRIVATE lsan_suppressions.cpp)
endif()
gtest_discover_tests(glstream_net_tests TEST_PREFIX net.unit. PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)

# Every test app through configs/send.toml against native (compare-native: the app reads
# its own picture back, a glReadPixels round trip), and glxgears/glmark2 through it.
if(TARGET glstream AND GLS_TEST_APPS)
  foreach(app ${GLS_TEST_APPS})
    add_test(NAME net.send.${app}
      COMMAND ${harness}/with-xvfb ${harness}/compare-native
              --glstream $<TARGET_FILE:glstream> --config ${PROJECT_SOURCE_DIR}/configs/send.toml
              --pngdiff $<TARGET_FILE:pngdiff>
              -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
    set_tests_properties(net.send.${app} PROPERTIES LABELS "integration;net" TIMEOUT 180)
  endforeach()
  # The socket path (send.shared_memory=off; net.send.* may use shared memory, the
  # default on the launcher's ipc socket, spu/send/README.md): the same pictures. These
  # apps' arrays are below the 64 KiB blob threshold and travel inside the records
  # either way; net.send_large_uploads_through_* below carry blobs on both paths.
  foreach(app textures vertex_arrays)
    add_test(NAME net.send_through_the_socket.${app}
      COMMAND ${harness}/with-xvfb ${harness}/compare-native
              --glstream $<TARGET_FILE:glstream> --config ${PROJECT_SOURCE_DIR}/configs/send.toml
              --set send.shared_memory=off --pngdiff $<TARGET_FILE:pngdiff>
              -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
    set_tests_properties(net.send_through_the_socket.${app} PROPERTIES LABELS "integration;net" TIMEOUT 180)
  endforeach()
  # Arrays of 768 KiB and 1 MiB per frame, overwritten by the app right after each call:
  # through shared memory (the default) and through the socket, the pictures are native's.
  if(TARGET large_uploads)
    foreach(path shared_memory socket)
      set(shared auto)
      if(path STREQUAL socket)
        set(shared off)
      endif()
      add_test(NAME net.send_large_uploads_through_${path}
        COMMAND ${harness}/with-xvfb ${harness}/compare-native
                --glstream $<TARGET_FILE:glstream> --config ${PROJECT_SOURCE_DIR}/configs/send.toml
                --set send.shared_memory=${shared} --pngdiff $<TARGET_FILE:pngdiff>
                -- $<TARGET_FILE:large_uploads> --frames 5 --size ${GLS_TEST_APP_SIZE})
      set_tests_properties(net.send_large_uploads_through_${path} PROPERTIES LABELS "integration;net" TIMEOUT 180)
    endforeach()
  endif()
  find_program(GLXGEARS glxgears)
  find_program(GLMARK2 glmark2)
  if(GLXGEARS)
    add_test(NAME net.send.glxgears_save_frames
      COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
              --glstream $<TARGET_FILE:glstream> --config ${PROJECT_SOURCE_DIR}/configs/send.toml
              --set send.exit_after_frames=30 --pngstat $<TARGET_FILE:pngstat>
              --min-frames 30 --nonblack all --timeout 60 -- ${GLXGEARS})
    set_tests_properties(net.send.glxgears_save_frames PROPERTIES LABELS "integration;net" TIMEOUT 180)
  endif()
  if(GLMARK2)
    add_test(NAME net.send.glmark2_save_frames
      COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
              --glstream $<TARGET_FILE:glstream> --config ${PROJECT_SOURCE_DIR}/configs/send.toml
              --pngstat $<TARGET_FILE:pngstat> --min-frames 1 --nonblack any --timeout 60
              --expect-stdout "Score: [0-9]+" -- ${GLMARK2} -s 300x300 -b build:duration=0.5)
    set_tests_properties(net.send.glmark2_save_frames PROPERTIES LABELS "integration;net" TIMEOUT 180)
  endif()
endif()

glstream_sanitizer_test_environment(LOADS_MESA)
