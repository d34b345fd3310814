# The config file reader (TOML, via toml++). toml++ stays private: the public header
# speaks only of Config/Value.
add_library(glstream_config STATIC
  src/value.cpp
  src/toml_value.cpp
  src/parse.cpp
  src/override.cpp)
target_include_directories(glstream_config PUBLIC include)
target_link_libraries(glstream_config PUBLIC glstream_common PRIVATE PkgConfig::TOMLPP fmt::fmt)
