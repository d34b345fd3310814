glstream_add_spu(render SOURCES x.cpp)
