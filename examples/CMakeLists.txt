# The seed's shot (issue 13): its fault-line terrain, its level files, its ships and
# the converter from a level to a shot, in a small library the example tools and
# tests link.
add_library(shardkit_shot STATIC shot/terrain.cpp shot/level_file.cpp shot/ship.cpp shot/level_shot.cpp)
target_include_directories(shardkit_shot PUBLIC shot)
target_link_libraries(shardkit_shot PUBLIC shardkit_model PRIVATE shardkit_frames)

add_executable(make_terrain shot/make_terrain.cpp)
target_link_libraries(make_terrain PRIVATE shardkit_shot shardkit_interchange shardkit_cli_common)

add_executable(level_to_shot shot/level_to_shot.cpp)
target_link_libraries(level_to_shot PRIVATE shardkit_shot shardkit_interchange shardkit_files shardkit_cli_common)
