# Internal to shardkit_import and shardkit_interchange, which both read glTF: loading
# (with the one tinygltf implementation, see gltf_load.cpp), accessors, node
# transforms and the JSON helpers, compiled once. Its headers (src/) are no public API.
add_library(shardkit_gltf_io STATIC
  src/gltf_load.cpp
  src/gltf_draco_json.cpp
  src/glb_json.cpp
  src/gltf_accessor.cpp
  src/gltf_transform.cpp
  src/image_bytes.cpp)
target_include_directories(shardkit_gltf_io PUBLIC src)
target_link_libraries(shardkit_gltf_io
  PUBLIC shardkit_model nlohmann_json::nlohmann_json  # glb_json.h exposes nlohmann::json
  PRIVATE shardkit_files)
