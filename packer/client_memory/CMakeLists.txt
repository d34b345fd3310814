# Client-side memory (include/glstream/client_memory.h): the packer entries for client
# arrays, pixel transfers and buffer maps; pixel_layout is shared with the server's
# layer (unpacker/client_memory), which checks byte counts with the same arithmetic.
# pixel_readbacks (the readback commands' sizes and calls) likewise.
add_library(glstream_pixel_layout STATIC pixel_layout.cpp pixel_readbacks.cpp)
target_include_directories(glstream_pixel_layout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glstream_pixel_layout PUBLIC glstream_glapi glstream_wire_model)

add_library(glstream_client_memory STATIC
  client_memory.cpp client_state.cpp client_tracking.cpp client_arrays.cpp
  client_array_element.cpp client_pixels.cpp client_maps.cpp client_queries.cpp
  client_gets.cpp client_indirect.cpp client_multi_draw.cpp client_readbacks.cpp
  client_render_mode.cpp)
target_link_libraries(glstream_client_memory PUBLIC glstream_packer glstream_pixel_layout)
