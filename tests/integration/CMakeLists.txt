# Integration tests: programs run through `glstream run CONFIG -- PROGRAM` must
# render exactly like native Mesa. All run under a private Xvfb (with-xvfb).
# They need the launcher (target `glstream`), the interposer and the SPUs; when
# the launcher target does not exist the tests are not added.
if(NOT TARGET glstream)
  message(STATUS "tests/integration: no `glstream` target, integration tests not added")
  return()
endif()
if(NOT TARGET pngdiff OR NOT GLS_TEST_APPS)
  message(STATUS "tests/integration: tests/apps or tests/tools missing, integration tests not added")
  return()
endif()

set(harness ${CMAKE_CURRENT_SOURCE_DIR}/../harness)
# The apps whose every call the packer handles today, so that a recording holds the whole
# run (calls passed straight through are not recorded). two_threads is left out: it
# saves one image per window, which the replay check does not split yet.
set(GLS_RECORD_REPLAY_APPS display_lists immediate_lighting textures vertex_arrays core33 draw_id)
set(configs ${PROJECT_SOURCE_DIR}/configs)

foreach(app ${GLS_TEST_APPS})
  # Chain [render]: the picture must equal the native one bit for bit.
  add_test(NAME integration.local.${app}
    COMMAND ${harness}/with-xvfb ${harness}/compare-native
            --glstream $<TARGET_FILE:glstream> --config ${configs}/local.toml
            --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  # Chain [wireframe, render]: must equal the native run forced to GL_LINE.
  add_test(NAME integration.wireframe.${app}
    COMMAND ${harness}/with-xvfb ${harness}/compare-native
            --glstream $<TARGET_FILE:glstream> --config ${configs}/wireframe.toml
            --native-args "--polygon-mode line"
            --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  # Chain [print, render]: printing every call (libffi interception) changes nothing.
  add_test(NAME integration.print.${app}
    COMMAND ${harness}/with-xvfb ${harness}/compare-native
            --glstream $<TARGET_FILE:glstream> --config ${configs}/print.toml
            --set "print.file=\"/dev/null\""
            --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  # Chain [loopback, render]: every packable call packed and unpacked again changes nothing.
  add_test(NAME integration.loopback.${app}
    COMMAND ${harness}/with-xvfb ${harness}/compare-native
            --glstream $<TARGET_FILE:glstream> --config ${configs}/loopback.toml
            --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  set_tests_properties(integration.local.${app} integration.wireframe.${app} integration.print.${app}
                       integration.loopback.${app}
    PROPERTIES LABELS "integration" TIMEOUT 180)
endforeach()

# Recorded (configs/record.toml: loopback's `record` option) and replayed with
# `glstream replay`: the replay's last frame equals the native image (wire issue 3).
foreach(app ${GLS_RECORD_REPLAY_APPS})
  add_test(NAME integration.record_replay.${app}
    COMMAND ${harness}/with-xvfb ${harness}/record-replay
            --glstream $<TARGET_FILE:glstream> --configs ${configs} --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  set_tests_properties(integration.record_replay.${app} PROPERTIES LABELS "integration" TIMEOUT 180)
endforeach()
# A recording whose header names another opcode table is refused, not misread.
add_test(NAME integration.replay_refuses_other_opcode_table
  COMMAND ${harness}/with-xvfb ${harness}/record-replay --doctor-header
          --glstream $<TARGET_FILE:glstream> --configs ${configs} --pngdiff $<TARGET_FILE:pngdiff>
          -- $<TARGET_FILE:display_lists> --frames 2 --size ${GLS_TEST_APP_SIZE})
set_tests_properties(integration.replay_refuses_other_opcode_table PROPERTIES LABELS "integration" TIMEOUT 120)

# What print prints: decoded enums, return values, glstream's window/context calls.
add_test(NAME integration.print_decodes_calls
  COMMAND ${harness}/with-xvfb ${harness}/check-print
          --glstream $<TARGET_FILE:glstream> --config ${configs}/print.toml --frames 3
          --expect "glsContextCreate\\(context=1, shareContext=0, attribList=\\[.*GLS_DOUBLEBUFFER=1.*\\]\\)"
          --expect "glsWindowCreate\\(window=1, nativeWindow=[0-9]+, displayName=\":[0-9]+\", attribList=\\[.*GLS_WINDOW_WIDTH=64, GLS_WINDOW_HEIGHT=48.*\\]\\)"
          --expect "glsMakeCurrent\\(drawWindow=1, readWindow=1, context=1\\)"
          --expect "glGenLists\\(range=1\\) = [1-9][0-9]*"
          --expect "glNewList\\(list=[0-9]+, mode=GL_COMPILE\\)"
          --expect "glNewList\\(list=[0-9]+, mode=GL_COMPILE_AND_EXECUTE\\)"
          --expect "glCallLists\\(n=[0-9]+, type=GL_UNSIGNED_BYTE, lists=0x[0-9a-f]+\\)"
          --expect "glClear\\(mask=GL_COLOR_BUFFER_BIT\\)"
          --expect "glReadPixels\\(x=0, y=0, width=64, height=48, format=GL_RGBA, type=GL_UNSIGNED_BYTE, pixels=0x[0-9a-f]+\\)"
          --expect "glGetError\\(\\) = GL_NO_ERROR"
          -- $<TARGET_FILE:display_lists> --size 64x48)
set_tests_properties(integration.print_decodes_calls PROPERTIES LABELS "integration" TIMEOUT 120)

# Real applications through the local chain, saving frames in the render SPU.
find_program(GLXGEARS glxgears)
find_program(GLMARK2 glmark2)
if(GLXGEARS)
  add_test(NAME integration.glxgears_save_frames
    COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
            --glstream $<TARGET_FILE:glstream> --config ${configs}/local.toml
            --set render.exit_after_frames=30 --pngstat $<TARGET_FILE:pngstat>
            --min-frames 30 --nonblack all --timeout 60
            -- ${GLXGEARS})
  set_tests_properties(integration.glxgears_save_frames PROPERTIES
    LABELS "integration" TIMEOUT 180)
  # Through the wire protocol (loopback), the same frames must come out.
  add_test(NAME integration.loopback.glxgears_save_frames
    COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
            --glstream $<TARGET_FILE:glstream> --config ${configs}/loopback.toml
            --set render.exit_after_frames=30 --pngstat $<TARGET_FILE:pngstat>
            --min-frames 30 --nonblack all --timeout 60
            -- ${GLXGEARS})
  set_tests_properties(integration.loopback.glxgears_save_frames PROPERTIES
    LABELS "integration" TIMEOUT 180)
endif()
if(GLMARK2)
  add_test(NAME integration.glmark2_save_frames
    COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
            --glstream $<TARGET_FILE:glstream> --config ${configs}/local.toml
            --pngstat $<TARGET_FILE:pngstat> --min-frames 1 --nonblack any --timeout 60
            --expect-stdout "Score: [0-9]+"
            -- ${GLMARK2} -s 300x300 -b build:duration=0.5)
  set_tests_properties(integration.glmark2_save_frames PROPERTIES
    LABELS "integration" TIMEOUT 180)
  add_test(NAME integration.loopback.glmark2_save_frames
    COMMAND ${harness}/with-xvfb ${harness}/run-saving-frames
            --glstream $<TARGET_FILE:glstream> --config ${configs}/loopback.toml
            --pngstat $<TARGET_FILE:pngstat> --min-frames 1 --nonblack any --timeout 90
            --expect-stdout "Score: [0-9]+"
            -- ${GLMARK2} -s 300x300 -b build:duration=0.5 -b texture:duration=0.5 -b shading:duration=0.5)
  set_tests_properties(integration.loopback.glmark2_save_frames PROPERTIES
    LABELS "integration" TIMEOUT 180)
endif()

glstream_sanitizer_test_environment(LOADS_MESA)
