glstream_add_spu(wireframe SOURCES wireframe.cpp)
