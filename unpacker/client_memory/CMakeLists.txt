# The server side of client-side memory: a dispatch layer the decoder's user composes
# in front of its chain (include/glstream/client_memory_layer.h).
add_library(glstream_client_memory_layer STATIC client_memory_layer.cpp program_interface_reply.cpp
            format_facts_reply.cpp program_resources_reply.cpp)
target_include_directories(glstream_client_memory_layer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glstream_client_memory_layer PUBLIC glstream_wire_model glstream_pixel_layout glstream_common
                      PRIVATE fmt::fmt)
