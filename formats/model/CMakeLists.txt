# The data model: plain structs in headers, no code to link. A compiled base that
# every part shares can be added next to it as a second target here.
add_library(shardkit_model INTERFACE)
target_include_directories(shardkit_model INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
