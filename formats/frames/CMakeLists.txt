# render's frame images: EXR frames (read and write), PNG previews, and the decode of
# embedded PNG / JPEG textures.
# ZIP frames are deflated by ISA-L's igzip (src/exr_zip.cpp says why); Debian's
# libisal-dev ships a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
add_library(shardkit_frames STATIC
  src/half_floats.cpp
  src/exr.cpp
  src/exr_header.cpp
  src/exr_zip.cpp
  src/zlib_level1.cpp
  src/png_preview.cpp
  src/decode_image.cpp)
target_include_directories(shardkit_frames PUBLIC include PRIVATE src)
target_link_libraries(shardkit_frames
  PUBLIC shardkit_model shardkit_files  # the writers stage into an io::OutputSet
  PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::STB PkgConfig::ISAL shardkit_parallel)
