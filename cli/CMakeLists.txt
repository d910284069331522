# What every tool shares: the progress bar, argument parsing.
add_library(shardkit_cli_common STATIC common/progress_bar.cpp common/arguments.cpp)
target_include_directories(shardkit_cli_common PUBLIC common)
target_link_libraries(shardkit_cli_common PUBLIC shardkit_model)

add_executable(fracture fracture/main.cpp fracture/settings.cpp fracture/report.cpp)
target_include_directories(fracture PRIVATE fracture)
target_link_libraries(fracture PRIVATE shardkit_fracture shardkit_import shardkit_interchange
                                       shardkit_cli_common nlohmann_json::nlohmann_json)

add_executable(simulate simulate/main.cpp simulate/settings.cpp)
target_include_directories(simulate PRIVATE simulate)
target_link_libraries(simulate PRIVATE shardkit_sim shardkit_interchange shardkit_cli_common)

# render's command line; one thread per --jobs job.
find_package(Threads REQUIRED)
add_executable(render render/main.cpp render/settings.cpp render/frame_pattern.cpp render/render_jobs.cpp
                      render/compare.cpp)
target_include_directories(render PRIVATE render)
target_link_libraries(render PRIVATE shardkit_render_core shardkit_image_compare shardkit_interchange
                                     shardkit_frames shardkit_cli_common Threads::Threads)

# Frame against frame, channel by channel: computation for render --compare and the
# golden-image tests, not a file format.
add_library(shardkit_image_compare STATIC render/image_compare/src/image_compare.cpp)
target_include_directories(shardkit_image_compare PUBLIC render/image_compare/include)
target_link_libraries(shardkit_image_compare PUBLIC shardkit_model)

# render's GL core: EGL surfaceless context, shaders, GPU scene, particles, camera.
# The render CLI and render_core_tests link it.
add_library(shardkit_render_core STATIC
  render/gl_context.cpp
  render/shaders.cpp
  render/scene_gpu.cpp
  render/camera.cpp
  render/lights.cpp
  render/particles_gpu.cpp
  render/render_targets.cpp
  render/screen_tiles.cpp
  render/renderer.cpp)
target_include_directories(shardkit_render_core PUBLIC render)
target_link_libraries(shardkit_render_core PUBLIC shardkit_model PRIVATE OpenGL::OpenGL OpenGL::EGL)
