# Our own glTF files and tracks, which all three tools exchange: the parts GLB
# (write_gltf, read_parts), simulate's animation and CSV/JSON tracks, render's input
# reader, and the input hash stamped into outputs.
add_library(shardkit_interchange STATIC
  src/content_hash.cpp
  src/write_gltf.cpp
  src/write_animation.cpp
  src/track_check.cpp
  src/write_track.cpp
  src/read_parts.cpp
  src/read_render_input.cpp)
target_include_directories(shardkit_interchange PUBLIC include PRIVATE src)
target_link_libraries(shardkit_interchange
  PUBLIC shardkit_model shardkit_files  # the writers stage into an io::OutputSet
  PRIVATE shardkit_gltf_io shardkit_parallel nlohmann_json::nlohmann_json)
