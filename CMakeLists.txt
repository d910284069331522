cmake_minimum_required(VERSION 3.25)
project(shardkit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Determinism: no fused multiply-add contraction, so the same source gives the same
# bits on every machine that runs this build. --version prints these flags.
set(SHARDKIT_DETERMINISM_FLAGS "-ffp-contract=off -fno-tree-slp-vectorize")
# -fno-tree-slp-vectorize: GCC 12.2 at -O2 and above drops the float rounding in
# `Vec3{float(x), float(y), float(z)}` widened back to double for two of the three
# members when it vectorises the block (tests/formats/toolchain_test.cpp replays it).
# Loop vectorisation, which the particle loops use, stays on.
add_compile_options(-ffp-contract=off -fno-tree-slp-vectorize -Wall -Wextra)

option(SHARDKIT_BUILD_TESTS "Build the GoogleTest suite" ON)
# `make sanitize`: AddressSanitizer and UndefinedBehaviorSanitizer on every target, the
# tests included; UB stops the run instead of printing and going on.
option(SHARDKIT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SHARDKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# `make tsan`: ThreadSanitizer on every target; the parallel paths' tests run under it.
option(SHARDKIT_TSAN "Build with -fsanitize=thread" OFF)
if(SHARDKIT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# `make fuzz`: clang's libFuzzer targets (tests/fuzz) over libraries built with coverage
# and ASan + UBSan; the suite itself is not built in this configuration.
option(SHARDKIT_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(SHARDKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHARDKIT_FUZZ needs clang (CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(SHARDKIT_BUILD_TESTS OFF)
endif()

# Dependencies: names and pitfalls are in ../shared/notes/dependencies.md.
find_package(PkgConfig REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)  # only for its header; we compile our own TU with Draco
find_package(draco CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenEXR 3.1 CONFIG REQUIRED)  # render's EXR frames (formats/frames/src/exr.cpp)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(TBB CONFIG REQUIRED)  # the parallel layer (formats/parallel)
find_package(meshoptimizer CONFIG REQUIRED)  # render's shadow casters (cli/render/core/src/shadow_casters.cpp)
# render: libOpenGL + libEGL through glvnd (software Mesa llvmpipe by default).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

configure_file(formats/model/include/shardkit/build_info.h.in
               ${CMAKE_BINARY_DIR}/generated/shardkit/build_info.h @ONLY)

add_subdirectory(formats)
add_subdirectory(libfracture)
add_subdirectory(libsim)
add_subdirectory(cli)
add_subdirectory(examples)

if(SHARDKIT_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SHARDKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
