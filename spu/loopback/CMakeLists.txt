glstream_add_spu(loopback SOURCES loopback.cpp LIBS glstream_packer glstream_unpacker glstream_wire_file glstream_glapi
                 glstream_client_memory glstream_client_memory_layer)
