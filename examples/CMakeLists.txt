# The seed's shot (issue 13): its fault-line terrain and its level files, in a small
# library the example tools and tests link.
add_library(shardkit_shot STATIC shot/terrain.cpp shot/level_file.cpp)
target_include_directories(shardkit_shot PUBLIC shot)
target_link_libraries(shardkit_shot PUBLIC shardkit_model PRIVATE shardkit_frames)

add_executable(make_terrain shot/make_terrain.cpp)
target_link_libraries(make_terrain PRIVATE shardkit_shot shardkit_interchange shardkit_cli_common)
