find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers: procedural shapes, mesh invariants, the glTF validator.
add_library(shardkit_test_support STATIC
  support/shapes.cpp
  support/invariants.cpp
  support/gltf_validator.cpp)
target_include_directories(shardkit_test_support PUBLIC support)
target_link_libraries(shardkit_test_support PUBLIC shardkit_model GTest::gtest)
target_compile_definitions(shardkit_test_support PUBLIC
  SHARDKIT_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-outputs"
  SHARDKIT_VALIDATOR="${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs"
  SHARDKIT_SHARED_MESHES="${CMAKE_SOURCE_DIR}/../shared/data/meshes")

function(shardkit_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE shardkit_test_support ${ARGN} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# write_gltf_test parses the writer's output with tinygltf itself (shardkit_gltf_io
# holds its one implementation TU), so no reader bug can hide a writer bug.
shardkit_test_binary(formats_tests formats shardkit_import shardkit_interchange shardkit_frames shardkit_parallel
                     shardkit_gltf_io)
if(TARGET formats_tests)
  target_include_directories(formats_tests PRIVATE ${CMAKE_SOURCE_DIR}/formats/frames/src)  # half_floats.h
  target_link_libraries(formats_tests PRIVATE OpenEXR::OpenEXR)  # reads Nuke's motion channels directly
  find_package(ZLIB REQUIRED)
  target_link_libraries(formats_tests PRIVATE ZLIB::ZLIB)  # inflates the ZIP writer's streams
endif()
shardkit_test_binary(fracture_tests fracture shardkit_fracture shardkit_parallel)
if(TARGET fracture_tests)
  # The cell tests check exact cap vertices before parts move to their pivots.
  target_include_directories(fracture_tests PRIVATE ${CMAKE_SOURCE_DIR}/libfracture/src)
endif()
shardkit_test_binary(sim_tests sim shardkit_sim shardkit_parallel)  # its private headers use the parallel layer
if(TARGET sim_tests)
  # The engine's tests reach its private headers (particles.h, simulation.h, ...).
  target_include_directories(sim_tests PRIVATE ${CMAKE_SOURCE_DIR}/libsim/src)
endif()
shardkit_test_binary(pipeline_tests pipeline shardkit_import shardkit_interchange shardkit_frames nlohmann_json::nlohmann_json)
if(TARGET pipeline_tests)
  # Pipeline tests run the real command line.
  target_compile_definitions(pipeline_tests PRIVATE
    SHARDKIT_FRACTURE_EXE="$<TARGET_FILE:fracture>"
    SHARDKIT_SIMULATE_EXE="$<TARGET_FILE:simulate>"
    SHARDKIT_RENDER_EXE="$<TARGET_FILE:render>"
    SHARDKIT_GOLDENS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/goldens"
    SHARDKIT_BLENDER_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/tools/blender_check.py"
    SHARDKIT_BLENDER_HIERARCHY="${CMAKE_CURRENT_SOURCE_DIR}/tools/blender_hierarchy.py"
    SHARDKIT_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
    SHARDKIT_BUILD_DIR="${CMAKE_BINARY_DIR}"
    SHARDKIT_MAKE_TERRAIN_EXE="$<TARGET_FILE:make_terrain>"
    SHARDKIT_LEVEL_TO_SHOT_EXE="$<TARGET_FILE:level_to_shot>")
  add_dependencies(pipeline_tests fracture simulate render make_terrain level_to_shot)
endif()

# Committed digests of every library call's output (Box2D-style determinism check).
shardkit_test_binary(digest_tests digests shardkit_fracture shardkit_sim shardkit_interchange shardkit_render_core)

# The seed's shot (examples/shot): terrain, level files, ships and the converter (whose
# scripts the tests parse with libsim's own parser).
shardkit_test_binary(shot_tests shot shardkit_shot shardkit_import shardkit_interchange shardkit_sim)

# Benchmarks: built by `make bench`, never timed in tests.
add_executable(write_bench EXCLUDE_FROM_ALL bench/write_bench.cpp)
target_link_libraries(write_bench PRIVATE shardkit_interchange shardkit_cli_common)
add_executable(fracture_bench EXCLUDE_FROM_ALL bench/fracture_bench.cpp)
target_link_libraries(fracture_bench PRIVATE shardkit_fracture shardkit_import shardkit_parallel shardkit_cli_common)
add_executable(particles_bench EXCLUDE_FROM_ALL bench/particles_bench.cpp)
target_include_directories(particles_bench PRIVATE ${CMAKE_SOURCE_DIR}/libsim/src)
target_link_libraries(particles_bench PRIVATE shardkit_sim shardkit_parallel)

# render's GL core, on Mesa's software rasteriser (EGL surfaceless).
shardkit_test_binary(render_core_tests render shardkit_render_core shardkit_image_compare)
if(TARGET render_core_tests)
  # Some unit tests reach the core's internals (screen_tiles.h, particles_gpu.h's
  # sorted_particles, scene_gpu.h, shadow_casters.h); the rest include shardkit/render/ only.
  target_include_directories(render_core_tests PRIVATE ${CMAKE_SOURCE_DIR}/cli/render/core/src)
endif()
add_executable(exr_bench EXCLUDE_FROM_ALL bench/exr_bench.cpp)
target_link_libraries(exr_bench PRIVATE shardkit_frames)
add_executable(render_bench EXCLUDE_FROM_ALL bench/render_bench.cpp)
target_link_libraries(render_bench PRIVATE shardkit_render_core shardkit_fracture shardkit_interchange
                                           shardkit_frames)

# The fuzz targets' replay over their seeds and past findings (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
