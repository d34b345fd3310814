glstream_add_spu(send SOURCES send.cpp send_options.cpp stream.cpp statistics.cpp local_state.cpp program_cache.cpp program_resource_queries.cpp program_stages.cpp program_interface_queries.cpp
                 subroutine_queries.cpp
                 format_cache.cpp
                 LIBS glstream_packer glstream_client_memory glstream_net glstream_state glstream_glapi fmt::fmt Threads::Threads)
