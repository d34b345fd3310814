glstream_add_spu(passthrough SOURCES passthrough.cpp)
