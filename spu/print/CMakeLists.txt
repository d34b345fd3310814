glstream_add_spu(print SOURCES print.cpp format_call.cpp LIBS glstream_glapi fmt::fmt)
