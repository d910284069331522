# The data model (headers only) and all file IO.
add_library(shardkit_model INTERFACE)
target_include_directories(shardkit_model INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)

add_library(shardkit_formats STATIC
  src/atomic_file.cpp
  src/content_hash.cpp
  src/read_model.cpp
  src/read_obj.cpp
  src/read_ply.cpp
  src/read_stl.cpp
  src/read_off.cpp
  src/read_draco.cpp
  src/read_gltf.cpp
  src/mesh_builder.cpp
  src/sniff.cpp
  src/image_bytes.cpp
  src/ply_format.cpp
  src/gltf_load.cpp
  src/glb_json.cpp
  src/gltf_accessor.cpp
  src/gltf_materials.cpp
  src/gltf_transform.cpp
  src/gltf_draco.cpp
  src/gltf_draco_json.cpp
  src/draco_decode.cpp
  src/write_gltf.cpp
  src/read_parts.cpp
  src/write_animation.cpp
  src/write_track.cpp
  src/track_check.cpp
  src/read_render_input.cpp
  src/exr.cpp
  src/half_floats.cpp
  src/image_compare.cpp
  src/png_preview.cpp
  src/decode_image.cpp
  src/tinygltf_impl.cpp)
target_include_directories(shardkit_formats PUBLIC include PRIVATE src)
target_link_libraries(shardkit_formats
  PUBLIC shardkit_model
  PRIVATE draco::draco PkgConfig::STB nlohmann_json::nlohmann_json
          tinyobjloader::tinyobjloader_double
          OpenEXR::OpenEXR)
