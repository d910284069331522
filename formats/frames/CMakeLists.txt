# render's frame images: EXR frames (read and write), PNG previews, and the decode of
# embedded PNG / JPEG textures.
add_library(shardkit_frames STATIC
  src/half_floats.cpp
  src/exr.cpp
  src/exr_header.cpp
  src/png_preview.cpp
  src/decode_image.cpp)
target_include_directories(shardkit_frames PUBLIC include PRIVATE src)
target_link_libraries(shardkit_frames
  PUBLIC shardkit_model shardkit_files  # the writers stage into an io::OutputSet
  PRIVATE OpenEXR::OpenEXR PkgConfig::STB)
