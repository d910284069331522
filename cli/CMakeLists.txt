# What every tool shares: the progress bar, argument parsing.
add_library(shardkit_cli_common STATIC common/progress_bar.cpp common/arguments.cpp common/tool.cpp)
target_include_directories(shardkit_cli_common PUBLIC common)
target_link_libraries(shardkit_cli_common PUBLIC shardkit_model PRIVATE shardkit_files)

add_executable(fracture fracture/main.cpp fracture/settings.cpp fracture/report.cpp)
target_include_directories(fracture PRIVATE fracture)
target_link_libraries(fracture PRIVATE shardkit_fracture shardkit_import shardkit_interchange
                                       shardkit_files shardkit_cli_common nlohmann_json::nlohmann_json)

add_executable(simulate simulate/main.cpp simulate/settings.cpp)
target_include_directories(simulate PRIVATE simulate)
target_link_libraries(simulate PRIVATE shardkit_sim shardkit_import shardkit_interchange shardkit_files shardkit_cli_common)

# render's front-end: settings, frame patterns, jobs (one thread per --jobs job) and
# --compare; the files directly in render/.
find_package(Threads REQUIRED)
add_executable(render render/main.cpp render/settings.cpp render/frame_pattern.cpp render/render_jobs.cpp
                      render/compare.cpp render/contact_sheet.cpp)
target_include_directories(render PRIVATE render)
target_link_libraries(render PRIVATE shardkit_render_core shardkit_image_compare shardkit_interchange
                                     shardkit_frames shardkit_files shardkit_cli_common shardkit_parallel
                                     Threads::Threads)

# Frame against frame, channel by channel: computation for render --compare and the
# golden-image tests, not a file format.
add_library(shardkit_image_compare STATIC render/image_compare/src/image_compare.cpp)
target_include_directories(shardkit_image_compare PUBLIC render/image_compare/include)
target_link_libraries(shardkit_image_compare PUBLIC shardkit_model)

# render's core: the Renderer (EGL surfaceless context, shaders, GPU scene, particles,
# render targets) behind core/include/shardkit/render/ (renderer.h, camera.h,
# gl_context.h); everything in core/src is private to it. The render front-end above
# and render_core_tests link it.
add_library(shardkit_render_core STATIC
  render/core/src/gl_context.cpp
  render/core/src/shaders.cpp
  render/core/src/scene_gpu.cpp
  render/core/src/shadow_casters.cpp
  render/core/src/camera.cpp
  render/core/src/lights.cpp
  render/core/src/particles_gpu.cpp
  render/core/src/frame_motion.cpp
  render/core/src/render_targets.cpp
  render/core/src/screen_tiles.cpp
  render/core/src/renderer.cpp)
target_include_directories(shardkit_render_core PUBLIC render/core/include PRIVATE render/core/src)
target_link_libraries(shardkit_render_core PUBLIC shardkit_model PRIVATE shardkit_parallel OpenGL::OpenGL OpenGL::EGL
                      ${CMAKE_DL_LIBS} meshoptimizer::meshoptimizer)
