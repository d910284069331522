# Mesh import for fracture: OBJ (+MTL), PLY, STL, OFF, glTF/GLB and Draco into a Model.
add_library(shardkit_import STATIC
  src/read_model.cpp
  src/sniff.cpp
  src/mesh_builder.cpp
  src/read_obj.cpp
  src/ply_format.cpp
  src/read_ply.cpp
  src/read_stl.cpp
  src/read_off.cpp
  src/draco_decode.cpp
  src/read_draco.cpp
  src/gltf_draco.cpp
  src/gltf_materials.cpp
  src/read_gltf.cpp
  src/read_points.cpp)
target_include_directories(shardkit_import PUBLIC include PRIVATE src)
target_link_libraries(shardkit_import
  PUBLIC shardkit_model shardkit_files  # read_model.h offers read_file.h's helpers
  PRIVATE shardkit_gltf_io draco::draco tinyobjloader::tinyobjloader_double)
